// SPDX-License-Identifier: AGPL-3.0-or-later
// What the Cylinder and 2D Sketch tools (paper section 4.1, Fig. 7) show and edit. A stroke drawn
// on the screen is projected onto a canvas plane parallel to the screen through the model's
// center. Cylinder: the stroke's best-fit circle gives the center and radius, the canvas normal the
// axis; the radius and the center are then dragged on the canvas. 2D Sketch: the stroke becomes
// evenly spaced 2D Hermite constraints on the canvas, dragged and turned like Freeform ones. The
// canvas moves with its center handle and turns with Ctrl+drag. vtkSheetStrokeWidget maps the mouse.
#ifndef vtkSheetStrokeRepresentation_h
#define vtkSheetStrokeRepresentation_h

#include "DualSheetWidgetsModule.h"
#include "vtkSheetToolRepresentation.h"

#include <memory>

class vtkDoubleArray;

class DUALSHEETWIDGETS_EXPORT vtkSheetStrokeRepresentation : public vtkSheetToolRepresentation
{
public:
  static vtkSheetStrokeRepresentation* New();
  vtkTypeMacro(vtkSheetStrokeRepresentation, vtkSheetToolRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    Cylinder = 0,
    Sketch = 1
  };
  void SetMode(int mode);
  vtkGetMacro(Mode, int);

  // Cylinder mode: vtkCylinder's parameters.
  void SetCenter(double x, double y, double z);
  void SetAxis(double x, double y, double z);
  void SetRadius(double radius);
  double* GetCenter() VTK_SIZEHINT(3);
  double* GetAxis() VTK_SIZEHINT(3);
  double GetRadius() const;

  // Sketch mode: vtkSketchRBFFunction's canvas and constraints (u v gu gv each).
  void SetOrigin(double x, double y, double z);
  void SetNormal(double x, double y, double z);
  void SetUp(double x, double y, double z);
  double* GetOrigin() VTK_SIZEHINT(3);
  double* GetNormal() VTK_SIZEHINT(3);
  double* GetUp() VTK_SIZEHINT(3);
  void SetNumberOfConstraints(int count);
  void SetConstraint(int index, double u, double v, double gu, double gv);
  vtkDoubleArray* GetConstraints();
  int GetNumberOfConstraints() const;
  // How many constraints a sketch stroke becomes.
  vtkSetClampMacro(StrokeConstraintCount, int, 2, 64);
  vtkGetMacro(StrokeConstraintCount, int);

  // The tools' actions, in display coordinates.
  void StartStroke(const double display[2]);
  void ExtendStroke(const double display[2]);
  // Fits the stroke; false (the sheet unchanged, the reason in GetStrokeError) when nothing fits.
  bool EndStroke();
  const char* GetStrokeError() const;
  bool IsStroking() const;
  // Selects the handle under the cursor: the canvas center, the radius, or a sketch constraint.
  bool SelectHandle(const double display[2]);
  vtkGetMacro(SelectedHandle, int);
  bool MoveSelectedHandle(const double display[2]);
  // Turns the selected sketch constraint's gradient in the canvas.
  bool TurnSelectedConstraint(double radians);
  bool RemoveSelectedConstraint();
  // Turns the canvas about its own V and U axes through its center, the sheet with it.
  bool RotateCanvas(double aboutV, double aboutU);

  void PlaceWidget(double bounds[6]) override;
  void BuildRepresentation() override;
  int ComputeInteractionState(int x, int y, int modify = 0) override;
  double* GetBounds() override;

protected:
  vtkSheetStrokeRepresentation();
  ~vtkSheetStrokeRepresentation() override;

  int Mode = Cylinder;
  int StrokeConstraintCount = 6;
  int SelectedHandle = -1; // 0 the canvas center, 1 the radius, 1 + k sketch constraint k

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkSheetStrokeRepresentation(const vtkSheetStrokeRepresentation&) = delete;
  void operator=(const vtkSheetStrokeRepresentation&) = delete;
};

#endif

// SPDX-License-Identifier: AGPL-3.0-or-later
// What the Freeform tool (paper section 4.1, Fig. 6) shows and edits: the Hermite constraints of
// one freeform sheet as points with arrows, and a preview of the sheet through them. Actions take
// display coordinates; vtkFreeformSheetWidget maps mouse and keys onto them.
#ifndef vtkFreeformSheetRepresentation_h
#define vtkFreeformSheetRepresentation_h

#include "DualSheetWidgetsModule.h"
#include "vtkSheetToolRepresentation.h"

#include <memory>

class vtkDoubleArray;
class vtkPolyData;

class DUALSHEETWIDGETS_EXPORT vtkFreeformSheetRepresentation : public vtkSheetToolRepresentation
{
public:
  static vtkFreeformSheetRepresentation* New();
  vtkTypeMacro(vtkFreeformSheetRepresentation, vtkSheetToolRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InteractionStateType
  {
    Outside = 0,
    OnConstraint
  };

  // The boundary with its 4-RoSy field: point arrays "Normals" and "Direction" (the domain's
  // third output).
  void SetBoundary(vtkPolyData* boundary);

  // Constraints as x y z gx gy gz, the Freeform function's "Constraints".
  void SetNumberOfConstraints(int count);
  void SetConstraint(int index, double x, double y, double z, double gx, double gy, double gz);
  vtkDoubleArray* GetConstraints();
  int GetNumberOfConstraints() const;
  vtkGetMacro(SelectedConstraint, int);

  // The sheet through the constraints, sampled over the model's box: shown while the constraints
  // differ from the applied ones (the panel turns it off on Apply).
  void SetPreviewVisible(bool visible);
  bool GetPreviewVisible() const;

  // With the boundary hidden, Shift+click picks the sheet inside instead of the boundary.
  vtkSetMacro(BoundaryHidden, bool);
  vtkGetMacro(BoundaryHidden, bool);

  // The tool's actions. Each returns whether a constraint changed.
  // Shift+click: a constraint on the boundary along the 4-RoSy direction closest to the sheet's
  // gradient there (the field's own for the first), or, with the boundary hidden, on the sheet
  // along its normal.
  bool AddConstraint(const double display[2]);
  // Press: selects the constraint under the cursor, if any.
  bool SelectConstraint(const double display[2]);
  // Drag: the selected constraint follows the cursor along the boundary (its gradient carried
  // along the surface), or in the screen plane for an interior constraint.
  bool MoveSelectedConstraint(const double display[2]);
  // Turns the selected constraint's gradient about the boundary normal (the view direction for an
  // interior constraint).
  bool TurnSelectedConstraint(double radians);
  bool RemoveSelectedConstraint();

  void PlaceWidget(double bounds[6]) override;
  void BuildRepresentation() override;
  int ComputeInteractionState(int x, int y, int modify = 0) override;
  double* GetBounds() override;

protected:
  vtkFreeformSheetRepresentation();
  ~vtkFreeformSheetRepresentation() override;

  int SelectedConstraint = -1;
  bool BoundaryHidden = false;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkFreeformSheetRepresentation(const vtkFreeformSheetRepresentation&) = delete;
  void operator=(const vtkFreeformSheetRepresentation&) = delete;
};

#endif

// SPDX-License-Identifier: AGPL-3.0-or-later
// The Cylinder and 2D Sketch tools' mouse (paper section 4.1, Fig. 7):
//   Shift+drag      draws a stroke on the screen; on release it becomes the cylinder or the sketch
//   drag a handle   the canvas center moves the canvas; the radius handle sets the radius; a
//                   sketch constraint moves on the canvas
//   Ctrl+drag       on a sketch constraint turns it; elsewhere turns the canvas about its center
//   Delete          removes the selected sketch constraint
// A click off every handle goes on to the camera.
#ifndef vtkSheetStrokeWidget_h
#define vtkSheetStrokeWidget_h

#include "DualSheetWidgetsModule.h"
#include "vtkAbstractWidget.h"

class vtkSheetStrokeRepresentation;

class DUALSHEETWIDGETS_EXPORT vtkSheetStrokeWidget : public vtkAbstractWidget
{
public:
  static vtkSheetStrokeWidget* New();
  vtkTypeMacro(vtkSheetStrokeWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkSheetStrokeRepresentation* representation);
  void CreateDefaultRepresentation() override;

  // Delete's action, also for the panel's button.
  bool RemoveSelectedConstraint();

protected:
  vtkSheetStrokeWidget();
  ~vtkSheetStrokeWidget() override;

  enum class Mode
  {
    Idle,
    Stroking,
    Moving,
    Turning,
    TurningCanvas
  };
  Mode State = Mode::Idle;
  int Last[2] = { 0, 0 };

private:
  vtkSheetStrokeRepresentation* Representation() const;
  void Begin(Mode state);
  static void StrokeAction(vtkAbstractWidget* widget);
  static void SelectAction(vtkAbstractWidget* widget);
  static void TurnAction(vtkAbstractWidget* widget);
  static void MoveAction(vtkAbstractWidget* widget);
  static void EndSelectAction(vtkAbstractWidget* widget);
  static void DeleteAction(vtkAbstractWidget* widget);
  vtkSheetStrokeWidget(const vtkSheetStrokeWidget&) = delete;
  void operator=(const vtkSheetStrokeWidget&) = delete;
};

#endif

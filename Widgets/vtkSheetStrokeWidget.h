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
#include "vtkSheetToolWidget.h"

class vtkSheetStrokeRepresentation;

class DUALSHEETWIDGETS_EXPORT vtkSheetStrokeWidget : public vtkSheetToolWidget
{
public:
  static vtkSheetStrokeWidget* New();
  vtkTypeMacro(vtkSheetStrokeWidget, vtkSheetToolWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkSheetStrokeRepresentation* representation);
  void CreateDefaultRepresentation() override;

  // Delete's action, also for the panel's button.
  bool RemoveSelectedConstraint();

protected:
  vtkSheetStrokeWidget();
  ~vtkSheetStrokeWidget() override;

  Press OnPress(Modifier modifier, const double display[2]) override;
  bool OnDrag(const double display[2], const int delta[2]) override;
  bool OnRelease() override;
  bool OnDelete() override;

  enum class Mode
  {
    Stroking,
    Moving,
    Turning,
    TurningCanvas
  };
  Mode State = Mode::Moving;

private:
  vtkSheetStrokeRepresentation* Representation() const;
  vtkSheetStrokeWidget(const vtkSheetStrokeWidget&) = delete;
  void operator=(const vtkSheetStrokeWidget&) = delete;
};

#endif

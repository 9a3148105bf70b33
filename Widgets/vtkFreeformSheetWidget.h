// SPDX-License-Identifier: AGPL-3.0-or-later
// The Freeform tool's mouse and keys (paper section 4.1, Fig. 6):
//   Shift+click      a constraint on the boundary (on the sheet while the boundary is hidden)
//   drag             moves the constraint under the cursor along the surface
//   Ctrl+drag        turns it about the surface normal
//   R                turns the selected constraint 90 degrees (the 4-RoSy symmetry)
//   Delete           removes it
//   Space            hides or shows the boundary (BoundaryVisibilityEvent)
// A click off every constraint goes on to the camera.
#ifndef vtkFreeformSheetWidget_h
#define vtkFreeformSheetWidget_h

#include "DualSheetWidgetsModule.h"
#include "vtkCommand.h"
#include "vtkSheetToolWidget.h"

class vtkFreeformSheetRepresentation;

class DUALSHEETWIDGETS_EXPORT vtkFreeformSheetWidget : public vtkSheetToolWidget
{
public:
  static vtkFreeformSheetWidget* New();
  vtkTypeMacro(vtkFreeformSheetWidget, vtkSheetToolWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Invoked on Space with the new hidden state (bool*) as call data.
  enum
  {
    BoundaryVisibilityEvent = vtkCommand::UserEvent + 7101
  };

  void SetRepresentation(vtkFreeformSheetRepresentation* representation);
  void CreateDefaultRepresentation() override;

  // The key actions, also for the panel's buttons. Each returns whether it did something.
  bool QuarterTurnSelectedConstraint();
  bool RemoveSelectedConstraint();
  void ToggleBoundary();

protected:
  vtkFreeformSheetWidget();
  ~vtkFreeformSheetWidget() override;

  Press OnPress(Modifier modifier, const double display[2]) override;
  bool OnDrag(const double display[2], const int delta[2]) override;
  bool OnDelete() override;

  bool Turning = false; // the drag turns the constraint instead of moving it

private:
  vtkFreeformSheetRepresentation* Representation() const;
  static void QuarterTurnAction(vtkAbstractWidget* widget);
  static void ToggleBoundaryAction(vtkAbstractWidget* widget);
  vtkFreeformSheetWidget(const vtkFreeformSheetWidget&) = delete;
  void operator=(const vtkFreeformSheetWidget&) = delete;
};

#endif

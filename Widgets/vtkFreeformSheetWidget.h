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
#include "vtkAbstractWidget.h"
#include "vtkCommand.h"

class vtkFreeformSheetRepresentation;

class DUALSHEETWIDGETS_EXPORT vtkFreeformSheetWidget : public vtkAbstractWidget
{
public:
  static vtkFreeformSheetWidget* New();
  vtkTypeMacro(vtkFreeformSheetWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Invoked on Space with the new hidden state (bool*) as call data.
  enum
  {
    BoundaryVisibilityEvent = vtkCommand::UserEvent + 7101
  };

  void SetRepresentation(vtkFreeformSheetRepresentation* representation);

  // The key actions, also for the panel's buttons. Each returns whether it did something.
  bool QuarterTurnSelectedConstraint();
  bool RemoveSelectedConstraint();
  void ToggleBoundary();
  void CreateDefaultRepresentation() override;

protected:
  vtkFreeformSheetWidget();
  ~vtkFreeformSheetWidget() override;

  enum class Mode
  {
    Idle,
    Moving,
    Turning
  };
  Mode State = Mode::Idle;
  int LastX = 0;

private:
  vtkFreeformSheetRepresentation* Representation() const;
  void Changed();
  static void AddAction(vtkAbstractWidget* widget);
  static void SelectAction(vtkAbstractWidget* widget);
  static void TurnAction(vtkAbstractWidget* widget);
  static void MoveAction(vtkAbstractWidget* widget);
  static void EndSelectAction(vtkAbstractWidget* widget);
  static void QuarterTurnAction(vtkAbstractWidget* widget);
  static void DeleteAction(vtkAbstractWidget* widget);
  static void ToggleBoundaryAction(vtkAbstractWidget* widget);
  vtkFreeformSheetWidget(const vtkFreeformSheetWidget&) = delete;
  void operator=(const vtkFreeformSheetWidget&) = delete;
};

#endif

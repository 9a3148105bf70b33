// SPDX-License-Identifier: AGPL-3.0-or-later
// The mouse the editing tools share: the left button pressed alone, with Shift or with Ctrl,
// dragged and released, and Delete (or BackSpace). A tool says what each does; an event it does
// not take goes on to the camera. ParaView copies the representation's state to the proxy on the
// interaction events this class sends.
#ifndef vtkSheetToolWidget_h
#define vtkSheetToolWidget_h

#include "DualSheetWidgetsModule.h"
#include "vtkAbstractWidget.h"

class DUALSHEETWIDGETS_EXPORT vtkSheetToolWidget : public vtkAbstractWidget
{
public:
  vtkTypeMacro(vtkSheetToolWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSheetToolWidget();
  ~vtkSheetToolWidget() override;

  enum class Press
  {
    Ignored, // the camera gets it
    Changed, // a change made at once
    Drag     // the change follows the mouse until the release
  };
  enum class Modifier
  {
    None,
    Shift,
    Control
  };
  virtual Press OnPress(Modifier modifier, const double display[2]) = 0;
  // While dragging; `delta` is the motion since the last call, in pixels. True if it changed.
  virtual bool OnDrag(const double display[2], const int delta[2]) = 0;
  // The end of a drag. True if it changed something (beyond what the drag reported).
  virtual bool OnRelease() { return false; }
  virtual bool OnDelete() { return false; }

  // A change made at once: the start, interaction and end events, and a render.
  void Changed();

private:
  bool Dragging = false;
  int Last[2] = { 0, 0 };
  void Pressed(Modifier modifier);
  static void PressAction(vtkAbstractWidget* widget);
  static void ShiftPressAction(vtkAbstractWidget* widget);
  static void ControlPressAction(vtkAbstractWidget* widget);
  static void MoveAction(vtkAbstractWidget* widget);
  static void ReleaseAction(vtkAbstractWidget* widget);
  static void DeleteAction(vtkAbstractWidget* widget);
  vtkSheetToolWidget(const vtkSheetToolWidget&) = delete;
  void operator=(const vtkSheetToolWidget&) = delete;
};

#endif

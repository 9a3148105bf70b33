// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSheetToolWidget.h"

#include <vtkCallbackCommand.h>
#include <vtkEvent.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEvent.h>

vtkSheetToolWidget::vtkSheetToolWidget()
{
  auto* m = this->CallbackMapper;
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::NoModifier, 0, 0, nullptr,
    vtkWidgetEvent::Select, this, PressAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ShiftModifier, 0, 0, nullptr,
    vtkWidgetEvent::AddPoint, this, ShiftPressAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ControlModifier, 0, 0, nullptr,
    vtkWidgetEvent::Rotate, this, ControlPressAction);
  m->SetCallbackMethod(vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, MoveAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonReleaseEvent, vtkWidgetEvent::EndSelect, this, ReleaseAction);
  for (const char* key : { "Delete", "BackSpace" })
    m->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 0, 1, key,
      vtkWidgetEvent::Delete, this, DeleteAction);
}

vtkSheetToolWidget::~vtkSheetToolWidget() = default;

void vtkSheetToolWidget::Changed()
{
  this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  this->Render();
}

void vtkSheetToolWidget::Pressed(Modifier modifier)
{
  const int* p = this->Interactor->GetEventPosition();
  const double display[2] = { double(p[0]), double(p[1]) };
  switch (this->OnPress(modifier, display))
  {
    case Press::Ignored:
      this->Render(); // a selection may have changed
      return;
    case Press::Changed:
      this->EventCallbackCommand->SetAbortFlag(1);
      this->Changed();
      return;
    case Press::Drag:
      this->Dragging = true;
      this->Last[0] = p[0];
      this->Last[1] = p[1];
      this->GrabFocus(this->EventCallbackCommand);
      this->EventCallbackCommand->SetAbortFlag(1);
      this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
      this->Render();
      return;
  }
}

void vtkSheetToolWidget::PressAction(vtkAbstractWidget* w)
{
  static_cast<vtkSheetToolWidget*>(w)->Pressed(Modifier::None);
}

void vtkSheetToolWidget::ShiftPressAction(vtkAbstractWidget* w)
{
  static_cast<vtkSheetToolWidget*>(w)->Pressed(Modifier::Shift);
}

void vtkSheetToolWidget::ControlPressAction(vtkAbstractWidget* w)
{
  static_cast<vtkSheetToolWidget*>(w)->Pressed(Modifier::Control);
}

void vtkSheetToolWidget::MoveAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetToolWidget*>(w);
  if (!self->Dragging)
    return;
  const int* p = self->Interactor->GetEventPosition();
  const double display[2] = { double(p[0]), double(p[1]) };
  const int delta[2] = { p[0] - self->Last[0], p[1] - self->Last[1] };
  self->Last[0] = p[0];
  self->Last[1] = p[1];
  self->EventCallbackCommand->SetAbortFlag(1);
  if (self->OnDrag(display, delta))
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->Render();
}

void vtkSheetToolWidget::ReleaseAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetToolWidget*>(w);
  if (!self->Dragging)
    return;
  self->Dragging = false;
  self->ReleaseFocus();
  self->EventCallbackCommand->SetAbortFlag(1);
  if (self->OnRelease())
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  self->Render();
}

void vtkSheetToolWidget::DeleteAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetToolWidget*>(w);
  if (!self->OnDelete())
    return;
  self->EventCallbackCommand->SetAbortFlag(1);
  self->Changed();
}

void vtkSheetToolWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dragging: " << this->Dragging << "\n";
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkFreeformSheetWidget.h"

#include "vtkFreeformSheetRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkEvent.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEvent.h>
#include <vtkWidgetEventTranslator.h>

vtkStandardNewMacro(vtkFreeformSheetWidget);

namespace
{
// One degree per pixel of horizontal mouse motion.
constexpr double TurnPerPixel = 3.14159265358979323846 / 180.0;
}

vtkFreeformSheetWidget::vtkFreeformSheetWidget()
{
  auto* m = this->CallbackMapper;
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ShiftModifier, 0, 0, nullptr,
    vtkWidgetEvent::AddPoint, this, AddAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::NoModifier, 0, 0, nullptr,
    vtkWidgetEvent::Select, this, SelectAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ControlModifier, 0, 0, nullptr,
    vtkWidgetEvent::Rotate, this, TurnAction);
  m->SetCallbackMethod(vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, MoveAction);
  m->SetCallbackMethod(
    vtkCommand::LeftButtonReleaseEvent, vtkWidgetEvent::EndSelect, this, EndSelectAction);
  for (const char* key : { "r", "R" })
    m->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, key[0], 1, key,
      vtkWidgetEvent::ModifyEvent, this, QuarterTurnAction);
  for (const char* key : { "Delete", "BackSpace" })
    m->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 0, 1, key,
      vtkWidgetEvent::Delete, this, DeleteAction);
  m->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, ' ', 1, "space",
    vtkWidgetEvent::Reset, this, ToggleBoundaryAction);
}

vtkFreeformSheetWidget::~vtkFreeformSheetWidget() = default;

void vtkFreeformSheetWidget::SetRepresentation(vtkFreeformSheetRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

void vtkFreeformSheetWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
    this->WidgetRep = vtkFreeformSheetRepresentation::New();
}

vtkFreeformSheetRepresentation* vtkFreeformSheetWidget::Representation() const
{
  return vtkFreeformSheetRepresentation::SafeDownCast(this->WidgetRep);
}

// ParaView copies the constraints to the proxy on the interaction events.
void vtkFreeformSheetWidget::Changed()
{
  this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  this->Render();
}

void vtkFreeformSheetWidget::AddAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  const double display[2] = { double(self->Interactor->GetEventPosition()[0]),
    double(self->Interactor->GetEventPosition()[1]) };
  if (!self->Representation()->AddConstraint(display))
    return; // nothing under the cursor: the camera may have it
  self->EventCallbackCommand->SetAbortFlag(1);
  self->Changed();
}

void vtkFreeformSheetWidget::SelectAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  const double display[2] = { double(self->Interactor->GetEventPosition()[0]),
    double(self->Interactor->GetEventPosition()[1]) };
  if (!self->Representation()->SelectConstraint(display))
  {
    self->Render();
    return;
  }
  self->State = Mode::Moving;
  self->GrabFocus(self->EventCallbackCommand);
  self->EventCallbackCommand->SetAbortFlag(1);
  self->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  self->Render();
}

void vtkFreeformSheetWidget::TurnAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  const double display[2] = { double(self->Interactor->GetEventPosition()[0]),
    double(self->Interactor->GetEventPosition()[1]) };
  if (!self->Representation()->SelectConstraint(display))
    return;
  self->State = Mode::Turning;
  self->LastX = self->Interactor->GetEventPosition()[0];
  self->GrabFocus(self->EventCallbackCommand);
  self->EventCallbackCommand->SetAbortFlag(1);
  self->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  self->Render();
}

void vtkFreeformSheetWidget::MoveAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  if (self->State == Mode::Idle)
    return;
  const int* position = self->Interactor->GetEventPosition();
  bool changed = false;
  if (self->State == Mode::Moving)
  {
    const double display[2] = { double(position[0]), double(position[1]) };
    changed = self->Representation()->MoveSelectedConstraint(display);
  }
  else
  {
    changed = self->Representation()->TurnSelectedConstraint((position[0] - self->LastX) * TurnPerPixel);
    self->LastX = position[0];
  }
  self->EventCallbackCommand->SetAbortFlag(1);
  if (changed)
  {
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
    self->Render();
  }
}

void vtkFreeformSheetWidget::EndSelectAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  if (self->State == Mode::Idle)
    return;
  self->State = Mode::Idle;
  self->ReleaseFocus();
  self->EventCallbackCommand->SetAbortFlag(1);
  self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  self->Render();
}

bool vtkFreeformSheetWidget::QuarterTurnSelectedConstraint()
{
  if (!this->Representation()->TurnSelectedConstraint(3.14159265358979323846 / 2))
    return false;
  this->Changed();
  return true;
}

bool vtkFreeformSheetWidget::RemoveSelectedConstraint()
{
  if (!this->Representation()->RemoveSelectedConstraint())
    return false;
  this->Changed();
  return true;
}

void vtkFreeformSheetWidget::ToggleBoundary()
{
  auto* rep = this->Representation();
  rep->SetBoundaryHidden(!rep->GetBoundaryHidden());
  bool hidden = rep->GetBoundaryHidden();
  this->InvokeEvent(BoundaryVisibilityEvent, &hidden);
  this->Render();
}

void vtkFreeformSheetWidget::QuarterTurnAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  if (self->QuarterTurnSelectedConstraint())
    self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkFreeformSheetWidget::DeleteAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  if (self->RemoveSelectedConstraint())
    self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkFreeformSheetWidget::ToggleBoundaryAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  self->ToggleBoundary();
  self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkFreeformSheetWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

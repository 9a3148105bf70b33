// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSheetStrokeWidget.h"

#include "vtkSheetStrokeRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkEvent.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEvent.h>

vtkStandardNewMacro(vtkSheetStrokeWidget);

namespace
{
// One degree per pixel of mouse motion.
constexpr double TurnPerPixel = 3.14159265358979323846 / 180.0;
}

vtkSheetStrokeWidget::vtkSheetStrokeWidget()
{
  auto* m = this->CallbackMapper;
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ShiftModifier, 0, 0, nullptr,
    vtkWidgetEvent::AddPoint, this, StrokeAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::NoModifier, 0, 0, nullptr,
    vtkWidgetEvent::Select, this, SelectAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ControlModifier, 0, 0, nullptr,
    vtkWidgetEvent::Rotate, this, TurnAction);
  m->SetCallbackMethod(vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, MoveAction);
  m->SetCallbackMethod(
    vtkCommand::LeftButtonReleaseEvent, vtkWidgetEvent::EndSelect, this, EndSelectAction);
  for (const char* key : { "Delete", "BackSpace" })
    m->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 0, 1, key,
      vtkWidgetEvent::Delete, this, DeleteAction);
}

vtkSheetStrokeWidget::~vtkSheetStrokeWidget() = default;

void vtkSheetStrokeWidget::SetRepresentation(vtkSheetStrokeRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

void vtkSheetStrokeWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
    this->WidgetRep = vtkSheetStrokeRepresentation::New();
}

vtkSheetStrokeRepresentation* vtkSheetStrokeWidget::Representation() const
{
  return vtkSheetStrokeRepresentation::SafeDownCast(this->WidgetRep);
}

void vtkSheetStrokeWidget::Begin(Mode state)
{
  this->State = state;
  this->Last[0] = this->Interactor->GetEventPosition()[0];
  this->Last[1] = this->Interactor->GetEventPosition()[1];
  this->GrabFocus(this->EventCallbackCommand);
  this->EventCallbackCommand->SetAbortFlag(1);
  if (state != Mode::Stroking)
    this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  this->Render();
}

void vtkSheetStrokeWidget::StrokeAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetStrokeWidget*>(w);
  const double display[2] = { double(self->Interactor->GetEventPosition()[0]),
    double(self->Interactor->GetEventPosition()[1]) };
  self->Representation()->StartStroke(display);
  self->Begin(Mode::Stroking);
}

void vtkSheetStrokeWidget::SelectAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetStrokeWidget*>(w);
  const double display[2] = { double(self->Interactor->GetEventPosition()[0]),
    double(self->Interactor->GetEventPosition()[1]) };
  if (self->Representation()->SelectHandle(display))
    self->Begin(Mode::Moving);
  else
    self->Render();
}

void vtkSheetStrokeWidget::TurnAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetStrokeWidget*>(w);
  auto* rep = self->Representation();
  const double display[2] = { double(self->Interactor->GetEventPosition()[0]),
    double(self->Interactor->GetEventPosition()[1]) };
  const bool onConstraint = rep->SelectHandle(display) && rep->GetMode() == vtkSheetStrokeRepresentation::Sketch &&
    rep->GetSelectedHandle() >= 1;
  self->Begin(onConstraint ? Mode::Turning : Mode::TurningCanvas);
}

void vtkSheetStrokeWidget::MoveAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetStrokeWidget*>(w);
  if (self->State == Mode::Idle)
    return;
  auto* rep = self->Representation();
  const int* p = self->Interactor->GetEventPosition();
  const double display[2] = { double(p[0]), double(p[1]) };
  const int dx = p[0] - self->Last[0];
  const int dy = p[1] - self->Last[1];
  self->Last[0] = p[0];
  self->Last[1] = p[1];
  bool changed = false;
  switch (self->State)
  {
    case Mode::Stroking:
      rep->ExtendStroke(display);
      break;
    case Mode::Moving:
      changed = rep->MoveSelectedHandle(display);
      break;
    case Mode::Turning:
      changed = rep->TurnSelectedConstraint(dx * TurnPerPixel);
      break;
    case Mode::TurningCanvas:
      changed = rep->RotateCanvas(dx * TurnPerPixel, -dy * TurnPerPixel);
      break;
    case Mode::Idle:
      break;
  }
  self->EventCallbackCommand->SetAbortFlag(1);
  if (changed)
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->Render();
}

void vtkSheetStrokeWidget::EndSelectAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetStrokeWidget*>(w);
  if (self->State == Mode::Idle)
    return;
  const Mode state = self->State;
  self->State = Mode::Idle;
  self->ReleaseFocus();
  self->EventCallbackCommand->SetAbortFlag(1);
  if (state == Mode::Stroking)
  {
    auto* rep = self->Representation();
    if (!rep->EndStroke())
    {
      vtkWarningWithObjectMacro(self, << "The stroke was not used: " << rep->GetStrokeError());
      self->Render();
      return;
    }
    self->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  }
  self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  self->Render();
}

bool vtkSheetStrokeWidget::RemoveSelectedConstraint()
{
  if (!this->Representation()->RemoveSelectedConstraint())
    return false;
  this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  this->Render();
  return true;
}

void vtkSheetStrokeWidget::DeleteAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkSheetStrokeWidget*>(w);
  if (self->RemoveSelectedConstraint())
    self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkSheetStrokeWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

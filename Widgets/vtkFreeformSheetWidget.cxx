// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkFreeformSheetWidget.h"

#include "vtkFreeformSheetRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkEvent.h>
#include <vtkObjectFactory.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEvent.h>

vtkStandardNewMacro(vtkFreeformSheetWidget);

namespace
{
constexpr double Pi = 3.14159265358979323846;
// One degree per pixel of horizontal mouse motion.
constexpr double TurnPerPixel = Pi / 180.0;
}

vtkFreeformSheetWidget::vtkFreeformSheetWidget()
{
  auto* m = this->CallbackMapper;
  for (const char* key : { "r", "R" })
    m->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, key[0], 1, key,
      vtkWidgetEvent::ModifyEvent, this, QuarterTurnAction);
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

vtkSheetToolWidget::Press vtkFreeformSheetWidget::OnPress(Modifier modifier, const double display[2])
{
  auto* rep = this->Representation();
  if (modifier == Modifier::Shift)
    return rep->AddConstraint(display) ? Press::Changed : Press::Ignored;
  if (!rep->SelectConstraint(display))
    return Press::Ignored;
  this->Turning = modifier == Modifier::Control;
  return Press::Drag;
}

bool vtkFreeformSheetWidget::OnDrag(const double display[2], const int delta[2])
{
  auto* rep = this->Representation();
  return this->Turning ? rep->TurnSelectedConstraint(delta[0] * TurnPerPixel)
                       : rep->MoveSelectedConstraint(display);
}

bool vtkFreeformSheetWidget::OnDelete()
{
  return this->Representation()->RemoveSelectedConstraint();
}

bool vtkFreeformSheetWidget::QuarterTurnSelectedConstraint()
{
  if (!this->Representation()->TurnSelectedConstraint(Pi / 2))
    return false;
  this->Changed();
  return true;
}

bool vtkFreeformSheetWidget::RemoveSelectedConstraint()
{
  if (!this->OnDelete())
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

void vtkFreeformSheetWidget::ToggleBoundaryAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFreeformSheetWidget*>(w);
  self->ToggleBoundary();
  self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkFreeformSheetWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Turning: " << this->Turning << "\n";
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkFeatureGraphEditWidget.h"

#include "vtkFeatureGraphEditRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkEvent.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEvent.h>

vtkStandardNewMacro(vtkFeatureGraphEditWidget);

vtkFeatureGraphEditWidget::vtkFeatureGraphEditWidget()
{
  this->CallbackMapper->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ShiftModifier, 0,
    0, nullptr, vtkWidgetEvent::Select, this, ToggleAction);
}

vtkFeatureGraphEditWidget::~vtkFeatureGraphEditWidget() = default;

void vtkFeatureGraphEditWidget::SetRepresentation(vtkFeatureGraphEditRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

void vtkFeatureGraphEditWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
    this->WidgetRep = vtkFeatureGraphEditRepresentation::New();
}

void vtkFeatureGraphEditWidget::ToggleAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkFeatureGraphEditWidget*>(w);
  auto* rep = vtkFeatureGraphEditRepresentation::SafeDownCast(self->WidgetRep);
  const double display[2] = { double(self->Interactor->GetEventPosition()[0]),
    double(self->Interactor->GetEventPosition()[1]) };
  if (!rep || !rep->ToggleEdit(display))
    return;
  self->EventCallbackCommand->SetAbortFlag(1);
  self->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  self->Render();
}

void vtkFeatureGraphEditWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkFeatureGraphEditWidget.h"

#include "vtkFeatureGraphEditRepresentation.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkFeatureGraphEditWidget);

vtkFeatureGraphEditWidget::vtkFeatureGraphEditWidget() = default;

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

vtkSheetToolWidget::Press vtkFeatureGraphEditWidget::OnPress(Modifier modifier, const double display[2])
{
  auto* rep = vtkFeatureGraphEditRepresentation::SafeDownCast(this->WidgetRep);
  return modifier == Modifier::Shift && rep && rep->ToggleEdit(display) ? Press::Changed : Press::Ignored;
}

void vtkFeatureGraphEditWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

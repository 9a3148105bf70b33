// SPDX-License-Identifier: AGPL-3.0-or-later
#include "pqSheetStrokePropertyWidget.h"

#include "SheetToolSupport.h"
#include "vtkSheetStrokeRepresentation.h"
#include "vtkSheetStrokeWidget.h"

#include <vtkPVXMLElement.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyGroup.h>
#include <vtkSMPropertyHelper.h>

#include <QPushButton>
#include <QVBoxLayout>

namespace
{
const char* WidgetProxyName(vtkSMPropertyGroup* group)
{
  vtkPVXMLElement* hints = group->GetHints();
  vtkPVXMLElement* tool = hints ? hints->FindNestedElementByName("StrokeTool") : nullptr;
  const char* name = tool ? tool->GetAttribute("widget") : nullptr;
  return name ? name : "CylinderStrokeWidgetRepresentation";
}
}

pqSheetStrokePropertyWidget::pqSheetStrokePropertyWidget(
  vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent)
  : Superclass("representations", WidgetProxyName(group), proxy, group, parent)
{
  auto* representation = dsm::gui::WidgetRepresentation<vtkSheetStrokeRepresentation>(this->widgetProxy());
  const bool sketch = representation && representation->GetMode() == vtkSheetStrokeRepresentation::Sketch;
  auto* layout = dsm::gui::ToolPanel(this, sketch ? tr("Show 2D Sketch tool") : tr("Show Cylinder tool"), true,
    sketch
      ? tr("<b>Shift+drag</b> a stroke on the screen: it is projected onto a canvas parallel to the "
           "screen and becomes 2D Hermite constraints. <b>Drag</b> a constraint on the canvas, "
           "<b>Ctrl+drag</b> it to turn it, <b>Delete</b> removes it. Drag the center handle to move "
           "the canvas, <b>Ctrl+drag</b> elsewhere to turn it.")
      : tr("<b>Shift+drag</b> a circle-like stroke on the screen: its best-fit circle on a canvas "
           "parallel to the screen gives the cylinder (axis along the view). <b>Drag</b> the radius "
           "handle to change the radius, the center handle to move it; <b>Ctrl+drag</b> turns the axis."));
  if (sketch)
  {
    auto* remove = new QPushButton(tr("Delete constraint (Del)"), this);
    remove->setObjectName("Delete");
    layout->addWidget(remove);
    if (auto* widget = vtkSheetStrokeWidget::SafeDownCast(this->widgetProxy()->GetWidget()))
      QObject::connect(remove, &QPushButton::clicked, [widget]() { widget->RemoveSelectedConstraint(); });
  }
  for (unsigned int i = 0; i < group->GetNumberOfProperties(); ++i)
  {
    vtkSMProperty* property = group->GetProperty(i);
    if (property == group->GetProperty("Input"))
      continue;
    auto* values = new dsm::gui::LinkedValue(this);
    this->addPropertyLink(values, "value", SIGNAL(valueChanged()), property);
  }
  this->placeWidget();
}

pqSheetStrokePropertyWidget::~pqSheetStrokePropertyWidget() = default;

void pqSheetStrokePropertyWidget::placeWidget()
{
  vtkBoundingBox box = this->dataBounds();
  if (!box.IsValid())
    return;
  double bounds[6];
  box.GetBounds(bounds);
  vtkSMPropertyHelper(this->widgetProxy(), "PlaceWidget").Set(bounds, 6);
  this->widgetProxy()->UpdateVTKObjects();
  this->render();
}

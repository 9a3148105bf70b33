// SPDX-License-Identifier: AGPL-3.0-or-later
#include "pqFeatureGraphEditPropertyWidget.h"

#include "SheetToolSupport.h"
#include "vtkFeatureGraphEditRepresentation.h"

#include <pqApplicationCore.h>
#include <pqPipelineSource.h>
#include <pqServerManagerModel.h>
#include <vtkPolyData.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyGroup.h>

#include <QComboBox>
#include <QVBoxLayout>

namespace
{
// The domain's edit properties, in vtkFeatureGraphEditRepresentation::EditType order.
const char* const EditProperties[] = { "AddedArcEdges", "AddedNodes", "RemovedNodes", "IsolatedNodes",
  "RemovedArcEdges" };
constexpr int EditTypes = vtkFeatureGraphEditRepresentation::NumberOfEditTypes;
static_assert(sizeof(EditProperties) / sizeof(EditProperties[0]) == EditTypes, "one property per edit type");
}

pqFeatureGraphEditPropertyWidget::pqFeatureGraphEditPropertyWidget(
  vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent)
  : Superclass("representations", "FeatureGraphEditWidgetRepresentation", proxy, group, parent)
{
  auto* layout = dsm::gui::ToolPanel(this, tr("Show feature graph tool"), false,
    tr("<b>Shift+click</b> the boundary: the nearest surface edge or vertex gets the chosen edit; "
       "Shift+click it again to take it back. Apply rebuilds the feature graph and checks the edits."));
  auto* mode = new QComboBox(this);
  mode->setObjectName("EditMode");
  mode->addItems({ tr("Edge becomes arc"), tr("Vertex becomes node (splits its arc)"),
    tr("Remove node of two arcs"), tr("Isolated node"), tr("Remove the arc through the edge") });
  layout->addWidget(mode);

  for (int k = 0; k < EditTypes; ++k)
    if (vtkSMProperty* property = group->GetProperty(EditProperties[k]))
    {
      this->Edits[k] = new dsm::gui::LinkedValue(this);
      this->addPropertyLink(this->Edits[k], "value", SIGNAL(valueChanged()), property);
      this->connect(this->Edits[k], SIGNAL(valueChanged()), SLOT(editsFromProperties()));
    }
  QObject::connect(mode, QOverload<int>::of(&QComboBox::currentIndexChanged), [this](int index) {
    if (auto* representation = dsm::gui::WidgetRepresentation<vtkFeatureGraphEditRepresentation>(this->widgetProxy()))
      representation->SetEditMode(index);
  });
  this->connect(this, SIGNAL(endInteraction()), SLOT(editsToProperties()));
  // The surface is the domain's own output: there once the domain has run.
  auto* model = pqApplicationCore::instance()->getServerManagerModel();
  if (auto* source = model->findItem<pqPipelineSource*>(proxy))
    this->connect(source, SIGNAL(dataUpdated(pqPipelineSource*)), SLOT(placeWidget()));
  this->placeWidget();
  this->editsFromProperties();
}

pqFeatureGraphEditPropertyWidget::~pqFeatureGraphEditPropertyWidget() = default;

void pqFeatureGraphEditPropertyWidget::placeWidget()
{
  if (auto* representation = dsm::gui::WidgetRepresentation<vtkFeatureGraphEditRepresentation>(this->widgetProxy()))
    representation->SetSurface(dsm::gui::DomainBoundary(this->proxy()));
  this->render();
}

void pqFeatureGraphEditPropertyWidget::editsFromProperties()
{
  auto* representation = dsm::gui::WidgetRepresentation<vtkFeatureGraphEditRepresentation>(this->widgetProxy());
  if (!representation)
    return;
  for (int k = 0; k < EditTypes; ++k)
  {
    std::vector<int> ids;
    if (this->Edits[k])
    {
      const QVariant value = this->Edits[k]->value();
      for (const QVariant& v : value.type() == QVariant::List ? value.toList() : QVariantList{ value })
        if (v.isValid())
          ids.push_back(v.toInt());
    }
    representation->SetEdits(k, ids);
  }
  this->render();
}

void pqFeatureGraphEditPropertyWidget::editsToProperties()
{
  auto* representation = dsm::gui::WidgetRepresentation<vtkFeatureGraphEditRepresentation>(this->widgetProxy());
  if (!representation)
    return;
  for (int k = 0; k < EditTypes; ++k)
  {
    if (!this->Edits[k])
      continue;
    QVariantList ids;
    for (int v : representation->GetEdits(k))
      ids.push_back(v);
    this->Edits[k]->setValue(ids);
  }
}

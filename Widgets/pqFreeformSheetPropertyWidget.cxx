// SPDX-License-Identifier: AGPL-3.0-or-later
#include "pqFreeformSheetPropertyWidget.h"

#include "SheetToolSupport.h"
#include "vtkFreeformSheetRepresentation.h"
#include "vtkFreeformSheetWidget.h"

#include <pqCoreUtilities.h>
#include <vtkPolyData.h>
#include <vtkSMNewWidgetRepresentationProxy.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyGroup.h>
#include <vtkSMPropertyHelper.h>

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

pqFreeformSheetPropertyWidget::pqFreeformSheetPropertyWidget(
  vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent)
  : Superclass("representations", "FreeformSheetWidgetRepresentation", proxy, group, parent)
{
  auto* layout = dsm::gui::ToolPanel(this, tr("Show Freeform tool"), true,
    tr("<b>Shift+click</b> the boundary: a constraint along the 4-RoSy field "
       "(the first one makes the sheet). <b>Drag</b> one along the surface, "
       "<b>Ctrl+drag</b> to turn it, <b>R</b> turns it 90°, <b>Delete</b> removes "
       "it. <b>Space</b> hides the boundary; then Shift+click the sheet for an "
       "interior constraint along its normal."));
  auto* buttons = new QHBoxLayout();
  auto* turn = new QPushButton(tr("Turn 90° (R)"), this);
  turn->setObjectName("QuarterTurn");
  auto* remove = new QPushButton(tr("Delete (Del)"), this);
  remove->setObjectName("Delete");
  auto* hide = new QPushButton(tr("Hide boundary (Space)"), this);
  hide->setObjectName("ToggleBoundary");
  hide->setCheckable(true);
  for (QPushButton* b : { turn, remove, hide })
    buttons->addWidget(b);
  layout->addLayout(buttons);
  this->Summary = new QLabel(this);
  this->Summary->setObjectName("Summary");
  layout->addWidget(this->Summary);

  if (vtkSMProperty* constraints = group->GetProperty("Constraints"))
  {
    auto* values = new dsm::gui::LinkedValue(this);
    this->addPropertyLink(values, "value", SIGNAL(valueChanged()), constraints);
    this->connect(values, SIGNAL(valueChanged()), SLOT(updateSummary()));
  }
  this->connect(this, SIGNAL(interaction()), SLOT(updateSummary()));
  this->connect(this, SIGNAL(endInteraction()), SLOT(updateSummary()));
  QObject::connect(this, &pqFreeformSheetPropertyWidget::interaction, [this]() { this->showPreview(true); });
  if (auto* widget = vtkFreeformSheetWidget::SafeDownCast(this->widgetProxy()->GetWidget()))
  {
    pqCoreUtilities::connect(widget, vtkFreeformSheetWidget::BoundaryVisibilityEvent, this, SLOT(showBoundary()));
    QObject::connect(turn, &QPushButton::clicked, [widget]() { widget->QuarterTurnSelectedConstraint(); });
    QObject::connect(remove, &QPushButton::clicked, [widget]() { widget->RemoveSelectedConstraint(); });
    QObject::connect(hide, &QPushButton::clicked, [widget]() { widget->ToggleBoundary(); });
  }
  this->Hide = hide;
  this->placeWidget();
  this->updateSummary();
}

pqFreeformSheetPropertyWidget::~pqFreeformSheetPropertyWidget() = default;

void pqFreeformSheetPropertyWidget::apply()
{
  this->Superclass::apply();
  this->showPreview(false); // the applied sheet is shown now
}

void pqFreeformSheetPropertyWidget::reset()
{
  this->Superclass::reset();
  this->showPreview(false);
}

void pqFreeformSheetPropertyWidget::showPreview(bool visible)
{
  if (auto* representation = dsm::gui::WidgetRepresentation<vtkFreeformSheetRepresentation>(this->widgetProxy()))
    representation->SetPreviewVisible(visible);
  this->render();
}

void pqFreeformSheetPropertyWidget::placeWidget()
{
  auto* representation =
    dsm::gui::WidgetRepresentation<vtkFreeformSheetRepresentation>(this->widgetProxy());
  if (!representation)
    return;
  representation->SetBoundary(dsm::gui::DomainBoundary(this->dataSource()));
  vtkBoundingBox box = this->dataBounds();
  if (box.IsValid())
  {
    double bounds[6];
    box.GetBounds(bounds);
    vtkSMPropertyHelper(this->widgetProxy(), "PlaceWidget").Set(bounds, 6);
    this->widgetProxy()->UpdateVTKObjects();
  }
  this->render();
}

void pqFreeformSheetPropertyWidget::updateSummary()
{
  auto* representation =
    dsm::gui::WidgetRepresentation<vtkFreeformSheetRepresentation>(this->widgetProxy());
  if (!representation)
    return;
  const int count = representation->GetNumberOfConstraints();
  const int selected = representation->GetSelectedConstraint();
  this->Summary->setText(count == 0
      ? tr("No constraint yet: Shift+click the boundary.")
      : tr("%1 constraint(s)%2").arg(count).arg(selected >= 0 ? tr(", number %1 selected").arg(selected) : QString()));
}

void pqFreeformSheetPropertyWidget::showBoundary()
{
  auto* representation =
    dsm::gui::WidgetRepresentation<vtkFreeformSheetRepresentation>(this->widgetProxy());
  if (!representation)
    return;
  this->Hide->setChecked(representation->GetBoundaryHidden());
  if (this->view())
    dsm::gui::SetBoundaryVisibility(this->proxy(), this->dataSource(), this->view(), !representation->GetBoundaryHidden());
  this->render();
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SheetToolSupport.h"

#include <pqInteractivePropertyWidget.h>
#include <pqView.h>
#include <vtkAlgorithm.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMRepresentationProxy.h>
#include <vtkSMSourceProxy.h>
#include <vtkSMViewProxy.h>

#include <QCheckBox>
#include <QLabel>
#include <QVBoxLayout>

namespace dsm
{
namespace gui
{
QVBoxLayout* ToolPanel(pqInteractivePropertyWidget* panel, const QString& show, bool visible, const QString& help)
{
  auto* layout = new QVBoxLayout(panel);
  layout->setMargin(0);
  auto* box = new QCheckBox(show, panel);
  box->setObjectName("ShowWidget");
  box->setChecked(visible);
  layout->addWidget(box);
  auto* text = new QLabel(help, panel);
  text->setWordWrap(true);
  layout->addWidget(text);
  QObject::connect(box, &QCheckBox::toggled, panel, &pqInteractivePropertyWidget::setWidgetVisible);
  panel->setWidgetVisible(visible);
  return layout;
}

vtkSMProxy* Upstream(vtkSMProxy* proxy)
{
  return proxy && proxy->GetProperty("Input") ? vtkSMPropertyHelper(proxy, "Input", true).GetAsProxy() : nullptr;
}

vtkPolyData* DomainBoundary(vtkSMProxy* source)
{
  for (vtkSMProxy* p = source; p; p = Upstream(p))
  {
    auto* algorithm = vtkAlgorithm::SafeDownCast(p->GetClientSideObject());
    if (!algorithm || algorithm->GetNumberOfOutputPorts() < 3)
      continue;
    auto* boundary = vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(2));
    if (boundary && boundary->GetPointData()->GetArray("Direction"))
      return boundary;
  }
  return nullptr;
}

void SetBoundaryVisibility(vtkSMProxy* sheetFunction, vtkSMProxy* source, pqView* view, bool visible)
{
  auto* viewProxy = view ? view->getViewProxy() : nullptr;
  if (!viewProxy)
    return;
  // Port 0 is the domain's tets and port 2 its boundary; the feature graph (port 1) stays.
  const auto show = [&](vtkSMProxy* p) {
    auto* sourceProxy = vtkSMSourceProxy::SafeDownCast(p);
    for (int port : { 0, 2 })
    {
      vtkSMProxy* representation = sourceProxy && port < int(sourceProxy->GetNumberOfOutputPorts())
        ? viewProxy->FindRepresentation(sourceProxy, port)
        : nullptr;
      if (!representation)
        continue;
      vtkSMPropertyHelper(representation, "Visibility").Set(visible ? 1 : 0);
      representation->UpdateVTKObjects();
    }
  };
  // The sheet's own first output is its domain too.
  for (unsigned int i = 0; sheetFunction && i < sheetFunction->GetNumberOfConsumers(); ++i)
    show(sheetFunction->GetConsumerProxy(i));
  for (vtkSMProxy* p = source; p; p = Upstream(p))
    show(p);
}
}
}

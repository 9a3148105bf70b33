// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SheetToolSupport.h"

#include <pqInteractivePropertyWidget.h>
#include <pqView.h>
#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <vtkPVSession.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMSession.h>
#include <vtkSMSessionProxyManager.h>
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

vtkSmartPointer<vtkDataObject> OutputData(vtkSMProxy* proxy, int port)
{
  auto* source = vtkSMSourceProxy::SafeDownCast(proxy);
  if (!source || port < 0 || port >= int(source->GetNumberOfOutputPorts()))
    return nullptr;
  auto* algorithm = vtkAlgorithm::SafeDownCast(source->GetClientSideObject());
  if (algorithm && source->GetSession()->HasProcessRole(vtkPVSession::DATA_SERVER))
    return algorithm->GetOutputDataObject(port);
  vtkSMSessionProxyManager* proxies = source->GetSessionProxyManager();
  vtkSmartPointer<vtkSMSourceProxy> reduce, move;
  reduce.TakeReference(vtkSMSourceProxy::SafeDownCast(proxies->NewProxy("filters", "ReductionFilter")));
  move.TakeReference(vtkSMSourceProxy::SafeDownCast(proxies->NewProxy("filters", "ClientServerMoveData")));
  if (!reduce || !move)
    return nullptr;
  vtkSMPropertyHelper(reduce, "Input").Set(source, static_cast<unsigned int>(port));
  vtkPVDataInformation* info = source->GetDataInformation(static_cast<unsigned int>(port));
  const bool poly = info && info->GetDataSetType() == VTK_POLY_DATA;
  vtkSMPropertyHelper(reduce, "PostGatherHelperName").Set(poly ? "vtkAppendPolyData" : "vtkAppendFilter");
  reduce->UpdateVTKObjects();
  reduce->UpdatePipeline();
  vtkPVDataInformation* gathered = reduce->GetDataInformation(0);
  vtkSMPropertyHelper(move, "Input").Set(reduce);
  vtkSMPropertyHelper(move, "OutputDataType").Set(gathered->GetDataSetType());
  vtkSMPropertyHelper(move, "WholeExtent").Set(gathered->GetExtent(), 6);
  move->UpdateVTKObjects();
  move->UpdatePipeline();
  auto* mover = vtkAlgorithm::SafeDownCast(move->GetClientSideObject());
  vtkDataObject* delivered = mover ? mover->GetOutputDataObject(0) : nullptr;
  if (!delivered)
    return nullptr;
  auto copy = vtkSmartPointer<vtkDataObject>::Take(delivered->NewInstance());
  copy->ShallowCopy(delivered);
  return copy;
}

vtkSmartPointer<vtkPolyData> DomainBoundary(vtkSMProxy* source)
{
  for (vtkSMProxy* p = source; p; p = Upstream(p))
  {
    auto* sourceProxy = vtkSMSourceProxy::SafeDownCast(p);
    if (!sourceProxy || sourceProxy->GetNumberOfOutputPorts() < 3)
      continue;
    vtkPVDataInformation* info = sourceProxy->GetDataInformation(2);
    if (!info || info->GetDataSetType() != VTK_POLY_DATA || !info->GetPointDataInformation()->GetArrayInformation("Direction"))
      continue;
    vtkSmartPointer<vtkPolyData> boundary = vtkPolyData::SafeDownCast(OutputData(p, 2));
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

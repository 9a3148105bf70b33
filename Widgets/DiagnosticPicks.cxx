// SPDX-License-Identifier: AGPL-3.0-or-later
#include "DiagnosticPicks.h"

#include "SheetToolSupport.h"

#include <pqOutputPort.h>
#include <pqPipelineSource.h>
#include <vtkAbstractArray.h>
#include <vtkDataSet.h>
#include <vtkIntArray.h>
#include <vtkPVArrayInformation.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <vtkPointData.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSMSourceProxy.h>

#include <algorithm>
#include <sstream>

namespace dsm
{
namespace gui
{
namespace
{
std::string ValueOf(vtkAbstractArray* array, vtkIdType i)
{
  return array ? array->GetVariantValue(i).ToString() : std::string();
}

// The rows of `diagnostics` (point data of a diagnostics output, or an extraction of it).
std::vector<PickedDiagnostic> Rows(vtkDataSet* diagnostics)
{
  std::vector<PickedDiagnostic> rows;
  vtkPointData* data = diagnostics ? diagnostics->GetPointData() : nullptr;
  vtkAbstractArray* sheetIds = data ? data->GetAbstractArray("SheetIds") : nullptr;
  if (!sheetIds)
    return rows;
  vtkAbstractArray* original = data->GetAbstractArray("vtkOriginalPointIds");
  auto* replaces = vtkIntArray::SafeDownCast(data->GetArray("ReplacesSheet"));
  auto* warning = vtkIntArray::SafeDownCast(data->GetArray("Warning"));
  for (vtkIdType i = 0; i < sheetIds->GetNumberOfValues(); ++i)
  {
    PickedDiagnostic d;
    d.Index = original ? original->GetVariantValue(i).ToLongLong() : i;
    d.Type = ValueOf(data->GetAbstractArray("Type"), i);
    d.Message = ValueOf(data->GetAbstractArray("Message"), i);
    d.SuggestedSheet = ValueOf(data->GetAbstractArray("SuggestedSheet"), i);
    d.ReplacesSheet = replaces ? replaces->GetValue(i) : -1;
    d.Warning = warning && warning->GetValue(i) != 0;
    std::istringstream ids(ValueOf(sheetIds, i));
    for (int id; ids >> id;)
      d.Sheets.push_back(id);
    rows.push_back(d);
  }
  return rows;
}

vtkSmartPointer<vtkDataSet> DiagnosticsOutput(pqPipelineSource* intersect)
{
  return vtkDataSet::SafeDownCast(OutputData(intersect->getProxy(), 1));
}
}

bool IsIntersect(pqPipelineSource* source)
{
  return source && QString(source->getProxy()->GetXMLName()) == "DualSheetIntersect";
}

std::vector<PickedDiagnostic> SelectedDiagnostics(pqOutputPort* port)
{
  pqPipelineSource* intersect = port ? port->getSource() : nullptr;
  if (!IsIntersect(intersect) || port->getPortNumber() != 1 || !port->getSelectionInput())
    return {};
  // Extracted where the data is (this process, or a separate pvserver), then brought here.
  vtkSmartPointer<vtkSMSourceProxy> extract;
  extract.TakeReference(
    vtkSMSourceProxy::SafeDownCast(intersect->getProxy()->GetSessionProxyManager()->NewProxy("filters", "ExtractSelection")));
  if (!extract)
    return {};
  vtkSMPropertyHelper(extract, "Input").Set(intersect->getProxy(), 1);
  vtkSMPropertyHelper(extract, "Selection").Set(port->getSelectionInput(), port->getSelectionInputPort());
  extract->UpdateVTKObjects();
  extract->UpdatePipeline();
  return Rows(vtkDataSet::SafeDownCast(OutputData(extract, 0)));
}

std::vector<PickedDiagnostic> AllDiagnostics(pqPipelineSource* intersect)
{
  return IsIntersect(intersect) ? Rows(DiagnosticsOutput(intersect)) : std::vector<PickedDiagnostic>{};
}

std::vector<vtkSMProxy*> SheetSources(pqPipelineSource* intersect, const std::vector<int>& ids)
{
  std::vector<vtkSMProxy*> sources;
  for (vtkSMProxy* p = intersect ? Upstream(intersect->getProxy()) : nullptr; p; p = Upstream(p))
  {
    // A Dual Sheet's surface carries its ID as field data; its data information says it here.
    auto* sheet = vtkSMSourceProxy::SafeDownCast(p);
    if (!sheet || QString(p->GetXMLName()) != "DualSheet" || sheet->GetNumberOfOutputPorts() < 2)
      continue;
    vtkPVDataInformation* info = sheet->GetDataInformation(1);
    vtkPVArrayInformation* id = info ? info->GetFieldDataInformation()->GetArrayInformation("SheetId") : nullptr;
    if (id && std::count(ids.begin(), ids.end(), int(id->GetComponentRange(0)[0])))
      sources.push_back(p);
  }
  return sources;
}
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "DiagnosticPicks.h"

#include "SheetToolSupport.h"
#include "vtkDualSheet.h"

#include <pqOutputPort.h>
#include <pqPipelineSource.h>
#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkDataSet.h>
#include <vtkExtractSelection.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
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

vtkDataSet* DiagnosticsOutput(pqPipelineSource* intersect)
{
  auto* algorithm = intersect ? vtkAlgorithm::SafeDownCast(intersect->getProxy()->GetClientSideObject()) : nullptr;
  return algorithm ? vtkDataSet::SafeDownCast(algorithm->GetOutputDataObject(1)) : nullptr;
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
  auto* selector = vtkAlgorithm::SafeDownCast(port->getSelectionInput()->GetClientSideObject());
  vtkDataSet* diagnostics = DiagnosticsOutput(intersect);
  if (!selector || !diagnostics)
    return {};
  selector->Update();
  vtkNew<vtkExtractSelection> extract;
  extract->SetInputData(0, diagnostics);
  extract->SetInputData(1, selector->GetOutputDataObject(0));
  extract->Update();
  return Rows(vtkDataSet::SafeDownCast(extract->GetOutputDataObject(0)));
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
    auto* sheet = vtkDualSheet::SafeDownCast(p->GetClientSideObject());
    auto* surface = sheet ? sheet->GetOutputDataObject(1) : nullptr;
    auto* id = surface ? vtkIntArray::SafeDownCast(surface->GetFieldData()->GetArray("SheetId")) : nullptr;
    if (id && id->GetNumberOfValues() > 0 && std::count(ids.begin(), ids.end(), id->GetValue(0)))
      sources.push_back(p);
  }
  return sources;
}
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkAddSuggestedSheet.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/SheetConfiguration.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <tuple>

vtkStandardNewMacro(vtkAddSuggestedSheet);

vtkAddSuggestedSheet::vtkAddSuggestedSheet()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  dsm::vtk::UseSMPTools();
}

int vtkAddSuggestedSheet::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkAddSuggestedSheet::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

namespace
{
// The suggested sheet of diagnostic `index` (-1: the first that has one): its JSON, the
// diagnostic's message, and the sheet ID it replaces (-1: none, it is added).
std::tuple<std::string, std::string, int> Suggestion(vtkPolyData* diagnostics, int index)
{
  auto* replaces = diagnostics ? vtkIntArray::SafeDownCast(diagnostics->GetPointData()->GetArray("ReplacesSheet")) : nullptr;
  auto* suggestions =
    diagnostics ? vtkStringArray::SafeDownCast(diagnostics->GetPointData()->GetAbstractArray("SuggestedSheet")) : nullptr;
  auto* messages = diagnostics ? vtkStringArray::SafeDownCast(diagnostics->GetPointData()->GetAbstractArray("Message")) : nullptr;
  if (!suggestions || !messages)
    throw dsm::InputError("the second input is not a diagnostics output (connect Dual Sheet Intersect's output 1)");
  const vtkIdType n = suggestions->GetNumberOfValues();
  if (index >= n)
    throw dsm::InputError("diagnostic " + std::to_string(index) + " does not exist (there are " + std::to_string(n) + ")");
  for (vtkIdType i = index < 0 ? 0 : index; i < (index < 0 ? n : index + 1); ++i)
    if (!suggestions->GetValue(i).empty())
      return { suggestions->GetValue(i), messages->GetValue(i), replaces ? replaces->GetValue(i) : -1 };
  throw dsm::InputError(index < 0 ? "none of the " + std::to_string(n) + " diagnostics suggests a sheet"
                                  : "diagnostic " + std::to_string(index) + " suggests no sheet: " + messages->GetValue(index));
}
}

int vtkAddSuggestedSheet::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkSmartPointer<vtkDataObject> wholeDomain, wholeDiagnostics;
  vtkUnstructuredGrid* input = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), wholeDomain);
  vtkPolyData* diagnostics = dsm::vtk::WholeOnFirstRank(vtkPolyData::GetData(inputVector[1]), wholeDiagnostics);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->AddedSheet.clear();
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    const dsm::TetMesh tets = dsm::vtk::ToTetMesh(input);
    const dsm::vtk::SheetArrays sheets = dsm::vtk::ReadSheets(input);
    const auto [json, what, replaces] = Suggestion(diagnostics, this->DiagnosticIndex);
    dsm::SheetSpec spec = dsm::ParseSheetSpec(json, sheets.Ids.size());
    const bool replacing = replaces >= 0 && std::count(sheets.Ids.begin(), sheets.Ids.end(), replaces);
    if (replacing) // C1: the sheet turned, in place of the one it was
      spec.Id = replaces;
    else if (std::count(sheets.Ids.begin(), sheets.Ids.end(), spec.Id)) // the design changed since
      spec.Id = *std::max_element(sheets.Ids.begin(), sheets.Ids.end()) + 1;
    const dsm::DualSheet sheet = dsm::MakeDualSheet(spec, dsm::vtk::BoundaryOf(tets));
    output->ShallowCopy(input);
    if (replacing)
      dsm::vtk::RemoveSheet(output, replaces);
    this->AddedSheet = dsm::WriteSheetSpec(spec);
    dsm::vtk::AppendSheet(output, sheet, dsm::EvaluateSheet(*sheet.Function, tets.Points), this->AddedSheet);
    vtkPolyData::GetData(outputVector, 1)->ShallowCopy(dsm::vtk::SheetSurface(output, spec.Id));
    vtkDebugMacro(<< "added " << this->AddedSheet << " for " << what);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  return 1;
}

void vtkAddSuggestedSheet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DiagnosticIndex: " << this->DiagnosticIndex << "\n";
  os << indent << "AddedSheet: " << this->AddedSheet << "\n";
}

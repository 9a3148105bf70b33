// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSuggestSheets.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/SheetSuggestion.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkSuggestSheets);

vtkSuggestSheets::vtkSuggestSheets()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  dsm::vtk::UseSMPTools();
}

int vtkSuggestSheets::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkSuggestSheets::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkSuggestSheets::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkSmartPointer<vtkDataObject> wholeDomain, wholeFeatures;
  vtkUnstructuredGrid* input = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), wholeDomain);
  vtkPolyData* featureInput = dsm::vtk::WholeOnFirstRank(vtkPolyData::GetData(inputVector[1]), wholeFeatures);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->Valid = 0;
  this->SuggestedSheets.clear();
  this->Steps.clear();
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    if (!featureInput)
      throw dsm::InputError("connect the domain's feature graph (Dual Sheet Domain's output 1) as the second input");
    dsm::Domain domain;
    domain.Tets = dsm::vtk::ToTetMesh(input);
    domain.Surface = dsm::vtk::BoundaryOf(domain.Tets);
    domain.Features = dsm::vtk::ToFeatureGraph(featureInput);
    dsm::SuggestionOptions options;
    options.MaximumRounds = this->MaximumRounds;
    options.CandidatesPerRound = this->CandidatesPerRound;
    options.TwoSteps = this->TwoSteps;
    options.MaximumSheets = this->MaximumSheets;
    options.SmallestGapTets = this->SmallestGapTets;
    options.Thresholds = dsm::vtk::ReadThresholds(input);
    const dsm::SuggestionResult result = dsm::SuggestSheets(domain, options, dsm::vtk::ProgressOf(this, 0, 0.95));

    output->ShallowCopy(input);
    for (int id : dsm::vtk::ReadSheets(input).Ids)
      dsm::vtk::RemoveSheet(output, id);
    vtkNew<vtkAppendPolyData> surfaces;
    std::string sheets = "[";
    for (const dsm::SheetSpec& spec : result.Sheets)
    {
      const dsm::DualSheet sheet = dsm::MakeDualSheet(spec, domain.Surface);
      const std::string json = dsm::WriteSheetSpec(spec);
      dsm::vtk::AppendSheet(output, sheet, dsm::EvaluateSheet(*sheet.Function, domain.Tets.Points), json);
      // The appended surfaces lose their field data: each cell carries its sheet's ID instead,
      // so that a view can color the design by sheet.
      vtkSmartPointer<vtkPolyData> surface = dsm::vtk::SheetSurface(output, spec.Id);
      vtkNew<vtkIntArray> sheetId;
      sheetId->SetName("SheetId");
      sheetId->SetNumberOfTuples(surface->GetNumberOfCells());
      sheetId->Fill(spec.Id);
      surface->GetCellData()->AddArray(sheetId);
      surfaces->AddInputData(surface);
      sheets += (sheets.size() > 1 ? ",\n" : "\n") + json;
    }
    surfaces->Update();
    vtkPolyData::GetData(outputVector, 1)->ShallowCopy(surfaces->GetOutput());
    this->SuggestedSheets = sheets + "\n]";
    for (const std::string& step : result.Steps)
      this->Steps += step + "\n";
    this->Valid = result.Valid() ? 1 : 0;
    if (!result.Valid())
      vtkWarningMacro(<< "No suggested design passes the checks; the best one found (" << result.Sheets.size()
                      << " sheets) has these violations left:\n"
                      << dsm::Describe(dsm::Violations(result.Diagnostics)));
  }
  catch (const dsm::Aborted&)
  {
    return dsm::vtk::Stopped(this);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  this->UpdateProgress(1);
  return 1;
}

void vtkSuggestSheets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumRounds: " << this->MaximumRounds << "\n";
  os << indent << "CandidatesPerRound: " << this->CandidatesPerRound << "\n";
  os << indent << "TwoSteps: " << this->TwoSteps << "\n";
  os << indent << "MaximumSheets: " << this->MaximumSheets << "\n";
  os << indent << "SmallestGapTets: " << this->SmallestGapTets << "\n";
  os << indent << "Valid: " << this->Valid << "\n";
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkDualSheetIntersect.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkDualSheetIntersect);

vtkDualSheetIntersect::vtkDualSheetIntersect()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  dsm::vtk::UseSMPTools();
}

int vtkDualSheetIntersect::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  if (port == 1)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkDualSheetIntersect::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkMultiBlockDataSet" : "vtkPolyData");
  return 1;
}

int vtkDualSheetIntersect::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkPolyData* diagnosticsOutput = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfDiagnostics = 0;
  this->NumberOfWarnings = 0;
  vtkSmartPointer<vtkDataObject> wholeDomain, wholeFeatures;
  vtkUnstructuredGrid* domain = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), wholeDomain);
  vtkPolyData* featureInput = dsm::vtk::WholeOnFirstRank(vtkPolyData::GetData(inputVector[1]), wholeFeatures);
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    const dsm::TetMesh mesh = dsm::vtk::ToTetMesh(domain);
    const dsm::vtk::SheetArrays sheets = dsm::vtk::ReadSheets(domain);
    if (sheets.Ids.size() < 3)
      throw dsm::InputError("a hex layout needs at least three dual sheets; the input has " +
        std::to_string(sheets.Ids.size()));
    const dsm::FeatureGraph features = dsm::vtk::ToFeatureGraph(featureInput);

    dsm::ConfigurationThresholds thresholds = dsm::vtk::ReadThresholds(domain);
    thresholds.FeaturesKnown = featureInput != nullptr;
    if (this->MinimumAngle >= 0)
      thresholds.MinimumAngleDegrees = this->MinimumAngle;
    if (this->C2Distance > 0)
      thresholds.C2Distance = this->C2Distance;

    dsm::ExtractionOptions options;
    options.Patches = this->ComputeSheetPatches;
    const dsm::DualStructure dual = dsm::ExtractDualStructure(mesh, sheets.Values, options,
      dsm::vtk::ProgressOf(this, 0, 0.8));
    const std::vector<dsm::Diagnostic> diagnostics =
      dsm::CheckConfiguration(mesh, sheets.Values, sheets.Ids, dual, features, thresholds);
    this->UpdateProgress(0.9);

    output->ShallowCopy(dsm::vtk::FromDualStructure(dual, sheets.Ids));
    diagnosticsOutput->ShallowCopy(dsm::vtk::FromDiagnostics(diagnostics));
    const auto violations = dsm::Violations(diagnostics);
    const auto warnings = dsm::Warnings(diagnostics);
    // Hex Layout Extract refuses a layout while DiagnosticMessages has any.
    for (const auto& [name, list] : { std::make_pair("DiagnosticMessages", &violations), std::make_pair("DiagnosticWarnings", &warnings) })
    {
      vtkNew<vtkStringArray> messages;
      messages->SetName(name);
      for (const auto& d : *list)
        messages->InsertNextValue(d.Message);
      output->GetFieldData()->AddArray(messages);
    }
    this->NumberOfDiagnostics = static_cast<int>(violations.size());
    this->NumberOfWarnings = static_cast<int>(warnings.size());
    // An invalid configuration is a step of design, not a failure of this filter: its outputs
    // hold the dual structure and the diagnostics (Hex Layout Extract refuses to build on it).
    if (!violations.empty())
      vtkWarningMacro("The sheet configuration is invalid (" << violations.size() << " violation(s)):\n"
                                                            << dsm::Describe(violations));
    if (!warnings.empty())
    {
      const char* lead = violations.empty() ? "The sheet configuration is valid, with " : "And ";
      vtkWarningMacro(<< lead << warnings.size() << " warning(s):\n" << dsm::Describe(warnings));
    }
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
  return 1;
}

void vtkDualSheetIntersect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "C2Distance: " << this->C2Distance << "\n";
  os << indent << "NumberOfDiagnostics: " << this->NumberOfDiagnostics << "\n";
  os << indent << "NumberOfWarnings: " << this->NumberOfWarnings << "\n";
}

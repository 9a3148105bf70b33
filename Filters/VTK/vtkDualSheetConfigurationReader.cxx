// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkDualSheetConfigurationReader.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/FeatureGraph.h"
#include "dsm/SheetConfiguration.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>

vtkStandardNewMacro(vtkDualSheetConfigurationReader);

vtkDualSheetConfigurationReader::vtkDualSheetConfigurationReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(3);
  dsm::vtk::UseSMPTools();
}

vtkDualSheetConfigurationReader::~vtkDualSheetConfigurationReader()
{
  this->SetFileName(nullptr);
}

int vtkDualSheetConfigurationReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkDualSheetConfigurationReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName given.");
    return 0;
  }
  if (!dsm::vtk::IsFirstRank()) // a parallel run: the domain is made on the first rank
    return 1;
  try
  {
    const dsm::SheetConfiguration config = dsm::ReadSheetConfiguration(this->FileName);
    const dsm::DomainOptions options{ config.FeatureAngle,
      this->TargetEdgeLength > 0 ? this->TargetEdgeLength : config.TargetEdgeLength, config.FeatureEdits,
      this->MaximumTets, this->TetGenTimeLimit,
      this->TetsAcrossWalls > 0 ? this->TetsAcrossWalls : config.TetsAcrossWalls };
    dsm::SurfaceMesh surface = dsm::vtk::ReadSurfaceFile(config.SurfacePath);
    if (!config.BoundaryGroups.empty()) // a wrong patch ID is found before the tets are made
    {
      const std::vector<int> patches =
        dsm::SurfacePatches(surface, dsm::ExtractFeatureGraph(surface, config.FeatureAngle, config.FeatureEdits));
      dsm::CheckBoundaryGroups(config.BoundaryGroups, patches.empty() ? 0 : *std::max_element(patches.begin(), patches.end()) + 1);
    }
    const dsm::Domain domain =
      dsm::PrepareDomain(std::move(surface), config.SurfacePath, options, dsm::vtk::ProgressOf(this, 0, 0.8));
    dsm::vtk::SetDomainOutputs(domain, options, outputVector);
    vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
    for (size_t i = 0; i < config.Sheets.size(); ++i)
    {
      const dsm::DualSheet sheet = dsm::MakeDualSheet(config.Sheets[i], domain.Surface);
      dsm::vtk::AppendSheet(output, sheet, dsm::EvaluateSheet(*sheet.Function, domain.Tets.Points),
        dsm::WriteSheetSpec(config.Sheets[i]));
      this->UpdateProgress(0.8 + 0.2 * (i + 1) / config.Sheets.size());
    }
    // The file's diagnostic thresholds travel with the domain (Dual Sheet Intersect uses them
    // unless its own are set).
    vtkNew<vtkDoubleArray> thresholds;
    thresholds->SetName("DualSheetThresholds");
    thresholds->InsertNextValue(config.Thresholds.MinimumAngleDegrees);
    thresholds->InsertNextValue(config.Thresholds.C2Distance);
    thresholds->InsertNextValue(config.Thresholds.ThinRegionTets);
    thresholds->InsertNextValue(config.Thresholds.NodeNearSheetTets);
    output->GetFieldData()->AddArray(thresholds);
    dsm::vtk::AddBoundaryGroupNames(output->GetFieldData(), config.BoundaryGroups);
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

void vtkDualSheetConfigurationReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TetsAcrossWalls: " << this->TetsAcrossWalls << "\n";
  os << indent << "MaximumTets: " << this->MaximumTets << "\n";
  os << indent << "TetGenTimeLimit: " << this->TetGenTimeLimit << "\n";
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkDualSheetDomain.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDualSheetDomain);

struct vtkDualSheetDomain::Edits : dsm::FeatureGraphEdits
{
};

vtkDualSheetDomain::vtkDualSheetDomain()
  : FeatureEdits(std::make_unique<Edits>())
{
  this->SetNumberOfOutputPorts(3);
  dsm::vtk::UseSMPTools();
}

vtkDualSheetDomain::~vtkDualSheetDomain() = default;

void vtkDualSheetDomain::AddArcEdge(int u, int v)
{
  this->FeatureEdits->AddedArcEdges.push_back({ u, v });
  this->Modified();
}

void vtkDualSheetDomain::RemoveAllArcEdges()
{
  this->FeatureEdits->AddedArcEdges.clear();
  this->Modified();
}

void vtkDualSheetDomain::AddNode(int vertex)
{
  this->FeatureEdits->AddedNodes.push_back(vertex);
  this->Modified();
}

void vtkDualSheetDomain::RemoveAllNodes()
{
  this->FeatureEdits->AddedNodes.clear();
  this->Modified();
}

void vtkDualSheetDomain::AddRemovedNode(int vertex)
{
  this->FeatureEdits->RemovedNodes.push_back(vertex);
  this->Modified();
}

void vtkDualSheetDomain::RemoveAllRemovedNodes()
{
  this->FeatureEdits->RemovedNodes.clear();
  this->Modified();
}

void vtkDualSheetDomain::AddIsolatedNode(int vertex)
{
  this->FeatureEdits->IsolatedNodes.push_back(vertex);
  this->Modified();
}

void vtkDualSheetDomain::RemoveAllIsolatedNodes()
{
  this->FeatureEdits->IsolatedNodes.clear();
  this->Modified();
}

void vtkDualSheetDomain::AddRemovedArcEdge(int u, int v)
{
  this->FeatureEdits->RemovedArcEdges.push_back({ u, v });
  this->Modified();
}

void vtkDualSheetDomain::RemoveAllRemovedArcEdges()
{
  this->FeatureEdits->RemovedArcEdges.clear();
  this->Modified();
}

int vtkDualSheetDomain::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkDualSheetDomain::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkDualSheetDomain::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkSmartPointer<vtkDataObject> whole; // a surface split over ranks, whole again
  vtkPolyData* input = dsm::vtk::WholeOnFirstRank(vtkPolyData::GetData(inputVector[0]), whole);
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    dsm::SurfaceMesh surface = dsm::vtk::ToSurface(input, "input surface");
    const dsm::DomainOptions options{ this->FeatureAngle, this->TargetEdgeLength, *this->FeatureEdits, this->MaximumTets,
      this->TetGenTimeLimit, this->TetsAcrossWalls };
    const dsm::Domain domain = dsm::PrepareDomain(std::move(surface), "input surface", options,
      dsm::vtk::ProgressOf(this));
    dsm::vtk::SetDomainOutputs(domain, options, outputVector);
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

void vtkDualSheetDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TetsAcrossWalls: " << this->TetsAcrossWalls << "\n";
  os << indent << "MaximumTets: " << this->MaximumTets << "\n";
  os << indent << "TetGenTimeLimit: " << this->TetGenTimeLimit << "\n";
}

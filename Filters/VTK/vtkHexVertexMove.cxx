// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHexVertexMove.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/HexMeshTopology.h"
#include "dsm/HexSmoothing.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkHexVertexMove);

vtkHexVertexMove::vtkHexVertexMove()
{
  this->SetNumberOfInputPorts(3);
}

int vtkHexVertexMove::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 2 ? "vtkPolyData" : "vtkUnstructuredGrid");
  if (port > 0)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkHexVertexMove::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSmartPointer<vtkDataObject> whole;
  vtkUnstructuredGrid* input = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), whole);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  this->MovedFraction = 0;
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    int others = 0;
    const std::vector<std::array<int, 8>> hexes = dsm::vtk::HexCells(input, &others);
    if (hexes.empty() || others > 0)
      throw dsm::InputError("the input is not an all-hex mesh (" + std::to_string(others) + " other cells)");
    output->ShallowCopy(input);
    if (this->PointId < 0)
      return 1;
    std::vector<dsm::Vec3> points = dsm::vtk::FromPoints(input->GetPoints());
    dsm::SurfaceMesh surface;
    vtkUnstructuredGrid* domain = inputVector[1]->GetNumberOfInformationObjects() ? vtkUnstructuredGrid::GetData(inputVector[1]) : nullptr;
    if (domain && domain->GetNumberOfPoints() > 0)
      surface = dsm::vtk::BoundaryOf(dsm::vtk::ToTetMesh(domain));
    else
    {
      surface.Points = points;
      for (const auto& q : dsm::BoundaryQuads(hexes))
      {
        surface.Triangles.push_back({ q[0], q[1], q[2] });
        surface.Triangles.push_back({ q[0], q[2], q[3] });
      }
    }
    vtkPolyData* graph = inputVector[2]->GetNumberOfInformationObjects() ? vtkPolyData::GetData(inputVector[2]) : nullptr;
    const dsm::FeatureGraph features = graph && domain ? dsm::vtk::ToFeatureGraph(graph) : dsm::FeatureGraph{};
    const dsm::VertexMove move = dsm::MoveHexVertex(points, hexes, static_cast<int>(this->PointId),
      dsm::Vec3(this->TargetPosition[0], this->TargetPosition[1], this->TargetPosition[2]), surface, features,
      this->MinimumScaledJacobian, this->LocalSmoothingIterations);
    this->MovedFraction = move.Fraction;
    if (move.Fixed)
      vtkWarningMacro("Hex vertex " << this->PointId << " is a feature node; it stays where it is.");
    else if (move.Fraction < 1)
      vtkWarningMacro("Hex vertex " << this->PointId << " stopped at " << 100 * move.Fraction
                                    << "% of the way: further on a hex around it would fall below a scaled Jacobian of "
                                    << this->MinimumScaledJacobian << ".");

    output->SetPoints(dsm::vtk::ToPoints(points));
    output->GetCellData()->AddArray(dsm::vtk::ScaledJacobianArray(output));
    vtkNew<vtkDoubleArray> fraction;
    fraction->SetName("MovedFraction");
    fraction->InsertNextValue(move.Fraction);
    output->GetFieldData()->AddArray(fraction);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  return 1;
}

void vtkHexVertexMove::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointId: " << this->PointId << "\n";
  os << indent << "TargetPosition: " << this->TargetPosition[0] << " " << this->TargetPosition[1] << " "
     << this->TargetPosition[2] << "\n";
  os << indent << "MinimumScaledJacobian: " << this->MinimumScaledJacobian << "\n";
  os << indent << "LocalSmoothingIterations: " << this->LocalSmoothingIterations << "\n";
}

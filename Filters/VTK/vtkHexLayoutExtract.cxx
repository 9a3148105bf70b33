// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHexLayoutExtract.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkHexLayoutExtract);

vtkHexLayoutExtract::vtkHexLayoutExtract()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkHexLayoutExtract::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

int vtkHexLayoutExtract::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkHexLayoutExtract::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* input = vtkMultiBlockDataSet::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* edges = vtkPolyData::GetData(outputVector, 1);
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    auto messages = input ? vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("DiagnosticMessages")) : nullptr;
    if (!messages)
      throw dsm::InputError("the input is not a dual structure (connect Dual Sheet Intersect's first output)");
    if (messages->GetNumberOfValues() > 0)
    {
      std::string all;
      for (vtkIdType i = 0; i < messages->GetNumberOfValues(); ++i)
        all += "\n" + messages->GetValue(i);
      throw dsm::InputError("no hex layout: the sheet configuration is invalid" + all);
    }
    const dsm::HexLayout layout = dsm::BuildHexLayout(dsm::vtk::ToDualStructure(input));
    if (layout.Hexes.empty())
      throw dsm::InputError("no hex layout: no three sheets intersect inside the volume");
    output->ShallowCopy(dsm::vtk::FromHexLayout(layout));
    edges->ShallowCopy(dsm::vtk::FromLayoutEdges(layout, dsm::ComputeLayoutEdges(layout)));
    const dsm::HexMeshReport report = dsm::vtk::ValidateGrid(output);
    if (!report.Conforming())
      throw dsm::InputError("the hex layout is not conforming:\n" + report.Describe());
    // Not the INVALID report: the topology is valid, only the straight-sided preview folds.
    if (!report.Valid())
      vtkWarningMacro("The layout preview has " << report.InvertedCells + report.BelowFloorCells << " of "
                                               << report.Cells << " straight-sided hexes inverted (min scaled Jacobian "
                                               << report.MinScaledJacobian
                                               << ") at its dual-cell centroids: expected where sheets curve; the "
                                                  "topology is valid and primalization places the vertices");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  return 1;
}

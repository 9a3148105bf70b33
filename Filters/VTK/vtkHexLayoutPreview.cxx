// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHexLayoutPreview.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/LayoutPreview.h"
#include "dsm/Tetrahedralize.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkHexLayoutPreview);

vtkHexLayoutPreview::vtkHexLayoutPreview()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkHexLayoutPreview::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkHexLayoutPreview::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSmartPointer<vtkDataObject> whole;
  vtkUnstructuredGrid* input = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), whole);
  vtkPolyData* quads = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* loops = vtkPolyData::GetData(outputVector, 1);
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    int others = 0;
    const std::vector<std::array<int, 8>> hexes = dsm::vtk::HexCells(input, &others);
    vtkDataArray* codes = input->GetCellData()->GetArray("DualCell");
    if (hexes.empty() || others > 0 || !codes)
      throw dsm::InputError("the input is not a hex mesh from Harmonic Primalize (all hexes, cell array 'DualCell')");
    const std::vector<dsm::ElementCode> dualCells = dsm::vtk::ElementCodes(codes);
    const std::vector<dsm::Vec3> points = dsm::vtk::FromPoints(input->GetPoints());
    const dsm::LayoutPreview preview = dsm::PreviewLayout(points, hexes, dualCells, this->SelectedSheet,
      this->LoopOffset * dsm::BoundingBoxDiagonal(points));

    quads->SetPoints(input->GetPoints());
    vtkNew<vtkCellArray> polys;
    for (const auto& q : preview.Quads)
    {
      const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
      polys->InsertNextCell(4, ids);
    }
    quads->SetPolys(polys);
    vtkNew<vtkIntArray> sheet;
    sheet->SetName("Sheet");
    for (int s : preview.QuadSheet)
      sheet->InsertNextValue(s);
    quads->GetCellData()->AddArray(sheet);
    // Each quad colored by its layout cell: the boundary's and each sheet's front side.
    if (vtkDataArray* layoutCell = input->GetCellData()->GetArray("LayoutCellId"))
    {
      vtkNew<vtkIntArray> cell;
      cell->SetName("LayoutCellId");
      for (int h : preview.QuadHex)
        cell->InsertNextValue(static_cast<int>(layoutCell->GetTuple1(h)));
      quads->GetCellData()->AddArray(cell);
      quads->GetCellData()->SetActiveScalars("LayoutCellId");
    }

    vtkNew<vtkPoints> loopPoints;
    loopPoints->SetDataTypeToDouble();
    for (const dsm::Vec3& p : preview.LoopPoints)
      loopPoints->InsertNextPoint(p.data());
    loops->SetPoints(loopPoints);
    vtkNew<vtkCellArray> lines;
    for (const auto& e : preview.LoopSegments)
    {
      const vtkIdType ids[2] = { e[0], e[1] };
      lines->InsertNextCell(2, ids);
    }
    loops->SetLines(lines);
    vtkNew<vtkIntArray> side;
    side->SetName("Side");
    for (int s : preview.LoopSide)
      side->InsertNextValue(s);
    loops->GetCellData()->AddArray(side);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  return 1;
}

void vtkHexLayoutPreview::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SelectedSheet: " << this->SelectedSheet << "\n";
  os << indent << "LoopOffset: " << this->LoopOffset << "\n";
}

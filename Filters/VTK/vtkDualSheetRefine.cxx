// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkDualSheetRefine.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/ConformingRefinement.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkDualSheetRefine);

vtkDualSheetRefine::vtkDualSheetRefine()
{
  this->SetNumberOfOutputPorts(2);
  dsm::vtk::UseSMPTools();
}

int vtkDualSheetRefine::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkDualSheetRefine::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkSmartPointer<vtkDataObject> whole;
  vtkUnstructuredGrid* domain = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), whole);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* facets = vtkPolyData::GetData(outputVector, 1);
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    const dsm::TetMesh mesh = dsm::vtk::ToTetMesh(domain);
    const dsm::vtk::SheetArrays sheets = dsm::vtk::ReadSheets(domain);
    dsm::RefinementOptions options;
    options.SnapFraction = this->SnapFraction;
    options.RadiusEdgeRatio = this->RadiusEdgeRatio;
    const dsm::RefinedMesh refined =
      dsm::RefineConforming(mesh, sheets.Values, options, dsm::vtk::ProgressOf(this));

    output->ShallowCopy(dsm::vtk::FromTetMesh(refined.Tets));
    vtkNew<vtkIntArray> cell;
    cell->SetName("DualCellId");
    vtkNew<vtkStringArray> code;
    code->SetName("VertexCode");
    for (int c : refined.TetDualCell)
    {
      cell->InsertNextValue(c);
      code->InsertNextValue(refined.DualCellCodes[c]);
    }
    output->GetCellData()->AddArray(cell);
    output->GetCellData()->AddArray(code);

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const dsm::Vec3& p : refined.Plc.Points)
      points->InsertNextPoint(p.data());
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIntArray> sheet;
    sheet->SetName("SheetId");
    vtkNew<vtkStringArray> facetCode;
    facetCode->SetName("ElementCode");
    for (const dsm::PlcFacet& f : refined.Plc.Facets)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(f.Points.size()));
      for (int p : f.Points)
        polys->InsertCellPoint(p);
      sheet->InsertNextValue(f.Sheet >= 0 ? sheets.Ids[f.Sheet] : -1);
      facetCode->InsertNextValue(f.Code);
    }
    facets->SetPoints(points);
    facets->SetPolys(polys);
    facets->GetCellData()->AddArray(sheet);
    facets->GetCellData()->AddArray(facetCode);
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

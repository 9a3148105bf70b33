// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHexMeshValidator.h"

#include "DualSheetConversion.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkHexMeshValidator);

vtkHexMeshValidator::vtkHexMeshValidator()
  : MinimumScaledJacobian(dsm::DefaultScaledJacobianFloor)
{
}

int vtkHexMeshValidator::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->ShallowCopy(input);
  dsm::HexMeshReport report;
  try
  {
    report = dsm::vtk::ValidateGrid(input, this->MinimumScaledJacobian);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  this->Valid = report.Valid();
  this->MinScaledJacobian = report.MinScaledJacobian;
  this->Report = report.Describe();

  output->GetCellData()->AddArray(dsm::vtk::ScaledJacobianArray(input));

  auto addNumber = [&](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  addNumber("Valid", report.Valid() ? 1 : 0);
  addNumber("MinScaledJacobian", report.MinScaledJacobian);
  addNumber("MeanScaledJacobian", report.MeanScaledJacobian);
  addNumber("Percentile1ScaledJacobian", report.Percentile1ScaledJacobian);
  addNumber("InvertedCells", report.InvertedCells);
  addNumber("BelowFloorCells", report.BelowFloorCells);
  addNumber("NonHexCells", report.NonHexCells);
  addNumber("SingularInteriorEdges", report.SingularInteriorEdges());
  vtkNew<vtkStringArray> text;
  text->SetName("Report");
  text->InsertNextValue(this->Report);
  output->GetFieldData()->AddArray(text);
  if (!report.Valid())
    vtkWarningMacro(<< this->Report);
  return 1;
}

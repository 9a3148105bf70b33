// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHexMeshValidator.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkHexMeshValidator);

vtkHexMeshValidator::vtkHexMeshValidator()
  : MinimumScaledJacobian(dsm::DefaultScaledJacobianFloor)
  , QualityThreshold(dsm::DefaultQualityThreshold)
{
  this->SetNumberOfOutputPorts(2);
}

void vtkHexMeshValidator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumScaledJacobian: " << this->MinimumScaledJacobian << "\n";
  os << indent << "QualityThreshold: " << this->QualityThreshold << "\n";
  os << indent << "Valid: " << this->Valid << "\n";
  os << indent << "MinScaledJacobian: " << this->MinScaledJacobian << "\n";
}

int vtkHexMeshValidator::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

namespace
{
// The scaled Jacobian histogram, one row per bin (a bar chart in ParaView: X BinCenter, Y Hexes).
vtkSmartPointer<vtkTable> HistogramTable(const dsm::HexMeshReport& report)
{
  vtkNew<vtkStringArray> label;
  label->SetName("Bin");
  vtkNew<vtkDoubleArray> center, from, to, fraction;
  center->SetName("BinCenter");
  from->SetName("From");
  to->SetName("To");
  fraction->SetName("Fraction");
  vtkNew<vtkIntArray> hexes;
  hexes->SetName("Hexes");
  for (int b = 0; b < dsm::HistogramBins; ++b)
  {
    const double lower = b == 0 ? -1 : (b - 1) / 10.0, upper = b == 0 ? 0 : b / 10.0;
    const int count = report.ScaledJacobianHistogram[size_t(b)];
    label->InsertNextValue(dsm::HistogramBinLabel(b));
    center->InsertNextValue(b == 0 ? -0.05 : 0.5 * (lower + upper));
    from->InsertNextValue(lower);
    to->InsertNextValue(upper);
    hexes->InsertNextValue(count);
    fraction->InsertNextValue(report.Cells > 0 ? double(count) / report.Cells : 0.0);
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  for (vtkAbstractArray* column : { static_cast<vtkAbstractArray*>(label), static_cast<vtkAbstractArray*>(center),
         static_cast<vtkAbstractArray*>(from), static_cast<vtkAbstractArray*>(to), static_cast<vtkAbstractArray*>(hexes),
         static_cast<vtkAbstractArray*>(fraction) })
    table->AddColumn(column);
  return table;
}
}

int vtkHexMeshValidator::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkSmartPointer<vtkDataObject> whole;
  vtkUnstructuredGrid* input = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), whole);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  // A parallel run: the verdict on the whole mesh, made on the first rank, is every rank's.
  if (!dsm::vtk::IsFirstRank())
  {
    dsm::vtk::ClearOutputs(this);
    const std::string verdict = dsm::vtk::BroadcastFromFirstRank("");
    this->Valid = verdict.rfind("VALID", 0) == 0;
    this->Report = verdict;
    return 1;
  }
  output->ShallowCopy(input);
  dsm::HexMeshReport report;
  try
  {
    report = dsm::vtk::ValidateGrid(input, this->MinimumScaledJacobian, this->QualityThreshold);
  }
  catch (const std::exception& e)
  {
    dsm::vtk::BroadcastFromFirstRank(dsm::vtk::ErrorMessage(e));
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  this->Valid = report.Valid();
  this->MinScaledJacobian = report.MinScaledJacobian;
  this->Report = dsm::vtk::BroadcastFromFirstRank(report.Describe());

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
  addNumber("Percentile5ScaledJacobian", report.Percentile5ScaledJacobian);
  addNumber("QualityThreshold", report.QualityThreshold);
  addNumber("BelowQualityThreshold", report.BelowQualityThreshold);
  addNumber("InvertedCells", report.InvertedCells);
  addNumber("BelowFloorCells", report.BelowFloorCells);
  addNumber("NonHexCells", report.NonHexCells);
  addNumber("SingularInteriorEdges", report.SingularInteriorEdges());
  vtkTable::GetData(outputVector, 1)->ShallowCopy(HistogramTable(report));
  if (!report.Valid())
    vtkWarningMacro(<< this->Report);
  return 1;
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkBoundaryOffsetSheet.h"

#include "DualSheetConversion.h"
#include "dsm/SheetConfiguration.h"

#include <vtkDoubleArray.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkBoundaryOffsetSheet);

bool vtkBoundaryOffsetSheet::EvaluateSheet(vtkUnstructuredGrid* domain, vtkDoubleArray* values)
{
  try
  {
    const dsm::TetMesh mesh = dsm::vtk::ToTetMesh(domain);
    const dsm::BoundaryOffsetSheet sheet(dsm::vtk::BoundaryOf(mesh), this->Distance);
    const std::vector<double> v = dsm::EvaluateSheet(sheet, mesh.Points);
    values->SetNumberOfValues(static_cast<vtkIdType>(v.size()));
    std::copy(v.begin(), v.end(), values->GetPointer(0));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    return false;
  }
  return true;
}

bool vtkBoundaryOffsetSheet::DescribeSheet(dsm::SheetSpec& spec)
{
  spec.Type = "offset";
  spec.Distance = this->Distance;
  return true;
}

void vtkBoundaryOffsetSheet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Distance: " << this->Distance << "\n";
}

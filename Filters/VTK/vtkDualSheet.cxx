// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkDualSheet.h"

#include "DualSheetConversion.h"
#include "ParallelRuns.h"
#include "dsm/SheetConfiguration.h"
#include "vtkHermiteRBFFunction.h"
#include "vtkSketchRBFFunction.h"

#include <vtkCylinder.h>
#include <vtkPlane.h>
#include <vtkSphere.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImplicitFunction.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkUnstructuredGrid.h>

#include <atomic>
#include <cmath>

vtkStandardNewMacro(vtkDualSheet);
vtkCxxSetObjectMacro(vtkDualSheet, ImplicitFunction, vtkImplicitFunction);

vtkDualSheet::vtkDualSheet()
{
  this->SetNumberOfOutputPorts(2);
  dsm::vtk::UseSMPTools();
}

vtkDualSheet::~vtkDualSheet()
{
  this->SetImplicitFunction(nullptr);
  this->SetSheetName(nullptr);
}

vtkMTimeType vtkDualSheet::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ImplicitFunction)
    t = std::max(t, this->ImplicitFunction->GetMTime());
  return t;
}

int vtkDualSheet::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkDualSheet::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

bool vtkDualSheet::EvaluateSheet(vtkUnstructuredGrid* domain, vtkDoubleArray* values)
{
  vtkImplicitFunction* f = this->ImplicitFunction;
  if (!f)
  {
    vtkErrorMacro("No implicit function: choose the sheet's function (plane, sphere, cylinder, freeform, sketch).");
    return false;
  }
  const vtkIdType n = domain->GetNumberOfPoints();
  values->SetNumberOfValues(n);
  // The first call is serial: functions that build state lazily (RBF solves) do it here.
  double p[3];
  domain->GetPoint(0, p);
  values->SetValue(0, f->FunctionValue(p));
  std::atomic<vtkIdType> bad{ -1 };
  vtkSMPTools::For(1, n, [&](vtkIdType begin, vtkIdType end) {
    double x[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      domain->GetPoint(i, x);
      const double v = f->FunctionValue(x);
      values->SetValue(i, v);
      if (!std::isfinite(v))
        bad = i;
    }
  });
  if (!std::isfinite(values->GetValue(0)))
    bad = 0;
  if (bad >= 0)
  {
    domain->GetPoint(bad, p);
    vtkErrorMacro("The sheet's function is not finite at (" << p[0] << ", " << p[1] << ", " << p[2] << ").");
    return false;
  }
  return true;
}

bool vtkDualSheet::DescribeSheet(dsm::SheetSpec& spec)
{
  const auto vec = [](const double* v) { return dsm::Vec3(v[0], v[1], v[2]); };
  if (auto* plane = vtkPlane::SafeDownCast(this->ImplicitFunction))
  {
    spec.Type = "plane";
    spec.Origin = vec(plane->GetOrigin());
    spec.Normal = vec(plane->GetNormal());
  }
  else if (auto* sphere = vtkSphere::SafeDownCast(this->ImplicitFunction))
  {
    spec.Type = "sphere";
    spec.Origin = vec(sphere->GetCenter());
    spec.Radius = sphere->GetRadius();
  }
  else if (auto* cylinder = vtkCylinder::SafeDownCast(this->ImplicitFunction))
  {
    spec.Type = "cylinder";
    spec.Origin = vec(cylinder->GetCenter());
    spec.Axis = vec(cylinder->GetAxis());
    spec.Radius = cylinder->GetRadius();
  }
  else if (auto* freeform = vtkHermiteRBFFunction::SafeDownCast(this->ImplicitFunction))
  {
    spec.Type = "hrbf";
    const std::vector<double> v = freeform->GetConstraintValues();
    for (size_t i = 0; i + 6 <= v.size(); i += 6)
      spec.Constraints3.push_back({ dsm::Vec3(v[i], v[i + 1], v[i + 2]), dsm::Vec3(v[i + 3], v[i + 4], v[i + 5]) });
  }
  else if (auto* sketch = vtkSketchRBFFunction::SafeDownCast(this->ImplicitFunction))
  {
    spec.Type = "sketch";
    spec.Origin = vec(sketch->GetOrigin());
    spec.Normal = vec(sketch->GetNormal());
    spec.Up = vec(sketch->GetUp());
    const std::vector<double> v = sketch->GetConstraintValues();
    for (size_t i = 0; i + 4 <= v.size(); i += 4)
      spec.Constraints2.push_back({ dsm::Vec2(v[i], v[i + 1]), dsm::Vec2(v[i + 2], v[i + 3]) });
  }
  else
    return false;
  return !this->ImplicitFunction->GetTransform();
}

int vtkDualSheet::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const dsm::vtk::CoresForThisUpdate cores; // threads where ParaView starts sequential
  vtkSmartPointer<vtkDataObject> whole;
  vtkUnstructuredGrid* input = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::GetData(inputVector[0]), whole);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* isosurface = vtkPolyData::GetData(outputVector, 1);
  if (!dsm::vtk::WorksOnThisRank(this))
    return 1;
  try
  {
    if (!input || input->GetNumberOfPoints() == 0 || !input->GetFieldData()->GetArray("SurfacePointCount"))
      throw dsm::InputError("the input is not a dual-sheet domain: connect Dual Sheet Domain, a configuration reader or another sheet");
    output->ShallowCopy(input);
    dsm::DualSheet sheet;
    sheet.Id = this->SheetId >= 0 ? this->SheetId : static_cast<int>(dsm::vtk::ReadSheets(input).Ids.size());
    sheet.Name = this->SheetName ? this->SheetName : "";
    sheet.FrontSubdivisions = this->FrontSubdivisions;
    sheet.BackSubdivisions = this->BackSubdivisions;
    vtkNew<vtkDoubleArray> values;
    if (!this->EvaluateSheet(input, values))
    {
      output->Initialize();
      return 0;
    }
    this->UpdateProgress(0.7);
    dsm::SheetSpec spec;
    spec.Id = sheet.Id;
    spec.Name = sheet.Name;
    spec.FrontSubdivisions = sheet.FrontSubdivisions;
    spec.BackSubdivisions = sheet.BackSubdivisions;
    dsm::vtk::AppendSheet(output, sheet,
      std::vector<double>(values->GetPointer(0), values->GetPointer(0) + values->GetNumberOfValues()),
      this->DescribeSheet(spec) ? dsm::WriteSheetSpec(spec) : std::string());

    isosurface->ShallowCopy(dsm::vtk::SheetSurface(output, sheet.Id));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    dsm::vtk::ClearOutputs(this);
    return 0;
  }
  return 1;
}

void vtkDualSheet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SheetId: " << this->SheetId << "\n";
  os << indent << "SheetName: " << (this->SheetName ? this->SheetName : "") << "\n";
  os << indent << "Subdivisions: " << this->FrontSubdivisions << " front, " << this->BackSubdivisions << " back\n";
}

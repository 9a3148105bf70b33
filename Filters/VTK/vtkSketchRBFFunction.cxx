// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSketchRBFFunction.h"

#include "LazySheet.h"
#include "dsm/SheetFunctions.h"

#include <vtkObjectFactory.h>

#include <limits>

vtkStandardNewMacro(vtkSketchRBFFunction);

struct vtkSketchRBFFunction::Internals
{
  std::vector<dsm::HermiteRBF<2>::Constraint> Constraints;
  dsm::vtk::LazySheet<dsm::SketchSheet> Sheet;

  const dsm::SketchSheet* Get(vtkSketchRBFFunction* self)
  {
    return this->Sheet.Get(self, self->GetMTime(), [&] {
      return std::make_unique<dsm::SketchSheet>(dsm::Vec3(self->Origin), dsm::Vec3(self->Normal), dsm::Vec3(self->Up),
        this->Constraints);
    });
  }
};

vtkSketchRBFFunction::vtkSketchRBFFunction()
  : Internal(std::make_unique<Internals>())
{
}

vtkSketchRBFFunction::~vtkSketchRBFFunction() = default;

void vtkSketchRBFFunction::AddConstraint(double u, double v, double gu, double gv)
{
  this->Internal->Constraints.push_back({ dsm::Vec2(u, v), dsm::Vec2(gu, gv) });
  this->Modified();
}

void vtkSketchRBFFunction::RemoveAllConstraints()
{
  this->Internal->Constraints.clear();
  this->Modified();
}

std::vector<double> vtkSketchRBFFunction::GetConstraintValues() const
{
  std::vector<double> values;
  for (const auto& c : this->Internal->Constraints)
  {
    values.insert(values.end(), c.Position.data(), c.Position.data() + 2);
    values.insert(values.end(), c.Gradient.data(), c.Gradient.data() + 2);
  }
  return values;
}

int vtkSketchRBFFunction::GetNumberOfConstraints() const
{
  return static_cast<int>(this->Internal->Constraints.size());
}

double vtkSketchRBFFunction::EvaluateFunction(double x[3])
{
  const auto* sheet = this->Internal->Get(this);
  return sheet ? sheet->Value(dsm::Vec3(x[0], x[1], x[2])) : std::numeric_limits<double>::quiet_NaN();
}

void vtkSketchRBFFunction::EvaluateGradient(double x[3], double g[3])
{
  const auto* sheet = this->Internal->Get(this);
  const dsm::Vec3 gradient = sheet ? sheet->Gradient(dsm::Vec3(x[0], x[1], x[2])) : dsm::Vec3::Zero();
  std::copy(gradient.data(), gradient.data() + 3, g);
}

void vtkSketchRBFFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2] << "\n";
  os << indent << "Constraints: " << this->Internal->Constraints.size() << "\n";
}

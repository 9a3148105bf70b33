// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHermiteRBFFunction.h"

#include "LazySheet.h"
#include "dsm/SheetFunctions.h"

#include <vtkObjectFactory.h>

#include <limits>

vtkStandardNewMacro(vtkHermiteRBFFunction);

struct vtkHermiteRBFFunction::Internals
{
  std::vector<dsm::HermiteRBF<3>::Constraint> Constraints;
  dsm::vtk::LazySheet<dsm::HermiteRBFSheet> Sheet;

  const dsm::HermiteRBFSheet* Get(vtkHermiteRBFFunction* self)
  {
    return this->Sheet.Get(self, self->GetMTime(), [&] { return std::make_unique<dsm::HermiteRBFSheet>(this->Constraints); });
  }
};

vtkHermiteRBFFunction::vtkHermiteRBFFunction()
  : Internal(std::make_unique<Internals>())
{
}

vtkHermiteRBFFunction::~vtkHermiteRBFFunction() = default;

void vtkHermiteRBFFunction::AddConstraint(double x, double y, double z, double gx, double gy, double gz)
{
  this->Internal->Constraints.push_back({ dsm::Vec3(x, y, z), dsm::Vec3(gx, gy, gz) });
  this->Modified();
}

void vtkHermiteRBFFunction::RemoveAllConstraints()
{
  this->Internal->Constraints.clear();
  this->Modified();
}

std::vector<double> vtkHermiteRBFFunction::GetConstraintValues() const
{
  std::vector<double> values;
  for (const auto& c : this->Internal->Constraints)
  {
    values.insert(values.end(), c.Position.data(), c.Position.data() + 3);
    values.insert(values.end(), c.Gradient.data(), c.Gradient.data() + 3);
  }
  return values;
}

int vtkHermiteRBFFunction::GetNumberOfConstraints() const
{
  return static_cast<int>(this->Internal->Constraints.size());
}

double vtkHermiteRBFFunction::EvaluateFunction(double x[3])
{
  const auto* sheet = this->Internal->Get(this);
  return sheet ? sheet->Value(dsm::Vec3(x[0], x[1], x[2])) : std::numeric_limits<double>::quiet_NaN();
}

void vtkHermiteRBFFunction::EvaluateGradient(double x[3], double g[3])
{
  const auto* sheet = this->Internal->Get(this);
  const dsm::Vec3 gradient = sheet ? sheet->Gradient(dsm::Vec3(x[0], x[1], x[2])) : dsm::Vec3::Zero();
  std::copy(gradient.data(), gradient.data() + 3, g);
}

void vtkHermiteRBFFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Constraints: " << this->Internal->Constraints.size() << "\n";
}

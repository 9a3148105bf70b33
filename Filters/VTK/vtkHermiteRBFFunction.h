// SPDX-License-Identifier: AGPL-3.0-or-later
// Freeform dual sheet (paper section 4.1): Hermite thin-plate RBF implicit function [MGV11]
// through position + gradient constraints. Positive along the gradients. With no valid
// constraint set it evaluates to NaN and reports why, so that a sheet built on it fails loudly.
#ifndef vtkHermiteRBFFunction_h
#define vtkHermiteRBFFunction_h

#include "DualSheetFiltersModule.h"
#include "vtkImplicitFunction.h"

#include <memory>
#include <vector>

class DUALSHEETFILTERS_EXPORT vtkHermiteRBFFunction : public vtkImplicitFunction
{
public:
  static vtkHermiteRBFFunction* New();
  vtkTypeMacro(vtkHermiteRBFFunction, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void AddConstraint(double x, double y, double z, double gx, double gy, double gz);
  void RemoveAllConstraints();
  int GetNumberOfConstraints() const;
  // x, y, z, gx, gy, gz per constraint.
  std::vector<double> GetConstraintValues() const;

  using vtkImplicitFunction::EvaluateFunction;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;

protected:
  vtkHermiteRBFFunction();
  ~vtkHermiteRBFFunction() override;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkHermiteRBFFunction(const vtkHermiteRBFFunction&) = delete;
  void operator=(const vtkHermiteRBFFunction&) = delete;
};

#endif

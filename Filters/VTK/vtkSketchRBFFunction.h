// SPDX-License-Identifier: AGPL-3.0-or-later
// 2D Sketch dual sheet (paper section 4.1, Fig. 7): a 2D Hermite RBF of canvas coordinates,
// extruded along the canvas normal. Canvas axes: U = Up x Normal, V = Up (orthogonalized).
// Positive along the constraints' gradients.
#ifndef vtkSketchRBFFunction_h
#define vtkSketchRBFFunction_h

#include "DualSheetFiltersModule.h"
#include "vtkImplicitFunction.h"

#include <memory>
#include <vector>

class DUALSHEETFILTERS_EXPORT vtkSketchRBFFunction : public vtkImplicitFunction
{
public:
  static vtkSketchRBFFunction* New();
  vtkTypeMacro(vtkSketchRBFFunction, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  vtkSetVector3Macro(Normal, double);
  vtkGetVector3Macro(Normal, double);
  vtkSetVector3Macro(Up, double);
  vtkGetVector3Macro(Up, double);

  // A constraint in canvas coordinates (u, v) with its 2D gradient.
  void AddConstraint(double u, double v, double gu, double gv);
  void RemoveAllConstraints();
  int GetNumberOfConstraints() const;
  // u, v, gu, gv per constraint.
  std::vector<double> GetConstraintValues() const;

  using vtkImplicitFunction::EvaluateFunction;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;

protected:
  vtkSketchRBFFunction();
  ~vtkSketchRBFFunction() override;

  double Origin[3] = { 0, 0, 0 };
  double Normal[3] = { 0, 0, 1 };
  double Up[3] = { 0, 1, 0 };

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkSketchRBFFunction(const vtkSketchRBFFunction&) = delete;
  void operator=(const vtkSketchRBFFunction&) = delete;
};

#endif

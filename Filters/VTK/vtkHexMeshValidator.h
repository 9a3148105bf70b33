// SPDX-License-Identifier: AGPL-3.0-or-later
// Checks that a grid is a valid all-hex mesh for a solver: all cells VTK_HEXAHEDRON,
// conforming, closed 2-manifold boundary, no duplicate points, positive scaled Jacobians
// (Verdict's definition) of at least MinimumScaledJacobian. Passes the input through with a ScaledJacobian cell array and the
// report's figures as numeric field data (Valid, MinScaledJacobian, MeanScaledJacobian, ...); its text is GetReport().
// Output 1: the scaled Jacobian histogram as a table (bins <=0, 0-0.1, ..., 0.9-1: Bin, BinCenter, From,
// To, Hexes, Fraction), which ParaView shows as a bar chart.
#ifndef vtkHexMeshValidator_h
#define vtkHexMeshValidator_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <string>

class DUALSHEETFILTERS_EXPORT vtkHexMeshValidator : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHexMeshValidator* New();
  vtkTypeMacro(vtkHexMeshValidator, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Hexes with a positive scaled Jacobian below this are degenerate: the mesh is not valid.
  vtkSetClampMacro(MinimumScaledJacobian, double, 0.0, 0.999);
  vtkGetMacro(MinimumScaledJacobian, double);
  // The report counts the hexes below this scaled Jacobian (BelowQualityThreshold); it does not
  // decide validity.
  vtkSetClampMacro(QualityThreshold, double, 0.0, 0.999);
  vtkGetMacro(QualityThreshold, double);

  // After an update.
  vtkGetMacro(Valid, bool);
  vtkGetMacro(MinScaledJacobian, double);
  const char* GetReport() const { return this->Report.c_str(); }

protected:
  vtkHexMeshValidator();
  ~vtkHexMeshValidator() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumScaledJacobian;
  double QualityThreshold;
  bool Valid = false;
  double MinScaledJacobian = 0;
  std::string Report;

private:
  vtkHexMeshValidator(const vtkHexMeshValidator&) = delete;
  void operator=(const vtkHexMeshValidator&) = delete;
};

#endif

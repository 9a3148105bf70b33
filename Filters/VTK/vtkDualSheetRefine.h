// SPDX-License-Identifier: AGPL-3.0-or-later
// The refined tet mesh conforming to all sheets and their intersections (paper section 7.1):
// Algorithm 1's PLC, tetrahedralized by TetGen with one region attribute per dual cell.
// Input: a domain with sheets (a valid configuration). Output 0: refined tets with DualCellId and
// VertexCode; output 1: the PLC facets with SheetId (-1: boundary) and their element code.
#ifndef vtkDualSheetRefine_h
#define vtkDualSheetRefine_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkDualSheetRefine : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkDualSheetRefine* New();
  vtkTypeMacro(vtkDualSheetRefine, vtkUnstructuredGridAlgorithm);

  // Crossings nearer a tet vertex than this fraction of the edge snap onto it.
  vtkSetClampMacro(SnapFraction, double, 0.0, 0.25);
  vtkGetMacro(SnapFraction, double);
  // > 0: TetGen's radius-edge quality bound for the refined tets.
  vtkSetClampMacro(RadiusEdgeRatio, double, 0.0, 10.0);
  vtkGetMacro(RadiusEdgeRatio, double);

protected:
  vtkDualSheetRefine();
  ~vtkDualSheetRefine() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SnapFraction = 0.02;
  double RadiusEdgeRatio = 0;

private:
  vtkDualSheetRefine(const vtkDualSheetRefine&) = delete;
  void operator=(const vtkDualSheetRefine&) = delete;
};

#endif

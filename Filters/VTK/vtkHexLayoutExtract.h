// SPDX-License-Identifier: AGPL-3.0-or-later
// The hex layout (paper sections 3 and 5.2): one VTK_HEXAHEDRON per dual vertex, one vertex per
// dual cell, consistently and positively oriented. Input: Dual Sheet Intersect's output 0.
// Output 0: the layout with VertexCode, OnBoundary (points) and CellCode, LayoutCellId,
// ScaledJacobian (cells); output 1: the layout edges with Valence, Singular, OnBoundary and
// EdgeCode. An invalid sheet configuration is an error: no layout is made.
#ifndef vtkHexLayoutExtract_h
#define vtkHexLayoutExtract_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkHexLayoutExtract : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHexLayoutExtract* New();
  vtkTypeMacro(vtkHexLayoutExtract, vtkUnstructuredGridAlgorithm);

protected:
  vtkHexLayoutExtract();
  ~vtkHexLayoutExtract() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkHexLayoutExtract(const vtkHexLayoutExtract&) = delete;
  void operator=(const vtkHexLayoutExtract&) = delete;
};

#endif

// SPDX-License-Identifier: AGPL-3.0-or-later
// Final adjustment by hand (paper section 4.3): drags one vertex of a hex mesh toward a target
// (the 3D handle in the GUI). A boundary vertex stays on the surface, an arc vertex on its arc,
// a feature node does not move; the vertex goes as far as the hexes around it keep the minimum
// scaled Jacobian, then its neighbours are smoothed. Inputs: the hex mesh, and optionally the
// domain (its boundary is the surface; without it, the mesh's own boundary) and feature graph.
#ifndef vtkHexVertexMove_h
#define vtkHexVertexMove_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class DUALSHEETFILTERS_EXPORT vtkHexVertexMove : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHexVertexMove* New();
  vtkTypeMacro(vtkHexVertexMove, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The vertex to move; -1 passes the mesh through.
  vtkSetMacro(PointId, vtkIdType);
  vtkGetMacro(PointId, vtkIdType);
  vtkSetVector3Macro(TargetPosition, double);
  vtkGetVector3Macro(TargetPosition, double);
  vtkSetClampMacro(MinimumScaledJacobian, double, 0.0, 1.0);
  vtkGetMacro(MinimumScaledJacobian, double);
  vtkSetClampMacro(LocalSmoothingIterations, int, 0, 100);
  vtkGetMacro(LocalSmoothingIterations, int);

  // After an update: how far the vertex got (0: not at all, 1: to the target).
  vtkGetMacro(MovedFraction, double);

protected:
  vtkHexVertexMove();
  ~vtkHexVertexMove() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType PointId = -1;
  double TargetPosition[3] = { 0, 0, 0 };
  double MinimumScaledJacobian = 0.05;
  int LocalSmoothingIterations = 3;
  double MovedFraction = 0;

private:
  vtkHexVertexMove(const vtkHexVertexMove&) = delete;
  void operator=(const vtkHexVertexMove&) = delete;
};

#endif

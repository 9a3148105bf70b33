// SPDX-License-Identifier: AGPL-3.0-or-later
// Domain preparation (paper section 4): checks the closed input surface, tetrahedralizes it with
// TetGen, extracts the feature graph (section 4.1.2) and a 4-RoSy field on the boundary.
// Output 0: tets; 1: feature graph (node verts, arc lines); 2: boundary with the field.
#ifndef vtkDualSheetDomain_h
#define vtkDualSheetDomain_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory>

class DUALSHEETFILTERS_EXPORT vtkDualSheetDomain : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkDualSheetDomain* New();
  vtkTypeMacro(vtkDualSheetDomain, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Dihedral angle (degrees) above which a surface edge is sharp.
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  // Target tet edge length; 0 picks the bounding-box diagonal / 25.
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  // > 0: where the material is thinner than this many tets, smaller tets there
  // (dsm::TetrahedralizeOptions::TetsAcrossWalls); 0: the same size everywhere.
  vtkSetClampMacro(TetsAcrossWalls, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TetsAcrossWalls, double);
  // The most tets the domain may need (dsm::TetrahedralizeOptions::MaximumTets).
  vtkSetClampMacro(MaximumTets, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumTets, double);
  // > 0: TetGen (its own process) is stopped past this many seconds.
  vtkSetClampMacro(TetGenTimeLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TetGenTimeLimit, double);

  // Feature-graph edits by surface vertex ID (paper section 4.1.2).
  void AddArcEdge(int u, int v);
  void RemoveAllArcEdges();
  void AddNode(int vertex);
  void RemoveAllNodes();
  void AddRemovedNode(int vertex);
  void RemoveAllRemovedNodes();
  void AddIsolatedNode(int vertex);
  void RemoveAllIsolatedNodes();
  // An arc dropped by one of its surface edges.
  void AddRemovedArcEdge(int u, int v);
  void RemoveAllRemovedArcEdges();

protected:
  vtkDualSheetDomain();
  ~vtkDualSheetDomain() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeatureAngle = 30;
  double TargetEdgeLength = 0;
  double TetsAcrossWalls = 0;
  double MaximumTets = 2e7; // dsm::DefaultMaximumTets
  double TetGenTimeLimit = 0;

private:
  struct Edits;
  std::unique_ptr<Edits> FeatureEdits;
  vtkDualSheetDomain(const vtkDualSheetDomain&) = delete;
  void operator=(const vtkDualSheetDomain&) = delete;
};

#endif

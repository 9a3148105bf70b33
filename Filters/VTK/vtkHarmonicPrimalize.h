// SPDX-License-Identifier: AGPL-3.0-or-later
// Primalization of a valid sheet configuration into an all-hex mesh (paper sections 6 and 7):
// the refined tet mesh (7.1), 2D harmonic maps of the dual faces (6.1), reference polyhedra
// (6.2), 3D harmonic maps of the dual cells (6.3) and the lattice with merged vertices (7.2).
// Input 0: a domain with sheets; input 1 (optional): its feature graph, then preserved (6.4):
// every feature node a hex vertex, every feature arc a run of hex edges. Output: VTK_HEXAHEDRON cells with LayoutCell and DualCell
// (element codes, one component per sheet: +1, -1, 0), LayoutCellId and ScaledJacobian, points with
// LayoutElement; ReusedMaps and InvertedMapTets (the 3D maps' tets still inverted) as field data; only numeric arrays. The validation report is GetReport(). Changing only
// subdivisions reuses the maps (section 4.3). An invalid configuration or mesh is an error.
#ifndef vtkHarmonicPrimalize_h
#define vtkHarmonicPrimalize_h

#include "DualSheetFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <memory>
#include <string>

class DUALSHEETFILTERS_EXPORT vtkHarmonicPrimalize : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHarmonicPrimalize* New();
  vtkTypeMacro(vtkHarmonicPrimalize, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // > 0: this many subdivisions on both sides of every sheet instead of each sheet's own.
  vtkSetClampMacro(SubdivisionOverride, int, 0, 64); // dsm::MaximumSubdivisions
  vtkGetMacro(SubdivisionOverride, int);
  // > 0 (and no override): subdivisions chosen for hex edges of about this length (section 4.2).
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);

  // Final adjustment (section 4.3): sweeps of feature-preserving smoothing that never lower the
  // worst scaled Jacobian around a vertex; 0 keeps the lattice as mapped.
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  // Final adjustment: rounds of shape optimization of the valid mesh (the untangling's energy
  // continued as a smoother); 0 turns it off (dsm::FinalAdjustmentOptions::ShapeOptimizationRounds).
  vtkSetClampMacro(ShapeOptimizationRounds, int, 0, 100);
  vtkGetMacro(ShapeOptimizationRounds, int);
  // Final adjustment: a lattice of more hexes than this starts from the adjusted lattice at half
  // the subdivisions, its moves interpolated; 0 turns it off (dsm::FinalAdjustmentOptions::NestedStartHexes).
  vtkSetClampMacro(NestedStartHexes, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NestedStartHexes, double);
  // With the maps reused (a new subdivision), start the final adjustment from the last run's,
  // interpolated: quicker, but the mesh then depends on the run before (off by default, so that
  // the same input gives the same mesh). A run's adjustment is kept only while this is on (a
  // copy of the lattice's moves): the first run after turning it on starts from the lattice.
  vtkSetMacro(WarmStart, bool);
  vtkGetMacro(WarmStart, bool);
  vtkBooleanMacro(WarmStart, bool);

  // Strict validity: hexes with a scaled Jacobian below MinimumScaledJacobian are degenerate and
  // the mesh is not output; nor is a mesh that misses feature nodes or arcs unless
  // AllowMissingFeatures (then with a warning that names them).
  vtkSetClampMacro(MinimumScaledJacobian, double, 0.0, 0.999);
  vtkGetMacro(MinimumScaledJacobian, double);
  // Subdivisions that would make more hexes than this are refused (dsm::PrimalizationOptions).
  vtkSetClampMacro(MaximumHexes, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumHexes, double);
  // The report counts the hexes below this scaled Jacobian; it does not decide validity.
  vtkSetClampMacro(QualityThreshold, double, 0.0, 0.999);
  vtkGetMacro(QualityThreshold, double);
  // Where the tets cannot represent a dual face (not a disk after every attempt of the
  // conforming refinement), the domain is refined around it and the sheets evaluated again from
  // their specs, at most this many times (dsm::LocalRefinementOptions); 0: the error is reported.
  vtkSetClampMacro(LocalRefinementRounds, int, 0, 8);
  vtkGetMacro(LocalRefinementRounds, int);
  vtkSetMacro(AllowMissingFeatures, bool);
  vtkGetMacro(AllowMissingFeatures, bool);
  vtkBooleanMacro(AllowMissingFeatures, bool);
  // Where a dual cell's 3D map still folds after its refinement, remesh the cell inside its faces
  // and map it again (dsm::UntanglingOptions::RemeshFoldedCells; off by default). Changing it
  // maps again.
  vtkSetMacro(RemeshFoldedCells, bool);
  vtkGetMacro(RemeshFoldedCells, bool);
  vtkBooleanMacro(RemeshFoldedCells, bool);

  // After an update: whether the last run reused the cached maps, and its stage timings.
  vtkGetMacro(ReusedMaps, bool);
  const char* GetTimings() const;
  // After an update: the validation of the mesh, against the input surface and its features
  // (also of a refused mesh); empty where no mesh was made.
  const char* GetReport() const { return this->Report.c_str(); }
  // After an update that refused its mesh (not valid, or missing features): that mesh, with
  // the same arrays as the output, to look at where it fails; null otherwise. It is never the
  // filter's output.
  vtkUnstructuredGrid* GetRefusedMesh();

protected:
  vtkHarmonicPrimalize();
  ~vtkHarmonicPrimalize() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SubdivisionOverride = 0;
  double TargetEdgeLength = 0;
  int SmoothingIterations = 10;
  int ShapeOptimizationRounds = 8; // dsm::FinalAdjustmentOptions::ShapeOptimizationRounds
  double NestedStartHexes = 20000; // dsm::FinalAdjustmentOptions::NestedStartHexes
  bool WarmStart = false;
  double MinimumScaledJacobian; // dsm::DefaultScaledJacobianFloor, set in the constructor
  bool AllowMissingFeatures = false;
  bool RemeshFoldedCells = false;
  int LocalRefinementRounds = 3; // dsm::LocalRefinementOptions::Rounds
  double MaximumHexes = 2e7; // dsm::DefaultMaximumHexes
  double QualityThreshold = 0.3; // dsm::DefaultQualityThreshold
  bool ReusedMaps = false;
  vtkSmartPointer<vtkUnstructuredGrid> RefusedMesh;
  std::string Report;

private:
  struct Cache;
  std::unique_ptr<Cache> Maps;
  vtkHarmonicPrimalize(const vtkHarmonicPrimalize&) = delete;
  void operator=(const vtkHarmonicPrimalize&) = delete;
};

#endif

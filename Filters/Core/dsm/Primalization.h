// SPDX-License-Identifier: AGPL-3.0-or-later
// The whole primalization as one entry point, which the Harmonic Primalize filter (and through
// it the command-line tools) and the tests call: the configuration check (paper section
// 4.1.1), conforming refinement (7.1), the 2D and 3D maps (6.1, 6.2), then for given
// subdivisions the lattice (6.3, 7.2), the final adjustment (4.3) and validation. The maps do
// not depend on the subdivisions: re-subdivision reuses them (section 4.3).
#pragma once

#include "dsm/ConfigurationCheck.h"
#include "dsm/HarmonicPrimalization.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/HexSmoothing.h"
#include "dsm/MeshExport.h"

namespace dsm
{
// 20 million hexes: about 4 GB for the mesh and its final adjustment.
constexpr double DefaultMaximumHexes = 2e7;

struct PrimalizationOptions
{
  // > 0: subdivisions per sheet side for hex edges of about this length (section 4.2) instead
  // of the sheets' own.
  double TargetEdgeLength = 0;
  // > 0: this many subdivisions on every sheet side (before TargetEdgeLength and the sheets').
  int SubdivisionOverride = 0;
  // The final adjustment; its ScaledJacobianFloor is also the validity floor.
  FinalAdjustmentOptions Adjustment;
  // false: a mesh that misses feature nodes or arcs is refused; true: output with a warning.
  bool AllowMissingFeatures = false;
  // Subdivisions that would make more hexes than this are refused before the lattice is made.
  double MaximumHexes = DefaultMaximumHexes;
  // The report counts the hexes below this scaled Jacobian (HexMeshReport::BelowQualityThreshold).
  double QualityThreshold = DefaultQualityThreshold;
  // Where the mesh is not valid (hexes below the floor), the dual cells whose 3D maps fold are
  // remeshed inside their faces and mapped again (UntanglingOptions::RemeshFoldedCells), and the
  // lattice made and adjusted again; the maps given do not change, so a mesh does not depend on
  // the runs before (ours: random sphere seed 6499 at one more subdivision, refused before).
  bool RemeshFoldedCellsWhereRefused = true;
};

// Local refinement of the domain (ours, not the paper's) where the tets cannot represent a dual
// face (a ResolutionError: a face that is not a disk after every attempt of the conforming
// refinement): the tets around it are split (RefineDomainAround), the sheets evaluated at the
// new points, and the check, the refinement and the 2D maps redone on the finer domain.
struct LocalRefinementOptions
{
  SheetEvaluator Evaluate; // empty: no local refinement, the error is thrown as it is
  int Rounds = 3;          // at most this many, each around what the last could not represent
  double Reach = 1.5;      // around each place, in mean tet edges of the domain
};

// The 2D and 3D maps spread over processes (MPI ranks; the VTK filter implements this with
// vtkMultiProcessController): each runs the same check and refinement, maps the dual faces and
// dual cells Mine marks, and sends its share (WriteFaceMaps, WriteCellMaps). The 2D maps of each
// refinement attempt go to every process (ShareFaces), which combines them into the same verdict
// on the attempt (accepted, or the error of its first face). The 3D maps go to the process that
// goes on to the lattice (ShareCells: there the other processes' shares, elsewhere nothing).
// Whatever a process does not receive (an empty or unfitting share: another process stopped, or
// solved on another refined mesh) it maps itself, so the maps are always those one process would
// make; once Live is false (a process stopped) each maps everything itself. An exchange may also
// throw Aborted where this process's work is no longer wanted (the VTK filter's other ranks).
struct MapSharing
{
  std::function<bool()> Live;
  // Given each dual face's or cell's size (its map's cost), those mapped here.
  std::function<std::vector<char>(const std::vector<size_t>& sizes)> Mine;
  std::function<std::vector<std::string>(const std::string& share)> ShareFaces;
  std::function<std::vector<std::string>(const std::string& share)> ShareCells;
  bool Active() const { return Live && Mine && ShareFaces && ShareCells && Live(); }
};

// What re-subdivision reuses. The maps depend on the tets, the sheets' values and the features.
struct PrimalizationMaps
{
  RefinedMesh Refined;
  std::vector<DualFaceMap> Faces;
  std::vector<DualCellMap> Cells;
  SurfaceMesh Boundary; // the domain's boundary: the input surface
  std::vector<int> BoundaryPatches; // per boundary triangle, SurfacePatches (for the solver formats)
  FeatureGraph Features;
  std::vector<int> SheetIds;          // per code position, for messages (SpellCode)
  std::vector<std::string> SheetNames;
  std::string Timings;  // one line per stage
  int DomainPointsAdded = 0; // by local refinement
  bool FoldedCellsRemeshed = false; // made with UntanglingOptions::RemeshFoldedCells
};

// The 3D maps' tets still inverted after their untangling, over every dual cell (the hex stage
// untangles the lattice; issue: robust primalization reports this per run).
int InvertedMapTets(const PrimalizationMaps& maps);

struct PrimalizationResult
{
  HexMesh Mesh;
  HexMeshReport Report;
  SmoothingResult Adjustment;
  std::string Timings; // one line per stage
  // Empty: the mesh may be output. Else why it is not: not valid (with its worst hexes, their
  // layout and dual cells) or missing features (by node and arc ID).
  std::string Refusal;
  // Set when missing features were let through (AllowMissingFeatures).
  std::string Warning;
  // The dual cells remeshed after a first refusal (RemeshFoldedCellsWhereRefused) for this mesh,
  // and the inverted tets of the 3D maps it was made from (InvertedMapTets, or fewer after that).
  int MapsRepaired = 0;
  int InvertedMapTets = 0;
  // Of an accepted mesh: its boundary faces on the surface patches (SurfacePatches of the domain's
  // boundary and features), for the solver formats; no groups (those are the configuration's).
  BoundaryGroups Boundary;
  bool Accepted() const { return Refusal.empty(); }
};

// Checks the configuration first, with the configuration's thresholds (InputError listing the
// violations: only a valid one is primalized), then refines and maps. `progress` goes from 0 to 1.
// A ResolutionError is met by local refinement (`local`) if it can evaluate the sheets. With
// `sharing`, the 2D and 3D maps are spread over processes. `cellMaps` is how the 3D maps are
// made injective (UntanglingOptions::RemeshFoldedCells turns on the remeshing of folded cells).
PrimalizationMaps ComputePrimalizationMaps(const TetMesh& mesh, const SheetValues& values,
  const std::vector<int>& sheetIds, const FeatureGraph& features, const ConfigurationThresholds& thresholds = {},
  const ProgressCallback& progress = {}, const LocalRefinementOptions& local = {}, const MapSharing& sharing = {},
  const UntanglingOptions& cellMaps = CellMapUntangling());

// The sheets' subdivisions as `options` decide them (override, target edge length or the
// sheets' own); throws InputError for a count past MaximumSubdivisions.
std::vector<std::array<int, 2>> ChooseSubdivisions(const PrimalizationMaps& maps,
  const std::vector<std::array<int, 2>>& sheetSubdivisions, const PrimalizationOptions& options);

// A lattice's final adjustment as moves of its points, with its regular subregions' points to
// interpolate them into another lattice of the same maps (InterpolateLatticeMoves).
struct AdjustedLattice
{
  std::vector<LatticeBlockPoints> Blocks;
  std::vector<Vec3> Moves;
};

// Lattice, final adjustment, validation against the floor and the input's features (and where
// that is refused, the repair of PrimalizationOptions::RemeshFoldedCellsWhereRefused). With
// `previous` (the `adjusted` of an earlier run on the same maps, at other subdivisions), the
// final adjustment starts from its moves, interpolated, where no nested start does (a new
// subdivision of a sheet, section 4.3: the user's next run); `adjusted`, if given, receives this
// run's.
PrimalizationResult PrimalizeWithMaps(const PrimalizationMaps& maps,
  const std::vector<std::array<int, 2>>& sheetSubdivisions, const PrimalizationOptions& options,
  const ProgressCallback& progress = {}, const AdjustedLattice* previous = nullptr, AdjustedLattice* adjusted = nullptr);

// The maps' share of a whole run's progress (fandisk at 2 per side: 9 s of maps, 3 s after).
// Progress is reported between stages and slices of them; a callback that throws Aborted stops
// the run there (and a TetGen child with it).
constexpr double MapsShareOfProgress = 0.75;

// Both steps.
PrimalizationResult Primalize(const TetMesh& mesh, const SheetValues& values, const std::vector<int>& sheetIds,
  const std::vector<std::array<int, 2>>& sheetSubdivisions, const FeatureGraph& features,
  const PrimalizationOptions& options = {}, const ConfigurationThresholds& thresholds = {},
  const ProgressCallback& progress = {});
}

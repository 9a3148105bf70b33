// SPDX-License-Identifier: AGPL-3.0-or-later
// Final adjustment (paper section 4.3), in this order:
// 1. every boundary vertex onto the input surface, and feature nodes and arcs the lattice
//    missed onto the nearest hex boundary vertices and edges (RecoverFeatures);
// 2. global untangling: the hexes below the scaled Jacobian floor, with everything around them,
//    are untangled at once by the maps' energy (MapUntangling.h) on every hex's corner tets,
//    boundary vertices sliding on the surface, arc vertices along their arcs, nodes fixed
//    (UntangleHexes; a robustness step beyond the paper, whose section 8 leaves folds open);
// 3. shape optimization: step 2's energy continued on the valid mesh as a smoother (SmoothMap),
//    the free vertices of the hexes not yet near-perfect (but for the start's settled ones; and two
//    rings around them) at once, on
//    the same places; the hexes a round leaves below the worst hex before it get their vertices
//    back, and a round is kept only if the mean rises;
// 4. where step 3 could not run (hexes below the floor) or kept nothing, and the mesh did not
//    start from an adjusted lattice (AdjustmentStart, taken): Laplacian smoothing
//    that keeps the same places and takes a move only if the worst scaled Jacobian around the
//    vertex does not drop, so a valid element never becomes invalid;
// 5. the vertices of hexes that stay poor are optimized one by one for the worst scaled
//    Jacobian around them (5a), then those of the hexes around them for that worst value and
//    their mean together, never lowering it (5b): the minimum that 5a reaches stays, and what
//    5a took from the neighbours comes back.
// Steps 1, 2, 3 and 5 run whatever the smoothing iterations (0 turns off step 4 only). Where step 2
// leaves hexes below the floor, steps 3 to 5 alone are also tried and the better mesh kept.
#pragma once

#include "dsm/FeatureGraph.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/MapUntangling.h"
#include "dsm/Types.h"

namespace dsm
{
// The map untangler's options for hexes: regions of at most 9 rings of corner tets around the folds.
UntanglingOptions HexUntangling();

// The rest shapes of the hexes' corner tets: tet 8 h + k is corner k (HexCorners) of a box with
// hex h's mean edge lengths along its three directions, whose edges run along the box's axes.
PatternShapes<3> CornerTetShapes(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes);

struct FinalAdjustmentOptions
{
  int SmoothingIterations = 10; // Laplacian sweeps (step 4)
  // Step 2's goal: every hex corner at or above this scaled Jacobian (the validator's floor).
  double ScaledJacobianFloor = DefaultScaledJacobianFloor;
  // Step 2 rounds: untangle in the tangent planes, put the sliding vertices back on the surface
  // and arcs (which can fold a corner again), take the planes anew.
  int UntanglingRounds = 8;
  // Step 2 stops after this many rounds in a row without fewer hexes below the floor (a fold
  // held by its constraints would otherwise take every round, each as long as the first).
  int UntanglingStallRounds = 2;
  // Step 3: rounds (each ends by putting the sliding vertices back on their places, and the
  // next takes their planes and the hexes' rest shapes anew) of at most this many L-BFGS
  // iterations; it stops at the first round that does not raise the mean; 0 rounds turn it off.
  // Fandisk at 2 per side, mean / 1st percentile / final adjustment: 3 rounds 0.92 / 0.33 / 1.4 s,
  // 8 rounds 0.956 / 0.36 / 2.7 s (the same at 12: it has stopped); 100 iterations a round 0.89
  // (measured with the energy summed in one block, on one core). The iterations let each round
  // converge (L-BFGS stops at a relative change of 1e-9): over 6 seeds of 1e-12 jitter of the
  // lattice (dsm-benchmark-adjustment --iterations), mean 0.9596-0.9638 with 200, where rounds
  // stopped midway; 0.9622-0.9636 with 400, the same as with 1000, in 0.3 s more than 200.
  int ShapeOptimizationRounds = 8;
  int ShapeOptimizationIterations = 400;
  // A round that uses all its iterations and does not raise the mean is tried again from where
  // it started with half of them (each try a round), while they are at least this many: a long
  // unconverged round slides the vertices far along the tangent planes it started with, and
  // putting them back on the surface took back more than it gained. Fandisk at 3 per side
  // (8,424 hexes; 2026-12-25): the third round of 400 lowered the mean (0.907 -> 0.905) and
  // ended it at mean 0.928, 1st percentile 0.40, 36 hexes below 0.3; with the halving, rounds of
  // 200 and 100 go on to mean 0.953, 1st percentile 0.60, 19 below 0.3. 0 turns it off; where
  // every round raises the mean (fandisk at 2 per side) nothing changes.
  int ShapeOptimizationFewestIterations = 50;
  // Each round moves the vertices of the hexes below this scaled Jacobian and of those within
  // this many rings of hexes around them, so that its cost follows the hexes that are not yet
  // near-perfect, not the mesh. The O-grid at 8 per side, 41k hexes: 24 s of final adjustment
  // over the whole mesh, 8.5 s so (min / mean 0.855 / 0.997 and 0.860 / 0.996); a target of 0.9
  // took 2.8 s but left the cross plate at 0.95 / 0.996 instead of 0.99998 / 0.999997.
  double ShapeOptimizationTarget = 0.99;
  int ShapeOptimizationRings = 2;
  // The nested start (dsm::PrimalizeWithMaps): a lattice of more hexes than this starts from the
  // adjusted lattice at half the subdivisions, its moves interpolated; 0 turns it off.
  double NestedStartHexes = 20000;
  // Step 5a moves the vertices of hexes below this scaled Jacobian for the worst hex around each
  // (the mean of those hexes, weighted 0.001, breaks ties).
  double WorstHexTarget = 0.3;
  // Step 5b moves the vertices of hexes below this target for the worst hex around each plus this
  // weight times their mean, never lowering the worst: the neighbours get back what step 5a took
  // from them, and the minimum stays. Fandisk at 2 per side, seeds of 1e-12 jitter of the lattice
  // (dsm-benchmark-adjustment), 1st percentile / mean: 0.35-0.39 / 0.954-0.957 without step 5b
  // (6 seeds), 0.59-0.64 / 0.962-0.964 with it (8 seeds); a target of 0.8: the same, 50% slower;
  // a weight of 0.05 without the rule that the worst may not drop: the minimum fell to 0.008.
  double NeighbourRecoveryTarget = 0.6;
  double NeighbourRecoveryMeanWeight = 0.3;
  UntanglingOptions Untangling = HexUntangling(); // step 2's energy and stopping rules
};

struct SmoothingResult
{
  double MinScaledJacobianBefore = 0, MinScaledJacobianAfter = 0;
  int AcceptedMoves = 0, RejectedMoves = 0;
  // Hexes below the floor before and after step 2, its rounds and the vertices it moved.
  int BelowFloorBefore = 0, BelowFloorAfterUntangling = 0, UntanglingRounds = 0, UntangledVertices = 0;
  // Step 3's rounds kept, and the mean scaled Jacobian before and after them; its L-BFGS
  // iterations and the hexes its rounds moved, summed over every round tried.
  int ShapeRoundsKept = 0, ShapeIterations = 0;
  int ShapeRoundsHalved = 0; // tried again with half the iterations (ShapeOptimizationFewestIterations)
  long long ShapeHexesMoved = 0;
  // Whether the start moves were given, and taken.
  bool StartMovesGiven = false, StartMovesTaken = false;
  double MeanBeforeShapeOptimization = 0, MeanAfterShapeOptimization = 0;
  // False when the untangling left hexes below the floor and steps 3 to 5 alone, from the
  // recovered lattice, did better: that mesh is the result.
  bool UntanglingKept = true;
  // Seconds of steps 1 (with the surface queries' set-up), 2, 3 and 4-5 (both tries, summed).
  double RecoverySeconds = 0, UntanglingSeconds = 0, ShapeSeconds = 0, SmoothingSeconds = 0;
};

// Where the final adjustment starts beside the lattice (the nested start: a coarser lattice's
// adjustment, interpolated; a warm start: the last run's). `Moves` (empty, or one per point) are
// added after step 1, each vertex kept on its place, unless they leave more hexes below the floor
// than there were. `Settled` (empty, or one per point): the vertices they put where an earlier
// adjustment left them among the same neighbours (a warm start's regular subregions of unchanged
// size); step 3's rounds start only at hexes with a vertex that is not.
struct AdjustmentStart
{
  std::vector<Vec3> Moves;
  std::vector<char> Settled;
};

// `progress` after each step and each round of step 3.
SmoothingResult SmoothHexMesh(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features, const FinalAdjustmentOptions& options,
  const ProgressCallback& progress = {}, AdjustmentStart start = {});

// Steps 4 and 5 only, on the vertices `only` (local smoothing after a drag); the others stay.
// With `only` empty, the whole final adjustment with `iterations` sweeps and default options.
SmoothingResult SmoothHexMesh(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features, int iterations, const std::vector<int>& only = {});

// Dragging one hex vertex (section 4.3): toward `target`, kept on its place (the surface, its
// arc; a feature node does not move), as far as the hexes around it keep a scaled Jacobian of
// at least the bound (or of what they had, if less); then `localSmoothing` sweeps over its
// neighbours. Throws InputError for a vertex that does not exist.
struct VertexMove
{
  Vec3 Reached = Vec3::Zero();
  double Fraction = 0; // of the way to the (constrained) target
  bool Fixed = false;  // a feature node
};
VertexMove MoveHexVertex(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, int vertex,
  const Vec3& target, const SurfaceMesh& surface, const FeatureGraph& features, double minimumScaledJacobian = 0.05,
  int localSmoothing = 3);
}

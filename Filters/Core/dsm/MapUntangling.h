// SPDX-License-Identifier: AGPL-3.0-or-later
// Folds of the piecewise-linear harmonic maps. In 3D a harmonic map need not be bijective (the
// paper's section 8 leaves the fix to future work), and in 2D neither is the map of a boundary
// dual face whose feature arcs (section 6.4) cut the polygon into pieces that are not convex.
// A folded map is untangled with its boundary fixed by the method of Garanzha, Kaporin,
// Kudryavtseva, Protais, Ray, Sokolov, "Foldover-free maps in 50 lines of code" (2021): a
// Winslow-type energy of each simplex's Jacobian (relative to its rest shape), whose determinant
// is regularized by a parameter that decreases as the worst determinant rises, minimized by
// L-BFGS. The harmonic map is the starting point: folds that moving single vertices removes
// are removed so (the rest of the map stays harmonic); for the others a neighbourhood of the
// folds is optimized, grown until the map is injective, at last the whole map.
#pragma once

#include "dsm/Types.h"

namespace dsm
{
struct UntanglingOptions
{
  // Weight of the area/volume term (det^2 + 1) / det against the shape term |J|^2 / det^(2/D);
  // the article's value. More weight keeps the sizes of the rest shapes, less their angles.
  double VolumeWeight = 1.0 / 128;
  // Decreasing-regularization steps, and L-BFGS iterations within each. Where the energy
  // stalls, a step lowers the regularization by 5% (the article's rule), so a fold with det J
  // of -3.5 (regularization 0.7) needs about 70 steps to reach the 0.02 at which it opens.
  int MaximumSteps = 100;
  int MaximumIterationsPerStep = 400;
  // Rings of simplices around the folds that move in the first attempt, tripled on failure, with
  // at most this many steps each (a region whose fixed rim admits no injective map would use
  // them all); the whole map gets MaximumSteps.
  int InitialRings = 3;
  int StepsPerPartialRegion = 10;
  // The largest region tried, in rings; 0: no limit (at last the whole map). The hex stage
  // stops early (HexUntangling): what larger regions would open costs seconds a round, and the
  // folds left are mostly held by their constraints (measured on fandisk, tets 0.03: 20.7 s -> 11.3 s
  // for 27 -> 9 rings, the same verdicts).
  int MaximumRings = 0;
  // Steps without progress (fewer folds, a better worst det J) after which an attempt stops.
  int StallSteps = 8;
  // False when the caller knows that the boundary values admit no injective map (a dual
  // cell whose faces' maps fold): the optimization is not tried.
  bool Feasible = true;
  // False: the vertex-by-vertex repair only (see CellMapUntangling).
  bool Optimize = true;
  // 3D maps only (ParameterizeDualCells): a cell whose map still folds after the edge splits is
  // remeshed inside its faces and mapped again (RemeshCellInterior in CellRefinement.h). Off by
  // default: measured on 2026-12-25 it takes the O-grid's folded map tets from 45 to 0 at the same
  // hexes, but fandisk's (2 per side) from 52 to 18 with its worst hex from 0.035 to 0.020 (three
  // seeds of dsm-benchmark-adjustment's jitter: 0.0195-0.0199) and its 3D maps from 0.8 to 2.3 s
  // (at 3 per side: mean 0.961 against 0.953, 31 hexes below 0.3 against 19).
  bool RemeshFoldedCells = false;
  // A simplex counts as folded when its signed measure is at most this fraction of the product
  // of its edge lengths from corner 0: 0 for the maps; the hex stage gives the scaled Jacobian
  // floor, as a hex's corner tet is its scaled Jacobian at that corner.
  double MinimumQuality = 0;
};

// What primalization uses for the 2D maps of the dual faces: the optimization wherever the
// vertex-by-vertex repair leaves a fold. A boundary dual face cut by a feature arc into pieces
// that are not convex (a rim crossing two adjacent sides) folds next to the arc; left so, the
// lattice there loses the arc (random cylinder configurations, seed 42). On fandisk it
// costs nothing measurable (2D maps 1.3-1.6 s with and without it).
UntanglingOptions FaceMapUntangling();

// What primalization uses for the 3D maps of the dual cells: the vertex-by-vertex repair only.
// The optimization makes more maps injective, but measured with the hex-level untangling after
// it (HexSmoothing.h) it does not make more meshes valid: fandisk at 3 per side ends with 7 hexes
// below the floor instead of 1, in 220 s instead of 25 s. The hexes get the same energy.
// With `remeshFoldedCells`, RemeshFoldedCells on.
UntanglingOptions CellMapUntangling(bool remeshFoldedCells = false);

struct UntanglingResult
{
  int Folded = 0;        // simplices with a free vertex and signed measure <= 0 after untangling
  int FoldedBefore = 0;  // the same, before
  int Moved = 0;         // free vertices in the last region optimized
  int Steps = 0;         // regularization steps run in all
};

// Rest shape of a simplex: the matrix of its edge vectors from corner 0 (columns), with a
// positive determinant. The Jacobian of the map on the simplex is (image edges) * shape^-1.
template <int D>
using SimplexShape = Eigen::Matrix<double, D, D>;

// Rest shapes that are one of a few patterns scaled along the axes: simplex s has the shape
// diag(Lengths[s / n]) * Patterns[s % n], n = Patterns.size(). The hexes' corner tets are so
// (simplex 8 h + k: corner k of a box with hex h's lengths, HexSmoothing.cxx); the energy then
// applies their inverses without holding one per simplex (80 bytes each with its weight: 0.8 GB
// for the O-grid's 10M corner tets at 25 per side). Patterns with positive determinants and
// lengths that are positive.
template <int D>
struct PatternShapes
{
  std::vector<SimplexShape<D>> Patterns;
  std::vector<Eigen::Matrix<double, D, 1>> Lengths;
};

// The rest shapes the energy takes: regular simplices (the article's choice; the default), one
// per simplex, or patterns. It refers to what it is made from, which must outlive it.
template <int D>
class RestShapes
{
public:
  RestShapes() = default;
  RestShapes(const std::vector<SimplexShape<D>>& perSimplex)
    : PerSimplex(perSimplex.empty() ? nullptr : &perSimplex)
  {
  }
  RestShapes(const PatternShapes<D>& patterns)
    : Patterned(&patterns)
  {
  }
  const std::vector<SimplexShape<D>>* PerSimplex = nullptr;
  const PatternShapes<D>* Patterned = nullptr;
};

// Tets as they lie in space (a negatively oriented one as its mirror image); triangles
// in their own plane, in a frame whose normal is their own (so their shape is positive).
std::vector<SimplexShape<3>> TetShapes(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets);
std::vector<SimplexShape<2>> TriangleShapes(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles);

// Per vertex, the orthogonal projector onto the directions it may move: the identity (anywhere),
// I - n n^T (in the plane of normal n, a vertex sliding on a surface), t t^T (along a line).
template <int D>
using Freedom = Eigen::Matrix<double, D, D>;

// Curved places of sliding vertices (the hex stage's surface and arcs): Project puts a position
// of vertex v onto its place, Directions gives its Freedom there.
template <int D>
struct SlidingPlaces
{
  virtual ~SlidingPlaces() = default;
  virtual Eigen::Matrix<double, D, 1> Project(int v, const Eigen::Matrix<double, D, 1>& x) const = 0;
  virtual Freedom<D> Directions(int v, const Eigen::Matrix<double, D, 1>& x) const = 0;
};

// `image`: the map's values per vertex; `fixed`: vertices with boundary values, which do not
// move; `shapes`: the simplices' rest shapes;
// `sliding`: per vertex its Freedom, or empty for every free vertex moving anywhere (the
// gradient is projected, so L-BFGS stays in those planes and lines). With `places`, the
// vertex-by-vertex repair moves sliding vertices on their places, and after each
// regularization step they are put back on them and their directions taken anew. Without, a
// caller whose vertices slide on curved places puts them back after, which can undo the repair:
// a fold opened in the tangent planes of a sphere closed again on it, round after round (random
// sphere seed 380 at 3 per side). A simplex whose corners are all fixed is not counted.
template <int D>
UntanglingResult UntangleMap(std::vector<Eigen::Matrix<double, D, 1>>& image,
  const std::vector<std::array<int, D + 1>>& simplices, const std::vector<char>& fixed,
  const RestShapes<D>& shapes = {}, const UntanglingOptions& options = {},
  const std::vector<Freedom<D>>& sliding = {}, const SlidingPlaces<D>* places = nullptr);

// The untangler's energy continued on an injective map as a smoother, as Garanzha et al. do
// after untangling: every free vertex at once, the regularization at its floor (the energy is
// then the Winslow-type energy, whose barrier at det J = 0 keeps the map injective), at most
// `iterations` L-BFGS iterations, sliding vertices put back on their places at the end. Nothing
// moves on a map that is not injective (that is UntangleMap's). Returns the iterations run. The
// caller judges the result (the hex stage keeps it only if no hex got worse than the worst).
template <int D>
int SmoothMap(std::vector<Eigen::Matrix<double, D, 1>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed, const RestShapes<D>& shapes, const UntanglingOptions& options,
  const std::vector<Freedom<D>>& sliding, const SlidingPlaces<D>* places, int iterations);

// A simplex folded in the sense of UntanglingOptions::MinimumQuality.
template <int D>
bool IsFolded(const std::vector<Eigen::Matrix<double, D, 1>>& image, const std::array<int, D + 1>& simplex,
  double minimumQuality);

// Simplices with a free vertex that are folded in the sense of UntanglingOptions::MinimumQuality.
template <int D>
int CountFolded(const std::vector<Eigen::Matrix<double, D, 1>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed, double minimumQuality = 0);
}

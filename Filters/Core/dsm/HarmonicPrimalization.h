// SPDX-License-Identifier: AGPL-3.0-or-later
// Primalization (paper sections 6.3, 7.2): each dual cell of the refined mesh is mapped onto its
// reference polyhedron by a 3D harmonic map whose boundary values come from the dual faces' 2D
// maps; a lattice over each regular subregion, mapped back to XYZ, gives the hexes, and lattice
// points shared between subregions and cells are merged by weighted handles with rational
// weights. The two steps are separate so that new subdivisions reuse the maps (section 4.3).
#pragma once

#include <functional>

#include "dsm/DualFaceParameterization.h"
#include "dsm/MapUntangling.h"
#include "dsm/ParameterLocator.h"
#include "dsm/ReferencePolyhedron.h"

#include <memory>

namespace dsm
{
struct DualCellMap
{
  ElementCode Code;
  ReferencePolyhedron Polyhedron;
  std::vector<int> CornerPoints;     // per polyhedron corner: the refined point it stands for
  std::vector<char> CornerIsDualVertex; // false: a boundary dual vertex's corner, cut off
  std::vector<int> FaceSheets;       // per polyhedron face: its sheet, -1 for the boundary
  std::vector<int> Points;           // refined point IDs of the cell's tets; -1 - k: the local refinement's k-th point
  std::vector<Vec3> XYZ;             // per entry of Points
  std::vector<Vec3> UVW;             // per entry of Points
  std::vector<std::array<int, 4>> Tets; // indices into Points
  int InvertedTets = 0;              // tets whose UVW image stays inverted after untangling and refinement
  int AddedPoints = 0;               // by the local refinement (CellRefinement.h), where the map folded
  int InvertedBeforeRefinement = 0;  // the inverted tets that made it refine
  int Remeshed = 0;                  // 1: remeshed inside its faces (UntanglingOptions::RemeshFoldedCells)
  std::shared_ptr<const ParameterLocator> Locator; // UVW -> XYZ, built with the map
};

// Throws InputError for a dual cell whose faces do not close up into a polyhedron. Where a map
// stays folded, the cell is refined between its faces and mapped again (CellRefinement.h).
// `mine` (per dual cell; empty: all) marks the cells mapped here; the others get their Code only,
// for another process's share to fill (ReadCellMaps).
std::vector<DualCellMap> ParameterizeDualCells(const RefinedMesh& refined, const std::vector<DualFaceMap>& faces,
  const ProgressCallback& progress = {}, const UntanglingOptions& untangling = CellMapUntangling(),
  const std::vector<char>& mine = {});

// The dual cells' 3D maps shared between processes (MPI ranks, Primalization.h): the solved part
// of the cells `which` marks (tets, points, UVW, counts, the built locator) as bytes, with a
// fingerprint of the refined mesh they were solved on.
std::string WriteCellMaps(const std::vector<DualCellMap>& cells, const std::vector<char>& which, const RefinedMesh& refined);

// Fills `cells` from bytes of WriteCellMaps, rebuilding what is cheap to make again (the reference
// polyhedron and its corners); returns the cells filled. Throws InputError for bytes
// written on another refined mesh or cut short (nothing is filled then).
std::vector<int> ReadCellMaps(std::vector<DualCellMap>& cells, const std::string& bytes, const RefinedMesh& refined,
  const std::vector<DualFaceMap>& faces);

struct HexMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 8>> Hexes; // VTK_HEXAHEDRON order
  ElementCodeColumn HexLayoutCell; // the layout hex (cell code) each hex subdivides
  ElementCodeColumn HexDualCell;   // the dual cell (vertex code) whose regular subregion holds it
  ElementCodeColumn PointLayoutElement; // the layout element a point came from: the code of
                                        // the element with the largest weight
};

// Subdivisions per sheet side (front, back) for hex edges of about `edgeLength` (paper section
// 4.2: "initialized according to a given target edge length"): each side's lattice blocks
// are measured along their dual edges and averaged. Throws InputError for a length that is not
// positive or needs more than MaximumSubdivisions on a side (naming the sheet and the count).
std::vector<std::array<int, 2>> SubdivisionsForEdgeLength(const RefinedMesh& refined,
  const std::vector<DualCellMap>& cells, int numberOfSheets, double edgeLength);

// How many hexes GenerateHexLattice makes with these subdivisions, before making any.
double CountLatticeHexes(const std::vector<DualCellMap>& cells, const std::vector<std::array<int, 2>>& subdivisions);

// The lattice points of one regular subregion (section 7.2): Size hexes along its three axes,
// the mesh point at (i, j, k) in Points[Index(i, j, k)].
struct LatticeBlockPoints
{
  std::array<int, 3> Size;
  std::vector<int> Points;
  size_t Index(int i, int j, int k) const { return size_t((i * (Size[1] + 1) + j) * (Size[2] + 1) + k); }
  int At(int i, int j, int k) const { return Points[Index(i, j, k)]; }
};

// Subdivisions per sheet (front, back), indexed like the sheets. `blocks`, if given, receives
// each regular subregion's points, in an order that does not depend on the subdivisions.
HexMesh GenerateHexLattice(const RefinedMesh& refined, const std::vector<DualCellMap>& cells,
  const std::vector<std::array<int, 2>>& subdivisions, const ProgressCallback& progress = {},
  std::vector<LatticeBlockPoints>* blocks = nullptr);

// Moves of the points of one lattice (`blocks`, `points` of them), interpolated trilinearly in
// each regular subregion from the moves of another lattice of the same maps at other
// subdivisions (`fromBlocks`, `fromMoves`): the block parameter (i / Size) is the same place in
// both. A point shared by blocks gets the same move from each, since a shared face has the same
// points in both lattices.
std::vector<Vec3> InterpolateLatticeMoves(const std::vector<LatticeBlockPoints>& fromBlocks,
  const std::vector<Vec3>& fromMoves, const std::vector<LatticeBlockPoints>& blocks, size_t points);

// Where a mesh is not valid: the worst `count` hexes that are inverted or degenerate (a scaled
// Jacobian <= 0 or below `floor`), each with its layout cell, dual cell, center and that dual
// cell's inverted map tets (empty when none). `spell` writes a code in the user's terms
// (SpellCode); the code as it is without one.
std::string DescribeDegenerateHexes(const HexMesh& mesh, const std::vector<DualCellMap>& cells, double floor,
  const std::function<std::string(const ElementCode&)>& spell = {}, int count = 5);
}

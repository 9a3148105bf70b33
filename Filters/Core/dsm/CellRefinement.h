// SPDX-License-Identifier: AGPL-3.0-or-later
// Local refinement of a dual cell for its 3D map (ours, not the paper's). A dual cell thinner than
// its tets has tets whose four corners all lie on the cell's faces; the 3D map there is the
// boundary values alone, and it folds where those do not make a positive tet. Splitting each
// interior edge between two boundary points at its middle adds free points there and leaves the
// cell's boundary triangles, hence its faces' 2D maps and its neighbours, as they are. Used around
// the folds an untangling leaves (RefineWhereFolded), then around the folded tets of four boundary
// corners that are left, alone, with the rest of the map kept (OpenFoldsBetweenBoundaryPoints;
// both in HarmonicPrimalization.cxx).
#pragma once

#include "dsm/Types.h"

namespace dsm
{
// Rounds of refinement around a dual cell's inverted tets, each while it leaves fewer inverted
// (fandisk's shipped design: the 3D stage 1.1 s -> 1.8 s at one round; see the README).
constexpr int CellRefinementRounds = 3;

// `xyz` and `onBoundary` per point (grown by the new points, which are free); `tets` positively
// oriented, split in place (each split keeps the orientation); the edges of the tets `where` marks
// (per tet; empty: all) are split. Returns how many points were added.
int SplitInteriorEdgesBetweenBoundaryPoints(std::vector<Vec3>& xyz, std::vector<char>& onBoundary,
  std::vector<std::array<int, 4>>& tets, const std::vector<char>& where = {});

// The dihedral angles RemeshWhereStillFolded asks of TetGen (UntanglingOptions::RemeshFoldedCells),
// one attempt each while the map folds (fandisk, 2 per side, measured alone: 5 degrees left 20
// folded tets of 52, 10 left 15).
constexpr double CellRemeshDihedralDegrees[] = { 5, 10 };

// A dual cell's tets made anew inside its boundary triangles (ours, not the paper's), for a map
// that splitting edges leaves folded: there the folds are slivers of the refined mesh, tets with
// three corners on one face of the cell and a free point split off an edge, flat in space and
// so in the map; no place of the free point opens them (measured on the O-grid: a linear program
// over its place, its neighbours where they are, has no solution with every tet around it
// positive). TetGen meshes the cell with dihedral angles of at least `minimumDihedralDegrees`
// (-q) and keeps the boundary triangles as they are (-Y: no point on them, so the faces' 2D maps
// and the neighbouring cells do not change). The cell's interior points are replaced. `xyz` and
// `tets` as above, positively oriented.
struct RemeshedCell
{
  std::vector<int> Kept;                // per new point below Kept.size(): its index in `xyz`
  std::vector<Vec3> XYZ;                // the kept points, then TetGen's (inside the cell)
  std::vector<std::array<int, 4>> Tets; // positively oriented
};
// Throws InputError where TetGen fails or does not keep the boundary triangles.
RemeshedCell RemeshCellInterior(const std::vector<Vec3>& xyz, const std::vector<std::array<int, 4>>& tets,
  double minimumDihedralDegrees);

// Local refinement of the domain (ours, not the paper's), where the tets cannot represent an
// element (ResolutionError): every interior edge of the tets whose centroid lies within `reach`
// of a point of `where` is split at its middle, with the tets around it (the mesh stays
// conforming and positively oriented). Boundary edges are kept, so the boundary triangles, the
// surface points (first) and the feature graph on them stay as they are; the new points are
// appended. Returns how many were added.
int RefineDomainAround(TetMesh& mesh, const std::vector<Vec3>& where, double reach);
}

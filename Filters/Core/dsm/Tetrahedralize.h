// SPDX-License-Identifier: AGPL-3.0-or-later
// Volume tetrahedralization with TetGen (paper section 4: preprocessing).
#pragma once

#include "dsm/Types.h"

namespace dsm
{
// 20 million tets: about 6 GB through refinement and the maps (fandisk: 119k tets, 300 MB).
constexpr double DefaultMaximumTets = 2e7;

struct TetrahedralizeOptions
{
  double TargetEdgeLength = 0; // <= 0: the bounding-box diagonal / 25
  double RadiusEdgeRatio = 1.5;
  // Refused before TetGen runs when the volume needs more tets than this at that edge length
  // (every tet is at most the regular tet of that edge: a lower bound; TetGen makes about 3x);
  // with TetsAcrossWalls, plus the thin walls' volume in regular tets of their sizes (an estimate).
  double MaximumTets = DefaultMaximumTets;
  // > 0: TetGen is stopped past this many seconds (an InputError says so).
  double TimeLimitSeconds = 0;
  // > 0: where the material is thinner than this many tets of TargetEdgeLength (measured from each
  // boundary triangle straight inward to the surface beyond), the tets there are made smaller, so
  // that this many fit across it (a TetGen sizing function at the surface points; section 5 asks
  // for tets "dense enough" for the sheets, and a sheet inside a thin wall needs them there only).
  // Never smaller than TargetEdgeLength times SmallestWallTetFraction. 0: the same size everywhere.
  double TetsAcrossWalls = 0;
  double SmallestWallTetFraction = 0.1;
  // Called about every 0.1 s while TetGen runs (progress, and an abort: see RunProgram).
  std::function<void()> WhileWaiting;
};

// Boundary preserved: the input surface points come first and in order; TetGen may split
// boundary triangles (Steiner points) for quality. Throws InputError when TetGen rejects the
// surface.
TetMesh Tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeOptions& options = {});

// Per surface point: the tet edge TetsAcrossWalls asks for there (at most `edge`), from the
// material's thickness straight inward from each triangle around it.
std::vector<double> WallTetSizes(const SurfaceMesh& surface, double edge, double tetsAcross, double smallestFraction);

// Makes every tet positively oriented and sets the outward boundary triangles.
void OrientAndFindBoundary(TetMesh& mesh);

double BoundingBoxDiagonal(const std::vector<Vec3>& points);
double MeanEdgeLength(const TetMesh& mesh);
}

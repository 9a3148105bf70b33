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
  // (every tet is at most the regular tet of that edge: a lower bound; TetGen makes about 3x).
  double MaximumTets = DefaultMaximumTets;
  // > 0: TetGen is stopped past this many seconds (an InputError says so).
  double TimeLimitSeconds = 0;
  // Called about every 0.1 s while TetGen runs (progress, and an abort: see RunProgram).
  std::function<void()> WhileWaiting;
};

// Boundary preserved: the input surface points come first and in order; TetGen may split
// boundary triangles (Steiner points) for quality. Throws InputError when TetGen rejects the
// surface.
TetMesh Tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeOptions& options = {});

// Makes every tet positively oriented and sets the outward boundary triangles.
void OrientAndFindBoundary(TetMesh& mesh);

double BoundingBoxDiagonal(const std::vector<Vec3>& points);
double MeanEdgeLength(const TetMesh& mesh);
}

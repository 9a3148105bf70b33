// SPDX-License-Identifier: AGPL-3.0-or-later
// Final adjustment (paper section 4.3): Laplacian smoothing of the hex mesh that keeps boundary
// vertices on the input surface, feature-arc vertices on their arcs and feature nodes fixed,
// and takes a move only if the worst scaled Jacobian of the hexes around the vertex does not
// drop, so a valid element never becomes invalid.
#pragma once

#include "dsm/FeatureGraph.h"
#include "dsm/Types.h"

namespace dsm
{
struct SmoothingResult
{
  double MinScaledJacobianBefore = 0, MinScaledJacobianAfter = 0;
  int AcceptedMoves = 0, RejectedMoves = 0;
};

// `only`: if not empty, the vertices that may move (local smoothing); others stay.
SmoothingResult SmoothHexMesh(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features, int iterations, const std::vector<int>& only = {});
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Final adjustment (paper section 4.3): feature nodes and arcs the lattice missed are put back
// on the nearest hex boundary vertices and edges (see RecoverFeatures); then Laplacian smoothing of the hex mesh that keeps boundary
// vertices on the input surface, feature-arc vertices on their arcs and feature nodes fixed,
// and takes a move only if the worst scaled Jacobian of the hexes around the vertex does not
// drop, so a valid element never becomes invalid. Then the vertices of hexes that stay poor or
// inverted (a folded 3D map) are optimized one by one for the worst scaled Jacobian around them.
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

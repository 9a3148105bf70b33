// SPDX-License-Identifier: AGPL-3.0-or-later
// 4-RoSy orientation field on the boundary surface (paper section 4, after Instant Meshes
// [JTPSH15]): smoothed by Gauss-Seidel averaging of the closest of the four rotations, with
// vertices on feature arcs held along the arc. The Freeform tool orients new constraints by it.
#pragma once

#include "dsm/FeatureGraph.h"

namespace dsm
{
struct OrientationField
{
  std::vector<Vec3> Normals;    // per surface vertex, unit
  std::vector<Vec3> Directions; // per surface vertex, unit, tangent; the others are +-90 degrees about the normal
  // The one of the four directions at a vertex closest to a given vector.
  Vec3 ClosestDirection(int vertex, const Vec3& reference) const;
};

OrientationField ComputeOrientationField(const SurfaceMesh& surface, const FeatureGraph& features,
  int iterations = 200);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Checks that a triangle surface bounds a volume (paper section 4: the input is a closed
// triangle mesh describing the boundary surface).
#pragma once

#include "dsm/Types.h"

namespace dsm
{
enum class SurfaceDefectType
{
  Empty,
  InvalidIndex,
  DegenerateTriangle,
  OpenBoundaryEdge,
  NonManifoldEdge,
  NonManifoldVertex,
  InconsistentOrientation,
  SelfIntersection
};
const char* ToString(SurfaceDefectType type);

struct SurfaceDefect
{
  SurfaceDefectType Type;
  std::vector<int> Triangles;
  std::vector<int> Vertices;
  Vec3 Location = Vec3::Zero();
  std::string Describe() const;
};

struct SurfaceCheckReport
{
  std::vector<SurfaceDefect> Defects;
  int Components = 0;
  double SignedVolume = 0; // negative: consistently oriented, but inward
  bool Ok() const { return Defects.empty(); }
  std::string Describe(size_t maxDefects = 10) const;
};

// Self-intersections are only searched once the surface is a closed, oriented 2-manifold.
SurfaceCheckReport CheckSurface(const SurfaceMesh& mesh);

// Throws InputError listing the defects; flips an inward-oriented surface outward.
void RequireValidSurface(SurfaceMesh& mesh, const std::string& name);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Distance, closest point and inside test for a closed triangle surface (CGAL AABB tree):
// the boundary-offset sheet, the validator's boundary distance and surface projection use it.
#pragma once

#include "dsm/Types.h"

#include <memory>

namespace dsm
{
class SurfaceDistance
{
public:
  // Inside tests need a second tree (over a closed mesh): built only when asked for.
  enum class Queries
  {
    Distance,
    DistanceAndInside
  };
  explicit SurfaceDistance(const SurfaceMesh& surface, Queries queries = Queries::Distance);
  ~SurfaceDistance();
  // Thread-safe once constructed.
  double Distance(const Vec3& p) const;
  Vec3 Closest(const Vec3& p) const;
  // The index of the triangle closest to p.
  int ClosestTriangle(const Vec3& p) const;
  // The unit normal of the triangle closest to p (its vertex order's orientation).
  Vec3 Normal(const Vec3& p) const;
  bool Inside(const Vec3& p) const; // only with Queries::DistanceAndInside
  // How far the ray from `origin` along the unit `direction` goes before it meets a triangle
  // other than `skip` (a triangle index: the one the ray starts on); infinity if it meets none.
  double RayDistance(const Vec3& origin, const Vec3& direction, int skip = -1) const;

private:
  struct Tree;
  std::unique_ptr<Tree> Tree_;
};
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Finds points in a dual cell's parameter-space (UVW) image, a uniform grid over its tets, and
// maps them back to XYZ by barycentric interpolation (paper section 6.3: "map the interpolated
// UVW coordinate back to the original 3D space"). Built once per 3D map and kept with it, so
// a new subdivision only queries it.
#pragma once

#include "dsm/Types.h"

#include <Eigen/Core>

namespace dsm
{
class ParameterLocator
{
public:
  // `tets` index `uvw`; `points` maps those indices to refined-mesh points.
  ParameterLocator(const std::vector<Vec3>& uvw, const std::vector<std::array<int, 4>>& tets,
    const std::vector<int>& points, std::string name);

  // The refined-mesh XYZ at `uvw`, from the tet holding it (clamped to the nearest one when
  // `uvw` lies just outside the image, as on a cut-off cross-section).
  Vec3 Locate(const Vec3& uvw, const std::vector<Vec3>& xyz) const;

  // For a point on the reference polyhedron's surface: the XYZ at the closest point of the
  // image's boundary triangles, which the 2D maps of the cell's faces fixed. So a lattice point
  // on a boundary dual face lies on the input surface, and one on a feature arc's image on the
  // arc, even where the 3D map folds next to them (an interior tet would hold it instead).
  Vec3 LocateOnSurface(const Vec3& uvw, const std::vector<Vec3>& xyz) const;

  // What it is built of, so that a process can send a built locator instead of the receiver
  // building it again (MapSharing: building is most of a 3D map's time on fandisk).
  struct Parts
  {
    std::string Name;
    std::vector<std::array<int, 4>> TetPoints; // refined-mesh point IDs
    std::vector<Eigen::Matrix4d> Inverse;      // barycentric coordinates from (u, v, w, 1)
    Vec3 Lo = Vec3::Zero(), Hi = Vec3::Zero();
    int Resolution = 1;
    std::vector<std::vector<int>> Buckets;
    // Faces of one tet only, oriented as in it: UVW corners and refined-mesh point IDs.
    std::vector<std::array<Vec3, 3>> SurfaceUVW;
    std::vector<std::array<int, 3>> SurfacePoints;
    std::vector<std::vector<int>> SurfaceBuckets;
  };
  explicit ParameterLocator(Parts parts) : P(std::move(parts)) {}
  const Parts& GetParts() const { return this->P; }

private:
  std::array<int, 3> Bucket(const Vec3& p) const;

  Parts P;
};
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// The point locator that maps lattice points from a dual cell's UVW image back to XYZ.
#include "dsm/ParameterLocator.h"

#include <gtest/gtest.h>

#include <numeric>

namespace
{
// The unit cube as 12 tets around its center: each face's two triangles joined to the center.
struct CubeAroundCenter
{
  std::vector<dsm::Vec3> XYZ;
  std::vector<std::array<int, 4>> Tets;
};

CubeAroundCenter MakeCube()
{
  CubeAroundCenter cube;
  for (int k = 0; k < 8; ++k)
    cube.XYZ.push_back(dsm::Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  cube.XYZ.push_back(dsm::Vec3(0.5, 0.5, 0.5));
  // Faces as corner quads (bit patterns), counter-clockwise seen from outside.
  const int faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  for (const auto& f : faces)
    for (const auto& t : { std::array<int, 3>{ f[0], f[1], f[2] }, std::array<int, 3>{ f[0], f[2], f[3] } })
      cube.Tets.push_back({ t[0], t[2], t[1], 8 }); // positive: the center lies inside
  return cube;
}
}

// A map that folds next to the boundary: the center's image is pushed through the bottom face,
// so the tets of the side faces overlap the bottom face's part of the image. A point on the
// bottom face of the image is still found on the input's bottom face, at the same place.
TEST(ParameterLocator, SurfacePointsLieOnTheBoundaryTrianglesWhereTheMapFolds)
{
  const CubeAroundCenter cube = MakeCube();
  std::vector<dsm::Vec3> uvw = cube.XYZ;
  uvw[8] = dsm::Vec3(0.5, 0.5, -0.2);
  std::vector<int> points(uvw.size());
  std::iota(points.begin(), points.end(), 0);
  const dsm::ParameterLocator locator(uvw, cube.Tets, points, "cube");
  double offSurface = 0;
  for (const dsm::Vec3& query : { dsm::Vec3(0.3, 0.4, 0), dsm::Vec3(0.9, 0.2, 0), dsm::Vec3(0.5, 0.5, 0) })
  {
    const dsm::Vec3 onSurface = locator.LocateOnSurface(query, cube.XYZ);
    EXPECT_LT((onSurface - query).norm(), 1e-12) << onSurface.transpose();
    offSurface = std::max(offSurface, locator.Locate(query, cube.XYZ)[2]);
  }
  EXPECT_GT(offSurface, 0.05) << "the tets' own location takes an overlapping tet, off the surface";
  // Points on the other faces too, and on an edge between two of them.
  for (const dsm::Vec3& query : { dsm::Vec3(0.2, 0.7, 1), dsm::Vec3(1, 0.5, 0.5), dsm::Vec3(0, 0.25, 0) })
    EXPECT_LT((locator.LocateOnSurface(query, cube.XYZ) - query).norm(), 1e-12);
  // Without folds both ways agree inside and on the surface.
  const dsm::ParameterLocator identity(cube.XYZ, cube.Tets, points, "cube");
  for (const dsm::Vec3& query : { dsm::Vec3(0.3, 0.4, 0), dsm::Vec3(1, 0.5, 0.5) })
    EXPECT_LT((identity.Locate(query, cube.XYZ) - identity.LocateOnSurface(query, cube.XYZ)).norm(), 1e-12);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Untangling folded piecewise-linear maps (2D dual faces, 3D dual cells).
#include "TestSupport.h"

#include "dsm/MapUntangling.h"

using dsm::Vec2;
using dsm::Vec3;

TEST(MapUntangling, AFanWhoseCenterLeftItsConvexBoundary)
{
  // A regular hexagon around its center, the center mapped outside: three triangles fold.
  std::vector<Vec2> uv{ Vec2(1.6, 0.3) };
  std::vector<std::array<int, 3>> triangles;
  for (int k = 0; k < 6; ++k)
  {
    uv.push_back(Vec2(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3)));
    triangles.push_back({ 0, 1 + k, 1 + (k + 1) % 6 });
  }
  std::vector<char> fixed(7, 1);
  fixed[0] = 0;
  const std::vector<Vec2> boundary(uv.begin() + 1, uv.end());
  EXPECT_EQ(dsm::UntangleMap<2>(uv, triangles, fixed), 0);
  for (const auto& t : triangles)
  {
    const Vec2 a = uv[t[1]] - uv[t[0]], b = uv[t[2]] - uv[t[0]];
    EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0);
  }
  EXPECT_LT(uv[0].norm(), 1.0);
  EXPECT_EQ(std::vector<Vec2>(uv.begin() + 1, uv.end()), boundary); // fixed values stay
}

TEST(MapUntangling, ATetStarWhoseCenterLeftTheOctahedron)
{
  // The octahedron's eight faces coned to its center, the center mapped past a vertex.
  std::vector<Vec3> uvw{ Vec3(0.2, 0.1, 1.4), Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0),
    Vec3(0, 0, 1), Vec3(0, 0, -1) };
  std::vector<std::array<int, 4>> tets;
  for (int x : { 1, 2 })
    for (int y : { 3, 4 })
      for (int z : { 5, 6 })
      {
        std::array<int, 4> t{ 0, x, y, z };
        const Vec3 a = uvw[x], b = uvw[y], c = uvw[z];
        if (a.cross(b).dot(c) < 0) // orient by the untangled star
          std::swap(t[2], t[3]);
        tets.push_back(t);
      }
  std::vector<char> fixed(7, 1);
  fixed[0] = 0;
  EXPECT_EQ(dsm::UntangleMap<3>(uvw, tets, fixed), 0);
  for (const auto& t : tets)
    EXPECT_GT((uvw[t[1]] - uvw[t[0]]).cross(uvw[t[2]] - uvw[t[0]]).dot(uvw[t[3]] - uvw[t[0]]), 0);
  EXPECT_LT(uvw[0].lpNorm<1>(), 1.0);
}

TEST(MapUntangling, SimplicesWithOnlyFixedCornersAreNotCounted)
{
  // A flat (boundary) triangle cannot be moved and is no fold of the map.
  std::vector<Vec2> uv{ Vec2(0, 0), Vec2(1, 0), Vec2(2, 0) };
  EXPECT_EQ(dsm::UntangleMap<2>(uv, { { 0, 1, 2 } }, { 1, 1, 1 }), 0);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Untangling folded piecewise-linear maps (2D dual faces, 3D dual cells).
#include "TestSupport.h"

#include "dsm/CellRefinement.h"
#include "dsm/DirichletSystem.h"
#include "dsm/HexMeshTopology.h"
#include "dsm/HexSmoothing.h"
#include "dsm/MapUntangling.h"

#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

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
  EXPECT_EQ(dsm::UntangleMap<2>(uv, triangles, fixed).Folded, 0);
  for (const auto& t : triangles)
  {
    const Vec2 a = uv[t[1]] - uv[t[0]], b = uv[t[2]] - uv[t[0]];
    EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0);
  }
  EXPECT_LT(uv[0].norm(), 1.0);
  EXPECT_EQ(std::vector<Vec2>(uv.begin() + 1, uv.end()), boundary); // fixed values stay
}

TEST(MapUntangling, AVertexOnAnOpenFanIsRepairedWhereItIsNotSentAway)
{
  // Two triangles on a line of fixed vertices, their free corner below it and sliding along a
  // vertical line: both fold. Above the line, the farther the vertex goes the larger both
  // triangles' areas, so a search for the largest worst area runs on (at fandisk's hex corners,
  // to 4e15); the worst shape (sine of the angle at the corner) has its best a finite height.
  std::vector<Vec2> uv{ Vec2(0.5, -0.1), Vec2(0, 0), Vec2(1, 0), Vec2(2, 0) };
  const std::vector<std::array<int, 3>> triangles{ { 0, 1, 2 }, { 0, 2, 3 } };
  const std::vector<char> fixed{ 0, 1, 1, 1 };
  std::vector<dsm::Freedom<2>> sliding(4, dsm::Freedom<2>::Zero());
  sliding[0] = Vec2(0, 1) * Vec2(0, 1).transpose();
  dsm::UntanglingOptions repairOnly;
  repairOnly.Optimize = false;
  EXPECT_EQ(dsm::UntangleMap<2>(uv, triangles, fixed, {}, repairOnly, sliding).Folded, 0);
  EXPECT_DOUBLE_EQ(uv[0].x(), 0.5); // on its line
  EXPECT_GT(uv[0].y(), 0);
  EXPECT_LT(uv[0].y(), 2.0); // the triangles' size, not the search's reach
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
  EXPECT_EQ(dsm::UntangleMap<3>(uvw, tets, fixed).Folded, 0);
  for (const auto& t : tets)
    EXPECT_GT((uvw[t[1]] - uvw[t[0]]).cross(uvw[t[2]] - uvw[t[0]]).dot(uvw[t[3]] - uvw[t[0]]), 0);
  EXPECT_LT(uvw[0].lpNorm<1>(), 1.0);
}

TEST(MapUntangling, SimplicesWithOnlyFixedCornersAreNotCounted)
{
  // A flat (boundary) triangle cannot be moved and is no fold of the map.
  std::vector<Vec2> uv{ Vec2(0, 0), Vec2(1, 0), Vec2(2, 0) };
  EXPECT_EQ(dsm::UntangleMap<2>(uv, { { 0, 1, 2 } }, { 1, 1, 1 }).Folded, 0);
}

namespace
{
// The harmonic map (uniform weights) of a mesh with the given boundary values.
template <int D, size_t K>
std::vector<Eigen::Matrix<double, D, 1>> HarmonicMap(size_t n, const std::vector<std::array<int, K>>& simplices,
  const std::unordered_map<int, Eigen::Matrix<double, D, 1>>& boundary)
{
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  dsm::DirichletSystem<D> system(ids, boundary);
  for (const auto& s : simplices)
    for (int a : s)
      for (int b : s)
        if (a != b)
          system.Add(a, b, 1.0);
  return system.Solve("test map");
}

template <int D, size_t K>
double MinimumMeasure(const std::vector<Eigen::Matrix<double, D, 1>>& x, const std::vector<std::array<int, K>>& simplices)
{
  double worst = 1e300;
  for (const auto& s : simplices)
  {
    Eigen::Matrix<double, D, D> e;
    for (int k = 1; k <= D; ++k)
      e.col(k - 1) = x[s[k]] - x[s[0]];
    worst = std::min(worst, e.determinant());
  }
  return worst;
}

// A harmonic map `image` that folds, which moving single vertices does not untangle and the
// optimization does: no folded simplex after it, the boundary values unchanged.
template <int D>
void ExpectUntangled(std::vector<Eigen::Matrix<double, D, 1>> image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::unordered_map<int, Eigen::Matrix<double, D, 1>>& boundary, const std::vector<dsm::SimplexShape<D>>& shapes)
{
  std::vector<char> fixed(image.size(), 0);
  for (const auto& [p, value] : boundary)
    fixed[p] = 1;
  const int before = dsm::CountFolded<D>(image, simplices, fixed);
  ASSERT_GT(before, 0) << "the case is meant to fold";
  auto repaired = image;
  EXPECT_GT(dsm::UntangleMap<D>(repaired, simplices, fixed, {}, dsm::CellMapUntangling()).Folded, 0)
    << "moving single vertices does not untangle it";
  const auto result = dsm::UntangleMap<D>(image, simplices, fixed, shapes);
  EXPECT_EQ(result.FoldedBefore, before);
  EXPECT_EQ(result.Folded, 0);
  EXPECT_GT(MinimumMeasure<D>(image, simplices), 0);
  for (const auto& [p, value] : boundary)
    EXPECT_EQ(image[p], value);
}
}

TEST(MapUntangling, AGridOntoAConcavePolygonWhoseHarmonicMapFolds)
{
  // A 16 x 16 triangulated square; its boundary onto a C-shaped polygon (a notch 1 wide and 2
  // deep) by arc length, the square's corners onto the C's outer corners.
  const int n = 16;
  auto id = [&](int i, int j) { return i * (n + 1) + j; };
  std::vector<Vec3> rest;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      rest.push_back(Vec3(double(i) / n, double(j) / n, 0));
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
    {
      triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  // The right side of the square goes along the notch: (3,0) (3,1) (1,1) (1,2) (3,2) (3,3).
  const std::vector<Vec2> notch{ Vec2(3, 0), Vec2(3, 1), Vec2(1, 1), Vec2(1, 2), Vec2(3, 2), Vec2(3, 3) };
  auto alongNotch = [&](double t) { // t in [0, 1] of the chain's length 7
    double s = 7 * t;
    for (size_t k = 0; k + 1 < notch.size(); ++k)
    {
      const double l = (notch[k + 1] - notch[k]).norm();
      if (s <= l || k + 2 == notch.size())
        return Vec2(notch[k] + std::min(s / l, 1.0) * (notch[k + 1] - notch[k]));
      s -= l;
    }
    return notch.back();
  };
  std::unordered_map<int, Vec2> boundary;
  for (int k = 0; k <= n; ++k)
  {
    const double t = double(k) / n;
    boundary[id(k, 0)] = Vec2(3 * t, 0);
    boundary[id(n, k)] = alongNotch(t);
    boundary[id(k, n)] = Vec2(3 * t, 3);
    boundary[id(0, k)] = Vec2(0, 3 * t);
  }
  ExpectUntangled<2>(HarmonicMap<2>(rest.size(), triangles, boundary), triangles, boundary,
    dsm::TriangleShapes(rest, triangles));
}

TEST(MapUntangling, AThinDentedCellWhoseHarmonicMapFolds)
{
  // A 6 x 6 x 6 grid of cubes, six tets each (Kuhn); its top face pressed down to 0.1 above the
  // bottom in the middle: a thin cell, and the harmonic map of the interior folds through it.
  const int n = 6;
  auto id = [&](int i, int j, int k) { return (i * (n + 1) + j) * (n + 1) + k; };
  std::vector<Vec3> rest;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        rest.push_back(Vec3(i, j, k) / n);
  static const int kuhn[6][4] = { { 0, 1, 3, 7 }, { 0, 3, 2, 7 }, { 0, 2, 6, 7 }, { 0, 6, 4, 7 }, { 0, 4, 5, 7 },
    { 0, 5, 1, 7 } };
  std::vector<std::array<int, 4>> tets;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& t : kuhn)
        {
          std::array<int, 4> tet;
          for (int c = 0; c < 4; ++c)
            tet[c] = id(i + (t[c] & 1), j + ((t[c] >> 1) & 1), k + ((t[c] >> 2) & 1));
          if ((rest[tet[1]] - rest[tet[0]]).cross(rest[tet[2]] - rest[tet[0]]).dot(rest[tet[3]] - rest[tet[0]]) < 0)
            std::swap(tet[2], tet[3]);
          tets.push_back(tet);
        }
  std::unordered_map<int, Vec3> boundary;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        if (i == 0 || j == 0 || k == 0 || i == n || j == n || k == n)
        {
          Vec3 p = rest[id(i, j, k)];
          const double r2 = (p.x() - 0.5) * (p.x() - 0.5) + (p.y() - 0.5) * (p.y() - 0.5);
          p.z() *= 1 - 0.9 * std::exp(-r2 / 0.02); // the dent, 0.1 deep at its bottom
          boundary[id(i, j, k)] = p;
        }
  ExpectUntangled<3>(HarmonicMap<3>(rest.size(), tets, boundary), tets, boundary, dsm::TetShapes(rest, tets));
}

TEST(MapUntangling, PatternShapesGiveTheEnergyOfTheirShapesOneByOne)
{
  // A 3 x 3 x 3 grid of boxes of unequal sides as their corner tets (tet 8 h + k: corner k of
  // box h), its 8 inner points moved and one of them through a neighbour (a fold): untangled
  // and smoothed with the rest shapes given one by one and as the corner patterns scaled by each
  // box's lengths, the two runs end at the same points.
  const double ticks[3][4] = { { 0, 1, 1.5, 3 }, { 0, 0.5, 1, 2 }, { 0, 2, 3, 3.5 } };
  auto id = [](int i, int j, int k) { return (i * 4 + j) * 4 + k; };
  std::vector<Vec3> points(64);
  std::vector<char> fixed(64, 1);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
      {
        points[id(i, j, k)] = Vec3(ticks[0][i], ticks[1][j], ticks[2][k]);
        fixed[id(i, j, k)] = i % 3 == 0 || j % 3 == 0 || k % 3 == 0;
      }
  std::vector<std::array<int, 8>> hexes;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
      {
        std::array<int, 8> hex;
        for (int c = 0; c < 8; ++c)
          hex[size_t(c)] = id(i + dsm::HexCornerBits[c][0], j + dsm::HexCornerBits[c][1], k + dsm::HexCornerBits[c][2]);
        hexes.push_back(hex);
      }
  const dsm::PatternShapes<3> patterns = dsm::CornerTetShapes(points, hexes);
  ASSERT_EQ(patterns.Lengths.size(), hexes.size());
  std::vector<std::array<int, 4>> tets;
  std::vector<dsm::SimplexShape<3>> oneByOne;
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int c = 0; c < 8; ++c)
    {
      ASSERT_GT(patterns.Patterns[size_t(c)].determinant(), 0);
      std::array<int, 4> tet;
      for (int m = 0; m < 4; ++m)
        tet[size_t(m)] = hexes[h][size_t(dsm::HexCorners[c][m])];
      tets.push_back(tet);
      oneByOne.push_back(patterns.Lengths[h].asDiagonal() * patterns.Patterns[size_t(c)]);
    }
  std::vector<Vec3> moved = points;
  for (size_t v = 0; v < moved.size(); ++v)
    if (!fixed[v])
      moved[v] += 0.15 * Vec3(std::sin(3.0 * v), std::cos(5.0 * v), std::sin(7.0 * v + 1));
  moved[id(1, 1, 1)].x() = ticks[0][2] + 0.2; // past its neighbour (2, 1, 1)
  ASSERT_GT(dsm::CountFolded<3>(moved, tets, fixed), 0);

  std::vector<Vec3> a = moved, b = moved;
  EXPECT_EQ(dsm::UntangleMap<3>(a, tets, fixed, oneByOne).Folded, 0);
  EXPECT_EQ(dsm::UntangleMap<3>(b, tets, fixed, patterns).Folded, 0);
  const dsm::UntanglingOptions options;
  EXPECT_GT(dsm::SmoothMap<3>(a, tets, fixed, oneByOne, options, {}, nullptr, 200), 0);
  EXPECT_GT(dsm::SmoothMap<3>(b, tets, fixed, patterns, options, {}, nullptr, 200), 0);
  double apart = 0, fromRest = 0;
  for (size_t v = 0; v < points.size(); ++v)
  {
    apart = std::max(apart, (a[v] - b[v]).norm());
    fromRest = std::max(fromRest, (a[v] - points[v]).norm());
  }
  EXPECT_LT(apart, 1e-9);
  // The energy of these shapes is least at the grid itself.
  EXPECT_LT(fromRest, 1e-3);
}

namespace
{
// The octahedron (+-x, +-y, +-z) as four tets around its axis from +z (4) to -z (5): every point
// lies on its boundary, and the axis is an edge inside it.
struct Octahedron
{
  std::vector<Vec3> Points{ Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1) };
  std::vector<std::array<int, 4>> Tets{ { 4, 5, 1, 0 }, { 4, 5, 2, 1 }, { 4, 5, 3, 2 }, { 4, 5, 0, 3 } };
  std::vector<char> OnBoundary = std::vector<char>(6, 1);
};

double Volume(const std::vector<Vec3>& p, const std::array<int, 4>& t)
{
  return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).dot(p[t[3]] - p[t[0]]) / 6;
}

std::set<std::array<int, 3>> BoundaryTriangles(const std::vector<std::array<int, 4>>& tets)
{
  std::map<std::array<int, 3>, int> uses;
  for (const auto& t : tets)
    for (const auto& f : dsm::TetFaces)
      ++uses[dsm::SortedFace({ t[f[0]], t[f[1]], t[f[2]] })];
  std::set<std::array<int, 3>> once;
  for (const auto& [f, n] : uses)
    if (n == 1)
      once.insert(f);
  return once;
}
}

TEST(CellRefinement, SplitsAnInteriorEdgeBetweenBoundaryPointsAndNothingElse)
{
  Octahedron o;
  for (const auto& t : o.Tets)
    ASSERT_GT(Volume(o.Points, t), 0);
  const auto boundary = BoundaryTriangles(o.Tets);
  ASSERT_EQ(boundary.size(), 8u);
  EXPECT_EQ(dsm::SplitInteriorEdgesBetweenBoundaryPoints(o.Points, o.OnBoundary, o.Tets), 1);
  ASSERT_EQ(o.Points.size(), 7u);
  EXPECT_LT(o.Points[6].norm(), 1e-15); // the axis's middle, free
  EXPECT_EQ(o.OnBoundary[6], 0);
  ASSERT_EQ(o.Tets.size(), 8u);
  double volume = 0;
  for (const auto& t : o.Tets)
  {
    EXPECT_GT(Volume(o.Points, t), 0);
    volume += Volume(o.Points, t);
  }
  EXPECT_NEAR(volume, 4.0 / 3, 1e-12);
  EXPECT_EQ(BoundaryTriangles(o.Tets), boundary); // the faces, and so the neighbours, as they were
  // Now every edge lies on the boundary or has a free end: nothing more to split.
  EXPECT_EQ(dsm::SplitInteriorEdgesBetweenBoundaryPoints(o.Points, o.OnBoundary, o.Tets), 0);
}

// The cell's tets made anew by TetGen inside its boundary triangles: the same triangles on the
// same points (so the faces' maps and the neighbours stay), every tet positive, the same volume,
// and what TetGen adds strictly inside. A unit cube cut into Kuhn's six tets around its diagonal.
TEST(CellRefinement, RemeshedCellKeepsItsBoundaryTrianglesAndVolume)
{
  std::vector<Vec3> box;
  for (int k = 0; k < 8; ++k)
    box.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  std::vector<std::array<int, 4>> tets; // Kuhn's six tets around the diagonal 0-7
  for (const auto& path : std::vector<std::array<int, 2>>{ { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } })
  {
    std::array<int, 4> t{ 0, path[0], path[1], 7 };
    if (Volume(box, t) < 0)
      std::swap(t[1], t[2]);
    tets.push_back(t);
  }
  double volume = 0;
  for (const auto& t : tets)
  {
    ASSERT_GT(Volume(box, t), 0);
    volume += Volume(box, t);
  }
  ASSERT_NEAR(volume, 1, 1e-15);
  const dsm::RemeshedCell remeshed = dsm::RemeshCellInterior(box, tets, 5);
  ASSERT_EQ(remeshed.Kept.size(), 8u); // every corner is on a boundary triangle
  for (size_t i = 0; i < remeshed.Kept.size(); ++i)
    EXPECT_EQ(remeshed.XYZ[i], box[size_t(remeshed.Kept[i])]);
  std::set<std::array<int, 3>> before = BoundaryTriangles(tets), after;
  for (auto f : BoundaryTriangles(remeshed.Tets))
  {
    for (int& p : f)
    {
      ASSERT_LT(size_t(p), remeshed.Kept.size()) << "a point of TetGen's on the boundary";
      p = remeshed.Kept[size_t(p)];
    }
    after.insert(dsm::SortedFace(f));
  }
  EXPECT_EQ(after, before);
  double remeshedVolume = 0;
  for (const auto& t : remeshed.Tets)
  {
    EXPECT_GT(Volume(remeshed.XYZ, t), 0);
    remeshedVolume += Volume(remeshed.XYZ, t);
  }
  EXPECT_NEAR(remeshedVolume, volume, 1e-12);
  for (size_t i = remeshed.Kept.size(); i < remeshed.XYZ.size(); ++i)
    EXPECT_TRUE((remeshed.XYZ[i].array() > 0).all() && (remeshed.XYZ[i].array() < 1).all()) << remeshed.XYZ[i].transpose();
}

TEST(CellRefinement, OnlyWhereAsked)
{
  Octahedron o;
  EXPECT_EQ(dsm::SplitInteriorEdgesBetweenBoundaryPoints(o.Points, o.OnBoundary, o.Tets, std::vector<char>(4, 0)), 0);
  EXPECT_EQ(o.Tets.size(), 4u);
  EXPECT_EQ(dsm::SplitInteriorEdgesBetweenBoundaryPoints(o.Points, o.OnBoundary, o.Tets, { 0, 0, 1, 0 }), 1);
  EXPECT_EQ(o.Tets.size(), 8u); // the axis is an edge of all four
}

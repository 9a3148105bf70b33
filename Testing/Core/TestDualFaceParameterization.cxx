// SPDX-License-Identifier: AGPL-3.0-or-later
// 2D harmonic parameterization of dual faces (paper section 6.1).
#include "TestSupport.h"

#include "dsm/DualFaceParameterization.h"

#include <cmath>
#include <map>
#include <set>

using namespace dsmtest;
using dsm::Vec2;

namespace
{
std::vector<dsm::DualFaceMap> Parameterize(const ChainRun& r)
{
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  return dsm::ParameterizeDualFaces(refined);
}

// Every map is onto its polygon and folds no triangle.
void ExpectBijective(const std::vector<dsm::DualFaceMap>& faces)
{
  int meanValue = 0;
  for (const auto& f : faces)
    meanValue += f.MeanValueWeights ? 1 : 0;
  std::cout << faces.size() << " dual faces, " << meanValue << " needed mean-value weights" << std::endl;
  for (const auto& f : faces)
  {
    EXPECT_EQ(f.FlippedTriangles, 0) << "dual face " << f.Code << " (sheet " << f.Sheet << ", " << f.Sides << " sides)";
    for (const Vec2& uv : f.UV)
      EXPECT_LE(uv.norm(), 1 + 1e-9) << f.Code;
  }
}
}

TEST(DualFaceParameterization, CubeThreePlanes)
{
  // Each plane is split by the other two into 4 quadrants: 12 dual faces around the layout
  // hex's 12 edges (valence 1), each touching the boundary once: N = valence + 2 = 3. Each of
  // the 8 dual cells meets the surface in one boundary dual face with 3 boundary dual edges.
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  const auto faces = Parameterize(r);
  int sheetFaces = 0, boundaryFaces = 0;
  for (const auto& f : faces)
  {
    EXPECT_EQ(f.Sides, 3) << f.Code;
    if (f.Sheet >= 0)
    {
      ++sheetFaces;
      EXPECT_TRUE(f.TouchesBoundary) << f.Code;
      EXPECT_EQ(f.Valence(), 1) << f.Code;
      EXPECT_EQ(f.DualEdgeSheets.back(), -1) << f.Code; // the boundary dual edge comes last
    }
    else
      ++boundaryFaces;
  }
  EXPECT_EQ(sheetFaces, 12);
  EXPECT_EQ(boundaryFaces, 8);
  ExpectBijective(faces);
}

TEST(DualFaceParameterization, CubeTwoPlanesPerAxis)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  const auto faces = Parameterize(r);
  // Per plane: 9 pieces; the middle one is interior with 4 dual edges (valence 4), the 4 edge
  // pieces touch the boundary with valence 2, the 4 corner pieces with valence 1.
  std::map<std::pair<bool, int>, int> byKind; // (touches boundary, valence) -> count, sheet faces
  for (const auto& f : faces)
    if (f.Sheet >= 0)
      ++byKind[{ f.TouchesBoundary, f.Valence() }];
  EXPECT_EQ(byKind[std::make_pair(false, 4)], 6);
  EXPECT_EQ(byKind[std::make_pair(true, 2)], 24);
  EXPECT_EQ(byKind[std::make_pair(true, 1)], 24);
  ExpectBijective(faces);
  // Interior faces: the dual vertices map onto the square's corners.
  for (const auto& f : faces)
    if (f.Sheet >= 0 && !f.TouchesBoundary)
    {
      int corners = 0;
      for (const Vec2& uv : f.UV)
        corners += std::abs(uv.norm() - 1) < 1e-12 && std::abs(std::abs(uv[0]) + std::abs(uv[1]) - 1) < 1e-12 ? 1 : 0;
      EXPECT_EQ(corners, 4) << f.Code;
    }
}

TEST(DualFaceParameterization, CylinderOGrid)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    CylinderOGridSheets()));
  const auto faces = Parameterize(r);
  // The 8 interior valence-3 layout edges are the inner cylinder's pieces between the two cross
  // planes... and the cross planes' pieces inside the core: 3-sided interior dual faces.
  int triangles = 0;
  for (const auto& f : faces)
    triangles += f.Sheet >= 0 && !f.TouchesBoundary && f.Sides == 3 ? 1 : 0;
  EXPECT_EQ(triangles, 8);
  ExpectBijective(faces);
}

// A closed feature loop (a rim, no nodes) starts somewhere along its polyline, and that start
// is no node: where it lies inside a boundary dual face, the face's center still goes to the
// middle of the loop's run through the face (paper Fig. 18c), not to where the polyline starts.
// The O-grid's cross planes are turned so that the top rim starts a quarter of the way into a
// quadrant (before the fix, its center sat at that start, 22.5 degrees off: raw lattice hexes of
// 0.14 at 6 per side, 0.06 at 12 where every other hex was above 0.76).
TEST(DualFaceParameterization, AClosedLoopsStartInsideAFaceIsNotTheFaceCenter)
{
  const ChainRun plain = RunConfiguration(Configuration("cylinder.off", CylinderOGridSheets()));
  const auto& points = plain.Domain.Tets.Points;
  const dsm::FeatureGraph& features = plain.Domain.Features;
  int rim = -1;
  for (size_t a = 0; a < features.Arcs.size(); ++a)
    if (features.IsClosedLoop(a) && points[features.Arcs[a].front()].z() > 0.49)
      rim = int(a);
  ASSERT_GE(rim, 0) << "the cylinder's top rim is a closed loop";
  const auto angle = [&](int p) { return std::atan2(points[p].y(), points[p].x()) * 180 / M_PI; };
  const double start = angle(features.Arcs[rim].front());
  // The planes meet the rim at alpha + k 90 degrees; alpha = start - 22.5.
  const double alpha = (start - 22.5) * M_PI / 180;
  const std::string sheets = R"({"type": "cylinder", "center": [0,0,0], "axis": [0,0,1], "radius": 0.25},)" +
    Plane(0, 0, 0, -std::sin(alpha), std::cos(alpha), 0) + "," + Plane(0, 0, 0, std::cos(alpha), std::sin(alpha), 0) +
    "," + Plane(0, 0, -0.2, 0, 0, 1) + "," + Plane(0, 0, 0.2, 0, 0, 1);
  const ChainRun r = RunConfiguration(Configuration("cylinder.off", sheets));
  ASSERT_TRUE(r.Diagnostics.empty());
  const dsm::FeatureGraph& turned = r.Domain.Features;
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  const auto faces = dsm::ParameterizeDualFaces(refined, turned);
  ExpectBijective(faces);
  std::set<int> onRim;
  for (size_t a = 0; a < turned.Arcs.size(); ++a)
    if (turned.IsClosedLoop(a) && points[turned.Arcs[a].front()].z() > 0.49)
      onRim.insert(turned.Arcs[a].begin(), turned.Arcs[a].end());
  ASSERT_EQ(onRim.size(), 48u) << "the same surface, the same rim";
  int checked = 0;
  for (const auto& f : faces)
  {
    if (f.Sheet >= 0)
      continue;
    int center = -1;
    double from = 180, to = -180; // the face's rim points, in degrees from its center
    for (size_t i = 0; i < f.Points.size(); ++i)
      if (onRim.count(f.Points[i]) && f.UV[i].norm() < 1e-12)
        center = f.Points[i];
    if (center < 0)
      continue;
    for (int p : f.Points)
      if (onRim.count(p))
      {
        const double d = std::remainder(angle(p) - angle(center), 360.0);
        from = std::min(from, d);
        to = std::max(to, d);
      }
    ++checked;
    // One rim edge is 7.5 degrees; the middle vertex is the one nearest the middle.
    EXPECT_LE(std::abs(from + to), 7.5 + 1e-9)
      << "dual face " << f.Code << ": its center is at " << angle(center) << " degrees, its rim runs from " << from
      << " to " << to << " degrees from there (the rim's polyline starts at " << start << ")";
  }
  EXPECT_EQ(checked, 4) << "the four top outer quadrants, each with the rim running through";
}

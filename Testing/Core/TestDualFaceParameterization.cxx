// SPDX-License-Identifier: AGPL-3.0-or-later
// 2D harmonic parameterization of dual faces (paper section 6.1).
#include "TestSupport.h"

#include "dsm/DualFaceParameterization.h"

#include <map>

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

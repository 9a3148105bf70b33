// SPDX-License-Identifier: AGPL-3.0-or-later
// The hex-mesh validator on meshes with known defects.
#include "TestSupport.h"

using namespace dsmtest;
using dsm::Vec3;

namespace
{
// An n x 1 x 1 row of unit hexes in VTK order.
void Row(int n, std::vector<Vec3>& points, std::vector<std::array<int, 8>>& hexes)
{
  for (int i = 0; i <= n; ++i)
    for (const auto& yz : { std::array<int, 2>{ 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } })
      points.push_back(Vec3(i, yz[0], yz[1]));
  // Point (i, y, z) has index 4 i + k with k over (0,0), (1,0), (1,1), (0,1).
  for (int i = 0; i < n; ++i)
  {
    const int a = 4 * i, b = 4 * (i + 1);
    hexes.push_back({ a + 0, b + 0, b + 1, a + 1, a + 3, b + 3, b + 2, a + 2 });
  }
}
}

TEST(Validator, UnitHexes)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 8>> h;
  Row(3, p, h);
  const auto r = dsm::ValidateHexMesh(p, h);
  EXPECT_TRUE(r.Valid()) << r.Describe();
  EXPECT_NEAR(r.MinScaledJacobian, 1, 1e-12);
  EXPECT_EQ(r.BoundaryFaces, 14);
  EXPECT_EQ(r.InteriorEdgeValences.size(), 0u);
  EXPECT_EQ(r.BoundaryEdgeValences.at(1), 20); // 12 along the row, 8 around its ends
  EXPECT_EQ(r.BoundaryEdgeValences.at(2), 8);
}

TEST(Validator, InvertedHex)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 8>> h;
  Row(2, p, h);
  auto& hex = h[1];
  std::swap(hex[0], hex[4]); // mirror: negative orientation
  std::swap(hex[1], hex[5]);
  std::swap(hex[2], hex[6]);
  std::swap(hex[3], hex[7]);
  const auto r = dsm::ValidateHexMesh(p, h);
  EXPECT_FALSE(r.Valid());
  EXPECT_EQ(r.InvertedCells, 1);
  EXPECT_EQ(r.MisorientedFaces, 1);
  EXPECT_NEAR(r.MinScaledJacobian, -1, 1e-12);
}

TEST(Validator, DuplicatePointsBreakConformity)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 8>> h;
  Row(2, p, h);
  // The second hex uses copies 12..15 of the shared face's points 4..7: the face is not shared.
  for (int k = 0; k < 4; ++k)
    p.push_back(p[4 + k]);
  for (int& i : h[1])
    if (i >= 4 && i < 8)
      i += 8;
  const auto r = dsm::ValidateHexMesh(p, h);
  EXPECT_FALSE(r.Conforming());
  EXPECT_GT(r.DuplicatePoints, 0);
}

TEST(Validator, FaceSharedByThreeHexes)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 8>> h;
  Row(2, p, h);
  h.push_back(h[1]);
  const auto r = dsm::ValidateHexMesh(p, h);
  EXPECT_FALSE(r.Conforming());
  EXPECT_GT(r.OverSharedFaces, 0);
}

TEST(Validator, ScaledJacobianOfASkewedHex)
{
  // Shear the top face by one edge length: the corner angles are 45 degrees.
  std::array<Vec3, 8> c = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(1, 0, 1), Vec3(2, 0, 1),
    Vec3(2, 1, 1), Vec3(1, 1, 1) };
  EXPECT_NEAR(dsm::HexScaledJacobian(c), std::sqrt(0.5), 1e-12);
}

TEST(Validator, HistogramPercentilesAndTheCountBelowAThreshold)
{
  // Separate parallelepipeds sheared so that every corner angle is asin(q): scaled Jacobian q.
  // Twenty hexes: q = 1 (x10), 0.95, 0.75, 0.55, 0.35, 0.25 (x2), 0.15, 0.05, 0.1 (the edge of a
  // bin goes to the lower one), and one mirrored (inverted).
  const std::vector<double> qualities{ 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0.95, 0.75, 0.55, 0.35, 0.25, 0.25, 0.15, 0.05, 0.1, -1 };
  std::vector<Vec3> p;
  std::vector<std::array<int, 8>> h;
  for (size_t i = 0; i < qualities.size(); ++i)
  {
    const double q = std::abs(qualities[i]), shear = std::sqrt(1 - q * q) / q; // the top face moved along x
    const Vec3 o(3.0 * i, 0, 0);
    const int b = int(p.size());
    for (const Vec3& c : { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) })
      p.push_back(o + c);
    for (const Vec3& c : { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) })
      p.push_back(o + c + Vec3(shear, 0, 1));
    h.push_back(qualities[i] > 0 ? std::array<int, 8>{ b, b + 1, b + 2, b + 3, b + 4, b + 5, b + 6, b + 7 }
                                 : std::array<int, 8>{ b, b + 3, b + 2, b + 1, b + 4, b + 7, b + 6, b + 5 });
  }
  for (size_t i = 0; i < qualities.size(); ++i)
    EXPECT_NEAR(dsm::HexScaledJacobian(p, h[i]), qualities[i], 1e-9) << i;
  const auto r = dsm::ValidateHexMesh(p, h, dsm::DefaultScaledJacobianFloor, 0.3);
  const std::array<int, dsm::HistogramBins> expected{ 1, 2, 1, 2, 1, 0, 1, 0, 1, 0, 11 };
  EXPECT_EQ(r.ScaledJacobianHistogram, expected);
  EXPECT_EQ(r.BelowQualityThreshold, 6); // -1, 0.05, 0.1, 0.15 and the two 0.25
  EXPECT_NEAR(r.Percentile1ScaledJacobian, -1, 1e-9); // the 1st of 20: the lowest
  EXPECT_NEAR(r.Percentile5ScaledJacobian, 0.05, 1e-9); // the 2nd lowest
  EXPECT_EQ(dsm::HistogramBinLabel(0), "<=0");
  EXPECT_EQ(dsm::HistogramBinLabel(3), "0.2-0.3");
  const std::string text = r.Describe();
  EXPECT_NE(text.find("histogram: <=0 1 | 0-0.1 2 | 0.1-0.2 1 | 0.2-0.3 2 |"), std::string::npos) << text;
  EXPECT_NE(text.find("below 0.3 6"), std::string::npos) << text;
  EXPECT_THROW(dsm::ValidateHexMesh(p, h, dsm::DefaultScaledJacobianFloor, 1.0), dsm::InputError);
}

TEST(Validator, SurfaceCoverageSeesAPartTheMeshLeavesOut)
{
  // Two unit hexes in the 3 x 1 x 1 box: every hex boundary point is on the box's surface, so
  // only the distance from the surface to the mesh shows the missing third.
  dsm::SurfaceMesh box;
  for (int k = 0; k < 8; ++k)
    box.Points.push_back(Vec3(k & 1 ? 3 : 0, k & 2 ? 1 : 0, k & 4 ? 1 : 0));
  box.Triangles = { { 0, 2, 3 }, { 0, 3, 1 }, { 4, 5, 7 }, { 4, 7, 6 }, { 0, 1, 5 }, { 0, 5, 4 }, { 2, 6, 7 },
    { 2, 7, 3 }, { 0, 4, 6 }, { 0, 6, 2 }, { 1, 3, 7 }, { 1, 7, 5 } };
  std::vector<Vec3> p;
  std::vector<std::array<int, 8>> h;
  Row(2, p, h);
  auto r = dsm::ValidateHexMesh(p, h);
  dsm::CheckAgainstSurface(r, p, h, box, {});
  const double diagonal = std::sqrt(11.0);
  EXPECT_TRUE(r.Valid());
  EXPECT_NEAR(r.BoundaryDistance, 0, 1e-12);
  EXPECT_NEAR(r.SurfaceCoverage, 1 / diagonal, 1e-9);
  p.clear();
  h.clear();
  Row(3, p, h);
  r = dsm::ValidateHexMesh(p, h);
  dsm::CheckAgainstSurface(r, p, h, box, {});
  EXPECT_NEAR(r.SurfaceCoverage, 0, 1e-12);
}

TEST(Validator, AFlatHexIsDegenerateBelowTheFloor)
{
  // A parallelepiped whose third edge is 5e-4 off the first: scaled Jacobian 5e-4 at every
  // corner, positive but below the default floor of 1e-3.
  const Vec3 a(1, 0, 0), b(0, 1, 0), c(1, 0, 5e-4);
  const std::vector<Vec3> p{ Vec3::Zero(), a, a + b, b, c, a + c, a + b + c, b + c };
  const std::vector<std::array<int, 8>> h{ { 0, 1, 2, 3, 4, 5, 6, 7 } };
  const auto strict = dsm::ValidateHexMesh(p, h);
  EXPECT_NEAR(strict.MinScaledJacobian, 5e-4, 1e-6);
  EXPECT_EQ(strict.InvertedCells, 0);
  EXPECT_EQ(strict.BelowFloorCells, 1);
  EXPECT_FALSE(strict.Valid());
  EXPECT_NE(strict.Describe().find("INVALID"), std::string::npos);
  EXPECT_NE(strict.Describe().find("below the floor 0.001 1"), std::string::npos) << strict.Describe();
  const auto lenient = dsm::ValidateHexMesh(p, h, 1e-4);
  EXPECT_TRUE(lenient.Valid()) << lenient.Describe();
  EXPECT_THROW(dsm::ValidateHexMesh(p, h, 1.0), dsm::InputError);
  EXPECT_THROW(dsm::ValidateHexMesh(p, h, -0.1), dsm::InputError);
  EXPECT_THROW(dsm::ValidateHexMesh(p, h, std::nan("")), dsm::InputError);
}

TEST(Validator, MissingFeaturesMakeAMeshInvalidUnlessLetThrough)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 8>> h;
  Row(1, p, h);
  dsm::HexMeshReport r = dsm::ValidateHexMesh(p, h);
  ASSERT_TRUE(r.Valid());
  // A feature node in the middle of a face is no hex vertex.
  dsm::SurfaceMesh surface;
  surface.Points = p;
  surface.Points.push_back(Vec3(0.5, 0.5, 0));
  dsm::FeatureGraph features;
  features.Nodes = { 0, int(surface.Points.size()) - 1 };
  dsm::CheckFeatures(r, p, h, surface, features);
  EXPECT_EQ(r.FeatureNodesMissing, 1);
  EXPECT_EQ(r.MissingFeatureNodeIds, std::vector<int>{ 1 });
  EXPECT_FALSE(r.Valid());
  EXPECT_NE(r.Describe().find("missing feature nodes (node ID: surface vertex ID): 1:8"), std::string::npos)
    << r.Describe();
  r.FeaturesRequired = false;
  EXPECT_TRUE(r.Valid());
}

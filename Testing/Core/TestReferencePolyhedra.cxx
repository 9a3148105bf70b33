// SPDX-License-Identifier: AGPL-3.0-or-later
// The paper's sanity check (section 8, Fig. 21), automated for all eleven reference polyhedra
// (Fig. 14): the polyhedron's surface as input and one sheet per face just inside it give a
// valid hex mesh whose one interior vertex has that signature.
#include "TestSupport.h"

#include "dsm/HarmonicPrimalization.h"

#include <map>

using namespace dsmtest;
using dsm::Vec3;

namespace
{
struct Case
{
  const char* Surface;
  std::array<int, 3> Signature; // faces of degree 3, 4, 5
  size_t Corners;               // layout hexes: one per corner of the polyhedron
  double TetEdgeLength;         // fine enough for the sheets near the sharp corners
};

// One plane per face of a convex polyhedron's surface, offset inward by `fraction` of the
// inradius, front toward the face.
std::string FaceSheets(const dsm::SurfaceMesh& surface, double fraction)
{
  std::map<std::array<long, 3>, std::pair<Vec3, double>> planes;
  for (const auto& t : surface.Triangles)
  {
    const Vec3 n = (surface.Points[t[1]] - surface.Points[t[0]]).cross(surface.Points[t[2]] - surface.Points[t[0]]).normalized();
    planes[{ std::lround(n[0] * 1e6), std::lround(n[1] * 1e6), std::lround(n[2] * 1e6) }] = { n, n.dot(surface.Points[t[0]]) };
  }
  double inradius = 1e300;
  for (const auto& [key, plane] : planes)
    inradius = std::min(inradius, plane.second);
  std::string sheets;
  for (const auto& [key, plane] : planes)
  {
    const Vec3 o = (plane.second - fraction * inradius) * plane.first;
    sheets += (sheets.empty() ? "" : ",") + Plane(o[0], o[1], o[2], plane.first[0], plane.first[1], plane.first[2]);
  }
  return sheets;
}
}

class ReferencePolyhedra : public ::testing::TestWithParam<Case>
{
};

TEST_P(ReferencePolyhedra, FaceParallelSheetsGiveOneInteriorVertexOfTheSignature)
{
  const Case c = GetParam();
  const dsm::SurfaceMesh surface = dsm::ReadOFF(DataPath(c.Surface));
  const ChainRun r = RunConfiguration(Configuration(c.Surface, FaceSheets(surface, 0.3),
    "\"target_edge_length\": " + std::to_string(c.TetEdgeLength) + ","));
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(r.Layout.Hexes.size(), c.Corners);
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  const auto faces = dsm::ParameterizeDualFaces(refined, r.Domain.Features);
  const auto cells = dsm::ParameterizeDualCells(refined, faces);
  const dsm::HexMesh mesh = dsm::GenerateHexLattice(refined, cells, std::vector<std::array<int, 2>>(r.Sheets.size(), { 2, 2 }));
  dsm::HexMeshReport report = dsm::ValidateHexMesh(mesh.Points, mesh.Hexes);
  dsm::CheckAgainstSurface(report, mesh.Points, mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  std::cout << c.Surface << ": " << report.Describe() << std::endl;
  EXPECT_TRUE(report.Valid()) << report.Describe();
  EXPECT_EQ(mesh.Hexes.size(), c.Corners * 64);
  EXPECT_EQ(report.FeatureNodesMissing + report.FeatureArcsMissing, 0);
  // The one dual cell behind every sheet is the interior vertex.
  int interior = 0;
  for (const auto& cell : cells)
    if (cell.Code.find('+') == std::string::npos)
    {
      ++interior;
      EXPECT_EQ(cell.Polyhedron.Signature, c.Signature);
      EXPECT_EQ(cell.Polyhedron.OtherFaces, 0);
    }
  EXPECT_EQ(interior, 1);
}

INSTANTIATE_TEST_SUITE_P(Fig21, ReferencePolyhedra,
  ::testing::Values(Case{ "tetrahedron.off", { 4, 0, 0 }, 4, 0.04 }, Case{ "triangular-prism.off", { 2, 3, 0 }, 6, 0.06 },
    Case{ "cube.off", { 0, 6, 0 }, 8, 0.06 }, Case{ "pentagonal-prism.off", { 0, 5, 2 }, 10, 0.06 },
    Case{ "dodecahedron.off", { 0, 0, 12 }, 20, 0.06 }, Case{ "polyhedron-2-2-2.off", { 2, 2, 2 }, 8, 0.04 },
    Case{ "polyhedron-1-3-3.off", { 1, 3, 3 }, 10, 0.04 }, Case{ "polyhedron-0-4-4.off", { 0, 4, 4 }, 12, 0.04 },
    Case{ "polyhedron-2-0-6.off", { 2, 0, 6 }, 12, 0.03 }, Case{ "polyhedron-0-3-6.off", { 0, 3, 6 }, 14, 0.04 },
    Case{ "polyhedron-0-2-8.off", { 0, 2, 8 }, 16, 0.04 }),
  [](const ::testing::TestParamInfo<Case>& info) {
    std::string name = info.param.Surface;
    name = name.substr(0, name.find('.'));
    name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
    return name;
  });

// SPDX-License-Identifier: AGPL-3.0-or-later
// The paper's sanity check (section 8, Fig. 21), automated for all eleven reference polyhedra
// (Fig. 14): the polyhedron's surface as input and one sheet per face just inside it give a
// valid hex mesh whose one interior vertex has that signature.
#include "TestSupport.h"

#include "dsm/HarmonicPrimalization.h"
#include "dsm/ReferencePolyhedron.h"

#include <cmath>
#include <map>
#include <set>
#include <numeric>
#include <random>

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

// Sorted distances between all corner pairs: equal for congruent (or mirrored) polyhedra.
std::vector<double> PairwiseDistances(const dsm::ReferencePolyhedron& p)
{
  std::vector<double> d;
  for (size_t i = 0; i < p.Corners.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      d.push_back((p.Corners[i] - p.Corners[j]).norm());
  std::sort(d.begin(), d.end());
  return d;
}

double LargestDifference(const std::vector<double>& a, const std::vector<double>& b)
{
  double worst = a.size() == b.size() ? 0 : 1e300;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// Every face's Newell normal points away from the center: the orientation a hex inherits.
bool FacesPointOutward(const dsm::ReferencePolyhedron& p)
{
  for (size_t f = 0; f < p.Faces.size(); ++f)
  {
    Vec3 normal = Vec3::Zero();
    const auto& face = p.Faces[f];
    for (size_t k = 0; k < face.size(); ++k)
      normal += p.Corners[face[k]].cross(p.Corners[face[(k + 1) % face.size()]]);
    if (normal.dot(p.FaceCentroids[f]) <= 0)
      return false;
  }
  return true;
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
  EXPECT_LT(report.BoundaryDistance, 1e-6); // planar faces: the hex boundary lies on them and covers them
  EXPECT_LT(report.SurfaceCoverage, 1e-6);
  // The one dual cell behind every sheet is the interior vertex.
  int interior = 0;
  for (const auto& cell : cells)
    if (cell.Code.find('+') == std::string::npos)
    {
      ++interior;
      EXPECT_EQ(cell.Polyhedron.Signature, c.Signature);
      EXPECT_EQ(cell.Polyhedron.OtherFaces, 0);
      // Mapped onto its tabulated type (section 6.2): congruent to it, oriented like the cell.
      const auto match = dsm::MatchReferencePolyhedron(cell.Polyhedron.Faces);
      ASSERT_TRUE(match.has_value());
      EXPECT_EQ(match->Reference->Signature, c.Signature);
      EXPECT_LT(LargestDifference(PairwiseDistances(cell.Polyhedron), PairwiseDistances(*match->Reference)), 1e-12);
      EXPECT_TRUE(FacesPointOutward(cell.Polyhedron));
    }
  EXPECT_EQ(interior, 1);
}

INSTANTIATE_TEST_SUITE_P(Fig21, ReferencePolyhedra,
  ::testing::Values(Case{ "tetrahedron.off", { 4, 0, 0 }, 4, 0.04 }, Case{ "triangular-prism.off", { 2, 3, 0 }, 6, 0.06 },
    Case{ "cube.off", { 0, 6, 0 }, 8, 0.06 }, Case{ "pentagonal-prism.off", { 0, 5, 2 }, 10, 0.06 },
    Case{ "dodecahedron.off", { 0, 0, 12 }, 20, 0.06 }, Case{ "polyhedron-2-2-2.off", { 2, 2, 2 }, 8, 0.04 },
    Case{ "polyhedron-1-3-3.off", { 1, 3, 3 }, 10, 0.04 }, Case{ "polyhedron-0-4-4.off", { 0, 4, 4 }, 12, 0.04 },
    Case{ "polyhedron-2-0-6.off", { 2, 0, 6 }, 12, 0.04 }, Case{ "polyhedron-0-3-6.off", { 0, 3, 6 }, 14, 0.04 },
    Case{ "polyhedron-0-2-8.off", { 0, 2, 8 }, 16, 0.04 }),
  [](const ::testing::TestParamInfo<Case>& info) { return TestNameOf(info.param.Surface); });

TEST(ReferencePolyhedronTable, ElevenTypesOneSignatureEach)
{
  const auto& table = dsm::ReferencePolyhedronTable();
  ASSERT_EQ(table.size(), 11u);
  std::set<std::array<int, 3>> signatures;
  for (const auto& p : table)
  {
    signatures.insert(p.Signature);
    EXPECT_EQ(p.OtherFaces, 0);
    EXPECT_EQ(3 * p.Signature[0] + 2 * p.Signature[1] + p.Signature[2], 12); // Euler, degree-3 corners
    Vec3 center = Vec3::Zero();
    for (const Vec3& x : p.Corners)
      center += x / double(p.Corners.size());
    EXPECT_LT(center.norm(), 1e-9);
    double shortest = 1e300, longest = 0;
    for (const auto& [edge, faces] : dsm::Adjacency(p).FacesOfEdge)
    {
      const double length = (p.Corners[edge.first] - p.Corners[edge.second]).norm();
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
    std::cout << "(" << p.Signature[0] << "," << p.Signature[1] << "," << p.Signature[2] << "): edges " << shortest
              << " - " << longest << std::endl;
    EXPECT_GT(shortest, 0.8);
    EXPECT_LT(longest, 1.2);
    EXPECT_TRUE(FacesPointOutward(p));
  }
  EXPECT_EQ(signatures.size(), 11u);
}

TEST(ReferencePolyhedronTable, CornerHandednessIsTheFaceCyclesNotThePositions)
{
  // On the eleven convex types the face cycles and the positions agree at every corner, for
  // every order of its edges; pushing a corner through the plane of its neighbours (a relaxed
  // polyhedron that is not convex there) flips the positions' answer, not the cycles'.
  for (const auto& p : dsm::ReferencePolyhedronTable())
  {
    const auto adjacency = dsm::Adjacency(p);
    for (int corner = 0; corner < int(p.Corners.size()); ++corner)
    {
      const std::vector<int> n(adjacency.Neighbors[corner].begin(), adjacency.Neighbors[corner].end());
      ASSERT_EQ(n.size(), 3u);
      auto byPositions = [&](const dsm::ReferencePolyhedron& q, const std::array<int, 3>& e) {
        const Vec3& c = q.Corners[corner];
        return (q.Corners[e[0]] - c).cross(q.Corners[e[1]] - c).dot(q.Corners[e[2]] - c) > 0;
      };
      dsm::ReferencePolyhedron dented = p;
      const Vec3 mean = (p.Corners[n[0]] + p.Corners[n[1]] + p.Corners[n[2]]) / 3;
      dented.Corners[corner] = mean - 0.5 * (p.Corners[corner] - mean);
      for (const std::array<int, 3>& ends : { std::array<int, 3>{ n[0], n[1], n[2] }, { n[0], n[2], n[1] }, { n[2], n[1], n[0] } })
      {
        EXPECT_EQ(dsm::CornerIsRightHanded(p, corner, ends), byPositions(p, ends));
        EXPECT_NE(byPositions(dented, ends), byPositions(p, ends));
        EXPECT_EQ(dsm::CornerIsRightHanded(dented, corner, ends), dsm::CornerIsRightHanded(p, corner, ends));
      }
    }
    EXPECT_THROW(dsm::CornerIsRightHanded(p, 0, { 0, 0, 0 }), dsm::InputError);
  }
}

TEST(ReferencePolyhedronTable, IsomorphismFindsRelabelledAndMirroredCells)
{
  std::mt19937 random(7);
  for (const auto& reference : dsm::ReferencePolyhedronTable())
    for (bool mirror : { false, true })
    {
      // Relabel the corners, rotate every cycle and shuffle the faces.
      std::vector<int> label(reference.Corners.size());
      std::iota(label.begin(), label.end(), 0);
      std::shuffle(label.begin(), label.end(), random);
      std::vector<std::vector<int>> faces;
      for (const auto& f : reference.Faces)
      {
        std::vector<int> g;
        for (int v : f)
          g.push_back(label[v]);
        std::rotate(g.begin(), g.begin() + random() % g.size(), g.end());
        if (mirror)
          std::reverse(g.begin(), g.end());
        faces.push_back(g);
      }
      std::shuffle(faces.begin(), faces.end(), random);
      const auto match = dsm::MatchReferencePolyhedron(faces);
      ASSERT_TRUE(match.has_value());
      EXPECT_EQ(match->Reference->Signature, reference.Signature);
      // Whatever the map, the cell's polyhedron is congruent to the type and oriented like the cell.
      const dsm::ReferencePolyhedron p = dsm::ReferencePolyhedronOf(faces, std::vector<Vec3>(label.size(), Vec3::Zero()));
      EXPECT_LT(LargestDifference(PairwiseDistances(p), PairwiseDistances(reference)), 1e-12);
      EXPECT_TRUE(FacesPointOutward(p));
    }
}

TEST(ReferencePolyhedronTable, CellsOutsideTheTableAreRelaxedFromThemselves)
{
  // A hexagonal prism has faces of degree 6: no tabulated type, relaxed instead.
  std::vector<std::vector<int>> faces{ { 5, 4, 3, 2, 1, 0 }, { 6, 7, 8, 9, 10, 11 } };
  std::vector<Vec3> initial;
  for (int k = 0; k < 6; ++k)
  {
    faces.push_back({ k, (k + 1) % 6, 6 + (k + 1) % 6, 6 + k });
    initial.push_back(Vec3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), -0.5));
  }
  for (int k = 0; k < 6; ++k)
    initial.push_back(initial[k] + Vec3(0, 0, 1));
  EXPECT_FALSE(dsm::MatchReferencePolyhedron(faces).has_value());
  const dsm::ReferencePolyhedron p = dsm::ReferencePolyhedronOf(faces, initial);
  EXPECT_EQ(p.OtherFaces, 2);
  EXPECT_TRUE(FacesPointOutward(p));
}

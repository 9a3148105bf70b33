// SPDX-License-Identifier: AGPL-3.0-or-later
// Domain preparation (paper section 4): surface checks, TetGen, feature graph, 4-RoSy field.
#include "TestSupport.h"

#include "dsm/AtomicWrite.h"
#include "dsm/CellRefinement.h"
#include "dsm/SurfaceCheck.h"
#include "dsm/SurfaceDistance.h"
#include "dsm/SurfaceIO.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <map>
#include <sstream>

#include <unistd.h>

using namespace dsmtest;
using dsm::SurfaceDefectType;
using dsm::Vec3;

namespace
{
dsm::SurfaceMesh Cube()
{
  return dsm::ReadOFF(DataPath("cube.off"));
}

const dsm::SurfaceDefect* Find(const dsm::SurfaceCheckReport& r, SurfaceDefectType type)
{
  for (const auto& d : r.Defects)
    if (d.Type == type)
      return &d;
  return nullptr;
}

// A surface that is a 2-manifold except where the test breaks it must fail PrepareDomain with
// a message naming the defect.
void ExpectRejected(dsm::SurfaceMesh mesh, const std::string& words)
{
  try
  {
    dsm::PrepareDomain(std::move(mesh), "test surface", {});
    ADD_FAILURE() << "accepted a surface with " << words;
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}
}

TEST(SurfaceCheck, ClosedCubeIsValid)
{
  const auto r = dsm::CheckSurface(Cube());
  EXPECT_TRUE(r.Ok()) << r.Describe();
  EXPECT_EQ(r.Components, 1);
  EXPECT_NEAR(r.SignedVolume, 1.0, 1e-12);
}

TEST(SurfaceCheck, OpenSurface)
{
  auto mesh = Cube();
  const auto removed = mesh.Triangles.back();
  mesh.Triangles.pop_back();
  const auto r = dsm::CheckSurface(mesh);
  const auto* d = Find(r, SurfaceDefectType::OpenBoundaryEdge);
  ASSERT_NE(d, nullptr) << r.Describe();
  for (int v : d->Vertices)
    EXPECT_NE(std::find(removed.begin(), removed.end(), v), removed.end());
  ExpectRejected(mesh, "open surface");
  // CGAL's open cube.
  ExpectRejected(dsm::ReadOFF(DataPath("external/cube-ouvert.off")), "open surface");
}

TEST(SurfaceCheck, NonManifoldEdge)
{
  auto mesh = Cube();
  const auto t = mesh.Triangles[0];
  mesh.Points.push_back(Vec3(0, 0, 2));
  mesh.Triangles.push_back({ t[0], t[1], int(mesh.Points.size()) - 1 });
  mesh.Triangles.push_back({ t[1], t[0], int(mesh.Points.size()) - 1 });
  const auto r = dsm::CheckSurface(mesh);
  const auto* d = Find(r, SurfaceDefectType::NonManifoldEdge);
  ASSERT_NE(d, nullptr) << r.Describe();
  EXPECT_EQ(d->Triangles.size(), 4u);
  ExpectRejected(mesh, "non-manifold edge");
}

TEST(SurfaceCheck, NonManifoldVertex)
{
  // Two tetrahedra touching at one vertex.
  dsm::SurfaceMesh mesh;
  mesh.Points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1) };
  mesh.Triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 }, { 0, 4, 5 }, { 0, 6, 4 }, { 0, 5, 6 }, { 4, 6, 5 } };
  const auto r = dsm::CheckSurface(mesh);
  const auto* d = Find(r, SurfaceDefectType::NonManifoldVertex);
  ASSERT_NE(d, nullptr) << r.Describe();
  EXPECT_EQ(d->Vertices, (std::vector<int>{ 0 }));
  ExpectRejected(mesh, "non-manifold vertex");
}

TEST(SurfaceCheck, InconsistentOrientation)
{
  auto mesh = Cube();
  std::swap(mesh.Triangles[5][1], mesh.Triangles[5][2]);
  const auto r = dsm::CheckSurface(mesh);
  const auto* d = Find(r, SurfaceDefectType::InconsistentOrientation);
  ASSERT_NE(d, nullptr) << r.Describe();
  EXPECT_NE(std::find(d->Triangles.begin(), d->Triangles.end(), 5), d->Triangles.end());
  ExpectRejected(mesh, "inconsistently oriented");
}

TEST(SurfaceCheck, InwardOrientationIsFlipped)
{
  auto mesh = Cube();
  for (auto& t : mesh.Triangles)
    std::swap(t[1], t[2]);
  EXPECT_LT(dsm::CheckSurface(mesh).SignedVolume, 0);
  dsm::RequireValidSurface(mesh, "inward cube");
  EXPECT_GT(dsm::CheckSurface(mesh).SignedVolume, 0);
}

TEST(SurfaceCheck, SelfIntersection)
{
  auto mesh = Cube();
  const auto second = Cube();
  const int offset = int(mesh.Points.size());
  for (const Vec3& p : second.Points)
    mesh.Points.push_back(p + Vec3(0.3, 0.2, 0.1));
  for (const auto& t : second.Triangles)
    mesh.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  const auto r = dsm::CheckSurface(mesh);
  const auto* d = Find(r, SurfaceDefectType::SelfIntersection);
  ASSERT_NE(d, nullptr) << r.Describe();
  ASSERT_EQ(d->Triangles.size(), 2u);
  EXPECT_NE(d->Triangles[0] < int(second.Triangles.size()), d->Triangles[1] < int(second.Triangles.size()));
  ExpectRejected(mesh, "self-intersecting");
}

TEST(SurfaceCheck, TwoComponentsAreValid)
{
  auto mesh = Cube();
  const auto second = Cube();
  const int offset = int(mesh.Points.size());
  for (const Vec3& p : second.Points)
    mesh.Points.push_back(p + Vec3(2, 0, 0));
  for (const auto& t : second.Triangles)
    mesh.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  const auto r = dsm::CheckSurface(mesh);
  EXPECT_TRUE(r.Ok()) << r.Describe();
  EXPECT_EQ(r.Components, 2);
}

TEST(SurfaceCheck, DegenerateTriangle)
{
  auto mesh = Cube();
  mesh.Triangles[3][2] = mesh.Triangles[3][1];
  const auto r = dsm::CheckSurface(mesh);
  const auto* d = Find(r, SurfaceDefectType::DegenerateTriangle);
  ASSERT_NE(d, nullptr) << r.Describe();
  EXPECT_EQ(d->Triangles, (std::vector<int>{ 3 }));
  ExpectRejected(mesh, "degenerate triangle");
}

TEST(SurfaceCheck, TolerancesFollowTheModelsSize)
{
  // The cube scaled by 1e-6 and by 1e6 is as valid as the unit cube (at 1e-6 every triangle used
  // to be "degenerate"); a collapsed triangle stays degenerate at either size.
  for (const double scale : { 1e-6, 1e6 })
  {
    auto mesh = Cube();
    for (Vec3& p : mesh.Points)
      p *= scale;
    const auto r = dsm::CheckSurface(mesh);
    EXPECT_TRUE(r.Ok()) << scale << ": " << r.Describe();
    EXPECT_NEAR(r.SignedVolume, std::pow(scale, 3), 1e-9 * std::pow(scale, 3));
    mesh.Points[mesh.Triangles[3][2]] = 0.5 * (mesh.Points[mesh.Triangles[3][0]] + mesh.Points[mesh.Triangles[3][1]]);
    EXPECT_NE(Find(dsm::CheckSurface(mesh), SurfaceDefectType::DegenerateTriangle), nullptr) << scale;
  }
}

TEST(SurfaceCheck, EmptySurface)
{
  std::istringstream in("OFF\n0 0 0\n");
  ExpectRejected(dsm::ReadOFF(in, "empty.off"), "empty surface");
}

TEST(SurfaceIO, NotAMeshFile)
{
  std::istringstream json(R"({"format": "dual-sheets"})");
  EXPECT_THROW(
    {
      try
      {
        dsm::ReadOFF(json, "config.json");
      }
      catch (const dsm::InputError& e)
      {
        EXPECT_NE(std::string(e.what()).find("not an OFF mesh"), std::string::npos) << e.what();
        throw;
      }
    },
    dsm::InputError);
  std::istringstream truncated("OFF\n3 1 0\n0 0 0\n1 0 0\n");
  try
  {
    dsm::ReadOFF(truncated, "truncated.off");
    ADD_FAILURE() << "accepted a truncated file";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("truncated.off:4: file ends after 2 of 3 vertices"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dsm::ReadOFF(DataPath("no-such-file.off")), dsm::InputError);
}

TEST(Tetrahedralize, KeepsTheSurfaceAndMeetsTheEdgeLength)
{
  const auto cube = Cube();
  const dsm::TetMesh coarse = dsm::Tetrahedralize(cube, { 0.2 });
  const dsm::TetMesh fine = dsm::Tetrahedralize(cube, { 0.05 });
  EXPECT_GT(fine.Points.size(), 4 * coarse.Points.size());
  EXPECT_NEAR(dsm::MeanEdgeLength(fine), 0.05, 0.03);
  for (int i = 0; i < fine.NumberOfSurfacePoints; ++i)
    EXPECT_EQ(fine.Points[i], cube.Points[i]);
  double volume = 0, area = 0;
  for (const auto& t : fine.Tets)
  {
    const Vec3& p = fine.Points[t[0]];
    const double v = (fine.Points[t[1]] - p).cross(fine.Points[t[2]] - p).dot(fine.Points[t[3]] - p) / 6;
    EXPECT_GT(v, 0);
    volume += v;
  }
  for (const auto& t : fine.BoundaryTriangles)
    area += 0.5 * (fine.Points[t[1]] - fine.Points[t[0]]).cross(fine.Points[t[2]] - fine.Points[t[0]]).norm();
  EXPECT_NEAR(volume, 1.0, 1e-9);
  EXPECT_NEAR(area, 6.0, 1e-9);
}

// A slab of the given thickness, [-0.5, 0.5]^2 x [-t/2, t/2], as 12 triangles (outward).
dsm::SurfaceMesh Slab(double thickness)
{
  dsm::SurfaceMesh slab;
  for (int k = 0; k < 8; ++k)
    slab.Points.push_back(Vec3(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, (k & 4 ? 0.5 : -0.5) * thickness));
  for (const auto& q : std::vector<std::array<int, 4>>{
         { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } })
  {
    slab.Triangles.push_back({ q[0], q[1], q[2] });
    slab.Triangles.push_back({ q[0], q[2], q[3] });
  }
  return slab;
}

TEST(SurfaceDistance, RayDistanceIsHowFarTheRayGoesInside)
{
  const dsm::SurfaceMesh slab = Slab(0.1);
  const dsm::SurfaceDistance distance(slab);
  const int top = distance.ClosestTriangle(Vec3(0.1, 0.2, 0.05));
  EXPECT_NEAR(distance.RayDistance(Vec3(0.1, 0.2, 0.05), Vec3(0, 0, -1), top), 0.1, 1e-12);
  EXPECT_NEAR(distance.RayDistance(Vec3(0.1, 0.2, 0.0), Vec3(1, 0, 0)), 0.4, 1e-12);
  EXPECT_TRUE(std::isinf(distance.RayDistance(Vec3(0.1, 0.2, 0.05), Vec3(0, 0, 1), top)));
}

// TetsAcrossWalls: the sizes at the surface points follow the material's thickness, and TetGen
// meets them: a slab 0.1 thick at tets of 0.2 gets tets of about a quarter of it instead of no
// point inside.
TEST(Tetrahedralize, ThinWallsGetTheTetsAcrossThemThatAreAskedFor)
{
  const double thickness = 0.1, edge = 0.2, across = 4;
  const dsm::SurfaceMesh slab = Slab(thickness);
  // On the slab's faces, thickness / across; inside its sides (1 across), the edge.
  const std::vector<double> sizes = dsm::WallTetSizes(slab, edge, across, 0.1);
  for (size_t i = 0; i < slab.Points.size(); ++i)
    EXPECT_NEAR(sizes[i], std::abs(slab.Points[i].z()) == 0.5 * thickness ? thickness / across : edge, 1e-12) << i;
  for (double size : dsm::WallTetSizes(Cube(), edge, across, 0.1)) // 1 thick: 0.25 > the edge
    EXPECT_EQ(size, edge);
  for (double size : dsm::WallTetSizes(slab, edge, across, 0.5)) // never below half the edge
    EXPECT_GE(size, 0.5 * edge);

  dsm::TetrahedralizeOptions uniform;
  uniform.TargetEdgeLength = edge;
  dsm::TetrahedralizeOptions graded = uniform;
  graded.TetsAcrossWalls = across;
  const dsm::TetMesh coarse = dsm::Tetrahedralize(slab, uniform), fine = dsm::Tetrahedralize(slab, graded);
  // Points strictly inside the slab (not on its faces): the layers across it.
  const auto inside = [&](const dsm::TetMesh& mesh) {
    return std::count_if(mesh.Points.begin(), mesh.Points.end(),
      [&](const Vec3& p) { return std::abs(p.z()) < 0.5 * thickness - 1e-9 && std::abs(p.x()) < 0.5 - 1e-9 && std::abs(p.y()) < 0.5 - 1e-9; });
  };
  // Measured: 0 and 3,277 points inside, mean edges 0.123 and 0.033.
  EXPECT_LT(inside(coarse), 10);
  EXPECT_GT(inside(fine), 1000);
  EXPECT_GT(dsm::MeanEdgeLength(coarse), thickness);
  EXPECT_LT(dsm::MeanEdgeLength(fine), 0.5 * thickness);
  EXPECT_GT(dsm::MeanEdgeLength(fine), 0.1 * thickness);
  for (int i = 0; i < fine.NumberOfSurfacePoints; ++i)
    EXPECT_EQ(fine.Points[i], slab.Points[i]);
  double volume = 0;
  for (const auto& t : fine.Tets)
  {
    const Vec3& p = fine.Points[t[0]];
    const double v = (fine.Points[t[1]] - p).cross(fine.Points[t[2]] - p).dot(fine.Points[t[3]] - p) / 6;
    EXPECT_GT(v, 0);
    volume += v;
  }
  EXPECT_NEAR(volume, thickness, 1e-9);

  // Nothing thin (the cube, 1 across at tets of 0.2): the same tets as without the option.
  dsm::TetrahedralizeOptions thick = uniform;
  thick.TetsAcrossWalls = across;
  EXPECT_EQ(dsm::Tetrahedralize(Cube(), thick).Tets, dsm::Tetrahedralize(Cube(), uniform).Tets);
  // The limit on tets counts the thin walls' smaller tets (the slab's 0.1 of volume needs 106
  // tets of 0.2, about 54,000 of 0.025): refused before TetGen runs, naming the option.
  uniform.MaximumTets = graded.MaximumTets = 10000;
  EXPECT_NO_THROW(dsm::Tetrahedralize(slab, uniform));
  try
  {
    dsm::Tetrahedralize(slab, graded);
    ADD_FAILURE() << "the sized slab passed a limit of 10,000 tets";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("with 4 tets across the thin walls needs about"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--tets-across-walls"), std::string::npos) << e.what();
  }
}

// Local refinement of the domain (dsm::RefineDomainAround): only around the place, conforming
// (every inner triangle shared by two tets), positively oriented, the volume and the boundary as
// they were.
TEST(Tetrahedralize, LocalRefinementSplitsTheTetsAroundAPlaceOnly)
{
  const dsm::TetMesh before = dsm::Tetrahedralize(Cube(), { 0.2 });
  dsm::TetMesh mesh = before;
  const Vec3 place(0.1, 0.2, -0.1);
  const double reach = 0.2;
  const int added = dsm::RefineDomainAround(mesh, { place }, reach);
  ASSERT_GT(added, 0);
  EXPECT_LT(added, int(before.Points.size()));
  ASSERT_EQ(mesh.Points.size(), before.Points.size() + size_t(added));
  for (size_t i = 0; i < before.Points.size(); ++i)
    ASSERT_EQ(mesh.Points[i], before.Points[i]);
  EXPECT_EQ(mesh.BoundaryTriangles, before.BoundaryTriangles);
  EXPECT_EQ(mesh.NumberOfSurfacePoints, before.NumberOfSurfacePoints);
  for (size_t i = before.Points.size(); i < mesh.Points.size(); ++i)
    EXPECT_LT((mesh.Points[i] - place).norm(), reach + 0.4) << "point " << i << " is far from the place";
  double volume = 0;
  std::map<std::array<int, 3>, int> uses;
  for (const auto& t : mesh.Tets)
  {
    const Vec3& p = mesh.Points[t[0]];
    const double v = (mesh.Points[t[1]] - p).cross(mesh.Points[t[2]] - p).dot(mesh.Points[t[3]] - p) / 6;
    EXPECT_GT(v, 0);
    volume += v;
    for (const auto& f : dsm::TetFaces)
      ++uses[dsm::SortedFace({ t[f[0]], t[f[1]], t[f[2]] })];
  }
  EXPECT_NEAR(volume, 1.0, 1e-9);
  std::set<std::array<int, 3>> boundary;
  for (const auto& t : mesh.BoundaryTriangles)
    boundary.insert(dsm::SortedFace(t));
  for (const auto& [face, count] : uses)
    EXPECT_EQ(count, boundary.count(face) ? 1 : 2);
  // Nothing near: nothing added.
  dsm::TetMesh untouched = before;
  EXPECT_EQ(dsm::RefineDomainAround(untouched, { Vec3(5, 5, 5) }, reach), 0);
  EXPECT_EQ(untouched.Tets, before.Tets);
}

TEST(FeatureGraph, CubeHasEightNodesAndTwelveArcs)
{
  const auto g = dsm::ExtractFeatureGraph(Cube(), 30);
  EXPECT_EQ(g.Nodes.size(), 8u);
  EXPECT_EQ(g.Arcs.size(), 12u);
  for (const auto& arc : g.Arcs)
  {
    EXPECT_EQ(arc.size(), 9u); // 8 edges along a cube edge
    EXPECT_GE(g.NodeOfVertex(arc.front()), 0);
    EXPECT_GE(g.NodeOfVertex(arc.back()), 0);
  }
}

TEST(FeatureGraph, SummaryOfTheCube)
{
  const auto cube = Cube();
  const dsm::FeatureSummary s = dsm::SummarizeFeatures(cube, dsm::ExtractFeatureGraph(cube, 30));
  EXPECT_EQ(s.Patches, 6);
  ASSERT_EQ(s.Nodes.size(), 8u);
  ASSERT_EQ(s.Arcs.size(), 12u);
  std::vector<int> sides(6, 0);
  for (const auto& arc : s.Arcs)
  {
    EXPECT_NEAR(arc.Length, 1.0, 1e-12);
    EXPECT_EQ(arc.Edges, 8);
    EXPECT_NEAR(arc.MinCreaseDegrees, 90, 1e-9); // convex
    EXPECT_NEAR(arc.MaxCreaseDegrees, 90, 1e-9);
    EXPECT_GE(arc.Nodes[0], 0);
    EXPECT_NE(arc.Nodes[0], arc.Nodes[1]);
    EXPECT_NE(arc.Patches[0], arc.Patches[1]);
    for (int p : arc.Patches)
      ++sides[size_t(p)];
  }
  EXPECT_EQ(sides, std::vector<int>(6, 4)); // each face is bounded by four arcs
  for (const auto& node : s.Nodes)
    EXPECT_EQ(node.Arcs.size(), 3u);
  // Every triangle of one face in one patch.
  for (size_t t = 0; t < cube.Triangles.size(); ++t)
    for (size_t u = 0; u < cube.Triangles.size(); ++u)
    {
      const auto normal = [&](size_t i) {
        const auto& tri = cube.Triangles[i];
        return (cube.Points[tri[1]] - cube.Points[tri[0]]).cross(cube.Points[tri[2]] - cube.Points[tri[0]]).normalized();
      };
      if (u > t && normal(t).dot(normal(u)) > 0.99)
        EXPECT_EQ(s.TrianglePatch[t], s.TrianglePatch[u]);
    }
  const std::string text = dsm::DescribeFeatures(s);
  EXPECT_NE(text.find("8 feature nodes, 12 feature arcs, 6 surface patches"), std::string::npos) << text;
}

TEST(FeatureGraph, SummarySaysWhereThePocketIsConcave)
{
  // Our pocket plate: the box's 12 edges and the pocket's 4 rim edges are convex, its 4 floor
  // and 4 corner edges concave; 6 box faces (the top one around the opening) and 5 pocket faces.
  const auto plate = dsm::ReadOFF(DataPath("pocket-plate.off"));
  const dsm::FeatureSummary s = dsm::SummarizeFeatures(plate, dsm::ExtractFeatureGraph(plate, 30));
  EXPECT_EQ(s.Patches, 11);
  ASSERT_EQ(s.Arcs.size(), 24u);
  int convex = 0, concave = 0;
  for (const auto& arc : s.Arcs)
  {
    convex += std::abs(arc.MeanCreaseDegrees - 90) < 1e-6 ? 1 : 0;
    concave += std::abs(arc.MeanCreaseDegrees + 90) < 1e-6 ? 1 : 0;
  }
  EXPECT_EQ(convex, 16);
  EXPECT_EQ(concave, 8);
}

// The patch IDs a user reads in dsm-layout --features (the input surface) are those the hex mesh's
// boundary sets get (the domain's boundary, where TetGen split triangles and the arcs' edges), and
// they do not depend on the order of the triangles.
TEST(FeatureGraph, PatchNumbersAreTheSameOnTheDomainsBoundaryAndInAnyTriangleOrder)
{
  const auto plate = dsm::ReadOFF(DataPath("pocket-plate.off"));
  const dsm::Domain d = dsm::PrepareDomain(plate, "pocket plate", { 30, 0.05 });
  const std::vector<int> onSurface = dsm::SurfacePatches(d.Surface, d.Features);
  const dsm::SurfaceMesh boundary{ d.Tets.Points, d.Tets.BoundaryTriangles };
  int added = 0;
  for (const auto& tri : boundary.Triangles)
    for (int v : tri)
      added += v >= int(plate.Points.size());
  ASSERT_GT(added, 0) << "TetGen put no points on the boundary: the test would not test the arcs' split edges";
  const std::vector<int> onBoundary = dsm::SurfacePatches(boundary, d.Features);
  EXPECT_EQ(*std::max_element(onBoundary.begin(), onBoundary.end()), 10);
  const dsm::SurfaceDistance distance(d.Surface);
  for (size_t t = 0; t < boundary.Triangles.size(); ++t)
  {
    const auto& tri = boundary.Triangles[t];
    const dsm::Vec3 centroid = (boundary.Points[size_t(tri[0])] + boundary.Points[size_t(tri[1])] + boundary.Points[size_t(tri[2])]) / 3;
    ASSERT_EQ(onBoundary[t], onSurface[size_t(distance.ClosestTriangle(centroid))]) << "domain boundary triangle " << t;
  }
  dsm::SurfaceMesh reversed = plate;
  std::reverse(reversed.Triangles.begin(), reversed.Triangles.end());
  std::vector<int> again = dsm::SurfacePatches(reversed, d.Features);
  std::reverse(again.begin(), again.end());
  EXPECT_EQ(again, onSurface);
}

TEST(FeatureGraph, CylinderRimsAreClosedLoops)
{
  const auto g = dsm::ExtractFeatureGraph(dsm::ReadOFF(DataPath("cylinder.off")), 30);
  EXPECT_TRUE(g.Nodes.empty());
  ASSERT_EQ(g.Arcs.size(), 2u);
  EXPECT_TRUE(g.IsClosedLoop(0));
  EXPECT_TRUE(g.IsClosedLoop(1));
  EXPECT_EQ(g.Arcs[0].size(), 49u);
}

TEST(FeatureGraph, Edits)
{
  const auto cube = Cube();
  const int mid = VertexAt("cube.off", Vec3(0.5, 0.5, 0));
  const int face = VertexAt("cube.off", Vec3(0.5, 0, 0));
  dsm::FeatureGraphEdits split;
  split.AddedNodes = { mid };
  const auto g = dsm::ExtractFeatureGraph(cube, 30, split);
  EXPECT_EQ(g.Nodes.size(), 9u);
  EXPECT_EQ(g.Arcs.size(), 13u);
  dsm::FeatureGraphEdits merged = split;
  merged.RemovedNodes = { mid };
  EXPECT_EQ(dsm::ExtractFeatureGraph(cube, 30, merged).Arcs.size(), 12u);
  dsm::FeatureGraphEdits isolated;
  isolated.IsolatedNodes = { face };
  const auto h = dsm::ExtractFeatureGraph(cube, 30, isolated);
  EXPECT_EQ(h.Nodes.size(), 9u);
  EXPECT_EQ(h.Arcs.size(), 12u);
  dsm::FeatureGraphEdits bad;
  bad.RemovedNodes = { VertexAt("cube.off", Vec3(0.5, 0.5, 0.5)) }; // three arcs
  EXPECT_THROW(dsm::ExtractFeatureGraph(cube, 30, bad), dsm::InputError);
  bad = {};
  bad.AddedArcEdges = { { face, VertexAt("cube.off", Vec3(-0.5, 0, 0)) } }; // not an edge
  EXPECT_THROW(dsm::ExtractFeatureGraph(cube, 30, bad), dsm::InputError);
  bad = {};
  bad.AddedNodes = { face }; // on no arc
  EXPECT_THROW(dsm::ExtractFeatureGraph(cube, 30, bad), dsm::InputError);
}

TEST(FeatureGraph, RemovedArcsGoWithTheNodesTheyLeaveBehind)
{
  // Fandisk's arc 11 ends in the middle of a face (node 7, one arc); removing it removes node 7,
  // and node 6 (arcs 2, 11, 12) is then between two arcs only: it goes, merging arcs 2 and 12.
  const auto fandisk = dsm::ReadOFF(DataPath("external/fandisk.off"));
  const auto before = dsm::ExtractFeatureGraph(fandisk, 30);
  ASSERT_EQ(before.Arcs.size(), 34u);
  dsm::FeatureGraphEdits edits;
  edits.RemovedArcs = { 11 };
  const auto after = dsm::ExtractFeatureGraph(fandisk, 30, edits);
  EXPECT_EQ(after.Nodes.size(), 22u);
  EXPECT_EQ(after.Arcs.size(), 32u);
  for (int v : before.Arcs[11])
    for (const auto& arc : after.Arcs)
      if (v != before.Arcs[11].front())
        EXPECT_EQ(std::count(arc.begin(), arc.end(), v), 0) << "vertex " << v << " of the removed arc is on an arc";
  // Through the configuration, and an ID past the arcs is an error that says how many there are.
  const dsm::SheetConfiguration c = dsm::ParseSheetConfiguration(
    R"({"format": "dual-sheets", "version": 1, "surface": "x.off", "feature_edits": {"removed_arcs": [11]},
        "sheets": [{"type": "plane", "origin": [0, 0, 0], "normal": [1, 0, 0]}]})", DataPath(""), "test");
  EXPECT_EQ(c.FeatureEdits.RemovedArcs, std::vector<int>{ 11 });
  EXPECT_NE(dsm::WriteSheetConfiguration(c, "").find("\"removed_arcs\""), std::string::npos);
  edits.RemovedArcs = { 34 };
  try
  {
    dsm::ExtractFeatureGraph(fandisk, 30, edits);
    ADD_FAILURE() << "no error";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("removed arc 34 is not an arc (0..33"), std::string::npos) << e.what();
  }
  // By one of its surface edges (the feature-graph tool's edit): the same graph; through the
  // configuration too; an edge on no arc is an error naming it.
  dsm::FeatureGraphEdits byEdge;
  byEdge.RemovedArcEdges = { { before.Arcs[11][3], before.Arcs[11][4] } };
  const auto same = dsm::ExtractFeatureGraph(fandisk, 30, byEdge);
  EXPECT_EQ(same.Nodes, after.Nodes);
  EXPECT_EQ(same.Arcs, after.Arcs);
  const dsm::SheetConfiguration e = dsm::ParseSheetConfiguration(
    R"({"format": "dual-sheets", "version": 1, "surface": "x.off", "feature_edits": {"removed_arc_edges": [[)" +
      std::to_string(before.Arcs[11][3]) + ", " + std::to_string(before.Arcs[11][4]) +
      R"(]]}, "sheets": [{"type": "plane", "origin": [0, 0, 0], "normal": [1, 0, 0]}]})",
    DataPath(""), "test");
  EXPECT_EQ(e.FeatureEdits.RemovedArcEdges, byEdge.RemovedArcEdges);
  const dsm::SheetConfiguration again =
    dsm::ParseSheetConfiguration(dsm::WriteSheetConfiguration(e, ""), DataPath(""), "written");
  EXPECT_EQ(again.FeatureEdits.RemovedArcEdges, byEdge.RemovedArcEdges);
  byEdge.RemovedArcEdges = { { before.Arcs[11][3], before.Arcs[11][5] } };
  try
  {
    dsm::ExtractFeatureGraph(fandisk, 30, byEdge);
    ADD_FAILURE() << "no error";
  }
  catch (const dsm::InputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("removed arc edge (" + std::to_string(before.Arcs[11][3])), std::string::npos)
      << error.what();
  }
}

TEST(FeatureGraph, Fandisk)
{
  // Counts checked by looking at Testing/Baselines/FandiskFeatures.png: at the default 30
  // degrees every crease is an arc, and the creases that fade out on smooth faces (the subtle
  // features of the paper's Fig. 9) end in degree-1 nodes.
  const auto fandisk = dsm::ReadOFF(DataPath("external/fandisk.off"));
  const auto g = dsm::ExtractFeatureGraph(fandisk, 30);
  std::cout << "fandisk: " << g.Nodes.size() << " nodes, " << g.Arcs.size() << " arcs" << std::endl;
  EXPECT_EQ(g.Nodes.size(), 24u);
  EXPECT_EQ(g.Arcs.size(), 34u);
  const dsm::Domain d = dsm::PrepareDomain(fandisk, "fandisk", { 30, 0 });
  std::cout << "fandisk tets: " << d.Tets.Points.size() << " points, " << d.Tets.Tets.size() << " tets" << std::endl;
  EXPECT_GT(d.Tets.Tets.size(), 10000u);
}

TEST(OrientationField, FollowsArcsAndIsSmooth)
{
  const auto cube = Cube();
  const auto g = dsm::ExtractFeatureGraph(cube, 30);
  const auto field = dsm::ComputeOrientationField(cube, g);
  // On a cube the smooth cross field aligned with the edges is the axis-aligned one.
  // Away from the corners (the field's singularities) it is axis aligned; next to them, within
  // a few degrees.
  int aligned = 0, checked = 0;
  for (size_t v = 0; v < cube.Points.size(); ++v)
  {
    if (g.NodeOfVertex(int(v)) >= 0)
      continue;
    const Vec3 d = field.Directions[v];
    EXPECT_NEAR(std::abs(d.dot(field.Normals[v])), 0, 1e-9);
    EXPECT_GT(d.cwiseAbs().maxCoeff(), std::cos(10 * M_PI / 180)) << "vertex " << v << " direction " << d.transpose();
    aligned += d.cwiseAbs().maxCoeff() > 0.999 ? 1 : 0;
    ++checked;
  }
  EXPECT_GT(aligned, 0.9 * checked);
  // The closest of the four directions.
  const int v = VertexAt("cube.off", Vec3(0, 0, 0.5));
  EXPECT_GT(field.ClosestDirection(v, Vec3(1, 0.2, 0)).dot(Vec3(1, 0, 0)), 0.99);
  EXPECT_GT(field.ClosestDirection(v, Vec3(-0.1, -1, 0)).dot(Vec3(0, -1, 0)), 0.99);
}

namespace
{
std::string ReadError(const std::function<void()>& read)
{
  try
  {
    read();
  }
  catch (const dsm::InputError& e)
  {
    return e.what();
  }
  return "no error";
}
}

TEST(SurfaceIO, HeadersAndPathsThatLieAreErrorsNotCrashes)
{
  // A header that claims 2e9 vertices threw bad_alloc (an abort) before reading any of them.
  std::istringstream huge("OFF\n2000000000 1 0\n0 0 0\n");
  EXPECT_NE(ReadError([&] { dsm::ReadOFF(huge, "huge.off"); }).find("file ends after 1 of 2000000000 vertices"),
    std::string::npos);
  std::istringstream tooMany("OFF\n3000000000 1 0\n");
  EXPECT_NE(ReadError([&] { dsm::ReadOFF(tooMany, "many.off"); }).find("more than 2^31"), std::string::npos);
  std::istringstream corners("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n");
  EXPECT_NE(ReadError([&] { dsm::ReadOFF(corners, "corners.off"); }).find("claims 2000000000 corners"),
    std::string::npos);
  // A folder, a loop of symbolic links, a missing file: each named as what it is.
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "dsm-surface-io-test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder / "a.off");
  std::filesystem::create_symlink(folder / "loop2.off", folder / "loop1.off");
  std::filesystem::create_symlink(folder / "loop1.off", folder / "loop2.off");
  EXPECT_NE(ReadError([&] { dsm::ReadOFF((folder / "a.off").string()); }).find("a folder, not a surface file"),
    std::string::npos);
  EXPECT_NE(ReadError([&] { dsm::ReadOFF((folder / "loop1.off").string()); }).find("a loop of symbolic links"),
    std::string::npos);
  EXPECT_NE(ReadError([&] { dsm::ReadOFF((folder / "none.off").string()); }).find("no such file"), std::string::npos);
  std::filesystem::remove_all(folder);
}

TEST(SurfaceIO, UnusedVerticesAreDroppedAndTheOthersKeepTheirOrder)
{
  dsm::SurfaceMesh mesh;
  for (int i = 0; i < 6; ++i)
    mesh.Points.push_back(dsm::Vec3(i, 0, 0));
  mesh.Triangles = { { 0, 1, 3 }, { 3, 1, 5 } }; // 2 and 4 unused, as interior tet points are
  const dsm::SurfaceMesh compact = dsm::WithoutUnusedVertices(mesh);
  ASSERT_EQ(compact.Points.size(), 4u);
  EXPECT_EQ(compact.Points[0], mesh.Points[0]);
  EXPECT_EQ(compact.Points[1], mesh.Points[1]);
  EXPECT_EQ(compact.Points[2], mesh.Points[3]);
  EXPECT_EQ(compact.Points[3], mesh.Points[5]);
  EXPECT_EQ(compact.Triangles[0], (std::array<int, 3>{ 0, 1, 2 }));
  EXPECT_EQ(compact.Triangles[1], (std::array<int, 3>{ 2, 1, 3 }));
}

TEST(AtomicWrite, AFailedWriteLeavesTheEarlierFileAndNoTemporaryOne)
{
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path() / ("dsm-atomic-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const std::string target = (folder / "design.json").string();
  auto put = [](const std::string& text) {
    return [text](const std::string& name) {
      std::ofstream(name) << text;
      return true;
    };
  };
  dsm::WriteAtomically(target, put("good"));
  auto contents = [&] {
    std::ifstream in(target);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(contents(), "good");
  // A writer that fails part-way (here: it throws after writing some of it), one that says it
  // failed, and one that writes nothing: each an error naming the file; the good file stays.
  EXPECT_THROW(dsm::WriteAtomically(target, [](const std::string& name) -> bool {
    std::ofstream(name) << "cut o";
    throw std::runtime_error("file-size limit");
  }), dsm::InputError);
  EXPECT_THROW(dsm::WriteAtomically(target, [](const std::string&) { return false; }), dsm::InputError);
  EXPECT_THROW(dsm::WriteAtomically(target, put("")), dsm::InputError);
  EXPECT_EQ(contents(), "good");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1); // no .part file left
  try
  {
    dsm::WriteAtomically((folder / "missing" / "x.json").string(), put("x"));
    ADD_FAILURE() << "wrote into a missing folder";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  dsm::WriteAtomically(target, put("better"));
  EXPECT_EQ(contents(), "better");
  fs::remove_all(folder);
}

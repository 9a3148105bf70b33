// SPDX-License-Identifier: AGPL-3.0-or-later
// One configuration per required condition (paper sections 4.1.1 and 4.1.2): the right type,
// the right IDs, a location within one tet size of the truth.
#include "TestSupport.h"

#include "dsm/SheetConfiguration.h"

#include <cmath>
#include <set>

using namespace dsmtest;
using dsm::DiagnosticType;
using dsm::Vec3;

namespace
{
const dsm::Diagnostic& Expect(const ChainRun& r, DiagnosticType type)
{
  const dsm::Diagnostic* d = r.First(type);
  if (!d)
  {
    ADD_FAILURE() << "no " << dsm::ToString(type) << " reported; got:\n" << dsm::Describe(r.Diagnostics);
    static const dsm::Diagnostic none{ type };
    return none;
  }
  return *d;
}

double TetSize(const ChainRun& r)
{
  return dsm::MeanEdgeLength(r.Domain.Tets);
}

std::vector<int> Sorted(std::vector<int> v)
{
  std::sort(v.begin(), v.end());
  return v;
}

int ArcThrough(const dsm::FeatureGraph& g, const dsm::SurfaceMesh& s, const Vec3& p)
{
  for (size_t a = 0; a < g.Arcs.size(); ++a)
    for (int v : g.Arcs[a])
      if ((s.Points[v] - p).norm() < 1e-9)
        return int(a);
  return -1;
}

// Surface edges of a closed loop through grid points of the cube face z = 0.5.
std::string LoopOnTopFace(const std::vector<std::array<double, 2>>& corners)
{
  std::string edges;
  for (size_t k = 0; k < corners.size(); ++k)
  {
    const auto& a = corners[k];
    const auto& b = corners[(k + 1) % corners.size()];
    const int steps = int(std::lround(std::max(std::abs(b[0] - a[0]), std::abs(b[1] - a[1])) * 8));
    for (int i = 0; i < steps; ++i)
    {
      const double t0 = double(i) / steps, t1 = double(i + 1) / steps;
      const int u = VertexAt("cube.off", Vec3(a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1]), 0.5));
      const int v = VertexAt("cube.off", Vec3(a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1]), 0.5));
      edges += (edges.empty() ? "" : ",") + std::string("[") + std::to_string(u) + "," + std::to_string(v) + "]";
    }
  }
  return edges;
}
}

TEST(Diagnostics, ValidConfigurationsReportNone)
{
  EXPECT_TRUE(RunConfiguration(Configuration("cube.off", CenterPlanes())).Diagnostics.empty());
}

TEST(Diagnostics, ASheetOnABoundaryFaceIsAWarningNamingIt)
{
  // The cube's three center planes and a fourth through its face x = 0.5.
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes() + "," + Plane(0.5, 0, 0, 1, 0, 0)));
  const auto on = std::find_if(r.Warnings.begin(), r.Warnings.end(),
    [](const dsm::Diagnostic& d) { return d.Type == DiagnosticType::SheetOnBoundary; });
  ASSERT_NE(on, r.Warnings.end()) << dsm::Describe(r.Warnings);
  EXPECT_EQ(on->Sheets, std::vector<int>{ 3 });
  EXPECT_LT((on->Location - Vec3(0.5, 0, 0)).norm(), 1e-9); // the face's middle
  EXPECT_NE(on->Message.find("(area 1)"), std::string::npos) << on->Message;
  // A warning, and the only one: the other planes cut the cube.
  EXPECT_EQ(std::count_if(r.Warnings.begin(), r.Warnings.end(),
              [](const dsm::Diagnostic& d) { return d.Type == DiagnosticType::SheetOnBoundary; }),
    1);
  EXPECT_TRUE(std::none_of(r.Diagnostics.begin(), r.Diagnostics.end(),
    [](const dsm::Diagnostic& d) { return d.Type == DiagnosticType::SheetOnBoundary; }));
  // A plane a tet edge inside is not on the boundary.
  const ChainRun inside = RunConfiguration(Configuration("cube.off", CenterPlanes() + "," + Plane(0.4, 0, 0, 1, 0, 0)));
  EXPECT_TRUE(std::none_of(inside.Warnings.begin(), inside.Warnings.end(),
    [](const dsm::Diagnostic& d) { return d.Type == DiagnosticType::SheetOnBoundary; }));
}

// Warnings before the long run: a plane 0.03 under the cube's top face leaves a layer thinner
// than two tets between it and the face (one warning for the four regions the center planes cut
// it into), and the top corners closer to it than a tet edge. The center planes alone warn of
// nothing.
TEST(Diagnostics, AThinLayerAndANodeNearASheetAreWarningsWithRemedies)
{
  const ChainRun clear = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  EXPECT_TRUE(clear.Warnings.empty()) << dsm::Describe(clear.Warnings);
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes() + "," + Plane(0, 0, 0.47, 0, 0, 1)));
  const double tet = TetSize(r);
  ASSERT_LT(0.03, 2 * tet);
  std::vector<const dsm::Diagnostic*> thin, near;
  for (const auto& d : r.Warnings)
  {
    if (d.Type == DiagnosticType::ThinRegion)
      thin.push_back(&d);
    if (d.Type == DiagnosticType::NodeNearSheet)
      near.push_back(&d);
  }
  ASSERT_EQ(thin.size(), 1u) << dsm::Describe(r.Warnings);
  EXPECT_EQ(thin[0]->Sheets, std::vector<int>{ 3 });
  EXPECT_GT(thin[0]->Location.z(), 0.47 - 1e-9);
  const std::string& m = thin[0]->Message;
  EXPECT_NE(m.find("the layer between sheet 3 and the boundary is 0.0"), std::string::npos) << m;
  EXPECT_NE(m.find("(4 regions between the sheets"), std::string::npos) << m;
  EXPECT_NE(m.find("move the sheet at least"), std::string::npos) << m;
  EXPECT_NE(m.find("or use a tet edge of"), std::string::npos) << m;
  // The features in the layer: the four top corners, the top face's four edges and the vertical
  // edges' top ends; no arc of the bottom face.
  const auto z = [&](int vertex) { return r.Domain.Surface.Points[size_t(vertex)].z(); };
  ASSERT_EQ(thin[0]->Nodes.size(), 4u) << m;
  for (int n : thin[0]->Nodes)
    EXPECT_NEAR(z(r.Domain.Features.Nodes[size_t(n)]), 0.5, 1e-9);
  EXPECT_EQ(thin[0]->Arcs.size(), 8u) << m;
  for (int a : thin[0]->Arcs)
  {
    const auto& arc = r.Domain.Features.Arcs[size_t(a)];
    EXPECT_GT(std::max(z(arc.front()), z(arc.back())), 0.47) << "arc " << a;
  }
  EXPECT_NE(m.find("the feature arcs and nodes named lie in the layer"), std::string::npos) << m;
  // The four top corners, each 0.03 from the plane.
  std::set<Vec3, bool (*)(const Vec3&, const Vec3&)> corners(
    [](const Vec3& a, const Vec3& b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); });
  for (const auto* d : near)
  {
    EXPECT_EQ(d->Sheets, std::vector<int>{ 3 });
    ASSERT_EQ(d->Nodes.size(), 1u);
    EXPECT_NEAR(d->Location.z(), 0.5, 1e-9);
    EXPECT_NE(d->Message.find("is 0.03 from sheet 3"), std::string::npos) << d->Message;
    corners.insert(d->Location);
  }
  EXPECT_EQ(near.size(), 4u) << dsm::Describe(r.Warnings);
  EXPECT_EQ(corners.size(), 4u);
  // Warnings, not violations: the configuration stays valid.
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
}

// A cylinder sheet a little larger than the cube's half width cuts out through its side faces:
// one cause, many violations. It comes first, named as the probable cause, and the others that
// name it are marked; the codes are spelled out as the sheets a region lies in front of and behind.
// (The names are checked through dsm-layout: this harness gives the checks none.)
TEST(Diagnostics, OneSheetInMostViolationsIsNamedAsTheirProbableCause)
{
  const std::string big = R"({"type": "cylinder", "name": "big", "center": [0,0,0], "axis": [0,0,1], "radius": 0.55})";
  const ChainRun r = RunConfiguration(Configuration("cube.off", Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, 0, 1, 0) +
    "," + Plane(0, 0, -0.2, 0, 0, 1) + "," + Plane(0, 0, 0.2, 0, 0, 1) + "," + big));
  ASSERT_GE(r.Diagnostics.size(), 6u);
  size_t naming = 0;
  for (const auto& d : r.Diagnostics)
    naming += std::count(d.Sheets.begin(), d.Sheets.end(), 4) ? 1 : 0;
  ASSERT_GE(2 * naming, r.Diagnostics.size());
  const std::string first = r.Diagnostics[0].Message;
  EXPECT_NE(first.find("; probable cause: sheet 4, in " + std::to_string(naming) + " of " +
              std::to_string(r.Diagnostics.size()) + " violations"),
    std::string::npos)
    << first;
  for (size_t i = 0; i < r.Diagnostics.size(); ++i)
  {
    const auto& d = r.Diagnostics[i];
    const bool names = std::count(d.Sheets.begin(), d.Sheets.end(), 4) > 0;
    EXPECT_EQ(i < naming, names) << "the violations naming the cause come first: " << d.Message;
    EXPECT_EQ(d.Cause, names ? 4 : -1);
    if (i > 0 && names)
      EXPECT_NE(d.Message.find("; with the probable cause, sheet 4"), std::string::npos) << d.Message;
  }
  const auto c3 = std::find_if(r.Diagnostics.begin(), r.Diagnostics.end(),
    [](const dsm::Diagnostic& d) { return d.Type == DiagnosticType::C3; });
  ASSERT_NE(c3, r.Diagnostics.end());
  EXPECT_NE(c3->Message.find(" = front of "), std::string::npos) << c3->Message;
  // One violation (C1 of two planes) has no probable cause.
  const double a = 10 * M_PI / 180;
  const ChainRun one = RunConfiguration(Configuration("cube.off",
    Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, std::cos(a), std::sin(a), 0) + "," + Plane(0, 0, 0, 0, 0, 1)));
  for (const auto& d : one.Diagnostics)
    EXPECT_EQ(d.Cause, -1) << d.Message;
}

TEST(Diagnostics, C1AcuteAngle)
{
  const double a = 10 * M_PI / 180;
  const ChainRun r = RunConfiguration(Configuration("cube.off",
    Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, std::cos(a), std::sin(a), 0) + "," + Plane(0, 0, 0, 0, 0, 1)));
  const auto& d = Expect(r, DiagnosticType::C1);
  EXPECT_EQ(d.Sheets, (std::vector<int>{ 0, 1 }));
  // The two planes meet on the z axis.
  EXPECT_LT(std::hypot(d.Location[0], d.Location[1]), TetSize(r));
  // The suggestion turns the later plane about that axis to meet the first at 90 degrees, in its
  // place; so replaced, the design passes.
  ASSERT_EQ(d.ReplacesSheet, 1) << d.Message;
  const dsm::SheetSpec turned = dsm::ParseSheetSpec(d.SuggestedSheet, 1);
  EXPECT_EQ(turned.Type, "plane");
  EXPECT_EQ(turned.Id, 1);
  EXPECT_NEAR(turned.Normal.dot(Vec3(1, 0, 0)), 0, 0.02) << d.SuggestedSheet;
  EXPECT_NEAR(turned.Normal.z(), 0, 0.02) << d.SuggestedSheet;
  EXPECT_NE(d.Message.find("; suggested sheet, in place of sheet 1: {"), std::string::npos) << d.Message;
  const ChainRun fixed = RunConfiguration(Configuration("cube.off",
    Plane(0, 0, 0, 1, 0, 0) + "," + d.SuggestedSheet + "," + Plane(0, 0, 0, 0, 0, 1)));
  EXPECT_TRUE(fixed.Diagnostics.empty()) << dsm::Describe(fixed.Diagnostics);

  // A plane nearly tangent to a cylinder (x = 0.29 on r = 0.3: 15 degrees): the plane is the one
  // turned, though it comes first; a curved sheet is not replaced by a plane.
  const std::string cylinder = R"({"type": "cylinder", "center": [0, 0, 0], "axis": [0, 0, 1], "radius": 0.3})";
  const ChainRun curved = RunConfiguration(Configuration("cube.off", Plane(0.29, 0, 0, 1, 0, 0) + "," + cylinder + "," +
    Plane(0, 0, 0, 0, 0, 1)));
  const auto& c1 = Expect(curved, DiagnosticType::C1);
  EXPECT_EQ(c1.ReplacesSheet, 0) << c1.Message;
  EXPECT_NE(c1.Message.find("in place of sheet 0: {"), std::string::npos) << c1.Message;
}

TEST(Diagnostics, C1ThresholdIsAProperty)
{
  const double a = 10 * M_PI / 180;
  const ChainRun r = RunConfiguration(Configuration("cube.off",
    Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, std::cos(a), std::sin(a), 0) + "," + Plane(0, 0, 0, 0, 0, 1),
    R"("thresholds": {"min_angle": 5},)"));
  EXPECT_FALSE(r.Has(DiagnosticType::C1)) << dsm::Describe(r.Diagnostics);
}

TEST(Diagnostics, C2FourSheetsAtOnePoint)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes() + "," + Plane(0, 0, 0, 1, 1, 0)));
  const auto& d = Expect(r, DiagnosticType::C2);
  EXPECT_EQ(Sorted(d.Sheets), (std::vector<int>{ 0, 1, 2, 3 }));
  EXPECT_LT(d.Location.norm(), TetSize(r));
}

TEST(Diagnostics, C3RegionCutOffByOneSheet)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off",
    CenterPlanes() + R"(, {"type": "sphere", "id": 7, "center": [0.5, 0.25, 0.25], "radius": 0.15})"));
  const auto& d = Expect(r, DiagnosticType::C3);
  EXPECT_EQ(d.Sheets, (std::vector<int>{ 7 }));
  EXPECT_LT((d.Location - Vec3(0.5, 0.25, 0.25)).norm(), 0.15 + TetSize(r));
  EXPECT_EQ(r.Diagnostics.size(), 1u) << dsm::Describe(r.Diagnostics);
}

// A slab between two planes far thinner than a tet holds no tet vertex; it is still one region
// per code (joined through the tet faces it crosses), so there is no C3, and two layout hexes.
TEST(Diagnostics, NoC3ForARegionThinnerThanATet)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off",
    Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0.01, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, 0, 1, 0) + "," +
      Plane(0, 0, 0, 0, 0, 1),
    R"("target_edge_length": 0.1, "thresholds": {"c2_distance": 0.001},)"));
  ASSERT_GT(TetSize(r), 5 * 0.01);
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(r.Layout.Hexes.size(), 2u);
  EXPECT_EQ(r.Layout.Points.size(), 12u);
  EXPECT_TRUE(r.Report.Valid()) << r.Report.Describe();
}

TEST(Diagnostics, C4SameTripletTwice)
{
  // The foundation issue's case: cylinder sheet + x = 0 + one cross plane, without y = 0.
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    R"({"type": "cylinder", "center": [0,0,0], "axis": [0,0,1], "radius": 0.25},)" + Plane(0, 0, 0, 1, 0, 0) + "," +
      Plane(0, 0, 0, 0, 0, 1)));
  const auto& d = Expect(r, DiagnosticType::C4);
  EXPECT_EQ(Sorted(d.Sheets), (std::vector<int>{ 0, 1, 2 }));
  const double toTruth = std::min((d.Location - Vec3(0, 0.25, 0)).norm(), (d.Location - Vec3(0, -0.25, 0)).norm());
  EXPECT_LT(toTruth, TetSize(r));
  EXPECT_NE(d.Message.find("2 locations"), std::string::npos) << d.Message;
}

TEST(Diagnostics, C4FixedByTheSeparatingSheet)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    R"({"type": "cylinder", "center": [0,0,0], "axis": [0,0,1], "radius": 0.25},)" + Plane(0, 0, 0, 1, 0, 0) + "," +
      Plane(0, 0, 0, 0, 0, 1) + "," + Plane(0, 0, 0, 0, 1, 0)));
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  EXPECT_TRUE(r.Report.Valid()) << r.Report.Describe();
}

TEST(Diagnostics, D1TwoNodesInOneBoundaryDualFace)
{
  const int extra = VertexAt("cube.off", Vec3(0.5, 0.25, 0.25));
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes(),
    R"("feature_edits": {"isolated_nodes": [)" + std::to_string(extra) + "]},"));
  const auto& d = Expect(r, DiagnosticType::D1);
  const auto& g = r.Domain.Features;
  const int corner = g.NodeOfVertex(VertexAt("cube.off", Vec3(0.5, 0.5, 0.5)));
  EXPECT_EQ(Sorted(d.Nodes), Sorted({ corner, g.NodeOfVertex(extra) }));
  EXPECT_GT(d.Location.minCoeff(), -TetSize(r)); // in the (+,+,+) boundary dual face
  EXPECT_EQ(r.Diagnostics.size(), 1u) << dsm::Describe(r.Diagnostics);
}

TEST(Diagnostics, D2TwoArcsThroughOneBoundaryDualEdge)
{
  // A closed feature loop on the top face that sheet x = 0 crosses where it also crosses the
  // cube edge (y, z) = (0.5, 0.5).
  const std::string loop = LoopOnTopFace({ { -0.125, 0.125 }, { 0.125, 0.125 }, { 0.125, 0.375 }, { -0.125, 0.375 } });
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes(),
    R"("feature_edits": {"arc_edges": [)" + loop + "]},"));
  const auto& g = r.Domain.Features;
  const int loopArc = ArcThrough(g, r.Domain.Surface, Vec3(-0.125, 0.125, 0.5));
  const int edgeArc = ArcThrough(g, r.Domain.Surface, Vec3(0, 0.5, 0.5));
  ASSERT_GE(loopArc, 0);
  ASSERT_GE(edgeArc, 0);
  ASSERT_TRUE(g.IsClosedLoop(loopArc));
  const dsm::Diagnostic* found = nullptr;
  for (const auto& d : r.Diagnostics)
    if (d.Type == DiagnosticType::D2 && Sorted(d.Arcs) == Sorted({ loopArc, edgeArc }))
      found = &d;
  ASSERT_NE(found, nullptr) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(found->Sheets, (std::vector<int>{ 0 }));
  EXPECT_LT(std::abs(found->Location[0]), TetSize(r));
  EXPECT_LT(std::abs(found->Location[2] - 0.5), TetSize(r));
  EXPECT_GT(found->Location[1], 0.0);
}

TEST(Diagnostics, D3ArcRunsThroughAFaceWithANode)
{
  // x = 0 and x = 0.25 cross the cube edge (y, z) = (0.5, 0.5): it runs through the boundary
  // dual face between them, which also holds an isolated node.
  const int extra = VertexAt("cube.off", Vec3(0.125, 0.5, 0.25));
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes() + "," + Plane(0.25, 0, 0, 1, 0, 0),
    R"("feature_edits": {"isolated_nodes": [)" + std::to_string(extra) + "]},"));
  const auto& d = Expect(r, DiagnosticType::D3);
  const auto& g = r.Domain.Features;
  EXPECT_EQ(d.Arcs, (std::vector<int>{ ArcThrough(g, r.Domain.Surface, Vec3(0.125, 0.5, 0.5)) }));
  EXPECT_EQ(d.Nodes, (std::vector<int>{ g.NodeOfVertex(extra) }));
  EXPECT_LT((d.Location - Vec3(0.125, 0.5, 0.5)).norm(), 0.125 + TetSize(r));
  EXPECT_EQ(r.Diagnostics.size(), 1u) << dsm::Describe(r.Diagnostics);
}

TEST(Diagnostics, D4ArcCrossedByNoSheet)
{
  const std::string loop = LoopOnTopFace({ { 0.125, 0.125 }, { 0.375, 0.125 }, { 0.375, 0.375 }, { 0.125, 0.375 } });
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes(),
    R"("feature_edits": {"arc_edges": [)" + loop + "]},"));
  const auto& d = Expect(r, DiagnosticType::D4);
  const int loopArc = ArcThrough(r.Domain.Features, r.Domain.Surface, Vec3(0.125, 0.125, 0.5));
  EXPECT_EQ(d.Arcs, (std::vector<int>{ loopArc }));
  EXPECT_LT(std::abs(d.Location[2] - 0.5), 1e-9);
  EXPECT_LT((d.Location - Vec3(0.25, 0.25, 0.5)).lpNorm<Eigen::Infinity>(), 0.125 + 1e-9);
  EXPECT_EQ(r.Diagnostics.size(), 1u) << dsm::Describe(r.Diagnostics);
}

// Suggested sheets: with the planes x = 0 and y = 0 only, the cube's four vertical edges are
// crossed by no sheet (D4; and so C3, D1, D2 too); the plane each D4 suggests (across its arc's
// middle, along the arc) is z = 0, and added, the configuration passes. A D1's plane separates
// its two nodes.
TEST(Diagnostics, SuggestedSheetsRemoveTheirViolations)
{
  const std::string two = Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, 0, 1, 0);
  const ChainRun r = RunConfiguration(Configuration("cube.off", two));
  std::vector<const dsm::Diagnostic*> d4;
  for (const auto& d : r.Diagnostics)
    if (d.Type == DiagnosticType::D4)
      d4.push_back(&d);
  ASSERT_EQ(d4.size(), 4u) << dsm::Describe(r.Diagnostics);
  for (const dsm::Diagnostic* p : d4)
  {
    const dsm::Diagnostic& d = *p;
    const dsm::SheetSpec plane = dsm::ParseSheetSpec(d.SuggestedSheet, 2);
    EXPECT_EQ(plane.Type, "plane");
    EXPECT_EQ(plane.Id, 2);
    EXPECT_NEAR(std::abs(plane.Normal.z()), 1, 1e-9) << d.SuggestedSheet;
    EXPECT_NEAR(plane.Origin.z(), 0, 1e-9) << d.SuggestedSheet;
    EXPECT_NE(d.Message.find("; suggested sheet: {"), std::string::npos) << d.Message;
  }
  const ChainRun fixed = RunConfiguration(Configuration("cube.off", two + "," + d4[0]->SuggestedSheet));
  EXPECT_TRUE(fixed.Diagnostics.empty()) << dsm::Describe(fixed.Diagnostics);
  EXPECT_FALSE(fixed.Layout.Hexes.empty());

  const int extra = VertexAt("cube.off", Vec3(0.5, 0.25, 0.25));
  const ChainRun d1 = RunConfiguration(Configuration("cube.off", CenterPlanes(),
    R"("feature_edits": {"isolated_nodes": [)" + std::to_string(extra) + "]},"));
  const auto& d = Expect(d1, DiagnosticType::D1);
  const dsm::SheetSpec plane = dsm::ParseSheetSpec(d.SuggestedSheet, 3);
  const auto side = [&](int node) {
    return plane.Normal.dot(d1.Domain.Surface.Points[size_t(d1.Domain.Features.Nodes[size_t(node)])] - plane.Origin);
  };
  ASSERT_EQ(d.Nodes.size(), 2u);
  EXPECT_LT(side(d.Nodes[0]) * side(d.Nodes[1]), 0) << d.SuggestedSheet;
}

// A fourth plane crosses the cube edge (y, z) = (0.5, 0.5) at x = 0.125, at 30 degrees to it, and
// meets x = 0 on the top face 0.07 from the edge: the edge runs straight along two sides of the
// boundary layout quad where the two meet.
std::string PlaneAlongTheTopEdge()
{
  return CenterPlanes() + "," + Plane(0.125, 0.5, 0, 0.5, -std::sqrt(0.75), 0);
}

TEST(Diagnostics, D5ArcAlongTwoSidesOfABoundaryQuad)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", PlaneAlongTheTopEdge()));
  const auto& d = Expect(r, DiagnosticType::D5);
  const int edge = ArcThrough(r.Domain.Features, r.Domain.Surface, Vec3(0, 0.5, 0.5));
  ASSERT_GE(edge, 0);
  const dsm::Diagnostic* top = nullptr;
  for (const auto& v : r.Diagnostics)
  {
    // The same flat hex seen from its edge on the face y = 0.5: two of its faces lie there (D6).
    if (v.Type == DiagnosticType::D6)
    {
      EXPECT_NE(v.Message.find("turns at most 0.0 degrees"), std::string::npos) << v.Message;
      EXPECT_NEAR(v.Location[1], 0.5, 1e-9) << v.Message;
      continue;
    }
    EXPECT_EQ(v.Type, DiagnosticType::D5) << v.Message;
    if (v.Arcs == std::vector<int>{ edge })
      top = &v;
  }
  ASSERT_NE(top, nullptr) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(top->Sheets, (std::vector<int>{ 0, 3 }));
  // Between the two crossings, (0, 0.5, 0.5) and (0.125, 0.5, 0.5).
  EXPECT_LT((top->Location - Vec3(0.0625, 0.5, 0.5)).norm(), TetSize(r));
  EXPECT_NE(d.Message.find("180.0 degrees"), std::string::npos) << d.Message;
}

TEST(Diagnostics, D5FollowsTheMinimumAngle)
{
  // The same corner is flat (the edge does not turn): only a minimum angle of 0 lets it through.
  const ChainRun r = RunConfiguration(
    Configuration("cube.off", PlaneAlongTheTopEdge(), R"("thresholds": {"min_angle": 0},)"));
  EXPECT_FALSE(r.Has(DiagnosticType::D5)) << dsm::Describe(r.Diagnostics);
}

TEST(Diagnostics, D5WarnsWhereTheArcTurnsALittle)
{
  // The cylinder's top rim (48 segments, vertices every 7.5 degrees from 0) crosses x = 0.02 at
  // 87.7 degrees and a vertical plane at 101 degrees, at 30 degrees to the rim; the two meet 0.05
  // inside the rim. The rim turns 15 degrees between (at 90 and 97.5): the corner is 165
  // degrees, a limit on quality, not a violation.
  const double a = 101 * M_PI / 180;
  const Vec3 rim(0.5 * std::cos(a), 0.5 * std::sin(a), 0.5);
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    Plane(0.02, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, 0, 1, 0) + "," + Plane(0, 0, 0, 0, 0, 1) + "," +
      Plane(rim[0], rim[1], 0, -0.3256, -0.9455, 0)));
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  const int top = ArcThrough(r.Domain.Features, r.Domain.Surface, Vec3(0, 0.5, 0.5));
  const dsm::Diagnostic* found = nullptr;
  for (const auto& w : r.Warnings)
    if (w.Type == DiagnosticType::D5 && w.Arcs == std::vector<int>{ top })
      found = &w;
  ASSERT_NE(found, nullptr) << dsm::Describe(r.Warnings);
  EXPECT_TRUE(found->Warning);
  EXPECT_EQ(found->Sheets, (std::vector<int>{ 0, 3 }));
  EXPECT_NE(found->Message.find("the arc turns 15.0"), std::string::npos) << found->Message;
  EXPECT_NE(found->Message.find("about 0.259 at best"), std::string::npos) << found->Message; // sin 15
  EXPECT_LT((found->Location - Vec3(0.5 * std::cos(94.35 * M_PI / 180), 0.5, 0.5)).norm(), TetSize(r));
}

TEST(Diagnostics, C4TwoSheetsMeetingTheBoundaryTwice)
{
  // A sphere sheet poking through the face x = 0.5 (a disk of radius 0.123 there) and the plane
  // z = -0.1 across that disk: they meet the face at two points that no sheet separates (random
  // cube seed 899, whose refinement found a boundary dual face of 2 sides).
  const ChainRun r = RunConfiguration(Configuration("cube.off", Plane(0, 0, 0, 1, 0, 0) + "," +
      Plane(0, 0.3, 0, 0, 1, 0) + "," + Plane(0, 0, -0.1, 0, 0, 1) + "," +
      R"({"type": "sphere", "center": [0.13, 0.02, 0.01], "radius": 0.39})"));
  const dsm::Diagnostic* found = nullptr;
  for (const auto& d : r.Diagnostics)
    if (d.Type == DiagnosticType::C4 && d.Message.find("the same two sheets meet the boundary at 2 locations") != std::string::npos)
      found = &d;
  ASSERT_NE(found, nullptr) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(found->Sheets, (std::vector<int>{ 2, 3 }));
  const double dy = std::sqrt(0.39 * 0.39 - 0.37 * 0.37 - 0.11 * 0.11);
  const double error = std::min((found->Location - Vec3(0.5, 0.02 + dy, -0.1)).norm(), (found->Location - Vec3(0.5, 0.02 - dy, -0.1)).norm());
  EXPECT_LT(error, TetSize(r)) << found->Message;
  // A plane y = 0.02 between the two points separates them.
  const ChainRun separated = RunConfiguration(Configuration("cube.off", Plane(0, 0, 0, 1, 0, 0) + "," +
      Plane(0, 0.02, 0, 0, 1, 0) + "," + Plane(0, 0, -0.1, 0, 0, 1) + "," +
      R"({"type": "sphere", "center": [0.13, 0.02, 0.01], "radius": 0.39})"));
  for (const auto& d : separated.Diagnostics)
    EXPECT_EQ(d.Message.find("meet the boundary at 2 locations"), std::string::npos) << d.Message;
}

// C3 on the boundary: the sphere of C4TwoSheetsMeetingTheBoundaryTwice pokes through the face
// x = 0.5 in a disk of radius 0.123 that no other sheet crosses (random cube seed 6472: refused
// after 4.5 minutes of refinement, "dual face ---+ is not a disk"). The check names the sphere
// and the curve; its suggested plane crosses the cap (what is left is the C4 of two sheets
// meeting the boundary twice, which one more plane resolves). With two planes across the cap
// nothing is reported.
TEST(Diagnostics, C3ASheetMeetingTheBoundaryInACurveNoSheetCrosses)
{
  const std::string sphere = R"({"type": "sphere", "center": [0.13, 0.02, 0.01], "radius": 0.39})";
  const std::string sheets = Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, -0.2, 0, 0, 1, 0) + "," +
    Plane(0, 0, 0.2, 0, 0, 1) + "," + sphere;
  const ChainRun r = RunConfiguration(Configuration("cube.off", sheets));
  const auto closed = [](const ChainRun& run) {
    std::vector<const dsm::Diagnostic*> found;
    for (const auto& d : run.Diagnostics)
      if (d.Type == DiagnosticType::C3 && d.Message.find("closed curve that no other sheet crosses") != std::string::npos)
        found.push_back(&d);
    return found;
  };
  const auto found = closed(r);
  ASSERT_EQ(found.size(), 1u) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(r.Diagnostics.size(), 1u) << dsm::Describe(r.Diagnostics);
  const dsm::Diagnostic& d = *found[0];
  EXPECT_EQ(d.Sheets, (std::vector<int>{ 3 }));
  const double radius = std::sqrt(0.39 * 0.39 - 0.37 * 0.37); // of the cap's rim on x = 0.5
  EXPECT_NEAR(d.Location.x(), 0.5, 1e-9) << d.Message;
  EXPECT_NEAR((d.Location - Vec3(0.5, 0.02, 0.01)).norm(), radius, TetSize(r)) << d.Message;
  ASSERT_FALSE(d.SuggestedSheet.empty()) << d.Message;
  const ChainRun fixed = RunConfiguration(Configuration("cube.off", sheets + "," + d.SuggestedSheet));
  EXPECT_TRUE(closed(fixed).empty()) << dsm::Describe(fixed.Diagnostics);
  EXPECT_EQ(fixed.First(DiagnosticType::C3), nullptr) << dsm::Describe(fixed.Diagnostics);
  const ChainRun crossed = RunConfiguration(Configuration("cube.off", Plane(0, 0, 0, 1, 0, 0) + "," +
      Plane(0, 0.02, 0, 0, 1, 0) + "," + Plane(0, 0, 0.01, 0, 0, 1) + "," + sphere));
  EXPECT_TRUE(crossed.Diagnostics.empty()) << dsm::Describe(crossed.Diagnostics);
}

TEST(Diagnostics, D6HexCornersWithThreeFacesOnASmoothBoundary)
{
  // Three planes through the sphere's center: one layout hex whose eight corners each have
  // three faces on the sphere. The offset sheet gives every corner hexes of its own.
  const ChainRun r = RunConfiguration(Configuration("sphere.off", CenterPlanes()));
  ASSERT_EQ(r.Diagnostics.size(), 8u) << dsm::Describe(r.Diagnostics);
  std::set<std::array<bool, 3>> octants;
  for (const auto& d : r.Diagnostics)
  {
    EXPECT_EQ(d.Type, DiagnosticType::D6) << d.Message;
    EXPECT_EQ(d.Sheets, (std::vector<int>{ 0, 1, 2 })) << d.Message;
    EXPECT_NE(d.Message.find("three faces on a smooth part of the boundary"), std::string::npos) << d.Message;
    EXPECT_GT(d.Location.norm(), 0.1) << d.Message; // its boundary part's centroid, not the center
    octants.insert({ d.Location[0] > 0, d.Location[1] > 0, d.Location[2] > 0 });
  }
  EXPECT_EQ(octants.size(), 8u);
  const ChainRun offset = RunConfiguration(Configuration("sphere.off",
    R"({"type": "offset", "distance": 0.15},)" + CenterPlanes(), R"("target_edge_length": 0.05,)"));
  EXPECT_TRUE(offset.Diagnostics.empty()) << dsm::Describe(offset.Diagnostics);
}

TEST(Diagnostics, D6AnEdgeOfOneHexOnAFlatFaceIsAViolation)
{
  // Planes x = 0 and y = 0 and a sphere around the top face's center: one layout hex, eight of
  // whose edges run on the flat top face between two of its faces (angle 180 degrees): the four
  // between the quadrants inside the sphere and the four where the sphere meets the top face.
  // Violations, with the hex's three sheets, on the top face; the other four cross the cube's
  // creases.
  const ChainRun r = RunConfiguration(Configuration("cube.off", Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, 0, 1, 0) +
      "," + R"({"type": "sphere", "center": [0, 0, 0.5], "radius": 0.3})"));
  int flatEdges = 0;
  for (const auto& d : r.Diagnostics)
  {
    if (d.Type != DiagnosticType::D6 || d.Message.find("a boundary layout edge") == std::string::npos)
      continue;
    ++flatEdges;
    EXPECT_FALSE(d.Warning) << d.Message;
    EXPECT_NE(d.Message.find("turns at most 0.0 degrees"), std::string::npos) << d.Message;
    EXPECT_NE(d.Message.find("no hex there reaches the scaled Jacobian floor"), std::string::npos) << d.Message;
    EXPECT_EQ(d.Sheets, (std::vector<int>{ 0, 1, 2 })) << d.Message;
    EXPECT_NEAR(d.Location[2], 0.5, 1e-9) << d.Message;
  }
  EXPECT_EQ(flatEdges, 8) << dsm::Describe(r.Diagnostics);
}

TEST(Diagnostics, SheetOutsideTheVolume)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off",
    CenterPlanes() + R"(, {"type": "plane", "id": 9, "name": "stray", "origin": [2, 0, 0], "normal": [1, 0, 0]})"));
  const auto& d = Expect(r, DiagnosticType::SheetOutsideVolume);
  EXPECT_EQ(d.Sheets, (std::vector<int>{ 9 }));
  EXPECT_NEAR(d.Location[0], 0.5, 1e-9); // closest approach: the face x = 0.5
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// A starting design from the surface alone (dsm::SuggestSheets, dsm-suggest).
#include "TestSupport.h"

#include "dsm/HarmonicPrimalization.h"
#include "dsm/Primalization.h"
#include "dsm/SheetSuggestion.h"
#include "dsm/SurfaceIO.h"

#include <Eigen/Geometry>

using namespace dsmtest;

namespace
{
dsm::Domain DomainOf(const std::string& surface, dsm::SurfaceMesh mesh = {})
{
  if (mesh.Points.empty())
    mesh = dsm::ReadOFF(DataPath(surface));
  return dsm::PrepareDomain(mesh, surface, dsm::DomainOptions{});
}

// The same frame up to the order and the signs of its axes.
void ExpectSameAxes(const std::array<dsm::Vec3, 3>& frame, const Eigen::Matrix3d& axes)
{
  for (const dsm::Vec3& a : frame)
  {
    double best = 0;
    for (int k = 0; k < 3; ++k)
      best = std::max(best, std::abs(a.dot(axes.col(k))));
    EXPECT_NEAR(best, 1, 1e-6) << a.transpose();
  }
}
}

TEST(SheetSuggestion, TheFrameFollowsTheSharpEdgesOfATurnedCube)
{
  dsm::SurfaceMesh cube = dsm::ReadOFF(DataPath("cube.off"));
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.3, dsm::Vec3(0, 0, 1)) * Eigen::AngleAxisd(0.5, dsm::Vec3(1, 1, 0).normalized())).toRotationMatrix();
  for (dsm::Vec3& p : cube.Points)
    p = turn * p;
  const dsm::FeatureGraph features = dsm::ExtractFeatureGraph(cube, 30);
  ExpectSameAxes(dsm::FeatureFrame(cube, features), turn);
  // Without features: the principal axes of the points (a box of three different sides).
  dsm::SurfaceMesh box = cube;
  for (dsm::Vec3& p : box.Points)
    p = turn * dsm::Vec3(1, 2, 3).cwiseProduct(turn.transpose() * p);
  ExpectSameAxes(dsm::FeatureFrame(box, {}), turn);
}

TEST(SheetSuggestion, ACubeGetsThreeSquarePlanesThatPass)
{
  const dsm::SuggestionResult r = dsm::SuggestSheets(DomainOf("cube.off"));
  ASSERT_TRUE(r.Valid()) << dsm::Describe(r.Diagnostics);
  ASSERT_EQ(r.Sheets.size(), 3u);
  for (size_t i = 0; i < 3; ++i)
  {
    EXPECT_EQ(r.Sheets[i].Type, "plane");
    EXPECT_EQ(r.Sheets[i].Id, int(i));
    EXPECT_NEAR(r.Sheets[i].Normal.dot(r.Sheets[(i + 1) % 3].Normal), 0, 1e-9);
  }
}

// The models whose suggestion passes (scripts/suggest-table, the README's table): meshed at 2 per
// side, as the table does, valid with every feature and above the table's figures less a margin.
// A tube's two rims on each end face lie in one boundary dual face unless a sheet runs between
// them, and no plane can: its suggestion has a cylinder on their axis. The joint's boss hole gets
// a cylinder in the middle of its wall.
struct SuggestedCase
{
  const char* Surface;
  size_t Hexes;
  double MinScaledJacobian, MeanScaledJacobian;
  bool Cylinder;
};

class SuggestedDesigns : public ::testing::TestWithParam<SuggestedCase>
{
};

TEST_P(SuggestedDesigns, PassTheChecksAndMeshValidWithEveryFeature)
{
  const SuggestedCase c = GetParam();
  const dsm::Domain domain = DomainOf(c.Surface);
  const dsm::SuggestionResult r = dsm::SuggestSheets(domain);
  ASSERT_TRUE(r.Valid()) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(std::any_of(r.Sheets.begin(), r.Sheets.end(), [](const dsm::SheetSpec& s) { return s.Type == "cylinder"; }),
    c.Cylinder);
  std::vector<dsm::DualSheet> sheets;
  for (const auto& spec : r.Sheets)
    sheets.push_back(dsm::MakeDualSheet(spec, domain.Surface));
  const dsm::PrimalizationResult p = dsm::Primalize(domain.Tets, dsm::EvaluateSheets(sheets, domain.Tets.Points),
    dsm::SheetIds(sheets), std::vector<std::array<int, 2>>(sheets.size(), { 2, 2 }), domain.Features);
  ASSERT_TRUE(p.Accepted()) << p.Refusal;
  dsm::HexMeshReport check = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(check, p.Mesh.Points, p.Mesh.Hexes, domain.Surface, domain.Features);
  EXPECT_TRUE(check.Valid()) << check.Describe();
  EXPECT_EQ(p.Mesh.Hexes.size(), c.Hexes);
  EXPECT_EQ(check.FeatureNodesMissing + check.FeatureArcsMissing, 0) << check.Describe();
  EXPECT_GT(check.MinScaledJacobian, c.MinScaledJacobian);
  EXPECT_GT(check.MeanScaledJacobian, c.MeanScaledJacobian);
}

INSTANTIATE_TEST_SUITE_P(CGAL, SuggestedDesigns,
  ::testing::Values(SuggestedCase{ "external/pipe.off", 256, 0.97, 0.97, true },
    SuggestedCase{ "external/joint.off", 2496, 0.63, 0.96, true },
    SuggestedCase{ "external/cross.off", 320, 0.98, 0.99, false }),
  [](const ::testing::TestParamInfo<SuggestedCase>& info) { return TestNameOf(info.param.Surface + 9); });

// Where the suggestions lead to no valid design, the result says so: its violations are left,
// and the last step says that no suggestion helps further (CGAL's part.off: a plate turned 15
// degrees with a shallow pocket).
TEST(SheetSuggestion, WhereNoDesignIsFoundTheViolationsAreLeftAndSaid)
{
  const dsm::SuggestionResult r = dsm::SuggestSheets(DomainOf("external/part.off"));
  EXPECT_FALSE(r.Valid());
  EXPECT_FALSE(dsm::Violations(r.Diagnostics).empty());
  ASSERT_FALSE(r.Steps.empty());
  EXPECT_NE(r.Steps.back().find("no further suggestion helps"), std::string::npos) << r.Steps.back();
}

// Where every suggestion of a round leaves more violations, the least bad of them goes with one
// of the suggestions it leaves if the two leave fewer than the round began with (CGAL's fandisk:
// 20 violations left without, 17 with, on 2026-12-25). The pair is one step, said as such.
TEST(SheetSuggestion, TwoStepsGoOnWhereEachSuggestionAloneLeavesMore)
{
  const dsm::Domain domain = DomainOf("external/fandisk.off");
  dsm::SuggestionOptions greedy;
  greedy.TwoSteps = false;
  const dsm::SuggestionResult one = dsm::SuggestSheets(domain, greedy);
  const dsm::SuggestionResult two = dsm::SuggestSheets(domain);
  const auto paired = std::find_if(two.Steps.begin(), two.Steps.end(),
    [](const std::string& s) { return s.find(", then added sheet") != std::string::npos; });
  ASSERT_NE(paired, two.Steps.end());
  std::cout << *paired << std::endl;
  EXPECT_LT(dsm::Violations(two.Diagnostics).size(), dsm::Violations(one.Diagnostics).size());
  EXPECT_LE(two.Rounds, dsm::SuggestionOptions{}.MaximumRounds);
}

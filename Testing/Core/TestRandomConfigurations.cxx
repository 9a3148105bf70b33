// SPDX-License-Identifier: AGPL-3.0-or-later
// Robust primalization (issue 10): seeded random configurations on the cube, the sphere, the
// cylinder and fandisk, five batches of ten that pass the checks (paper section 4.1). Each is
// meshed at its subdivisions and at one more: what primalization accepts must be valid with
// every feature by an independent validation; what it refuses is printed with why. The issue's
// goal, all of them valid, is asserted (the benchmark's 300 do not reach it yet): each refused
// case is printed and saved for dsm-mesh as Testing/Temporary/random-<seed>.json. Cases the generator
// found that the checks did not catch are tests of the checks here.
#include "RandomConfigurations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace
{
constexpr int CasesPerBatch = 10;
// Candidates a batch may draw to find its ten: about one in five passes the checks.
constexpr int CandidatesPerBatch = 400;

void Save(const dsmtest::RandomCase& c)
{
  std::filesystem::create_directories(DSM_TEMP_DIR);
  const std::string path = std::string(DSM_TEMP_DIR) + "/random-" + std::to_string(c.Seed) + ".json";
  dsm::SaveSheetConfiguration(c.Configuration, path);
  std::cout << "saved as " << path << std::endl;
}
}

// Cylinder seed 1189 (hrbf, sketch, sketch, cylinder) passed the checks, and its refinement found
// the boundary dual face ++-- "not a disk": the region of code ++-- meets the boundary on the side
// wall and on the bottom face, apart. C3 now says so before any meshing.
TEST(RandomConfigurationChecks, ARegionMeetingTheBoundaryInTwoPiecesIsC3)
{
  const dsmtest::RandomCase c = dsmtest::MakeRandomCase(1189);
  ASSERT_EQ(c.Model->Surface, std::string("cylinder.off")) << c.Summary;
  const dsm::Domain& domain = dsmtest::RandomModelDomain(*c.Model);
  const std::vector<dsm::DualSheet> sheets = dsmtest::RandomCaseSheets(c, domain);
  const auto diagnostics = dsm::CheckConfiguration(domain.Tets, dsm::EvaluateSheets(sheets, domain.Tets.Points),
    dsm::SheetIds(sheets), domain.Features, c.Configuration.Thresholds);
  const dsm::Diagnostic* found = nullptr;
  for (const auto& d : diagnostics)
    if (d.Type == dsm::DiagnosticType::C3 && d.Message.find("(code ++-- = front of 0, 1 / back of 2, 3) meets the boundary in 2 separate pieces") != std::string::npos)
      found = &d;
  ASSERT_NE(found, nullptr) << dsm::Describe(diagnostics);
  // On the side wall (radius 0.5) and on the bottom face (z = -0.5).
  EXPECT_NEAR(std::hypot(found->Location[0], found->Location[1]), 0.5, 0.03) << found->Message;
  EXPECT_NE(found->Message.find(", -0.5))"), std::string::npos) << found->Message;
}

// The two random cases the benchmark refuses at one subdivision more (sphere 380, 1463) have a
// layout hex with two faces on the sphere along an edge of that one hex, where the sphere turns
// little between them: D6 warns before the long run, naming that hex's sheets and the turn (the
// largest angle between the normals of the boundary triangles its boundary dual edge crosses).
TEST(RandomConfigurationChecks, ASmoothEdgeOfOneHexWhereTheSurfaceTurnsLittleIsAD6Warning)
{
  struct Expected
  {
    uint32_t Seed;
    std::vector<int> Sheets;
    double Turn;
  };
  for (const Expected& e : { Expected{ 380, { 1, 2, 3 }, 7.9 }, Expected{ 1463, { 0, 1, 3 }, 17.3 } })
  {
    const dsmtest::RandomCase c = dsmtest::MakeRandomCase(e.Seed);
    ASSERT_EQ(c.Model->Surface, std::string("sphere.off")) << c.Summary;
    const dsm::Domain& domain = dsmtest::RandomModelDomain(*c.Model);
    const std::vector<dsm::DualSheet> sheets = dsmtest::RandomCaseSheets(c, domain);
    const auto diagnostics = dsm::CheckConfiguration(domain.Tets, dsm::EvaluateSheets(sheets, domain.Tets.Points),
      dsm::SheetIds(sheets), domain.Features, c.Configuration.Thresholds);
    std::vector<const dsm::Diagnostic*> smoothEdges;
    for (const auto& d : diagnostics)
    {
      EXPECT_TRUE(d.Warning) << d.Message; // the case passes the checks
      if (d.Type == dsm::DiagnosticType::D6)
        smoothEdges.push_back(&d);
    }
    ASSERT_EQ(smoothEdges.size(), 1u) << "seed " << e.Seed << ": " << dsm::Describe(diagnostics);
    const dsm::Diagnostic& d = *smoothEdges[0];
    EXPECT_EQ(d.Sheets, e.Sheets) << d.Message;
    std::ostringstream turn;
    turn << std::fixed << std::setprecision(1) << "turns at most " << e.Turn << " degrees";
    EXPECT_NE(d.Message.find(turn.str()), std::string::npos) << d.Message;
    EXPECT_NEAR(d.Location.norm(), 0.5, 0.02) << d.Message; // on the sphere (radius 0.5)
  }
}

// Sphere seed 380 (hrbf, plane, plane, cylinder), 3 per side everywhere: the untangling opened
// its folds in the tangent planes of the sphere, and putting the vertices back on the sphere
// closed them, round after round (4 hexes below the floor before and after, no vertex moved).
// The repair now moves them on the sphere, and the optimization puts them back after each step.
// (At its own subdivisions plus one, 500 hexes, one hex stays at -8e-4: see the README.)
TEST(RandomConfigurationCases, FoldsOnASphereOpenOnTheSphereNotInItsTangentPlanes)
{
  const dsmtest::RandomCase c = dsmtest::MakeRandomCase(380);
  ASSERT_EQ(c.Model->Surface, std::string("sphere.off")) << c.Summary;
  const auto [domain, sheets, values] = dsmtest::EvaluateRandomCase(c);
  const dsm::PrimalizationMaps maps = dsm::ComputePrimalizationMaps(
    domain.Tets, values, dsm::SheetIds(sheets), domain.Features, c.Configuration.Thresholds);
  const dsm::PrimalizationResult r =
    dsm::PrimalizeWithMaps(maps, std::vector<std::array<int, 2>>(sheets.size(), { 3, 3 }), {});
  ASSERT_TRUE(r.Accepted()) << r.Refusal;
  EXPECT_GT(r.Adjustment.BelowFloorBefore, 0); // the lattice folds
  dsm::HexMeshReport check = dsm::ValidateHexMesh(r.Mesh.Points, r.Mesh.Hexes);
  dsm::CheckAgainstSurface(check, r.Mesh.Points, r.Mesh.Hexes, domain.Surface, domain.Features);
  EXPECT_TRUE(check.Valid() && check.FeaturesKept()) << check.Describe();
  EXPECT_EQ(r.Mesh.Hexes.size(), 1080u);
}

// Cylinder seed 1709, three planes: the sheets are linear, so their discretization is exact, and
// still the conforming refinement's dual face +0- is not a disk (boundary pieces off its outer
// loop) at every snap fraction, with and without facet splitting: the tets there are too coarse.
// Without local refinement that is the error, naming the face and where; with it the domain's tets
// around that place are split, and the case meshes valid with every feature.
TEST(RandomConfigurationCases, ADualFaceTheTetsCannotRepresentIsMetByLocalRefinement)
{
  const dsmtest::RandomCase c = dsmtest::MakeRandomCase(1709);
  ASSERT_EQ(c.Summary, std::string("cylinder.off: plane plane plane"));
  const auto [domain, sheets, values] = dsmtest::EvaluateRandomCase(c);
  const std::vector<int> ids = dsm::SheetIds(sheets);
  try
  {
    dsm::ComputePrimalizationMaps(domain.Tets, values, ids, domain.Features, c.Configuration.Thresholds);
    ADD_FAILURE() << "the coarse domain represented every dual face: this case no longer tests local refinement";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("dual face +0- is not a disk"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(" at ("), std::string::npos) << e.what();
  }
  const dsm::PrimalizationMaps maps = dsm::ComputePrimalizationMaps(domain.Tets, values, ids, domain.Features,
    c.Configuration.Thresholds, {}, dsm::LocalRefinementOptions{ dsm::EvaluatorOf(sheets) });
  EXPECT_GT(maps.DomainPointsAdded, 0);
  EXPECT_LT(maps.DomainPointsAdded, int(domain.Tets.Points.size()) / 2); // local, not everywhere
  EXPECT_NE(maps.Timings.find("domain refined locally (dual face +0- is not a disk"), std::string::npos) << maps.Timings;
  const dsm::PrimalizationResult r =
    dsm::PrimalizeWithMaps(maps, std::vector<std::array<int, 2>>(sheets.size(), { 2, 2 }), {});
  ASSERT_TRUE(r.Accepted()) << r.Refusal;
  dsm::HexMeshReport check = dsm::ValidateHexMesh(r.Mesh.Points, r.Mesh.Hexes);
  dsm::CheckAgainstSurface(check, r.Mesh.Points, r.Mesh.Hexes, domain.Surface, domain.Features);
  EXPECT_TRUE(check.Valid() && check.FeaturesKept()) << check.Describe();
  EXPECT_GT(check.MinScaledJacobian, 0.1);
}

// Sphere seed 6499 (hrbf, plane, sketch, sphere, sketch), one more subdivision than its own: the
// lattice from the maps as they are is refused (a hex at -0.0016 in a dual cell whose map folds),
// and the same lattice from the folded cells remeshed inside their faces is valid. The maps given
// stay as they were.
TEST(RandomConfigurationCases, AMeshRefusedWhereMapsFoldIsMadeAgainFromTheCellsRemeshed)
{
  const dsmtest::RandomCase c = dsmtest::MakeRandomCase(6499);
  ASSERT_EQ(c.Summary, std::string("sphere.off: hrbf plane sketch sphere sketch"));
  const auto [domain, sheets, values] = dsmtest::EvaluateRandomCase(c);
  const dsm::PrimalizationMaps maps = dsm::ComputePrimalizationMaps(domain.Tets, values, dsm::SheetIds(sheets),
    domain.Features, c.Configuration.Thresholds, {}, dsm::LocalRefinementOptions{ dsm::EvaluatorOf(sheets) });
  std::vector<std::array<int, 2>> subdivisions;
  for (const auto& spec : c.Configuration.Sheets)
    subdivisions.push_back({ spec.FrontSubdivisions + 1, spec.BackSubdivisions + 1 });
  const int folded = dsm::InvertedMapTets(maps);
  const dsm::PrimalizationResult r = dsm::PrimalizeWithMaps(maps, subdivisions, {});
  ASSERT_TRUE(r.Accepted()) << r.Refusal;
  EXPECT_GT(r.MapsRepaired, 0) << "accepted at the first try: this case no longer tests the repair";
  EXPECT_LT(r.InvertedMapTets, folded);
  EXPECT_EQ(dsm::InvertedMapTets(maps), folded);
  EXPECT_NE(r.Timings.find("the lattice made and adjusted again: accepted"), std::string::npos) << r.Timings;
  dsm::HexMeshReport check = dsm::ValidateHexMesh(r.Mesh.Points, r.Mesh.Hexes);
  dsm::CheckAgainstSurface(check, r.Mesh.Points, r.Mesh.Hexes, domain.Surface, domain.Features);
  EXPECT_TRUE(check.Valid() && check.FeaturesKept()) << check.Describe();
  std::cout << "repaired: min " << check.MinScaledJacobian << ", mean " << check.MeanScaledJacobian << std::endl;
  EXPECT_GT(check.MinScaledJacobian, 0.02); // the README's 0.022 and 0.911
  EXPECT_GT(check.MeanScaledJacobian, 0.9);
  dsm::PrimalizationOptions without;
  without.RemeshFoldedCellsWhereRefused = false;
  EXPECT_FALSE(dsm::PrimalizeWithMaps(maps, subdivisions, without).Accepted());
}

class RandomConfigurations : public ::testing::TestWithParam<uint32_t>
{
};

TEST_P(RandomConfigurations, WhatIsAcceptedIsValidAndWhatIsRefusedSaysWhy)
{
  const uint32_t first = GetParam() * 10000;
  int passing = 0, candidates = 0, valid = 0;
  for (uint32_t seed = first; passing < CasesPerBatch && candidates < CandidatesPerBatch; ++seed, ++candidates)
  {
    const dsmtest::RandomCase c = dsmtest::MakeRandomCase(seed);
    const dsmtest::RandomOutcome o = dsmtest::RunRandomCase(c);
    if (!o.PassesChecks)
      continue;
    ++passing;
    std::cout << "seed " << seed << " " << c.Summary << ": " << o.Hexes << " hexes, min scaled Jacobian "
              << o.MinScaledJacobian << ", " << o.Seconds << " s" << std::endl;
    EXPECT_TRUE(o.AcceptedButBroken.empty()) << "seed " << seed << " (" << c.Summary << "): " << o.AcceptedButBroken;
    if (o.Valid)
    {
      ++valid;
      EXPECT_GT(o.Hexes, 0u);
      EXPECT_GE(o.MinScaledJacobian, dsm::DefaultScaledJacobianFloor);
    }
    else
    {
      std::cout << "  refused: " << o.Failure.substr(0, o.Failure.find('\n')) << std::endl;
      Save(c);
    }
  }
  std::cout << valid << " of " << passing << " valid" << std::endl;
  // The robustness issue's goal, which these 50 reach (the README's figure): every case that
  // passes the checks is meshed valid, at its subdivisions and at one more.
  EXPECT_EQ(valid, passing) << "refused: see the lines above and Testing/Temporary/random-<seed>.json";
  // The generator must keep making configurations that pass, or this test tests nothing.
  EXPECT_EQ(passing, CasesPerBatch) << "only " << passing << " of " << candidates << " candidates pass the checks";
}

INSTANTIATE_TEST_SUITE_P(Batch, RandomConfigurations, ::testing::Range(0u, 5u));

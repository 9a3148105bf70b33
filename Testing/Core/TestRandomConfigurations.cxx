// SPDX-License-Identifier: AGPL-3.0-or-later
// Robust primalization (issue 10): seeded random configurations on the cube, the sphere, the
// cylinder and fandisk, five batches of ten that pass the checks (paper section 4.1). Each is
// meshed at its subdivisions and at one more: what primalization accepts must be valid with
// every feature by an independent validation; what it refuses is printed with why. The issue's
// goal, all of them valid, is not reached yet (36 of these 50; most refusals are cylinder rims
// lost where a boundary dual face's map folds): each refused case is printed and saved for
// dsm-mesh as Testing/Temporary/random-<seed>.json.
#include "RandomConfigurations.h"

#include <gtest/gtest.h>

#include <filesystem>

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
  // The generator must keep making configurations that pass, or this test tests nothing.
  EXPECT_EQ(passing, CasesPerBatch) << "only " << passing << " of " << candidates << " candidates pass the checks";
}

INSTANTIATE_TEST_SUITE_P(Batch, RandomConfigurations, ::testing::Range(0u, 5u));

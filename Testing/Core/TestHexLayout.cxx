// SPDX-License-Identifier: AGPL-3.0-or-later
// Layout counts of the foundation issue's acceptance list (paper sections 3 and 5).
#include "TestSupport.h"

using namespace dsmtest;

namespace
{
void ExpectValidLayout(const ChainRun& r, size_t hexes, size_t vertices)
{
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(r.Layout.Hexes.size(), hexes);
  EXPECT_EQ(r.Layout.Points.size(), vertices);
  EXPECT_TRUE(r.Report.Valid()) << r.Report.Describe();
}
}

TEST(HexLayout, CubeThreePlanesIsOneHex)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off",
    CenterPlanes()));
  ExpectValidLayout(r, 1, 8);
}

TEST(HexLayout, CubeTwoPlanesPerAxisIsEightHexes)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  ExpectValidLayout(r, 8, 27);
  EXPECT_EQ(r.Report.SingularInteriorEdges(), 0);
}

TEST(HexLayout, CylinderOGridIsTenHexes)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    CylinderOGridSheets()));
  ExpectValidLayout(r, 10, 24);
  int valence3 = 0, valence5 = 0;
  for (const auto& e : dsm::ComputeLayoutEdges(r.Layout))
  {
    if (!e.OnBoundary)
    {
      valence3 += e.Valence == 3 ? 1 : 0;
      valence5 += e.Valence == 5 ? 1 : 0;
    }
  }
  EXPECT_EQ(valence3, 8);
  EXPECT_EQ(valence5, 0);
}

TEST(HexLayout, SphereWithOffsetSheetIsSevenHexes)
{
  const ChainRun r = RunConfiguration(Configuration("sphere.off",
    R"({"type": "offset", "distance": 0.15},)" + Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, 0, 1, 0) + "," +
      Plane(0, 0, 0, 0, 0, 1), R"("target_edge_length": 0.05,)"));
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(r.Layout.Hexes.size(), 7u);
  EXPECT_TRUE(r.Report.Conforming()) << r.Report.Describe();
}

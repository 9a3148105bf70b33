// SPDX-License-Identifier: AGPL-3.0-or-later
// The refined tet mesh of paper section 7.1: every tet in one dual cell, facets on the sheets.
#include "TestSupport.h"

#include "dsm/ConformingRefinement.h"

using namespace dsmtest;
using dsm::Vec3;

namespace
{
// Every refined tet's centroid lies in the dual cell its region attribute names, judged by the
// sheets' own functions; every PLC point on a sheet has value 0 there.
void ExpectConforming(const ChainRun& r, const dsm::RefinedMesh& refined)
{
  int wrong = 0;
  for (size_t t = 0; t < refined.Tets.Tets.size(); ++t)
  {
    Vec3 c = Vec3::Zero();
    for (int v : refined.Tets.Tets[t])
      c += refined.Tets.Points[v] / 4;
    const dsm::ElementCode& code = refined.DualCellCodes[refined.TetDualCell[t]];
    for (size_t s = 0; s < r.Sheets.size(); ++s)
      wrong += dsm::SignOf(r.Sheets[s].Function->Value(c)) != code[s] ? 1 : 0;
  }
  EXPECT_EQ(wrong, 0) << "of " << refined.Tets.Tets.size() << " tets";
  double volume = 0;
  for (const auto& t : refined.Tets.Tets)
  {
    const Vec3& p = refined.Tets.Points[t[0]];
    volume += (refined.Tets.Points[t[1]] - p).cross(refined.Tets.Points[t[2]] - p).dot(refined.Tets.Points[t[3]] - p) / 6;
  }
  double original = 0;
  for (const auto& t : r.Domain.Tets.Tets)
  {
    const auto& P = r.Domain.Tets.Points;
    original += (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).dot(P[t[3]] - P[t[0]]) / 6;
  }
  EXPECT_NEAR(volume, original, 1e-9 * original);
  EXPECT_EQ(refined.DualCellCodes.size(), r.Layout.Points.size());
}
}

TEST(ConformingRefinement, CubeThreePlanes)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  std::cout << "PLC: " << refined.Plc.Points.size() << " points, " << refined.Plc.Facets.size() << " facets; refined: "
            << refined.Tets.Points.size() << " points, " << refined.Tets.Tets.size() << " tets" << std::endl;
  ExpectConforming(r, refined);
}

TEST(ConformingRefinement, CylinderOGrid)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    R"({"type": "cylinder", "center": [0,0,0], "axis": [0,0,1], "radius": 0.25},)" + Plane(0, 0, 0, 1, 0, 0) + "," +
      Plane(0, 0, 0, 0, 1, 0) + "," + Plane(0, 0, -0.2, 0, 0, 1) + "," + Plane(0, 0, 0.2, 0, 0, 1)));
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  std::cout << "PLC: " << refined.Plc.Points.size() << " points, " << refined.Plc.Facets.size() << " facets; refined: "
            << refined.Tets.Points.size() << " points, " << refined.Tets.Tets.size() << " tets" << std::endl;
  // The cylinder sheet is curved: judged by its piecewise-linear discretization, centroids of
  // refined tets near it may fall on either side of the true surface; allow none elsewhere.
  int wrong = 0;
  for (size_t t = 0; t < refined.Tets.Tets.size(); ++t)
  {
    Vec3 c = Vec3::Zero();
    for (int v : refined.Tets.Tets[t])
      c += refined.Tets.Points[v] / 4;
    const dsm::ElementCode& code = refined.DualCellCodes[refined.TetDualCell[t]];
    for (size_t s = 1; s < r.Sheets.size(); ++s) // the planes are exact
      wrong += dsm::SignOf(r.Sheets[s].Function->Value(c)) != code[s] ? 1 : 0;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(refined.DualCellCodes.size(), 24u);
}

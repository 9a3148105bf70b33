// SPDX-License-Identifier: AGPL-3.0-or-later
// The refined tet mesh of paper section 7.1: every tet in one dual cell, facets on the sheets.
#include "TestSupport.h"

#include "dsm/ConformingRefinement.h"
#include "dsm/TetGen.h"

using namespace dsmtest;
using dsm::Vec3;

namespace
{
// Conforming: no refined tet is crossed by a sheet's piecewise-linear function (its PLC-point
// values never have opposite signs in one tet) and those values agree with the tet's dual cell
// (TetGen's region attribute). The refined mesh fills the same volume.
void ExpectConforming(const ChainRun& r, const dsm::RefinedMesh& refined)
{
  const auto& values = refined.Plc.Values;
  const int plcPoints = int(refined.Plc.Points.size());
  int crossed = 0, disagreeing = 0;
  for (size_t t = 0; t < refined.Tets.Tets.size(); ++t)
  {
    const dsm::ElementCode& code = refined.DualCellCodes[refined.TetDualCell[t]];
    for (size_t s = 0; s < values.size(); ++s)
    {
      bool plus = false, minus = false;
      for (int v : refined.Tets.Tets[t])
      {
        if (v >= plcPoints)
          continue; // a TetGen Steiner point
        plus |= values[s][v] > 0;
        minus |= values[s][v] < 0;
      }
      crossed += plus && minus ? 1 : 0;
      disagreeing += (plus && code[s] == '-') || (minus && code[s] == '+') ? 1 : 0;
    }
  }
  EXPECT_EQ(crossed, 0) << "of " << refined.Tets.Tets.size() << " tets";
  EXPECT_EQ(disagreeing, 0) << "of " << refined.Tets.Tets.size() << " tets";
  auto volume = [](const dsm::TetMesh& m) {
    double v = 0;
    for (const auto& t : m.Tets)
      v += (m.Points[t[1]] - m.Points[t[0]]).cross(m.Points[t[2]] - m.Points[t[0]]).dot(m.Points[t[3]] - m.Points[t[0]]) / 6;
    return v;
  };
  EXPECT_NEAR(volume(refined.Tets), volume(r.Domain.Tets), 1e-9 * volume(r.Domain.Tets));
  EXPECT_EQ(refined.DualCellCodes.size(), r.Layout.Points.size());
  std::cout << "PLC: " << refined.Plc.Points.size() << " points, " << refined.Plc.Facets.size() << " facets; refined: "
            << refined.Tets.Points.size() << " points, " << refined.Tets.Tets.size() << " tets" << std::endl;
}
}

TEST(ConformingRefinement, CubeThreePlanes)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  ExpectConforming(r, dsm::RefineConforming(r.Domain.Tets, r.Values));
}

TEST(ConformingRefinement, CylinderOGrid)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    CylinderOGridSheets(),
    R"("target_edge_length": 0.05,)"));
  ExpectConforming(r, dsm::RefineConforming(r.Domain.Tets, r.Values));
}

TEST(ConformingRefinement, SphereWithOffsetSheet)
{
  const ChainRun r = RunConfiguration(Configuration("sphere.off",
    R"({"type": "offset", "distance": 0.15},)" + CenterPlanes(), R"("target_edge_length": 0.05,)"));
  ExpectConforming(r, dsm::RefineConforming(r.Domain.Tets, r.Values));
}

// CGAL's fandisk with twelve sheets (fan-axis planes and cylinders, a back plane, a plane along a
// crease, ...) that pass C1-C4 and D1-D4.
const char* const FandiskSheets = R"(
  {"type": "plane", "name": "h=-0.13", "origin": [0.457, -0.2726, -0.128], "normal": [0, 0.174, 0.985]},
  {"type": "plane", "name": "h=0.03", "origin": [0.457, -0.2448, 0.0295], "normal": [0, 0.174, 0.985]},
  {"type": "plane", "name": "h=0.14", "origin": [0.457, -0.2256, 0.1379], "normal": [0, 0.174, 0.985]},
  {"type": "plane", "name": "h=0.3", "origin": [0.457, -0.1978, 0.2955], "normal": [0, 0.174, 0.985]},
  {"type": "cylinder", "name": "r=0.355", "center": [0.457, -0.25, 0.0], "axis": [0, 0.174, 0.985], "radius": 0.355},
  {"type": "cylinder", "name": "r=0.425", "center": [0.457, -0.25, 0.0], "axis": [0, 0.174, 0.985], "radius": 0.425},
  {"type": "plane", "name": "theta=125", "origin": [0.457, -0.25, 0.0], "normal": [-0.8192, -0.565, 0.0998]},
  {"type": "plane", "name": "y=-0.05", "origin": [0, -0.05, 0], "normal": [0, 1, 0]},
  {"type": "plane", "name": "back", "origin": [0.0, 0.256, 0.07], "normal": [0.0, 1.0, -0.12]},
  {"type": "plane", "name": "x=0.36", "origin": [0.36, 0, 0], "normal": [1, 0, 0]},
  {"type": "plane", "name": "x=-0.42", "origin": [-0.42, 0, 0], "normal": [1, 0, 0]},
  {"type": "plane", "name": "crease19", "origin": [0.261, 0.133, -0.362], "normal": [0.494, 0.0, 0.869]})";

TEST(ConformingRefinement, RegionsWithoutASeedGetTheirCodeFromThePlc)
{
  // Some dual cells get no seed (no tet lies wholly inside them) and TetGen numbers those regions
  // itself, past the seeds' attributes: they used to index past the dual-cell codes (and
  // primalization crashed).
  const ChainRun r = RunConfiguration(Configuration("external/fandisk.off", FandiskSheets, R"("target_edge_length": 0.04,)"));
  // C1-C4 and D1-D4 hold. D5 does not (five flat boundary quad corners), nor D6 (a hex corner
  // flat on the fan's side), which refinement does not depend on.
  for (const auto& d : r.Diagnostics)
    ASSERT_TRUE(d.Type == dsm::DiagnosticType::D5 || d.Type == dsm::DiagnosticType::D6) << d.Message;
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  for (int cell : refined.TetDualCell)
  {
    ASSERT_GE(cell, 0);
    ASSERT_LT(cell, int(refined.DualCellCodes.size()));
  }
  ExpectConforming(r, refined);
}

// Points closer than TetGen's tolerance are dropped or moved: a TetGenMovedPoints error, which the
// refinement takes as a failed attempt and answers with its other snappings (random cube seed
// 6472 ended at the first before).
TEST(ConformingRefinement, PointsTetGenMovesAreAnErrorOfTheirOwn)
{
  dsm::TetGenInput in;
  for (int i = 0; i < 8; ++i)
    in.Points.push_back(dsm::Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  in.Points.push_back(in.Points[7] + dsm::Vec3(1e-13, 0, 0)); // the same corner, as TetGen sees it
  in.Facets = { { 0, 2, 3, 1 }, { 4, 5, 8, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  try
  {
    dsm::RunTetGen(in, "pQ", "a cube with a corner twice");
    ADD_FAILURE() << "TetGen kept both points";
  }
  catch (const dsm::TetGenMovedPoints& e)
  {
    EXPECT_NE(std::string(e.what()).find("a cube with a corner twice: TetGen dropped 1 input points"), std::string::npos)
      << e.what();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << "another error: " << e.what();
  }
}

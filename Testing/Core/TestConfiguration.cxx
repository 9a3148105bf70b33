// SPDX-License-Identifier: AGPL-3.0-or-later
// The sheet-configuration file: every sheet type, errors that name the key and the sheet.
#include "TestSupport.h"

#include <fstream>

using namespace dsmtest;

namespace
{
std::string ErrorOf(const std::string& json)
{
  try
  {
    dsm::ParseSheetConfiguration(json, DSM_DATA_DIR, "cfg.json");
  }
  catch (const dsm::InputError& e)
  {
    return e.what();
  }
  return "no error";
}

void ExpectError(const std::string& json, const std::vector<std::string>& words)
{
  const std::string message = ErrorOf(json);
  for (const auto& w : words)
    EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' missing from: " << message;
}
}

TEST(Configuration, ReadsEverySheetType)
{
  const auto c = dsm::ParseSheetConfiguration(R"({"format": "dual-sheets", "version": 1, "surface": "cube.off",
    "feature_angle": 40, "target_edge_length": 0.05,
    "sheets": [
      {"type": "plane", "origin": [0,0,0], "normal": [1,0,0], "name": "mid", "subdivisions": 3},
      {"type": "sphere", "center": [0,0,0], "radius": 0.5, "subdivisions": [2, 4]},
      {"type": "cylinder", "center": [0,0,0], "axis": [0,0,1], "radius": 0.3},
      {"type": "hrbf", "constraints": [{"position": [0,0,0], "gradient": [1,0,0]}]},
      {"type": "sketch", "origin": [0,0,0], "normal": [0,0,1], "up": [0,1,0],
       "constraints": [{"position": [0,0], "gradient": [1,0]}]},
      {"type": "offset", "distance": 0.1, "id": 10}
    ]})", DSM_DATA_DIR, "cfg.json");
  EXPECT_EQ(c.SurfacePath, DataPath("cube.off"));
  EXPECT_EQ(c.FeatureAngle, 40);
  EXPECT_EQ(c.TargetEdgeLength, 0.05);
  ASSERT_EQ(c.Sheets.size(), 6u);
  EXPECT_EQ(c.Sheets[0].Name, "mid");
  EXPECT_EQ(c.Sheets[0].FrontSubdivisions, 3);
  EXPECT_EQ(c.Sheets[0].BackSubdivisions, 3);
  EXPECT_EQ(c.Sheets[1].FrontSubdivisions, 2);
  EXPECT_EQ(c.Sheets[1].BackSubdivisions, 4);
  EXPECT_EQ(c.Sheets[4].Id, 4);
  EXPECT_EQ(c.Sheets[5].Id, 10);
  const dsm::SurfaceMesh cube = dsm::ReadOFF(c.SurfacePath);
  for (const auto& s : c.Sheets)
    EXPECT_NE(dsm::MakeDualSheet(s, cube).Function, nullptr);
}

TEST(Configuration, RoundTrip)
{
  const std::string text = R"({"format": "dual-sheets", "version": 1, "surface": "cube.off", "tets_across_walls": 3,
    "feature_edits": {"arc_edges": [[1, 2]], "nodes": [3], "removed_nodes": [], "isolated_nodes": [4]},
    "thresholds": {"min_angle": 15, "c2_distance": 0.02},
    "sheets": [{"type": "cylinder", "center": [0,0,0], "axis": [0,0,1], "radius": 0.3, "name": "core", "subdivisions": [2, 5]},
               {"type": "sketch", "origin": [0,0,0], "normal": [0,0,1], "up": [0,1,0],
                "constraints": [{"position": [0,0], "gradient": [1,0]}, {"position": [0.1,0.2], "gradient": [1,1]}]}]})";
  const auto a = dsm::ParseSheetConfiguration(text, DSM_DATA_DIR, "a.json");
  const auto b = dsm::ParseSheetConfiguration(dsm::WriteSheetConfiguration(a, DSM_DATA_DIR), DSM_DATA_DIR, "b.json");
  EXPECT_EQ(b.SurfacePath, a.SurfacePath);
  EXPECT_EQ(a.TetsAcrossWalls, 3);
  EXPECT_EQ(b.TetsAcrossWalls, 3);
  EXPECT_EQ(b.FeatureEdits.AddedArcEdges, a.FeatureEdits.AddedArcEdges);
  EXPECT_EQ(b.FeatureEdits.IsolatedNodes, a.FeatureEdits.IsolatedNodes);
  EXPECT_EQ(b.Thresholds.MinimumAngleDegrees, 15);
  EXPECT_EQ(b.Thresholds.C2Distance, 0.02);
  ASSERT_EQ(b.Sheets.size(), 2u);
  EXPECT_EQ(b.Sheets[0].Name, "core");
  EXPECT_EQ(b.Sheets[0].BackSubdivisions, 5);
  EXPECT_EQ(b.Sheets[0].Radius, 0.3);
  EXPECT_EQ(b.Sheets[1].Constraints2.size(), 2u);
  EXPECT_EQ(b.Sheets[1].Constraints2[1].Position, a.Sheets[1].Constraints2[1].Position);
}

TEST(Configuration, ErrorsNameTheKeyAndTheSheet)
{
  const std::string head = R"({"format": "dual-sheets", "version": 1, "surface": "cube.off", "sheets": [)";
  ExpectError("{not json", { "cfg.json", "not valid JSON" });
  ExpectError(R"({"format": "other", "version": 1})", { "'format'" });
  ExpectError(R"({"format": "dual-sheets", "version": 7, "surface": "x", "sheets": []})", { "version 7" });
  ExpectError(R"({"format": "dual-sheets", "version": 1, "sheets": []})", { "missing key 'surface'" });
  ExpectError(head + R"({"type": "plane", "origin": [0,0,0], "normal": [1,0,0]}, {"type": "sphere", "name": "ball", "center": [0,0]}]})",
    { "sheet 1", "'ball'", "'center'", "3 numbers" });
  ExpectError(head + R"({"type": "sphere", "center": [0,0,0], "radius": -1}]})", { "sheet 0", "radius must be positive" });
  ExpectError(head + R"({"type": "torus"}]})", { "sheet 0", "unknown type 'torus'" });
  ExpectError(head + R"({"type": "plane", "origin": [0,0,0], "normal": [0,0,0]}]})", { "sheet 0", "normal" });
  ExpectError(head + R"({"type": "hrbf", "constraints": [{"position": [0,0,0]}]}]})", { "sheet 0", "constraint 0", "'gradient'" });
  ExpectError(head + R"({"type": "plane", "origin": [0,0,0], "normal": [1,0,0], "subdivisions": [1, 0]}]})", { "sheet 0", "subdivisions" });
  ExpectError(head + R"({"type": "plane", "id": 3, "origin": [0,0,0], "normal": [1,0,0]}, {"type": "plane", "id": 3, "origin": [0,0,0], "normal": [0,1,0]}]})",
    { "id 3 is used twice" });
  ExpectError(head + R"({"type": "offset", "distance": "far"}]})", { "sheet 0", "'distance' must be a number" });
  EXPECT_THROW(dsm::ReadSheetConfiguration(DataPath("no-such.json")), dsm::InputError);
}

TEST(Configuration, ShippedExamplesParse)
{
  for (const char* name : { "cube-3-planes.json", "cylinder-ogrid.json", "sphere-offset.json" })
    EXPECT_NO_THROW(dsm::ReadSheetConfiguration(DataPath(name))) << name;
}

TEST(Configuration, MisspelledKeysAndBadThresholdsAreErrorsThatSayWhatWasMeant)
{
  const std::string plane = R"({"type": "plane", "origin": [0,0,0], "normal": [1,0,0]})";
  auto config = [&](const std::string& top, const std::string& sheetKeys = "") {
    std::string sheet = plane;
    if (!sheetKeys.empty())
      sheet.insert(sheet.size() - 1, ", " + sheetKeys);
    return R"({"format": "dual-sheets", "version": 1, "surface": "cube.off", )" + top + R"("sheets": [)" + sheet + "]}";
  };
  // Ignored before: the key was read as absent.
  ExpectError(config("", R"("subdivision": 3)"), { "sheet 0", "unknown key 'subdivision'", "did you mean 'subdivisions'" });
  ExpectError(config(R"("target_edge_lenght": 0.05, )"), { "unknown key 'target_edge_lenght'", "'target_edge_length'" });
  ExpectError(config(R"("thresholds": {"min_angel": 10}, )"), { "thresholds", "did you mean 'min_angle'" });
  // A key the type does not use, far from any it does: the keys it has are listed.
  ExpectError(config("", R"("radius": 0.3)"), { "sheet 0", "unknown key 'radius'", "origin, normal" });
  // Zero or negative fell back to the default before.
  ExpectError(config(R"("target_edge_length": 0, )"), { "'target_edge_length' must be positive", "not 0" });
  ExpectError(config(R"("target_edge_length": -0.1, )"), { "'target_edge_length' must be positive", "-0.1" });
  ExpectError(config(R"("tets_across_walls": 0, )"), { "'tets_across_walls' must be positive", "not 0" });
  ExpectError(config(R"("thresholds": {"min_angle": -5}, )"), { "'min_angle'", "[0, 90]", "-5" });
  ExpectError(config(R"("thresholds": {"c2_distance": -1}, )"), { "'c2_distance'", "0 or more", "-1" });
  EXPECT_EQ(ErrorOf(config(R"("target_edge_length": 0.05, "thresholds": {"min_angle": 15, "c2_distance": 0}, )")),
    "no error");
}

TEST(Configuration, IntegersOutOfRangeAreErrorsNotWrappedValues)
{
  auto withSheet = [](const std::string& keys) {
    return R"({"format": "dual-sheets", "version": 1, "surface": "cube.off", "sheets": [
      {"type": "plane", "origin": [0,0,0], "normal": [1,0,0], )" + keys + "}]}";
  };
  // 4294967297 = 2^32 + 1 became 1 through get<int>; 10^9 subdivisions ran into bad_alloc.
  ExpectError(withSheet(R"("subdivisions": 4294967297)"), { "sheet 0", "'subdivisions'", "[1, 64]", "4294967297" });
  ExpectError(withSheet(R"("subdivisions": 1000000000)"), { "'subdivisions'", "[1, 64]", "1000000000" });
  ExpectError(withSheet(R"("subdivisions": [2, 65])"), { "'subdivisions'", "[1, 64]", "[2,65]" });
  ExpectError(withSheet(R"("subdivisions": [2, 4294967297])"), { "'subdivisions'", "integers" });
  ExpectError(withSheet(R"("subdivisions": 0)"), { "'subdivisions'", "[1, 64]" });
  ExpectError(withSheet(R"("id": 1099511627776)"), { "sheet 0", "'id'", "1099511627776" });
  ExpectError(withSheet(R"("id": -3)"), { "'id'", "-3" });
  EXPECT_EQ(ErrorOf(withSheet(R"("subdivisions": 64, "id": 2147483647)")), "no error");
}

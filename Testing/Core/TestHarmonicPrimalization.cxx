// SPDX-License-Identifier: AGPL-3.0-or-later
// From a valid configuration to a validated all-hex mesh (paper sections 6 and 7).
#include "TestSupport.h"

#include "dsm/CompressedRows.h"
#include "dsm/DualFaceParameterization.h"
#include "dsm/HarmonicPrimalization.h"
#include "dsm/HexMeshTopology.h"
#include "dsm/HexSmoothing.h"
#include "dsm/LayoutPreview.h"
#include "dsm/MeshExport.h"
#include "dsm/Polyline.h"
#include "dsm/Primalization.h"

#include <algorithm>
#include <map>
#include <random>

using namespace dsmtest;

namespace
{
struct Primalized
{
  dsm::RefinedMesh Refined;
  std::vector<dsm::DualFaceMap> Faces;
  std::vector<dsm::DualCellMap> Cells;
  dsm::HexMesh Mesh;
  dsm::HexMeshReport Report;
};

// The maps (sections 6.1-6.3) of a run's configuration, with the default options.
dsm::PrimalizationMaps MapsOf(const ChainRun& r)
{
  return dsm::ComputePrimalizationMaps(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets), r.Domain.Features);
}

// Floors of a mesh's scaled Jacobian: min, mean, 1st and 5th percentile.
struct QualityFloors
{
  double Min, Mean, Percentile1, Percentile5;
};
void ExpectAbove(const dsm::HexMeshReport& report, const QualityFloors& floors)
{
  EXPECT_GT(report.MinScaledJacobian, floors.Min);
  EXPECT_GT(report.MeanScaledJacobian, floors.Mean);
  EXPECT_GT(report.Percentile1ScaledJacobian, floors.Percentile1);
  EXPECT_GT(report.Percentile5ScaledJacobian, floors.Percentile5);
}

// One data configuration's mesh at `perSide` subdivisions on every sheet side, from one set of
// maps, with the default options and with `other`.
struct TwoRuns
{
  dsm::PrimalizationResult Default, Other;
};
TwoRuns DefaultAndOther(const std::string& configuration, int perSide, const dsm::PrimalizationOptions& other)
{
  const ChainRun r = RunDataConfiguration(configuration);
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  const dsm::PrimalizationMaps maps = MapsOf(r);
  const std::vector<std::array<int, 2>> subdivisions(r.Sheets.size(), { perSide, perSide });
  return { dsm::PrimalizeWithMaps(maps, subdivisions, {}), dsm::PrimalizeWithMaps(maps, subdivisions, other) };
}

Primalized Primalize(const ChainRun& r, const std::vector<std::array<int, 2>>& subdivisions)
{
  Primalized p;
  dsm::PrimalizationMaps maps = MapsOf(r);
  p.Refined = std::move(maps.Refined);
  p.Faces = std::move(maps.Faces);
  p.Cells = std::move(maps.Cells);
  p.Mesh = dsm::GenerateHexLattice(p.Refined, p.Cells, subdivisions);
  p.Report = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(p.Report, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  int inverted = 0;
  for (const auto& c : p.Cells)
    inverted += c.InvertedTets;
  std::cout << "hex mesh " << p.Report.Describe() << "\n" << p.Cells.size() << " dual cells, " << inverted
            << " tets inverted by the 3D maps" << std::endl;
  return p;
}

// The unit cube with two planes per axis at 2 subdivisions per side: 512 hexes with edges of
// 1/8, which the final-adjustment tests fold and move off their features.
Primalized CubeLattice(const ChainRun& cube)
{
  return Primalize(cube, std::vector<std::array<int, 2>>(6, { 2, 2 }));
}

// The final adjustment with no Laplacian sweeps; the mesh must come out valid, with every
// feature, on the surface.
dsm::SmoothingResult AdjustWithoutSmoothing(Primalized& p, const ChainRun& r)
{
  dsm::FinalAdjustmentOptions options;
  options.SmoothingIterations = 0;
  const auto result = dsm::SmoothHexMesh(p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features, options);
  std::cout << "hexes below the floor " << result.BelowFloorBefore << " -> " << result.BelowFloorAfterUntangling << " in "
            << result.UntanglingRounds << " rounds, " << result.UntangledVertices << " vertices" << std::endl;
  dsm::HexMeshReport after = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(after, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  EXPECT_TRUE(after.Valid()) << after.Describe();
  EXPECT_TRUE(after.FeaturesKept()) << after.Describe();
  EXPECT_LT(after.BoundaryDistance, 1e-9);
  return result;
}
}

TEST(HarmonicPrimalization, CubeThreePlanesWithSubdivisions)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  const Primalized p = Primalize(r, { { 2, 3 }, { 1, 2 }, { 2, 2 } });
  EXPECT_EQ(p.Mesh.Hexes.size(), size_t((2 + 3) * (1 + 2) * (2 + 2)));
  EXPECT_TRUE(p.Report.Valid()) << p.Report.Describe();
  EXPECT_EQ(p.Report.Points, (5 + 1) * (3 + 1) * (4 + 1));
  // With the cube's feature graph preserved the lattice is regular (the issue's bound).
  EXPECT_GT(p.Report.MinScaledJacobian, 0.99);
  EXPECT_EQ(p.Report.FeatureNodesMissing, 0);
  EXPECT_EQ(p.Report.FeatureArcsMissing, 0);
  EXPECT_LT(p.Report.BoundaryDistance, 1e-9);
  EXPECT_LT(p.Report.SurfaceCoverage, 1e-9);
}

TEST(HarmonicPrimalization, CubeTwoPlanesPerAxis)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  const Primalized p = Primalize(r, std::vector<std::array<int, 2>>(6, { 2, 2 }));
  EXPECT_EQ(r.Layout.Hexes.size(), 8u);
  EXPECT_EQ(p.Mesh.Hexes.size(), 8u * 4 * 4 * 4);
  EXPECT_TRUE(p.Report.Valid()) << p.Report.Describe();
  EXPECT_GT(p.Report.MinScaledJacobian, 0.99);
  EXPECT_EQ(p.Report.FeatureNodesMissing + p.Report.FeatureArcsMissing, 0);
}

TEST(MeshExport, EachCubeFaceIsOnePatchOfItsQuads)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  const Primalized p = CubeLattice(r);
  const std::vector<int> patches = dsm::SurfacePatches(r.Domain.Surface, r.Domain.Features);
  const dsm::BoundaryGroups b =
    dsm::FindBoundaryGroups(p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, patches, { { "sides", { 0, 1 } } });
  EXPECT_EQ(b.Patches, 6);
  ASSERT_EQ(b.Faces.size(), 6u * 64);
  std::vector<int> perPatch(6, 0);
  for (const auto& f : b.Faces)
  {
    ++perPatch[size_t(f.Patch)];
    // The quad's outward normal is its patch's: the patch of the input triangles it lies on.
    const auto& hex = p.Mesh.Hexes[size_t(f.Hex)];
    const auto corner = [&](int k) { return p.Mesh.Points[size_t(hex[size_t(dsm::HexFaces[f.Face][k])])]; };
    const dsm::Vec3 normal = (corner(2) - corner(0)).cross(corner(3) - corner(1)).normalized();
    const dsm::Vec3 centroid = (corner(0) + corner(1) + corner(2) + corner(3)) / 4;
    EXPECT_NEAR(centroid.cwiseAbs().maxCoeff(), 0.5, 1e-9);
    int axis = 0;
    centroid.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(std::abs(normal[axis]), 1, 1e-9);
  }
  EXPECT_EQ(perPatch, std::vector<int>(6, 64));
  EXPECT_THROW(dsm::FindBoundaryGroups(p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, patches, { { "top", { 6 } } }),
    dsm::InputError);
  EXPECT_THROW(dsm::FindBoundaryGroups(p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, patches, { { "a b", { 0 } } }),
    dsm::InputError);
}

TEST(HarmonicPrimalization, CylinderOGrid)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    CylinderOGridSheets()));
  const Primalized p = Primalize(r, std::vector<std::array<int, 2>>(5, { 2, 2 }));
  EXPECT_EQ(p.Mesh.Hexes.size(), 10u * 64);
  EXPECT_TRUE(p.Report.Valid()) << p.Report.Describe();
  EXPECT_EQ(p.Report.FeatureArcsMissing, 0); // the two rims
  EXPECT_LT(p.Report.BoundaryDistance, 0.005);
  EXPECT_LT(p.Report.SurfaceCoverage, 0.05); // the rims' chords
  // The lattice itself, before any adjustment: 0.82, as even in every quadrant as the design
  // (0.16 while the top rim's start, inside a boundary dual face, was taken for its center).
  EXPECT_GT(p.Report.MinScaledJacobian, 0.8);
  std::cout << "cylinder O-grid: min scaled Jacobian " << p.Report.MinScaledJacobian << ", mean "
            << p.Report.MeanScaledJacobian << std::endl;
}

TEST(HarmonicPrimalization, SphereWithOffsetSheet)
{
  const ChainRun r = RunConfiguration(Configuration("sphere.off",
    R"({"type": "offset", "distance": 0.15},)" + CenterPlanes(), R"("target_edge_length": 0.05,)"));
  const Primalized p = Primalize(r, std::vector<std::array<int, 2>>(4, { 2, 2 }));
  EXPECT_EQ(p.Mesh.Hexes.size(), 7u * 64);
  EXPECT_TRUE(p.Report.Valid()) << p.Report.Describe();
  EXPECT_LT(p.Report.BoundaryDistance, 0.005);
  EXPECT_LT(p.Report.SurfaceCoverage, 0.05); // the sphere's chords
  EXPECT_GT(p.Report.MinScaledJacobian, 0.74);  // the README's 0.758 (Data/sphere-offset.json)
  EXPECT_GT(p.Report.MeanScaledJacobian, 0.88); // the README's 0.896
  std::cout << "sphere: min scaled Jacobian " << p.Report.MinScaledJacobian << ", mean "
            << p.Report.MeanScaledJacobian << std::endl;
}

// Mechanical parts with their shipped configurations, every feature kept: CGAL's cross-shaped
// plate (the plus sign's five squares, one layer), its pipe (a tube, genus 1: a cylinder sheet in
// the wall and three planes make a ring of four layout hexes), our pocket plate (a floor thinner
// than a tet, a sheet inside it) and CGAL's joint (genus 2: a cylinder sheet around each hole).
// The quality floors are the README's figures less a small margin.
struct PartCase
{
  const char* Configuration;
  size_t LayoutHexes, LayoutVertices, Sheets;
  int FeatureNodes, FeatureArcs;
  double MinScaledJacobian, MeanScaledJacobian;
  double SurfaceCoverage; // the chords of curved faces leave some of the surface out
};

class MechanicalParts : public ::testing::TestWithParam<PartCase>
{
};

TEST_P(MechanicalParts, ValidMeshesThatKeepEveryFeature)
{
  const PartCase c = GetParam();
  const ChainRun r = RunDataConfiguration(c.Configuration);
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(r.Layout.Hexes.size(), c.LayoutHexes);
  EXPECT_EQ(r.Layout.Points.size(), c.LayoutVertices);
  ASSERT_EQ(r.Sheets.size(), c.Sheets);
  // The whole chain as the filter runs it (dsm::Primalize, default options).
  const dsm::PrimalizationResult p = dsm::Primalize(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets),
    std::vector<std::array<int, 2>>(c.Sheets, { 2, 2 }), r.Domain.Features);
  ASSERT_TRUE(p.Accepted()) << p.Refusal;
  EXPECT_EQ(p.Mesh.Hexes.size(), c.LayoutHexes * 64);
  // Checked again, independently of the primalization's own report.
  dsm::HexMeshReport check = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(check, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  EXPECT_TRUE(check.Valid()) << check.Describe();
  EXPECT_EQ(check.FeatureNodes, c.FeatureNodes);
  EXPECT_EQ(check.FeatureArcs, c.FeatureArcs);
  EXPECT_EQ(check.FeatureNodesMissing + check.FeatureArcsMissing, 0) << check.Describe();
  EXPECT_LT(check.BoundaryDistance, 0.005);
  EXPECT_LT(check.SurfaceCoverage, c.SurfaceCoverage);
  EXPECT_GT(check.MinScaledJacobian, c.MinScaledJacobian);
  EXPECT_GT(check.MeanScaledJacobian, c.MeanScaledJacobian);
  std::cout << c.Configuration << ": " << p.Mesh.Hexes.size() << " hexes, min scaled Jacobian "
            << check.MinScaledJacobian << ", mean " << check.MeanScaledJacobian << ", surface coverage "
            << check.SurfaceCoverage << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Data, MechanicalParts,
  ::testing::Values(PartCase{ "cross-plate.json", 5, 24, 7, 24, 36, 0.99, 0.999, 0.01 },
    PartCase{ "pipe-ring.json", 4, 16, 4, 0, 4, 0.975, 0.975, 0.01 },
    PartCase{ "pocket-plate.json", 17, 48, 8, 16, 24, 0.95, 0.995, 0.001 },
    PartCase{ "joint.json", 19, 50, 8, 12, 22, 0.64, 0.94, 0.015 }),
  [](const ::testing::TestParamInfo<PartCase>& info) { return TestNameOf(info.param.Configuration); });

// CGAL's joint at the size of the paper's published mesh (2,010 hexes, min 0.249, mean 0.927):
// hex edges of about 0.052 (dsm-mesh --edge-length 0.052) give 1,944, every feature kept. The
// quality issue asks for min >= 0.35 and mean >= 0.93 there; the floors are the README's
// figures (0.657, 0.969) less a small margin.
TEST(HarmonicPrimalization, JointAtThePapersSizeBeatsItsPublishedMesh)
{
  const ChainRun r = RunDataConfiguration("joint.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  dsm::PrimalizationOptions options;
  options.TargetEdgeLength = 0.052;
  const dsm::PrimalizationResult p = dsm::Primalize(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets),
    std::vector<std::array<int, 2>>(r.Sheets.size(), { 2, 2 }), r.Domain.Features, options);
  ASSERT_TRUE(p.Accepted()) << p.Refusal;
  EXPECT_GT(p.Mesh.Hexes.size(), 1800u);
  EXPECT_LT(p.Mesh.Hexes.size(), 2200u);
  dsm::HexMeshReport check = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(check, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  EXPECT_TRUE(check.Valid()) << check.Describe();
  EXPECT_EQ(check.FeatureNodes, 12);
  EXPECT_EQ(check.FeatureArcs, 22);
  EXPECT_EQ(check.FeatureNodesMissing + check.FeatureArcsMissing, 0) << check.Describe();
  EXPECT_GT(check.MinScaledJacobian, 0.63);
  EXPECT_GT(check.MeanScaledJacobian, 0.96);
  std::cout << "joint at edge 0.052: " << p.Mesh.Hexes.size() << " hexes, min " << check.MinScaledJacobian << ", mean "
            << check.MeanScaledJacobian << std::endl;
}

// CGAL's fandisk with the shipped feature-preserving design (Data/fandisk.json): the lattice
// has folds where thin layers meet the creases; the whole chain as the filter runs it
// (dsm::Primalize, default options) must give a valid mesh with every feature.
TEST(HarmonicPrimalization, FandiskKeepsEveryFeatureAfterTheFinalAdjustment)
{
  const ChainRun r = RunDataConfiguration("fandisk.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  EXPECT_EQ(r.Layout.Hexes.size(), 39u);
  EXPECT_EQ(r.Layout.Points.size(), 101u);
  ASSERT_EQ(r.Sheets.size(), 14u);
  const dsm::PrimalizationResult p = dsm::Primalize(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets),
    std::vector<std::array<int, 2>>(14, { 2, 2 }), r.Domain.Features);
  std::cout << p.Timings << p.Report.Describe() << std::endl;
  ASSERT_TRUE(p.Accepted()) << p.Refusal;
  EXPECT_EQ(p.Mesh.Hexes.size(), 39u * 64);
  EXPECT_GT(p.Adjustment.BelowFloorBefore, 0); // the lattice is not valid by itself
  const dsm::HexMeshReport& after = p.Report;
  EXPECT_TRUE(after.Valid()) << after.Describe();
  EXPECT_EQ(after.BelowFloorCells, 0);
  EXPECT_GT(after.MinScaledJacobian, 0.03); // the README's 0.035
  EXPECT_GT(after.MeanScaledJacobian, 0.955); // the README's 0.964
  EXPECT_GT(after.Percentile1ScaledJacobian, 0.55); // the README's 0.61
  EXPECT_GT(after.Percentile5ScaledJacobian, 0.78); // the README's 0.82
  EXPECT_EQ(after.FeatureNodes, 24);
  EXPECT_EQ(after.FeatureArcs, 34);
  EXPECT_EQ(after.FeatureNodesMissing + after.FeatureArcsMissing, 0) << after.Describe();
  EXPECT_LT(after.BoundaryDistance, 0.005);
  EXPECT_LT(after.SurfaceCoverage, 0.03); // chords of the curved faces
}

// Fandisk's 3D maps: no folded tet is left with all four corners on its cell's faces (no free
// vertex could open it; there were 439 such tets, and the report, which counted only tets with a
// free vertex, did not show them), and the report counts every folded tet, as counted here
// independently from the maps' tets and values.
TEST(HarmonicPrimalization, FandiskMapsKeepNoFoldBetweenBoundaryPointsAndReportEveryFold)
{
  const ChainRun r = RunDataConfiguration("fandisk.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  const dsm::PrimalizationMaps maps = MapsOf(r);
  int folded = 0, betweenBoundaryPoints = 0;
  for (const dsm::DualCellMap& cell : maps.Cells)
  {
    std::map<std::array<int, 3>, int> uses; // a triangle one tet uses is on the cell's faces
    for (const auto& t : cell.Tets)
      for (const auto& f : dsm::TetFaces)
        ++uses[dsm::SortedFace({ t[f[0]], t[f[1]], t[f[2]] })];
    std::vector<char> onFaces(cell.Points.size(), 0);
    for (const auto& [triangle, count] : uses)
      if (count == 1)
        for (int p : triangle)
          onFaces[size_t(p)] = 1;
    for (const auto& t : cell.Tets)
    {
      const dsm::Vec3& a = cell.UVW[size_t(t[0])];
      if ((cell.UVW[size_t(t[1])] - a).cross(cell.UVW[size_t(t[2])] - a).dot(cell.UVW[size_t(t[3])] - a) > 0)
        continue;
      ++folded;
      betweenBoundaryPoints += std::all_of(t.begin(), t.end(), [&](int p) { return onFaces[size_t(p)]; });
    }
  }
  EXPECT_EQ(betweenBoundaryPoints, 0);
  EXPECT_EQ(dsm::InvertedMapTets(maps), folded);
  EXPECT_LE(folded, 60); // 52 on 2026-12-21, each with a free vertex the untangling could not place
  EXPECT_NE(maps.Timings.find(" -> " + std::to_string(folded) + "\n"), std::string::npos) << maps.Timings;
}

// With RemeshFoldedCells the O-grid's 3D maps are injective: the edge splits leave 45 folded
// tets, slivers of the refined mesh with their four corners on one face of their cell, flat in
// space and in the map, which no free point could open; the cells that keep them are remeshed
// inside their faces (TetGen, with a minimum dihedral angle) and mapped again. The faces stay,
// so the 2D maps are the same, and the lattice is valid.
TEST(HarmonicPrimalization, OGridMapsAreInjectiveAfterTheFoldedCellsAreRemeshed)
{
  const ChainRun r = RunDataConfiguration("cylinder-ogrid.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  dsm::PrimalizationMaps maps = MapsOf(r);
  EXPECT_GT(dsm::InvertedMapTets(maps), 0) << "the default leaves folds here (45 on 2026-12-25)";
  const dsm::UntanglingOptions remeshing = dsm::CellMapUntangling(true);
  maps.Cells = dsm::ParameterizeDualCells(maps.Refined, maps.Faces, {}, remeshing);
  int folded = 0;
  for (const dsm::DualCellMap& cell : maps.Cells)
    for (const auto& t : cell.Tets)
    {
      const dsm::Vec3& a = cell.UVW[size_t(t[0])];
      folded += (cell.UVW[size_t(t[1])] - a).cross(cell.UVW[size_t(t[2])] - a).dot(cell.UVW[size_t(t[3])] - a) <= 0;
    }
  EXPECT_EQ(folded, 0);
  EXPECT_EQ(dsm::InvertedMapTets(maps), 0);
  const dsm::HexMesh mesh = dsm::GenerateHexLattice(maps.Refined, maps.Cells, std::vector<std::array<int, 2>>(5, { 2, 2 }));
  const dsm::HexMeshReport report = dsm::ValidateHexMesh(mesh.Points, mesh.Hexes);
  EXPECT_TRUE(report.Valid()) << report.Describe();
}

// The final adjustment does not follow the last digits of its input: fandisk's lattice, moved by
// 1e-12 of a hex edge (what another summation order would change), ends with nearly the same
// mean and 1st percentile (before each round of the shape optimization converged and step 5b
// gave the neighbours of the worst hexes back their quality, the mean went from 0.937 to 0.959),
// and no seed loses the minimum to its neighbours' gains (dsm-benchmark-adjustment prints more).
TEST(HarmonicPrimalization, FandiskFinalAdjustmentDoesNotFollowTheLastDigits)
{
  const ChainRun r = RunDataConfiguration("fandisk.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  const dsm::PrimalizationMaps maps = MapsOf(r);
  const dsm::HexMesh lattice =
    dsm::GenerateHexLattice(maps.Refined, maps.Cells, std::vector<std::array<int, 2>>(r.Sheets.size(), { 2, 2 }));
  double meanLow = 1, meanHigh = 0, firstLow = 1, firstHigh = 0;
  for (unsigned seed = 0; seed < 3; ++seed)
  {
    dsm::HexMesh mesh = lattice;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-1e-12 * 0.05, 1e-12 * 0.05);
    if (seed > 0)
      for (auto& p : mesh.Points)
        p += dsm::Vec3(jitter(random), jitter(random), jitter(random));
    dsm::SmoothHexMesh(mesh.Points, mesh.Hexes, maps.Boundary, maps.Features, dsm::FinalAdjustmentOptions{});
    const dsm::HexMeshReport report = dsm::ValidateHexMesh(mesh.Points, mesh.Hexes);
    ASSERT_TRUE(report.Valid()) << "seed " << seed << ": " << report.Describe();
    EXPECT_GT(report.MinScaledJacobian, 0.02) << "seed " << seed;
    meanLow = std::min(meanLow, report.MeanScaledJacobian);
    meanHigh = std::max(meanHigh, report.MeanScaledJacobian);
    firstLow = std::min(firstLow, report.Percentile1ScaledJacobian);
    firstHigh = std::max(firstHigh, report.Percentile1ScaledJacobian);
  }
  std::cout << "mean " << meanLow << "-" << meanHigh << ", 1st percentile " << firstLow << "-" << firstHigh << std::endl;
  EXPECT_GT(meanLow, 0.955);
  EXPECT_LT(meanHigh - meanLow, 0.005);
  EXPECT_GT(firstLow, 0.55);
  EXPECT_LT(firstHigh - firstLow, 0.06);
}

// What D5 reports is real: let through (minimum angle 0), the cube whose top edge runs straight
// along two sides of one boundary layout quad is refused, a hex at that corner flat.
TEST(Primalization, ACornerD5ReportsIsFlatInTheMesh)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off",
    CenterPlanes() + "," + Plane(0.125, 0.5, 0, 0.5, -std::sqrt(0.75), 0), R"("thresholds": {"min_angle": 0},)"));
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  const dsm::PrimalizationResult p = dsm::Primalize(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets),
    std::vector<std::array<int, 2>>(4, { 2, 2 }), r.Domain.Features, {}, r.Configuration.Thresholds);
  EXPECT_FALSE(p.Accepted()) << p.Report.Describe();
  int flatAtTheCorner = 0;
  for (size_t h = 0; h < p.Mesh.Hexes.size(); ++h)
  {
    dsm::Vec3 center = dsm::Vec3::Zero();
    for (int k : p.Mesh.Hexes[h])
      center += p.Mesh.Points[k] / 8;
    flatAtTheCorner += dsm::HexScaledJacobian(p.Mesh.Points, p.Mesh.Hexes[h]) < dsm::DefaultScaledJacobianFloor &&
      (center - dsm::Vec3(0.0625, 0.45, 0.45)).norm() < 0.15;
  }
  EXPECT_GT(flatAtTheCorner, 0) << p.Refusal;
}

TEST(Primalization, CountsItsHexesBeforeMakingThemAndRefusesPastTheLimit)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off", CylinderOGridSheets()));
  const dsm::PrimalizationMaps maps = MapsOf(r);
  const std::vector<std::array<int, 2>> subdivisions{ { 1, 2 }, { 2, 1 }, { 1, 1 }, { 2, 2 }, { 1, 3 } };
  const double counted = dsm::CountLatticeHexes(maps.Cells, subdivisions);
  EXPECT_EQ(counted, double(dsm::GenerateHexLattice(maps.Refined, maps.Cells, subdivisions).Hexes.size()));
  dsm::PrimalizationOptions options;
  options.MaximumHexes = counted - 1;
  try
  {
    dsm::PrimalizeWithMaps(maps, subdivisions, options);
    ADD_FAILURE() << "made more hexes than the limit";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("more than the limit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-hexes"), std::string::npos) << e.what();
  }
  options.MaximumHexes = counted;
  EXPECT_TRUE(dsm::PrimalizeWithMaps(maps, subdivisions, options).Accepted());
}

TEST(Primalization, RefusesAMeshBelowTheFloorAndReusesItsMaps)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off", CylinderOGridSheets()));
  const dsm::PrimalizationMaps maps = MapsOf(r);
  const std::vector<std::array<int, 2>> subdivisions(5, { 2, 2 });
  const dsm::PrimalizationResult accepted = dsm::PrimalizeWithMaps(maps, subdivisions, {});
  ASSERT_TRUE(accepted.Accepted()) << accepted.Refusal;
  EXPECT_EQ(accepted.Mesh.Hexes.size(), 640u);
  EXPECT_NE(accepted.Timings.find("final adjustment (4.3)"), std::string::npos);
  // The same maps again: the same mesh, point for point.
  const dsm::PrimalizationResult again = dsm::PrimalizeWithMaps(maps, subdivisions, {});
  ASSERT_EQ(again.Mesh.Points.size(), accepted.Mesh.Points.size());
  for (size_t v = 0; v < again.Mesh.Points.size(); ++v)
    ASSERT_EQ(again.Mesh.Points[v], accepted.Mesh.Points[v]) << v;
  // A floor above the O-grid's worst hex (0.84): refused, saying how many are below it.
  dsm::PrimalizationOptions strict;
  strict.Adjustment.ScaledJacobianFloor = 0.95;
  const dsm::PrimalizationResult refused = dsm::PrimalizeWithMaps(maps, subdivisions, strict);
  EXPECT_FALSE(refused.Accepted());
  EXPECT_NE(refused.Refusal.find("not valid"), std::string::npos) << refused.Refusal;
  EXPECT_NE(refused.Refusal.find("below the floor 0.95 " + std::to_string(refused.Report.BelowFloorCells)),
    std::string::npos) << refused.Refusal;
  EXPECT_GT(refused.Report.BelowFloorCells, 0);
  // The override wins over the sheets' subdivisions.
  dsm::PrimalizationOptions one;
  one.SubdivisionOverride = 1;
  EXPECT_EQ(dsm::PrimalizeWithMaps(maps, subdivisions, one).Mesh.Hexes.size(), 80u);
  one.SubdivisionOverride = dsm::MaximumSubdivisions + 1;
  EXPECT_THROW(dsm::ChooseSubdivisions(maps, subdivisions, one), dsm::InputError);
}

// The 2D and 3D maps shared by two processes (MapSharing, as the filter does over MPI ranks),
// run one after the other: each maps every other dual face and cell. The first, given no face
// share, maps the rest of the faces itself; the second reads the first's faces, maps only its
// own and hands over its shares; the first, run again with them, has the maps and the mesh a
// single process makes, number for number. A cell share cut short, or that is no share, is
// mapped again there.
TEST(Primalization, SharedMapsAreTheMapsOfOneProcess)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off", CylinderOGridSheets()));
  const auto ids = dsm::SheetIds(r.Sheets);
  const dsm::PrimalizationMaps alone = dsm::ComputePrimalizationMaps(r.Domain.Tets, r.Values, ids, r.Domain.Features);
  const auto everyOther = [](int rank) {
    return [rank](const std::vector<size_t>& sizes) {
      std::vector<char> mine(sizes.size(), 0);
      for (size_t i = size_t(rank); i < sizes.size(); i += 2)
        mine[i] = 1;
      return mine;
    };
  };
  const auto process = [&](int rank, const std::string& facesIn, const std::string& cellsIn, std::string* facesOut,
                         std::string* cellsOut) {
    const auto give = [](const std::string& in, std::string* out) {
      return [in, out](const std::string& mine) {
        if (out)
          *out = mine;
        return in.empty() ? std::vector<std::string>{} : std::vector<std::string>{ in };
      };
    };
    const dsm::MapSharing sharing{ [] { return true; }, everyOther(rank), give(facesIn, facesOut), give(cellsIn, cellsOut) };
    return dsm::ComputePrimalizationMaps(r.Domain.Tets, r.Values, ids, r.Domain.Features, {}, {}, {}, sharing);
  };
  const size_t faces = alone.Faces.size(), cells = alone.Cells.size();
  const auto line = [](const char* maps, size_t here, size_t all, const char* what, size_t again) {
    return std::string(maps) + " maps shared by 2 processes: " + std::to_string(here) + " of " + std::to_string(all) +
      " dual " + what + " mapped here, " + std::to_string(again) + " again";
  };
  std::string firstFaces, secondFaces, secondCells;
  const dsm::PrimalizationMaps first = process(0, "not a share", "", &firstFaces, nullptr);
  EXPECT_NE(first.Timings.find(line("2D", faces - faces / 2, faces, "faces", faces / 2)), std::string::npos) << first.Timings;
  const dsm::PrimalizationMaps second = process(1, firstFaces, "", &secondFaces, &secondCells);
  EXPECT_NE(second.Timings.find(line("2D", faces / 2, faces, "faces", 0)), std::string::npos) << second.Timings;
  ASSERT_FALSE(secondCells.empty());
  const std::vector<std::array<int, 2>> subdivisions(5, { 2, 2 });
  const dsm::PrimalizationResult expected = dsm::PrimalizeWithMaps(alone, subdivisions, {});
  ASSERT_TRUE(expected.Accepted()) << expected.Refusal;
  for (const std::string& given : { secondCells, secondCells.substr(0, secondCells.size() / 2), std::string("not a share") })
  {
    const dsm::PrimalizationMaps shared = process(0, secondFaces, given, nullptr, nullptr);
    const bool whole = given.size() == secondCells.size();
    EXPECT_NE(shared.Timings.find(line("2D", faces - faces / 2, faces, "faces", 0)), std::string::npos) << shared.Timings;
    EXPECT_NE(shared.Timings.find(line("3D", cells - cells / 2, cells, "cells", whole ? 0 : cells / 2)), std::string::npos)
      << shared.Timings;
    ASSERT_EQ(shared.Faces.size(), alone.Faces.size());
    for (size_t f = 0; f < faces; ++f)
    {
      EXPECT_EQ(shared.Faces[f].Points, alone.Faces[f].Points) << f;
      EXPECT_EQ(shared.Faces[f].Triangles, alone.Faces[f].Triangles) << f;
      EXPECT_EQ(shared.Faces[f].UV, alone.Faces[f].UV) << f;
      EXPECT_EQ(shared.Faces[f].CornerPoints, alone.Faces[f].CornerPoints) << f;
      EXPECT_EQ(shared.Faces[f].DualEdgeSheets, alone.Faces[f].DualEdgeSheets) << f;
    }
    ASSERT_EQ(shared.Cells.size(), alone.Cells.size());
    for (size_t c = 0; c < cells; ++c)
    {
      EXPECT_EQ(shared.Cells[c].Points, alone.Cells[c].Points) << c;
      EXPECT_EQ(shared.Cells[c].Tets, alone.Cells[c].Tets) << c;
      EXPECT_EQ(shared.Cells[c].UVW, alone.Cells[c].UVW) << c;
      EXPECT_EQ(shared.Cells[c].CornerPoints, alone.Cells[c].CornerPoints) << c;
      EXPECT_EQ(shared.Cells[c].Polyhedron.Corners, alone.Cells[c].Polyhedron.Corners) << c;
    }
    const dsm::PrimalizationResult mesh = dsm::PrimalizeWithMaps(shared, subdivisions, {});
    ASSERT_TRUE(mesh.Accepted()) << mesh.Refusal;
    EXPECT_EQ(mesh.Mesh.Points, expected.Mesh.Points);
    EXPECT_EQ(mesh.Mesh.Hexes, expected.Mesh.Hexes);
  }
}

// A face's error goes with its share: the process that reads it has the verdict the one that met
// it has (here a face that is not a disk, with its place, so a resolution error). A share cut
// short or of another refined mesh fills nothing.
TEST(DualFaceParameterization, ASharedFaceCarriesItsError)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  dsm::DualFaceAttempts met = dsm::GroupDualFaces(refined);
  ASSERT_GT(met.Faces.size(), 2u);
  met.Errors[1] = "dual face " + met.Faces[1].Code + " is not a disk";
  met.Unresolved[1] = { dsm::Vec3(0.5, 0.5, 0.5) };
  std::vector<char> which(met.Faces.size(), 0);
  which[1] = 1;
  const std::string share = dsm::WriteFaceMaps(met, which, refined);
  dsm::DualFaceAttempts read = dsm::GroupDualFaces(refined);
  for (const std::string& bad : { share.substr(0, share.size() - 1), std::string(share.size(), '\0') })
  {
    EXPECT_THROW(dsm::ReadFaceMaps(read, bad, refined), dsm::InputError);
    EXPECT_TRUE(read.Errors[1].empty());
  }
  EXPECT_EQ(dsm::ReadFaceMaps(read, share, refined), std::vector<int>{ 1 });
  dsm::MapEachDualFace(read, refined, r.Domain.Features, [&] {
    std::vector<char> rest(which.size(), 1);
    rest[1] = 0;
    return rest;
  }());
  try
  {
    dsm::CombineDualFaces(std::move(read));
    ADD_FAILURE() << "a face's error in a share was lost";
  }
  catch (const dsm::ResolutionError& e)
  {
    EXPECT_EQ(std::string(e.what()), met.Errors[1]);
    ASSERT_EQ(e.Where.size(), 1u);
    EXPECT_EQ(e.Where[0], dsm::Vec3(0.5, 0.5, 0.5));
  }
}

TEST(HarmonicPrimalization, SubdivisionsFromATargetEdgeLength)
{
  // Planes through the center of the unit cube: each side spans 0.5, so h = 0.125 -> 4.
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  const dsm::RefinedMesh refined = dsm::RefineConforming(r.Domain.Tets, r.Values);
  const auto faces = dsm::ParameterizeDualFaces(refined, r.Domain.Features);
  const auto cells = dsm::ParameterizeDualCells(refined, faces);
  const auto subdivisions = dsm::SubdivisionsForEdgeLength(refined, cells, 3, 0.125);
  for (const auto& s : subdivisions)
    EXPECT_EQ(s, (std::array<int, 2>{ 4, 4 }));
  // 0.5 / 64 is the finest length a side takes; finer is an error that names the count.
  EXPECT_NO_THROW(dsm::SubdivisionsForEdgeLength(refined, cells, 3, 0.5 / 64));
  try
  {
    dsm::SubdivisionsForEdgeLength(refined, cells, 3, 1e-300);
    ADD_FAILURE() << "1e-300 accepted";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("needs 5e+299 subdivisions"), std::string::npos) << e.what();
  }
  for (double bad : { 0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity() })
    EXPECT_THROW(dsm::SubdivisionsForEdgeLength(refined, cells, 3, bad), dsm::InputError) << bad;
  const dsm::HexMesh mesh = dsm::GenerateHexLattice(refined, cells, subdivisions);
  EXPECT_EQ(mesh.Hexes.size(), 512u);
  EXPECT_TRUE(dsm::ValidateHexMesh(mesh.Points, mesh.Hexes).Valid());
}

// The final adjustment's per-vertex lists (a vertex's hexes, its neighbours) as compressed rows:
// in the order given, or sorted without repeats; an item with no entries has an empty row.
TEST(CompressedRows, RowsKeepTheOrderGivenOrAreSortedWithoutRepeats)
{
  const std::vector<std::pair<int, int>> pairs{ { 2, 7 }, { 0, 5 }, { 2, 3 }, { 0, 5 }, { 2, 7 }, { 0, 1 } };
  const auto emitAll = [&pairs](const auto& emit) {
    for (const auto& [item, entry] : pairs)
      emit(item, entry);
  };
  const auto rowOf = [](const dsm::CompressedRows& a, size_t i) { return std::vector<int>(a[i].begin(), a[i].end()); };
  const dsm::CompressedRows ordered(4, emitAll, false), unique(4, emitAll, true);
  ASSERT_EQ(ordered.size(), 4u);
  EXPECT_EQ(rowOf(ordered, 0), (std::vector<int>{ 5, 5, 1 }));
  EXPECT_TRUE(ordered[1].empty());
  EXPECT_EQ(rowOf(ordered, 2), (std::vector<int>{ 7, 3, 7 }));
  EXPECT_EQ(rowOf(unique, 0), (std::vector<int>{ 1, 5 }));
  EXPECT_EQ(rowOf(unique, 2), (std::vector<int>{ 3, 7 }));
  EXPECT_EQ(unique[2].size(), 2u);
  EXPECT_EQ(unique[2][1], 7);
  EXPECT_TRUE(unique[1].empty() && unique[3].empty());
}

TEST(HexSmoothing, ImprovesTheOGridAndKeepsItValidAndOnItsFeatures)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off",
    CylinderOGridSheets()));
  Primalized p = Primalize(r, std::vector<std::array<int, 2>>(5, { 2, 2 }));
  const auto result = dsm::SmoothHexMesh(p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features, 10);
  dsm::HexMeshReport after = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(after, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  std::cout << "smoothing: min scaled Jacobian " << result.MinScaledJacobianBefore << " -> " << result.MinScaledJacobianAfter
            << " (" << result.AcceptedMoves << " moves, " << result.RejectedMoves << " rejected); mean "
            << p.Report.MeanScaledJacobian << " -> " << after.MeanScaledJacobian << std::endl;
  EXPECT_TRUE(after.Valid()) << after.Describe();
  EXPECT_GE(after.MinScaledJacobian, p.Report.MinScaledJacobian);
  EXPECT_GT(after.MinScaledJacobian, 0.845); // the README's 0.857
  EXPECT_GT(after.MeanScaledJacobian, 0.955); // the README's 0.962
  EXPECT_EQ(after.FeatureArcsMissing, 0);
  EXPECT_LT(after.BoundaryDistance, 1e-6);
  EXPECT_LT(after.SurfaceCoverage, 0.05); // chords of the cylinder's rims
}

// The shipped O-grid (Data/cylinder-ogrid.json) with `perSide` subdivisions on every sheet side,
// through the one entry point; the report and the timings printed.
namespace
{
dsm::PrimalizationResult PrimalizeShippedOGrid(int perSide)
{
  const ChainRun r = RunDataConfiguration("cylinder-ogrid.json");
  EXPECT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  dsm::PrimalizationResult p = dsm::Primalize(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets),
    std::vector<std::array<int, 2>>(r.Sheets.size(), { perSide, perSide }), r.Domain.Features);
  std::cout << p.Report.Describe() << "\n" << p.Timings << std::endl;
  return p;
}
}

// The shipped O-grid at 8 per side, 41k hexes, as the README's quality table prints it: the
// minimum does not drop as the mesh gets finer, and the mean rises.
TEST(HarmonicPrimalization, CylinderOGridAtEightPerSideKeepsItsQuality)
{
  const dsm::PrimalizationResult p = PrimalizeShippedOGrid(8);
  ASSERT_TRUE(p.Accepted()) << p.Refusal;
  EXPECT_EQ(p.Mesh.Hexes.size(), 10u * 16 * 16 * 16);
  EXPECT_GT(p.Report.MinScaledJacobian, 0.85);           // the README's 0.860
  EXPECT_GT(p.Report.Percentile1ScaledJacobian, 0.97);   // 0.976
  EXPECT_GT(p.Report.Percentile5ScaledJacobian, 0.99);   // 0.993
  EXPECT_GT(p.Report.MeanScaledJacobian, 0.995);         // 0.996
  EXPECT_EQ(p.Report.FeatureNodesMissing + p.Report.FeatureArcsMissing, 0) << p.Report.Describe();
}

// The quality issue's large case: 1.25M hexes, the figures the README gives for it as floors.
// Its time and peak memory are the benchmark's (scripts/quality-table), not asserted here.
TEST(HarmonicPrimalization, CylinderOGridAtTwentyFivePerSideKeepsItsQuality)
{
  const dsm::PrimalizationResult p = PrimalizeShippedOGrid(25);
  ASSERT_TRUE(p.Accepted()) << p.Refusal;
  EXPECT_EQ(p.Mesh.Hexes.size(), 10u * 50 * 50 * 50);
  EXPECT_TRUE(p.Adjustment.StartMovesTaken);
  EXPECT_GT(p.Report.MinScaledJacobian, 0.85);           // the README's 0.861
  EXPECT_GT(p.Report.Percentile1ScaledJacobian, 0.99);   // 0.993
  EXPECT_GT(p.Report.Percentile5ScaledJacobian, 0.993);  // 0.996
  EXPECT_GT(p.Report.MeanScaledJacobian, 0.997);         // 0.998
  EXPECT_EQ(p.Report.FeatureNodesMissing + p.Report.FeatureArcsMissing, 0) << p.Report.Describe();
}

// Step 3 of the final adjustment (the untangler's energy continued as a smoother): on the
// O-grid it raises the mean, never lowers the worst hex, keeps the rims; without it the mesh is
// worse on both counts.
TEST(HexSmoothing, ShapeOptimizationRaisesTheMeanAndNeverLowersTheWorst)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off", CylinderOGridSheets()));
  const Primalized p = Primalize(r, std::vector<std::array<int, 2>>(5, { 2, 2 }));
  std::vector<dsm::Vec3> with = p.Mesh.Points, without = p.Mesh.Points;
  dsm::FinalAdjustmentOptions options, off;
  off.ShapeOptimizationRounds = 0;
  const auto result = dsm::SmoothHexMesh(with, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features, options);
  const auto plain = dsm::SmoothHexMesh(without, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features, off);
  EXPECT_GT(result.ShapeRoundsKept, 0);
  EXPECT_EQ(plain.ShapeRoundsKept, 0);
  EXPECT_GT(result.MeanAfterShapeOptimization, result.MeanBeforeShapeOptimization + 0.01);
  dsm::HexMeshReport a = dsm::ValidateHexMesh(with, p.Mesh.Hexes), b = dsm::ValidateHexMesh(without, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(a, with, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  EXPECT_TRUE(a.Valid() && a.FeaturesKept()) << a.Describe();
  EXPECT_GE(a.MinScaledJacobian, b.MinScaledJacobian);
  EXPECT_GT(a.MeanScaledJacobian, b.MeanScaledJacobian);
  std::cout << "with shape optimization: min " << a.MinScaledJacobian << ", mean " << a.MeanScaledJacobian
            << "; without: min " << b.MinScaledJacobian << ", mean " << b.MeanScaledJacobian << std::endl;
}

TEST(HexSmoothing, UntanglesFoldedHexesAndSaysWhereTheyWere)
{
  // Fold the mesh as a non-injective 3D map would: interior vertices pushed through the
  // opposite faces of their hexes.
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  Primalized p = CubeLattice(r);
  ASSERT_TRUE(p.Report.Valid());
  const double edge = 1.0 / 8;
  int folded = 0;
  for (auto& x : p.Mesh.Points)
    if (x.cwiseAbs().maxCoeff() < 0.5 - 1e-6 && std::abs(x.x() - x.y()) < 1e-6 && ++folded % 2)
      x += dsm::Vec3(1.3 * edge, -0.6 * edge, 0.4 * edge);
  const dsm::HexMeshReport tangled = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  ASSERT_GT(tangled.InvertedCells, 0);
  const std::string where = dsm::DescribeDegenerateHexes(p.Mesh, p.Cells, 0, [](const dsm::ElementCode& code) {
    return dsm::SpellCode(code, { 0, 1, 2, 3, 4, 5 }, { "x-", "x+" });
  }, 2);
  std::cout << tangled.InvertedCells << " inverted hexes:\n" << where;
  EXPECT_NE(where.find(") in layout cell "), std::string::npos);
  // The codes in the user's terms: the sheets' IDs and names the hex lies in front of and behind.
  EXPECT_NE(where.find(" = front of "), std::string::npos) << where;
  EXPECT_NE(where.find("'x-'"), std::string::npos) << where;
  EXPECT_NE(where.find(" at ("), std::string::npos);
  EXPECT_NE(where.find("and " + std::to_string(tangled.InvertedCells - 2) + " more"), std::string::npos);

  const auto result = dsm::SmoothHexMesh(p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features, 1);
  dsm::HexMeshReport after = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(after, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  std::cout << "untangling: min scaled Jacobian " << result.MinScaledJacobianBefore << " -> "
            << result.MinScaledJacobianAfter << std::endl;
  EXPECT_LT(result.MinScaledJacobianBefore, 0);
  EXPECT_TRUE(after.Valid()) << after.Describe();
  EXPECT_GT(after.MinScaledJacobian, 0.3);
  EXPECT_LT(after.BoundaryDistance, 1e-6);
  EXPECT_LT(after.SurfaceCoverage, 1e-6);
  EXPECT_EQ(after.FeatureNodesMissing + after.FeatureArcsMissing, 0);
  EXPECT_TRUE(dsm::DescribeDegenerateHexes(p.Mesh, p.Cells, dsm::DefaultScaledJacobianFloor).empty());
}

// A hex below the floor but not inverted (random cylinder seed 6008: 1e-11) makes the mesh invalid,
// and the refusal names it as it names an inverted one (it named none before).
TEST(HexSmoothing, ARefusalNamesADegenerateHexThatIsNotInverted)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  Primalized p = CubeLattice(r);
  const int h = 0;
  const int moved = p.Mesh.Hexes[h][6];
  const dsm::Vec3 from = p.Mesh.Points[size_t(moved)], to = p.Mesh.Points[size_t(p.Mesh.Hexes[h][0])];
  // Corner 6 moved towards corner 0 until the hex is nearly flat but not inverted.
  double valid = 0, inverted = 1.5;
  auto quality = [&](double t) {
    p.Mesh.Points[size_t(moved)] = from + t * (to - from);
    return dsm::HexScaledJacobian(p.Mesh.Points, p.Mesh.Hexes[h]);
  };
  ASSERT_LE(quality(inverted), 0);
  double q = 1;
  for (int i = 0; i < 200 && !(q > 0 && q < 1e-4); ++i)
  {
    const double t = 0.5 * (valid + inverted);
    q = quality(t);
    (q > 0 ? valid : inverted) = t;
  }
  ASSERT_GT(q, 0);
  ASSERT_LT(q, 1e-4);
  const dsm::HexMeshReport report = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  EXPECT_FALSE(report.Valid());
  EXPECT_EQ(report.InvertedCells, 0);
  const std::string where = dsm::DescribeDegenerateHexes(p.Mesh, p.Cells, dsm::DefaultScaledJacobianFloor);
  EXPECT_NE(where.find("hex " + std::to_string(h) + " (scaled Jacobian "), std::string::npos) << where;
  EXPECT_NE(where.find(") in layout cell "), std::string::npos) << where;
  EXPECT_TRUE(dsm::DescribeDegenerateHexes(p.Mesh, p.Cells, 0).find("hex " + std::to_string(h) + " ") == std::string::npos);
}

TEST(HexUntangling, OpensFoldsAllAtOnceWithoutSmoothing)
{
  // The interior mirrored (x -> -x): every hex in it inverted, and each vertex among mirrored
  // neighbours, so that moving single vertices opens nothing. No Laplacian sweeps either.
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  Primalized p = CubeLattice(r);
  ASSERT_TRUE(p.Report.Valid());
  for (auto& x : p.Mesh.Points)
    if (x.cwiseAbs().maxCoeff() < 0.5 - 1e-6)
      x.x() = -x.x();
  ASSERT_GT(dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes).InvertedCells, 100);
  const auto result = AdjustWithoutSmoothing(p, r);
  EXPECT_GT(result.BelowFloorBefore, 10);
  EXPECT_GT(result.UntangledVertices, 0); // the L-BFGS optimization ran, not only the local repair
  EXPECT_EQ(result.BelowFloorAfterUntangling, 0);
}

TEST(HexUntangling, SlidesBoundaryVerticesOnTheSurface)
{
  // A face vertex moved within its face past its neighbour folds the boundary hexes; with the
  // boundary fixed nothing could open them. The untangling slides it back, on the face.
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  Primalized p = CubeLattice(r);
  ASSERT_TRUE(p.Report.Valid());
  const double edge = 1.0 / 8;
  const auto& points = p.Mesh.Points;
  const int moved = int(std::find_if(points.begin(), points.end(), [](const dsm::Vec3& x) {
    return std::abs(x.x() + 0.5) < 1e-9 && std::abs(x.y()) < 0.3 && std::abs(x.z()) < 0.3;
  }) - points.begin());
  ASSERT_LT(moved, int(points.size())); // a vertex inside the face x = -0.5
  p.Mesh.Points[moved] += dsm::Vec3(0, 1.4 * edge, 0.6 * edge);
  const dsm::HexMeshReport tangled = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  ASSERT_GT(tangled.InvertedCells, 0);
  EXPECT_EQ(AdjustWithoutSmoothing(p, r).BelowFloorAfterUntangling, 0);
  EXPECT_NEAR(p.Mesh.Points[moved].x(), -0.5, 1e-9);
}

TEST(HexSmoothing, PutsBackFeaturesAndBoundaryVerticesAFoldMovedOff)
{
  // What a fold near a feature does to the lattice: a corner node and the vertices along one
  // cube edge slid onto a face, and a face vertex pushed inside.
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  Primalized p = CubeLattice(r);
  ASSERT_TRUE(p.Report.Valid());
  const double edge = 1.0 / 8;
  int inside = -1;
  for (int v = 0; v < int(p.Mesh.Points.size()); ++v)
  {
    dsm::Vec3& x = p.Mesh.Points[v];
    if (std::abs(x.x() - 0.5) < 1e-9 && std::abs(x.y() - 0.5) < 1e-9)
      x.y() -= (std::abs(std::abs(x.z()) - 0.5) < 1e-9 ? 0.4 : 0.3) * edge; // the edge and its corners
    else if (inside < 0 && std::abs(x.x() + 0.5) < 1e-9 && std::abs(x.y()) < 0.4 && std::abs(x.z()) < 0.4)
      inside = v;
  }
  ASSERT_GE(inside, 0);
  p.Mesh.Points[inside].x() += 0.3 * edge;
  dsm::HexMeshReport moved = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(moved, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  std::cout << "moved off: " << moved.Describe() << std::endl;
  ASSERT_EQ(moved.FeatureNodesMissing, 2);
  ASSERT_GE(moved.FeatureArcsMissing, 1);
  ASSERT_GT(moved.BoundaryDistance, 0.01);

  dsm::SmoothHexMesh(p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features, 3);
  dsm::HexMeshReport after = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(after, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  EXPECT_TRUE(after.Valid()) << after.Describe();
  EXPECT_EQ(after.FeatureNodesMissing + after.FeatureArcsMissing, 0) << after.Describe();
  EXPECT_LT(after.BoundaryDistance, 1e-9);
  EXPECT_LT(after.SurfaceCoverage, 1e-6);
  EXPECT_GT(after.MinScaledJacobian, 0.9);
}

TEST(HexSmoothing, PutsBackAClosedRimWhereAFoldMovedAVertexOff)
{
  // What random cylinder seed 44 did: at a rim's crossing of a sheet, a lattice vertex off the
  // rim on the flat end face. A rim is a closed loop, with no nodes to route a run between.
  const ChainRun r = RunConfiguration(Configuration("cylinder.off", CylinderOGridSheets()));
  Primalized p = Primalize(r, std::vector<std::array<int, 2>>(5, { 2, 2 }));
  ASSERT_TRUE(p.Report.Valid());
  ASSERT_TRUE(r.Domain.Features.IsClosedLoop(0));
  std::vector<dsm::Vec3> rim;
  for (int v : r.Domain.Features.Arcs[0])
    rim.push_back(r.Domain.Surface.Points[v]);
  int crossing = -1;
  double edge = std::numeric_limits<double>::infinity();
  for (int v = 0; v < int(p.Mesh.Points.size()); ++v)
  {
    const dsm::Vec3& x = p.Mesh.Points[v];
    if (dsm::ClosestOnPolyline(rim, x).Distance < 1e-9 && std::abs(x.x()) < 1e-6 && x.y() > 0)
      crossing = v;
  }
  ASSERT_GE(crossing, 0); // where the plane x = 0 crosses the rim
  for (const auto& x : p.Mesh.Points)
    if (dsm::ClosestOnPolyline(rim, x).Distance < 1e-9 && x != p.Mesh.Points[crossing])
      edge = std::min(edge, (x - p.Mesh.Points[crossing]).norm());
  p.Mesh.Points[crossing].y() -= 0.3 * edge; // inward, on the end face
  dsm::HexMeshReport moved = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
  dsm::CheckAgainstSurface(moved, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
  ASSERT_EQ(moved.MissingFeatureArcs, std::vector<int>{ 0 }) << moved.Describe();

  const auto result = AdjustWithoutSmoothing(p, r); // asserts every feature kept
  std::cout << "min scaled Jacobian " << result.MinScaledJacobianBefore << " -> " << result.MinScaledJacobianAfter
            << std::endl;
  EXPECT_LT(dsm::ClosestOnPolyline(rim, p.Mesh.Points[crossing]).Distance, 1e-9);
}

TEST(HexSmoothing, DraggedVertexStaysOnItsPlaceAndKeepsTheMeshValid)
{
  const ChainRun r = RunConfiguration(Configuration("cube.off", TwoPlanesPerAxis()));
  Primalized p = Primalize(r, std::vector<std::array<int, 2>>(6, { 1, 1 }));
  ASSERT_TRUE(p.Report.Valid());
  const auto nearest = [&](const dsm::Vec3& x) {
    int best = 0;
    for (int i = 0; i < int(p.Mesh.Points.size()); ++i)
      if ((p.Mesh.Points[i] - x).norm() < (p.Mesh.Points[best] - x).norm())
        best = i;
    return best;
  };
  const auto check = [&](const char* what) {
    dsm::HexMeshReport report = dsm::ValidateHexMesh(p.Mesh.Points, p.Mesh.Hexes);
    dsm::CheckAgainstSurface(report, p.Mesh.Points, p.Mesh.Hexes, r.Domain.Surface, r.Domain.Features);
    EXPECT_TRUE(report.Valid()) << what << ": " << report.Describe();
    EXPECT_GE(report.MinScaledJacobian, 0.05) << what;
    EXPECT_LT(report.BoundaryDistance, 1e-6) << what;
    EXPECT_LT(report.SurfaceCoverage, 1e-6) << what;
    EXPECT_EQ(report.FeatureNodesMissing + report.FeatureArcsMissing, 0) << what;
  };
  // An interior vertex dragged far: it stops before any hex around it degenerates.
  const int center = nearest(dsm::Vec3(0, 0, 0));
  const dsm::VertexMove inner = dsm::MoveHexVertex(p.Mesh.Points, p.Mesh.Hexes, center, dsm::Vec3(2, 0, 0),
    r.Domain.Surface, r.Domain.Features);
  EXPECT_GT(inner.Fraction, 0.0);
  EXPECT_LT(inner.Fraction, 0.5);
  EXPECT_GT(inner.Reached.x(), 0.05);
  check("interior vertex");
  // A vertex in the middle of a face, dragged off the surface: it slides along the face.
  const int face = nearest(dsm::Vec3(0.5, 0, 0));
  const dsm::VertexMove onFace = dsm::MoveHexVertex(p.Mesh.Points, p.Mesh.Hexes, face, dsm::Vec3(0.8, 0.1, 0.05),
    r.Domain.Surface, r.Domain.Features);
  EXPECT_NEAR(onFace.Reached.x(), 0.5, 1e-9);
  EXPECT_GT(onFace.Reached.y(), 0.05);
  check("face vertex");
  // A corner of the cube is a feature node: it stays.
  const int corner = nearest(dsm::Vec3(0.5, 0.5, 0.5));
  const dsm::Vec3 before = p.Mesh.Points[corner];
  EXPECT_TRUE(dsm::MoveHexVertex(p.Mesh.Points, p.Mesh.Hexes, corner, dsm::Vec3(0, 0, 0), r.Domain.Surface,
    r.Domain.Features).Fixed);
  EXPECT_EQ(p.Mesh.Points[corner], before);
  check("corner");
  EXPECT_THROW(dsm::MoveHexVertex(p.Mesh.Points, p.Mesh.Hexes, -1, dsm::Vec3::Zero(), r.Domain.Surface, r.Domain.Features),
    dsm::InputError);
}

TEST(LayoutPreview, SheetQuadsAndTheSelectedSheetsTwoSides)
{
  // The cube's three center planes, subdivisions (2, 3) (1, 2) (2, 2): a 5 x 3 x 4 lattice.
  const ChainRun r = RunConfiguration(Configuration("cube.off", CenterPlanes()));
  const Primalized p = Primalize(r, { { 2, 3 }, { 1, 2 }, { 2, 2 } });
  ASSERT_TRUE(p.Report.Valid());
  ASSERT_EQ(p.Mesh.HexDualCell.size(), p.Mesh.Hexes.size());
  const dsm::LayoutPreview preview = dsm::PreviewLayout(p.Mesh.Points, p.Mesh.Hexes, p.Mesh.HexDualCell.Expanded(), 0, 0.01);
  std::map<int, int> quadsOn;
  for (int s : preview.QuadSheet)
    ++quadsOn[s];
  EXPECT_EQ(quadsOn[-1], 2 * (5 * 3 + 3 * 4 + 4 * 5)); // the boundary
  EXPECT_EQ(quadsOn[0], 3 * 4);                      // the x = 0 plane: y x z quads
  EXPECT_EQ(quadsOn[1], 5 * 4);
  EXPECT_EQ(quadsOn[2], 5 * 3);
  // Each quad's hex has the quad as a face; a sheet quad's hex lies in front of the sheet.
  ASSERT_EQ(preview.QuadHex.size(), preview.Quads.size());
  for (size_t q = 0; q < preview.Quads.size(); ++q)
  {
    const auto& hex = p.Mesh.Hexes[preview.QuadHex[q]];
    for (int v : preview.Quads[q])
      EXPECT_NE(std::find(hex.begin(), hex.end(), v), hex.end());
    if (preview.QuadSheet[q] >= 0)
      EXPECT_EQ(p.Mesh.HexDualCell[preview.QuadHex[q]][preview.QuadSheet[q]], '+');
  }
  // Sheet 0's loop runs around the square x = 0 (2 * (3 + 4) edges), once in front and once behind.
  ASSERT_EQ(preview.LoopSegments.size(), 2u * 2 * (3 + 4));
  for (size_t e = 0; e < preview.LoopSegments.size(); ++e)
    for (int v : preview.LoopSegments[e])
      EXPECT_NEAR(preview.LoopPoints[v].x(), 0.01 * preview.LoopSide[e], 1e-9);
  EXPECT_THROW(dsm::PreviewLayout(p.Mesh.Points, p.Mesh.Hexes, {}, 0, 0.01), dsm::InputError);
}

// The nested start's interpolation between two lattices of the same maps: a point both lattices
// have (the O-grid's lattice at 2 per side is every second point of the one at 4) gets that
// point's move exactly, a constant move stays constant, and the moves of the coarse points'
// positions give every fine point a place within a fine hex edge of its own.
TEST(HarmonicPrimalization, LatticeMovesInterpolateBetweenSubdivisions)
{
  const ChainRun r = RunDataConfiguration("cylinder-ogrid.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  const dsm::PrimalizationMaps maps = MapsOf(r);
  std::vector<dsm::LatticeBlockPoints> coarseBlocks, fineBlocks;
  const dsm::HexMesh coarse = dsm::GenerateHexLattice(
    maps.Refined, maps.Cells, std::vector<std::array<int, 2>>(r.Sheets.size(), { 2, 2 }), {}, &coarseBlocks);
  const dsm::HexMesh fine = dsm::GenerateHexLattice(
    maps.Refined, maps.Cells, std::vector<std::array<int, 2>>(r.Sheets.size(), { 4, 4 }), {}, &fineBlocks);
  ASSERT_EQ(coarseBlocks.size(), fineBlocks.size());
  ASSERT_EQ(coarseBlocks.size(), 80u); // 10 layout hexes, each of 8 regular subregions
  EXPECT_EQ(fineBlocks[0].Size, (std::array<int, 3>{ 4, 4, 4 }));
  EXPECT_EQ(fineBlocks[0].Points.size(), 125u);

  const dsm::Vec3 shift(0.25, -0.5, 1);
  const auto shifted = dsm::InterpolateLatticeMoves(
    coarseBlocks, std::vector<dsm::Vec3>(coarse.Points.size(), shift), fineBlocks, fine.Points.size());
  ASSERT_EQ(shifted.size(), fine.Points.size());
  for (const auto& move : shifted)
    ASSERT_LT((move - shift).norm(), 1e-12);

  const auto moved = dsm::InterpolateLatticeMoves(coarseBlocks, coarse.Points, fineBlocks, fine.Points.size());
  double edge = 0;
  for (const auto& hex : fine.Hexes)
    edge += (fine.Points[hex[0]] - fine.Points[hex[1]]).norm() / fine.Hexes.size();
  int shared = 0;
  for (size_t b = 0; b < fineBlocks.size(); ++b)
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j)
        for (int k = 0; k <= 4; ++k)
        {
          const int v = fineBlocks[b].At(i, j, k);
          ASSERT_LT((moved[size_t(v)] - fine.Points[size_t(v)]).norm(), edge) << "point " << v;
          if (i % 2 || j % 2 || k % 2)
            continue;
          const int c = coarseBlocks[b].At(i / 2, j / 2, k / 2);
          ASSERT_LT((fine.Points[size_t(v)] - coarse.Points[size_t(c)]).norm(), 1e-9);
          ASSERT_EQ(moved[size_t(v)], coarse.Points[size_t(c)]);
          ++shared;
        }
  EXPECT_EQ(shared, 80 * 27);
}

// The nested start on the O-grid at 8 per side (40,960 hexes, over NestedStartHexes): the
// adjusted lattice at 4 per side gives the fine one its start. The mesh is as good as without
// it, and the fine lattice's shape optimization does less: fewer L-BFGS iterations over fewer
// hexes (work counted, not timed).
TEST(HarmonicPrimalization, NestedStartKeepsTheQualityWithLessWork)
{
  dsm::PrimalizationOptions off;
  off.Adjustment.NestedStartHexes = 0;
  const TwoRuns runs = DefaultAndOther("cylinder-ogrid.json", 8, off);
  const dsm::PrimalizationResult &nested = runs.Default, &plain = runs.Other;
  ASSERT_TRUE(nested.Accepted()) << nested.Refusal;
  ASSERT_TRUE(plain.Accepted()) << plain.Refusal;
  EXPECT_TRUE(nested.Adjustment.StartMovesGiven && nested.Adjustment.StartMovesTaken);
  EXPECT_FALSE(plain.Adjustment.StartMovesGiven);
  EXPECT_NE(nested.Timings.find("nested start"), std::string::npos) << nested.Timings;
  std::cout << "nested start: min " << nested.Report.MinScaledJacobian << ", mean " << nested.Report.MeanScaledJacobian
            << ", " << nested.Adjustment.ShapeIterations << " iterations over " << nested.Adjustment.ShapeHexesMoved
            << " hexes; without: min " << plain.Report.MinScaledJacobian << ", mean " << plain.Report.MeanScaledJacobian
            << ", " << plain.Adjustment.ShapeIterations << " iterations over " << plain.Adjustment.ShapeHexesMoved
            << " hexes" << std::endl;
  EXPECT_GT(nested.Report.MinScaledJacobian, plain.Report.MinScaledJacobian - 0.005);
  EXPECT_GT(nested.Report.MeanScaledJacobian, plain.Report.MeanScaledJacobian - 0.0005);
  EXPECT_GT(nested.Report.Percentile1ScaledJacobian, plain.Report.Percentile1ScaledJacobian - 0.002);
  EXPECT_EQ(nested.Report.FeatureNodesMissing + nested.Report.FeatureArcsMissing, 0) << nested.Report.Describe();
  EXPECT_LT(nested.Adjustment.ShapeIterations, plain.Adjustment.ShapeIterations);
  EXPECT_LT(nested.Adjustment.ShapeHexesMoved, plain.Adjustment.ShapeHexesMoved);
}

// A new subdivision of one sheet on the same maps (the user's next run, section 4.3) may start
// its final adjustment from the last run's, interpolated: valid, as good a mesh as from the bare
// lattice, with fewer L-BFGS iterations; without `previous` the run is as it was.
TEST(Primalization, ANewSubdivisionStartsFromTheLastRunsAdjustment)
{
  const ChainRun r = RunConfiguration(Configuration("cylinder.off", CylinderOGridSheets()));
  const dsm::PrimalizationMaps maps = MapsOf(r);
  std::vector<std::array<int, 2>> subdivisions(5, { 2, 2 });
  dsm::AdjustedLattice adjusted;
  const dsm::PrimalizationResult first = dsm::PrimalizeWithMaps(maps, subdivisions, {}, {}, nullptr, &adjusted);
  ASSERT_TRUE(first.Accepted()) << first.Refusal;
  ASSERT_EQ(adjusted.Moves.size(), first.Mesh.Points.size());
  EXPECT_FALSE(adjusted.Blocks.empty());
  subdivisions[0][0] = 3;
  const dsm::PrimalizationResult cold = dsm::PrimalizeWithMaps(maps, subdivisions, {});
  const dsm::PrimalizationResult warm = dsm::PrimalizeWithMaps(maps, subdivisions, {}, {}, &adjusted);
  ASSERT_TRUE(cold.Accepted()) << cold.Refusal;
  ASSERT_TRUE(warm.Accepted()) << warm.Refusal;
  EXPECT_EQ(cold.Timings.find("warm start"), std::string::npos);
  EXPECT_NE(warm.Timings.find("warm start: the last run's moves taken"), std::string::npos) << warm.Timings;
  EXPECT_EQ(warm.Mesh.Hexes.size(), cold.Mesh.Hexes.size());
  EXPECT_LT(warm.Adjustment.ShapeIterations, cold.Adjustment.ShapeIterations);
  EXPECT_GT(warm.Report.MinScaledJacobian, cold.Report.MinScaledJacobian - 0.01);
  EXPECT_GT(warm.Report.MeanScaledJacobian, cold.Report.MeanScaledJacobian - 0.002);
}

// The README's Warm Start figures (dsm-benchmark-primalize's steps on fandisk: sheet 0's front
// side 3 from the bare lattice; 2 from the lattice, then 3 from its adjustment): both valid with
// every feature, the warm one with fewer than half the iterations and about as good.
TEST(Primalization, FandisksWarmReSubdivisionIsAsGoodAsFromTheLattice)
{
  const ChainRun r = RunDataConfiguration("fandisk.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  const dsm::PrimalizationMaps maps = MapsOf(r);
  std::vector<std::array<int, 2>> base(r.Sheets.size(), { 2, 2 }), next = base;
  next[0][0] = 3;
  dsm::AdjustedLattice fromBase;
  const dsm::PrimalizationResult cold = dsm::PrimalizeWithMaps(maps, next, {});
  ASSERT_TRUE(dsm::PrimalizeWithMaps(maps, base, {}, {}, nullptr, &fromBase).Accepted());
  const dsm::PrimalizationResult warm = dsm::PrimalizeWithMaps(maps, next, {}, {}, &fromBase);
  for (const dsm::PrimalizationResult* p : { &cold, &warm })
  {
    ASSERT_TRUE(p->Accepted()) << p->Refusal;
    EXPECT_EQ(p->Report.FeatureNodesMissing + p->Report.FeatureArcsMissing, 0) << p->Report.Describe();
    EXPECT_EQ(p->Mesh.Hexes.size(), 2544u);
  }
  EXPECT_TRUE(warm.Adjustment.StartMovesTaken);
  EXPECT_LT(warm.Adjustment.ShapeIterations, cold.Adjustment.ShapeIterations / 2);
  // README: from the lattice min 0.0352, mean 0.9636, 1st percentile 0.585, 5th 0.817; warm
  // 0.0334, 0.9628, 0.619, 0.825.
  ExpectAbove(cold.Report, { 0.03, 0.962, 0.57, 0.80 });
  ExpectAbove(warm.Report, { 0.03, 0.962, 0.60, 0.81 });
}

// A shape round that uses all its iterations and lowers the mean is tried again with half of
// them: fandisk at 3 per side (8,424 hexes) stopped after its third round of 400 (mean 0.907 ->
// 0.905) at mean 0.928, 1st percentile 0.40, 36 hexes below 0.3; with rounds of 200 and 100 after
// it, 0.953, 0.60 and 19 (2026-12-25). Valid, every feature, either way.
TEST(HexSmoothing, AShapeRoundThatWentTooFarIsTriedAgainWithHalfTheIterations)
{
  dsm::PrimalizationOptions once;
  once.Adjustment.ShapeOptimizationFewestIterations = 0;
  const TwoRuns runs = DefaultAndOther("fandisk.json", 3, once);
  const dsm::PrimalizationResult &halved = runs.Default, &stopped = runs.Other;
  for (const dsm::PrimalizationResult* p : { &halved, &stopped })
  {
    ASSERT_TRUE(p->Accepted()) << p->Refusal;
    EXPECT_EQ(p->Mesh.Hexes.size(), 8424u);
    EXPECT_EQ(p->Report.FeatureNodesMissing + p->Report.FeatureArcsMissing, 0) << p->Report.Describe();
  }
  std::cout << "halved: " << halved.Report.Describe() << "\nstopped: " << stopped.Report.Describe() << std::endl;
  EXPECT_GT(halved.Adjustment.ShapeRoundsHalved, 0);
  EXPECT_EQ(stopped.Adjustment.ShapeRoundsHalved, 0);
  // README's quality table: min 0.027, 1st percentile 0.601, 5th 0.721, mean 0.953, 19 below 0.3.
  ExpectAbove(halved.Report, { 0.02, 0.945, 0.55, 0.70 });
  EXPECT_LE(halved.Report.BelowQualityThreshold, 25);
  EXPECT_GT(halved.Report.MeanScaledJacobian, stopped.Report.MeanScaledJacobian + 0.01);
  EXPECT_GE(halved.Report.MinScaledJacobian, stopped.Report.MinScaledJacobian);
}

// The shape optimization runs on a valid mesh only. Where the untangling leaves a hex below the
// floor and the one-by-one moves after it open it, it runs then: fandisk at 3 per side from the
// remeshed cells' maps (RemeshFoldedCells) has 1 hex below the floor after the untangling, and
// was left at mean 0.863, 1st percentile 0.36 with no shape round; now 0.961 and 0.61 (2026-12-25).
TEST(HexSmoothing, TheShapeOptimizationRunsOnceTheOneByOneMovesMadeTheMeshValid)
{
  const ChainRun r = RunDataConfiguration("fandisk.json");
  ASSERT_TRUE(r.Diagnostics.empty()) << dsm::Describe(r.Diagnostics);
  dsm::PrimalizationMaps maps = MapsOf(r);
  const dsm::UntanglingOptions remeshing = dsm::CellMapUntangling(true);
  maps.Cells = dsm::ParameterizeDualCells(maps.Refined, maps.Faces, {}, remeshing);
  const dsm::PrimalizationResult p = dsm::PrimalizeWithMaps(maps, std::vector<std::array<int, 2>>(r.Sheets.size(), { 3, 3 }), {});
  ASSERT_TRUE(p.Accepted()) << p.Refusal;
  std::cout << p.Report.Describe() << std::endl;
  EXPECT_GT(p.Adjustment.BelowFloorAfterUntangling, 0) << "the case this test is for";
  EXPECT_GT(p.Adjustment.ShapeRoundsKept, 0);
  EXPECT_EQ(p.Report.FeatureNodesMissing + p.Report.FeatureArcsMissing, 0) << p.Report.Describe();
  EXPECT_GT(p.Report.MeanScaledJacobian, 0.95);
  EXPECT_GT(p.Report.Percentile1ScaledJacobian, 0.55);
}

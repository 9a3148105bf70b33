// SPDX-License-Identifier: AGPL-3.0-or-later
// How much the final adjustment (paper section 4.3; HexSmoothing.h) depends on the last digits of
// its input: the maps are computed once, then the lattice's points are moved by seeded random
// amounts of 1e-12 of the mean hex edge (what another summation order or compiler would change)
// and adjusted again, once per seed (seed 0: the lattice as it is). A stable optimization gives
// nearly the same figures for every seed. With `--iterations N,M,...` each count of L-BFGS
// iterations per shape-optimization round is run on the same seeds, in one run, so that this
// noisy machine's timings compare. Prints one row per setting; asserts nothing.
#include "dsm/Domain.h"
#include "dsm/Primalization.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/SurfaceIO.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

namespace
{
struct Range
{
  double Low = 1e300, High = -1e300;
  void Add(double x)
  {
    Low = std::min(Low, x);
    High = std::max(High, x);
  }
};

dsm::PrimalizationMaps MapsOf(const std::string& path)
{
  const dsm::SheetConfiguration configuration = dsm::ReadSheetConfiguration(path);
  const dsm::DomainOptions domainOptions{ configuration.FeatureAngle, configuration.TargetEdgeLength, configuration.FeatureEdits };
  const dsm::Domain domain =
    dsm::PrepareDomain(dsm::ReadOFF(configuration.SurfacePath), configuration.SurfacePath, domainOptions);
  std::vector<dsm::DualSheet> sheets;
  for (const auto& spec : configuration.Sheets)
    sheets.push_back(dsm::MakeDualSheet(spec, domain.Surface));
  const dsm::SheetValues values = dsm::EvaluateSheets(sheets, domain.Tets.Points);
  return dsm::ComputePrimalizationMaps(domain.Tets, values, dsm::SheetIds(sheets), domain.Features, configuration.Thresholds);
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: dsm-benchmark-adjustment CONFIG.json SUBDIVISIONS [SEEDS] [--iterations N,M,...]\n");
    return 1;
  }
  try
  {
    const dsm::PrimalizationMaps maps = MapsOf(argv[1]);
    const int subdivisions = std::atoi(argv[2]);
    int seeds = 8;
    std::vector<int> iterations{ dsm::FinalAdjustmentOptions{}.ShapeOptimizationIterations };
    for (int i = 3; i < argc; ++i)
      if (std::string(argv[i]) == "--iterations" && i + 1 < argc)
      {
        iterations.clear();
        std::istringstream list(argv[++i]);
        for (std::string n; std::getline(list, n, ',');)
          iterations.push_back(std::stoi(n));
      }
      else
        seeds = std::atoi(argv[i]);
    const size_t sheetCount = maps.SheetIds.size();
    const dsm::HexMesh lattice = dsm::GenerateHexLattice(
      maps.Refined, maps.Cells, std::vector<std::array<int, 2>>(sheetCount, { subdivisions, subdivisions }));
    double edge = 0;
    for (const auto& hex : lattice.Hexes)
      edge += (lattice.Points[hex[1]] - lattice.Points[hex[0]]).norm();
    edge /= double(std::max<size_t>(1, lattice.Hexes.size()));
    std::printf("%s, %d per side, %zu hexes, %d seeds of 1e-12 jitter\n\n", argv[1], subdivisions, lattice.Hexes.size(), seeds);
    std::printf("| L-BFGS iterations per round | min | 1st pct | mean | below 0.3 | adjustment [s] |\n"
                "|---:|---|---|---|---|---|\n");
    for (int count : iterations)
    {
      dsm::FinalAdjustmentOptions options;
      options.ShapeOptimizationIterations = count;
      Range minimum, first, mean, below, seconds;
      for (int seed = 0; seed < seeds; ++seed)
      {
        dsm::HexMesh mesh = lattice;
        std::mt19937 random(static_cast<unsigned>(seed));
        std::uniform_real_distribution<double> jitter(-1e-12 * edge, 1e-12 * edge);
        if (seed > 0)
          for (auto& p : mesh.Points)
            p += dsm::Vec3(jitter(random), jitter(random), jitter(random));
        const auto start = std::chrono::steady_clock::now();
        dsm::SmoothHexMesh(mesh.Points, mesh.Hexes, maps.Boundary, maps.Features, options);
        seconds.Add(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        const dsm::HexMeshReport report = dsm::ValidateHexMesh(mesh.Points, mesh.Hexes);
        minimum.Add(report.MinScaledJacobian);
        first.Add(report.Percentile1ScaledJacobian);
        mean.Add(report.MeanScaledJacobian);
        below.Add(report.BelowQualityThreshold);
      }
      std::printf("| %d | %.4f-%.4f | %.3f-%.3f | %.4f-%.4f | %.0f-%.0f | %.2f-%.2f |\n", count, minimum.Low, minimum.High,
        first.Low, first.High, mean.Low, mean.High, below.Low, below.High, seconds.Low, seconds.High);
      std::fflush(stdout);
    }
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "dsm-benchmark-adjustment: %s\n", e.what());
    return 1;
  }
}

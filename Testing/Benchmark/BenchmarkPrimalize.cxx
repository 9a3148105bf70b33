// SPDX-License-Identifier: AGPL-3.0-or-later
// Primalization speed and memory (paper section 8 reports 1-2 min for refinement and 2D maps,
// ~1 min for 3D maps and lattice, ~2 GB, with 150k-200k refined vertices). One row per run:
// stage times, peak memory (this process and TetGen's child), and the time to apply a new
// subdivision of one sheet (its front side + 1) with the cached maps (section 4.3's "quicker
// this time"), from the bare lattice and with Warm Start (from the run before's adjustment).
// Prints a table row; asserts nothing.
#include "vtkDualSheetConfigurationReader.h"
#include "vtkHarmonicPrimalize.h"

#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace
{
double Seconds(const std::chrono::steady_clock::time_point& since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double PeakMegabytes(int who)
{
  rusage usage{};
  getrusage(who, &usage);
  return usage.ru_maxrss / 1024.0;
}

// "stage 1.23 s" lines -> the seconds of the stage whose name starts with `prefix`.
double StageSeconds(const std::string& timings, const std::string& prefix)
{
  std::istringstream in(timings);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0)
      return std::stod(line.substr(line.rfind(' ', line.size() - 3) + 1));
  return 0;
}
}

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::fprintf(stderr, "usage: dsm-benchmark-primalize CONFIG.json TET_EDGE_LENGTH SUBDIVISIONS [--header]\n");
    return 1;
  }
  if (argc > 4)
    std::printf("| case | domain points | refined points | hexes | domain [s] | refine [s] | 2D [s] | 3D [s] | lattice [s] | adjust [s] | "
                "total [s] | one sheet re-subdivided [s] | hexes after | speed-up | re-subdivided, Warm Start [s] | peak MB (self / TetGen) |\n"
                "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const std::string config = argv[1];
  const double edge = std::stod(argv[2]);
  const int subdivisions = std::stoi(argv[3]);

  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkDualSheetConfigurationReader> reader;
  reader->SetFileName(config.c_str());
  reader->SetTargetEdgeLength(edge);
  reader->Update();
  const double domainSeconds = Seconds(start);
  auto* domain = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
  auto* perSheet = vtkIntArray::SafeDownCast(domain->GetFieldData()->GetArray("DualSheetSubdivisions"));
  for (vtkIdType s = 0; s < perSheet->GetNumberOfTuples(); ++s)
    for (int side = 0; side < 2; ++side)
      perSheet->SetTypedComponent(s, side, subdivisions);
  vtkNew<vtkHarmonicPrimalize> primalize;
  primalize->SetInputConnection(0, reader->GetOutputPort(0));
  primalize->SetInputConnection(1, reader->GetOutputPort(1));
  const auto primalizeStart = std::chrono::steady_clock::now();
  primalize->Update();
  const double total = domainSeconds + Seconds(primalizeStart);
  const std::string timings = primalize->GetTimings();
  auto* mesh = vtkUnstructuredGrid::SafeDownCast(primalize->GetOutputDataObject(0));
  const long long hexes = mesh->GetNumberOfCells();

  perSheet->SetTypedComponent(0, 0, subdivisions + 1);
  primalize->Modified();
  const auto again = std::chrono::steady_clock::now();
  primalize->Update();
  const double resubdivide = Seconds(again);
  const long long hexesAfter = vtkUnstructuredGrid::SafeDownCast(primalize->GetOutputDataObject(0))->GetNumberOfCells();
  if (std::getenv("DSM_BENCHMARK_VERBOSE"))
    std::fprintf(stderr, "first run:\n%s\nsecond run:\n%s%s\n", timings.c_str(), primalize->GetTimings(), primalize->GetReport());
  // The same step with Warm Start: turned on, the first subdivisions again (from the lattice,
  // the adjustment kept), then the new one from that run's.
  primalize->WarmStartOn();
  perSheet->SetTypedComponent(0, 0, subdivisions);
  primalize->Modified();
  primalize->Update();
  perSheet->SetTypedComponent(0, 0, subdivisions + 1);
  primalize->Modified();
  const auto warm = std::chrono::steady_clock::now();
  primalize->Update();
  const double warmSeconds = Seconds(warm);
  if (std::getenv("DSM_BENCHMARK_VERBOSE"))
    std::fprintf(stderr, "warm run:\n%s%s\n", primalize->GetTimings(), primalize->GetReport());
  if (!primalize->GetReusedMaps())
    std::fprintf(stderr, "warning: the second run did not reuse the maps\n");

  std::string name = config.substr(config.find_last_of('/') + 1);
  std::string refined = "-";
  const auto at = timings.find("refined mesh ");
  if (at != std::string::npos)
    refined = timings.substr(at + 13, timings.find(' ', at + 13) - at - 13);
  std::printf("| %s h=%g | %lld | %s | %lld | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.3f | %lld | %.0fx | %.3f | %.0f / %.0f |\n",
    name.c_str(), edge, static_cast<long long>(vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0))->GetNumberOfPoints()),
    refined.c_str(), hexes, domainSeconds, StageSeconds(timings, "refinement"), StageSeconds(timings, "2D"),
    StageSeconds(timings, "3D"), StageSeconds(timings, "lattice"), StageSeconds(timings, "final adjustment"), total, resubdivide, hexesAfter, total / resubdivide,
    warmSeconds, PeakMegabytes(RUSAGE_SELF), PeakMegabytes(RUSAGE_CHILDREN));
  return 0;
}

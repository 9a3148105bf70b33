// SPDX-License-Identifier: AGPL-3.0-or-later
// Topology extraction speed (paper section 5) on a tet mesh of about 10k vertices with 10
// sheets: the budget for live diagnostics while a sheet is dragged is 0.3 s. Prints a table;
// asserts nothing.
#include "dsm/ConfigurationCheck.h"
#include "dsm/Domain.h"
#include "dsm/SurfaceIO.h"

#include "vtkDualSheetConfigurationReader.h"
#include "vtkDualSheetIntersect.h"

#include <vtkDataSet.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkSMPTools.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace
{
double MedianSeconds(int runs, const std::function<void()>& work)
{
  std::vector<double> t;
  for (int i = 0; i < runs; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Ten sheets across fandisk's bounding box: planes in three directions, two cylinders, a
// sphere and a freeform sheet.
std::string Configuration(const std::string& surface, double edge)
{
  return R"({"format": "dual-sheets", "version": 1, "surface": ")" + surface + R"(", "target_edge_length": )" +
    std::to_string(edge) + R"(, "sheets": [
    {"type": "plane", "origin": [0, 0, 0], "normal": [1, 0, 0]},
    {"type": "plane", "origin": [0.3, 0, 0], "normal": [1, 0, 0]},
    {"type": "plane", "origin": [-0.3, 0, 0], "normal": [1, 0.1, 0]},
    {"type": "plane", "origin": [0, 0, 0], "normal": [0, 1, 0]},
    {"type": "plane", "origin": [0, 0.15, 0], "normal": [0, 1, 0.1]},
    {"type": "plane", "origin": [0, 0, 0], "normal": [0, 0, 1]},
    {"type": "cylinder", "center": [0, 0, 0], "axis": [0, 0, 1], "radius": 0.4},
    {"type": "cylinder", "center": [0.5, 0, 0], "axis": [0, 1, 0], "radius": 0.25},
    {"type": "sphere", "center": [0, 0, 0.2], "radius": 0.6},
    {"type": "hrbf", "constraints": [{"position": [0, 0, 0.3], "gradient": [0.1, 0.2, 1]},
                                     {"position": [0.3, 0.1, 0.35], "gradient": [0, 0.3, 1]}]}]})";
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: dsm-benchmark-topology fandisk.off\n");
    return 1;
  }
  const std::string surface = argv[1];
  // The ten sheets are a timing load, not a valid design: keep their diagnostics off the table.
  vtkObject::GlobalWarningDisplayOff();
  std::printf("Topology extraction (section 5) + checks C1-C4 (section 4.1.1), fandisk, 10 sheets, median of 7 runs\n\n");
  std::printf("| tet points | tets | variant | threads | dual vertices | diagnostics | time [s] |\n"
              "|---:|---:|---|---:|---:|---:|---:|\n");
  for (double edge : { 0.075, 0.035 })
  {
    const std::string path = "/tmp/dsm-benchmark-" + std::to_string(edge) + ".json";
    std::ofstream(path) << Configuration(surface, edge);
    vtkNew<vtkDualSheetConfigurationReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    auto* domain = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
    if (!domain || domain->GetNumberOfPoints() == 0)
      return 1;
    const long long points = domain->GetNumberOfPoints(), tets = domain->GetNumberOfCells();
    for (bool patches : { false, true })
      for (int threads : { 1, 2 })
      {
        vtkSMPTools::Initialize(threads);
        vtkNew<vtkDualSheetIntersect> intersect;
        intersect->SetInputConnection(reader->GetOutputPort(0));
        intersect->SetComputeSheetPatches(patches);
        const double t = MedianSeconds(7, [&] {
          intersect->Modified();
          intersect->Update();
        });
        auto* blocks = vtkMultiBlockDataSet::SafeDownCast(intersect->GetOutputDataObject(0));
        std::printf("| %lld | %lld | vtkDualSheetIntersect%s | %d | %lld | %d | %.4f |\n", points, tets,
          patches ? " + sheet patches" : "", threads,
          static_cast<long long>(vtkDataSet::SafeDownCast(blocks->GetBlock(0))->GetNumberOfPoints()),
          intersect->GetNumberOfDiagnostics(), t);
      }
  }
  return 0;
}

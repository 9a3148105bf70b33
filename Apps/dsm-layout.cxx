// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-layout: sheet configuration -> validated hex layout, the same filter chain the ParaView
// plugin runs. Exit codes: 0 valid layout written, 1 bad input, 2 invalid sheet configuration.
#include "CommandLine.h"
#include "dsm/FeatureGraph.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/Tetrahedralize.h"
#include "DualSheetConversion.h"
#include "vtkDualSheetConfigurationReader.h"
#include "vtkDualSheetIntersect.h"
#include "vtkHexLayoutExtract.h"

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <iostream>
#include <string>

namespace
{
void Usage()
{
  std::cerr << "usage: dsm-layout CONFIG.json -o LAYOUT.vtu [--diagnostics DIAG.vtp] [options]\n"
               "       dsm-layout CONFIG.json --features [--json]\n"
               "  Reads a dual-sheet configuration, checks it (C1-C4, D1-D6) and writes its hex layout.\n"
               "  --diagnostics D.vtp  the checks' diagnostics as points with their type, message and IDs\n"
               "  --features           first list the surface's feature nodes and arcs (IDs, positions, lengths,\n"
               "                       crease angles, the surface patches beside each arc); without -o, only that\n"
            << dsmcli::DomainLimitUsage
            << "  --quiet              errors and warnings only\n"
               "  --json               one JSON report on stdout at the end (the other lines go to stderr)\n";
}

// The configuration's surface and feature graph (no tets: quick), listed; false after saying why
// it could not be read.
bool ListFeatures(const std::string& config)
{
  try
  {
    const dsm::SheetConfiguration c = dsm::ReadSheetConfiguration(config);
    const dsm::SurfaceMesh surface = dsm::vtk::ReadSurfaceFile(c.SurfacePath);
    const dsm::FeatureSummary summary =
      dsm::SummarizeFeatures(surface, dsm::ExtractFeatureGraph(surface, c.FeatureAngle, c.FeatureEdits));
    dsmcli::Say("%s", dsm::DescribeFeatures(summary).c_str());
    nlohmann::json& out = dsmcli::Output().Report["features"];
    out["patches"] = summary.Patches;
    out["nodes"] = nlohmann::json::array();
    out["arcs"] = nlohmann::json::array();
    for (const auto& n : summary.Nodes)
      out["nodes"].push_back({ { "id", out["nodes"].size() }, { "surface_vertex", n.Vertex },
        { "position", { n.Position[0], n.Position[1], n.Position[2] } }, { "arcs", n.Arcs } });
    for (const auto& a : summary.Arcs)
      out["arcs"].push_back({ { "id", out["arcs"].size() }, { "closed_loop", a.Nodes[0] < 0 && a.Nodes[1] < 0 },
        { "nodes", a.Nodes }, { "start", { a.Start[0], a.Start[1], a.Start[2] } },
        { "end", { a.End[0], a.End[1], a.End[2] } }, { "length", a.Length }, { "edges", a.Edges },
        { "crease_degrees", { { "min", a.MinCreaseDegrees }, { "mean", a.MeanCreaseDegrees }, { "max", a.MaxCreaseDegrees } } },
        { "patches", a.Patches } });
    return true;
  }
  catch (const std::exception& e)
  {
    dsmcli::Complain("error: %s\n", dsm::vtk::ErrorMessage(e).c_str());
    return false;
  }
}

int Run(int argc, char* argv[])
{
  std::string config, output, diagnosticsFile;
  bool features = false;
  dsmcli::DomainLimitTexts limitTexts;
  auto options = limitTexts.Options();
  options["--diagnostics"] = &diagnosticsFile;
  if (const int code =
        dsmcli::ParseArguments(argc, argv, config, output, options, Usage, { { "--features", &features } }, &features);
      code >= 0)
    return code;
  dsmcli::DomainLimits limits;
  if (!dsmcli::ParseDomainLimits(limitTexts, limits) ||
    (!output.empty() && !dsmcli::HasExtension(output, { ".vtu" })) ||
    (!diagnosticsFile.empty() && !dsmcli::HasExtension(diagnosticsFile, { ".vtp" })))
    return 1;
  dsmcli::InstallMessages();
  dsmcli::UseTheCores();
  dsmcli::Output().Report["tool"] = "dsm-layout";
  dsmcli::Output().Report["configuration"] = config;
  if (features && !ListFeatures(config))
    return 1;
  if (output.empty())
    return 0;

  vtkNew<vtkDualSheetConfigurationReader> reader;
  vtkNew<vtkDualSheetIntersect> intersect;
  const int checked = dsmcli::ReadAndCheck(config, limits, reader, intersect);
  if (!diagnosticsFile.empty() && checked != 1)
  {
    const bool written = dsmcli::WriteFile(diagnosticsFile, [&](const std::string& name) {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputConnection(intersect->GetOutputPort(1));
      writer->SetDataModeToBinary();
      return dsmcli::WriteXML(writer.GetPointer(), name);
    });
    if (!written)
      return 1;
    dsmcli::Output().Report["written"].push_back(diagnosticsFile);
  }
  if (checked != 0)
    return checked;

  vtkNew<vtkHexLayoutExtract> layout;
  vtkUnstructuredGrid* grid = dsmcli::RunLayout(layout, intersect);
  if (!grid)
    return 1;
  // The layout's hexes are straight-sided previews between the dual-cell centroids; where sheets
  // curve some are inverted, which says nothing about the mesh (its hexes follow the maps).
  const dsm::HexMeshReport report = dsm::vtk::ValidateGrid(grid);
  if (report.Valid())
    dsmcli::Say("%s\n", report.Describe().c_str());
  else
    dsmcli::Say("layout preview: %d of %d straight-sided hexes inverted or below the floor (min scaled Jacobian %g); "
                "expected where sheets curve, not an error: the mesh's hexes follow the maps\n",
      report.InvertedCells + report.BelowFloorCells, report.Cells, report.MinScaledJacobian);

  dsmcli::Output().Report["layout"]["preview_inverted"] = report.InvertedCells + report.BelowFloorCells;
  return dsmcli::WriteGrid(output, layout->GetOutputPort(0)) ? 0 : 1;
}
}

int main(int argc, char* argv[])
{
  return dsmcli::Finish(Run(argc, argv));
}

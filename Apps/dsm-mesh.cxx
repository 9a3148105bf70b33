// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-mesh: sheet configuration -> validated all-hex mesh (.vtu or Exodus II), the same filter
// chain the ParaView plugin runs. Exit codes: 0 mesh written, 1 bad input or no valid mesh,
// 2 invalid sheet configuration.
#include "CommandLine.h"
#include "dsm/FeatureGraph.h"
#include "DualSheetConversion.h"
#include "dsm/MeshExport.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/Primalization.h"
#include "dsm/Tetrahedralize.h"
#include "vtkDualSheetConfigurationReader.h"
#include "vtkDualSheetIntersect.h"
#include "vtkHarmonicPrimalize.h"
#include "vtkHexLayoutExtract.h"
#include "vtkHexMeshValidator.h"

#include <vtkCellData.h>
#include <vtkExodusIIWriter.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkTrivialProducer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <iostream>
#include <string>

namespace
{
void Usage()
{
  std::cerr << "usage: dsm-mesh CONFIG.json -o MESH.vtu|.exo|.msh|.inp [--edge-length H | --subdivisions N] [--tet-edge-length T]\n"
               "  Reads a dual-sheet configuration, checks it (C1-C4, D1-D6), primalizes it into an\n"
               "  all-hex mesh, validates the mesh and writes it (.vtu; Exodus II for .exo/.e; Gmsh MSH 4.1\n"
               "  for .msh and Abaqus for .inp, both with a named set per surface patch, patch_<ID>, and per\n"
               "  boundary group of the configuration's \"boundary_groups\").\n"
               "  --edge-length H      subdivide every sheet side for hex edges of about H\n"
               "  --subdivisions N     N subdivisions on both sides of every sheet (default: the file's)\n"
            << dsmcli::DomainLimitUsage
            << "  --smooth S           S sweeps of feature-preserving smoothing where the shape optimization keeps\n"
               "                       nothing (default 10; 0: none; feature recovery and untangling run anyway)\n"
               "  --shape-optimization R  at most R rounds of shape optimization of the valid mesh (default 8; 0: off)\n"
               "  --min-scaled-jacobian F  hexes below F are degenerate: no mesh is written (default 0.001)\n"
               "  --quality-threshold Q  the report counts the hexes below Q, beside its histogram (default 0.3)\n"
               "  --allow-missing-features  write a mesh that misses feature nodes or arcs (with a warning)\n"
               "  --max-hexes N        refuse subdivisions that make more than N hexes (default 2e7)\n"
               "  --local-refinement R  where a dual face is not a disk after the conforming refinement,\n"
               "                       refine the domain around it and retry, at most R times (default 3; 0: no)\n"
               "  --refused-mesh R.vtu  where the mesh is refused, write it to R.vtu to look at (cell arrays\n"
               "                       ScaledJacobian, LayoutCell, DualCell); the output is never written\n"
               "  --quiet              errors and warnings only\n"
               "  --json               one JSON report on stdout at the end (the other lines go to stderr)\n";
}

struct Options
{
  std::string Config, Output, RefusedPath;
  dsmcli::DomainLimits Domain;
  double EdgeLength = 0, Floor = dsm::DefaultScaledJacobianFloor, MaxHexes = dsm::DefaultMaximumHexes;
  double QualityThreshold = dsm::DefaultQualityThreshold;
  int Subdivisions = 0, Smoothing = 10, LocalRefinement = 3, ShapeRounds = 8;
  bool AllowMissingFeatures = false;
};

// -1 to go on, else the exit code (after the usage or the bad option's message).
int Parse(int argc, char* argv[], Options& o)
{
  std::string edgeText, smoothText, subdivisionText, floorText, maxHexesText, thresholdText, localText, shapeText;
  dsmcli::DomainLimitTexts domainTexts;
  auto options = domainTexts.Options();
  options.insert({ { "--edge-length", &edgeText }, { "--smooth", &smoothText }, { "--subdivisions", &subdivisionText },
    { "--min-scaled-jacobian", &floorText }, { "--refused-mesh", &o.RefusedPath }, { "--max-hexes", &maxHexesText },
    { "--quality-threshold", &thresholdText }, { "--local-refinement", &localText },
    { "--shape-optimization", &shapeText } });
  if (const int code = dsmcli::ParseArguments(argc, argv, o.Config, o.Output, options, Usage,
        { { "--allow-missing-features", &o.AllowMissingFeatures } });
      code >= 0)
    return code;
  const bool ok = dsmcli::ParseLength(edgeText, "--edge-length", o.EdgeLength) &&
    dsmcli::ParseDomainLimits(domainTexts, o.Domain) &&
    dsmcli::ParseInteger(smoothText, "--smooth", o.Smoothing, 0, 1000) &&
    dsmcli::ParseInteger(localText, "--local-refinement", o.LocalRefinement, 0, 8) &&
    dsmcli::ParseInteger(shapeText, "--shape-optimization", o.ShapeRounds, 0, 100) &&
    dsmcli::ParseInteger(subdivisionText, "--subdivisions", o.Subdivisions, 1, dsm::MaximumSubdivisions) &&
    dsmcli::ParseScaledJacobian(floorText, "--min-scaled-jacobian", o.Floor) &&
    dsmcli::ParseScaledJacobian(thresholdText, "--quality-threshold", o.QualityThreshold) &&
    dsmcli::ParseLimit(maxHexesText, "--max-hexes", o.MaxHexes) &&
    dsmcli::HasExtension(o.Output, { ".vtu", ".exo", ".e", ".msh", ".inp" }) &&
    (o.RefusedPath.empty() || dsmcli::HasExtension(o.RefusedPath, { ".vtu" }));
  return ok ? -1 : 1;
}

// The validated mesh with its boundary sets, to Gmsh (.msh) or Abaqus (.inp): the patches are
// those of the configuration's surface and feature graph (read again: no tets). 0 when written.
int WriteSolverMesh(const std::string& config, const std::string& output, vtkHexMeshValidator* validator)
{
  try
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(validator->GetOutputDataObject(0));
    const std::vector<dsm::Vec3> points = dsm::vtk::FromPoints(grid->GetPoints());
    const std::vector<std::array<int, 8>> hexes = dsm::vtk::HexCells(grid);
    const dsm::SheetConfiguration c = dsm::ReadSheetConfiguration(config);
    const dsm::SurfaceMesh surface = dsm::vtk::ReadSurfaceFile(c.SurfacePath);
    const std::vector<int> patches =
      dsm::SurfacePatches(surface, dsm::ExtractFeatureGraph(surface, c.FeatureAngle, c.FeatureEdits));
    const dsm::BoundaryGroups boundary = dsm::FindBoundaryGroups(points, hexes, surface, patches, c.BoundaryGroups);
    if (dsmcli::EndsWith(output, ".msh"))
      dsm::WriteGmsh(output, points, hexes, boundary);
    else
      dsm::WriteAbaqus(output, points, hexes, boundary);
    dsmcli::Say("wrote %s (%zu hexes, %zu boundary faces on %d surface patches, %zu boundary groups)\n", output.c_str(),
      hexes.size(), boundary.Faces.size(), boundary.Patches, boundary.Groups.size());
    dsmcli::Output().Report["written"].push_back(output);
    dsmcli::Output().Report["boundary"] = { { "patches", boundary.Patches }, { "faces", boundary.Faces.size() },
      { "groups", boundary.Groups } };
    return 0;
  }
  catch (const std::exception& e)
  {
    dsmcli::Complain("error: %s\n", dsm::vtk::ErrorMessage(e).c_str());
    return 1;
  }
}

// The validated mesh to .vtu, or to Exodus II (its point and cell variables; the field data, the
// validator's figures, is dropped). 0 when written.
int WriteMesh(const std::string& config, const std::string& output, vtkHexMeshValidator* validator)
{
  if (dsmcli::EndsWith(output, ".msh") || dsmcli::EndsWith(output, ".inp"))
    return WriteSolverMesh(config, output, validator);
  if (!dsmcli::EndsWith(output, ".exo") && !dsmcli::EndsWith(output, ".e"))
    return dsmcli::WriteGrid(output, validator->GetOutputPort()) ? 0 : 1;
  vtkNew<vtkUnstructuredGrid> numeric;
  numeric->ShallowCopy(validator->GetOutputDataObject(0));
  for (vtkDataSetAttributes* attributes : { static_cast<vtkDataSetAttributes*>(numeric->GetPointData()),
         static_cast<vtkDataSetAttributes*>(numeric->GetCellData()) })
    for (int a = attributes->GetNumberOfArrays() - 1; a >= 0; --a)
      if (!attributes->GetArray(a))
        attributes->RemoveArray(a);
  numeric->GetFieldData()->Initialize();
  const bool written = dsmcli::WriteFile(output, [&](const std::string& name) {
    vtkNew<vtkExodusIIWriter> writer;
    writer->SetInputData(numeric);
    writer->SetFileName(name.c_str());
    writer->WriteAllTimeStepsOff();
    return writer->Write() != 0 && writer->GetErrorCode() == 0;
  });
  if (!written)
    return 1;
  dsmcli::Say("wrote %s\n", output.c_str());
  dsmcli::Output().Report["written"].push_back(output);
  return 0;
}

int Run(int argc, char* argv[])
{
  Options o;
  if (const int code = Parse(argc, argv, o); code >= 0)
    return code;
  dsmcli::InstallMessages();
  dsmcli::UseTheCores();
  dsmcli::Output().Report["tool"] = "dsm-mesh";
  dsmcli::Output().Report["configuration"] = o.Config;

  vtkNew<vtkDualSheetConfigurationReader> reader;
  vtkNew<vtkDualSheetIntersect> intersect;
  intersect->ComputeSheetPatchesOff();
  if (const int checked = dsmcli::ReadAndCheck(o.Config, o.Domain, reader, intersect))
    return checked;
  vtkNew<vtkHexLayoutExtract> layout;
  if (!dsmcli::RunLayout(layout, intersect))
    return 1;

  vtkNew<vtkHarmonicPrimalize> primalize;
  primalize->SetInputConnection(0, reader->GetOutputPort(0));
  primalize->SetInputConnection(1, reader->GetOutputPort(1));
  primalize->SetSubdivisionOverride(o.Subdivisions);
  primalize->SetTargetEdgeLength(o.EdgeLength);
  primalize->SetSmoothingIterations(o.Smoothing);
  primalize->SetShapeOptimizationRounds(o.ShapeRounds);
  primalize->SetMinimumScaledJacobian(o.Floor);
  primalize->SetAllowMissingFeatures(o.AllowMissingFeatures);
  primalize->SetMaximumHexes(o.MaxHexes);
  primalize->SetLocalRefinementRounds(o.LocalRefinement);
  primalize->SetQualityThreshold(o.QualityThreshold);
  vtkNew<vtkHexMeshValidator> validator;
  validator->SetMinimumScaledJacobian(o.Floor);
  validator->SetQualityThreshold(o.QualityThreshold);
  validator->SetInputConnection(primalize->GetOutputPort());
  if (!dsmcli::Stage("primalization", primalize))
  {
    if (vtkUnstructuredGrid* refused = primalize->GetRefusedMesh(); refused && !o.RefusedPath.empty())
    {
      vtkNew<vtkTrivialProducer> source;
      source->SetOutput(refused);
      dsmcli::WriteGrid(o.RefusedPath, source->GetOutputPort());
    }
    return 1;
  }
  dsmcli::Say("%s", primalize->GetTimings());
  if (!dsmcli::Stage("validation", validator))
    return 1;
  // The primalization's report adds the checks against the input surface and its features.
  const std::string text = *primalize->GetReport() ? primalize->GetReport() : validator->GetReport();
  dsmcli::Say("%s\n", text.c_str());
  dsmcli::ReportMesh(validator, text);
  // The validator sees the file alone; the primalization also checked it against the input.
  if (!validator->GetValid())
    return 1;
  return WriteMesh(o.Config, o.Output, validator);
}
}

int main(int argc, char* argv[])
{
  return dsmcli::Finish(Run(argc, argv));
}

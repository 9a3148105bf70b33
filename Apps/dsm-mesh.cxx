// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-mesh: sheet configuration -> validated all-hex mesh (.vtu or a solver format), the same filter
// chain the ParaView plugin runs. Exit codes: 0 mesh written, 1 bad input or no valid mesh,
// 2 invalid sheet configuration.
#include "CommandLine.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/Primalization.h"
#include "dsm/Tetrahedralize.h"
#include "vtkDualSheetConfigurationReader.h"
#include "vtkDualSheetIntersect.h"
#include "vtkHarmonicPrimalize.h"
#include "vtkHexLayoutExtract.h"
#include "vtkHexMeshValidator.h"
#include "vtkHexMeshWriter.h"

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
  std::cerr << "usage: dsm-mesh CONFIG.json -o MESH.vtu|.exo|.msh|.inp|.cgns [--edge-length H | --subdivisions N] [--tet-edge-length T]\n"
               "  Reads a dual-sheet configuration, checks it (C1-C4, D1-D6), primalizes it into an\n"
               "  all-hex mesh, validates the mesh and writes it: .vtu, or for a solver Exodus II (.exo/.e,\n"
               "  side sets and node sets), Gmsh MSH 4.1 (.msh, physical groups), Abaqus (.inp, *SURFACE and\n"
               "  *NSET) or CGNS (.cgns, boundary conditions), each with a named set per surface patch,\n"
               "  patch_<ID>, and per boundary group of the configuration's \"boundary_groups\".\n"
               "  --edge-length H      subdivide every sheet side for hex edges of about H\n"
               "  --subdivisions N     N subdivisions on both sides of every sheet (default: the file's)\n"
            << dsmcli::DomainLimitUsage
            << "  --smooth S           S sweeps of feature-preserving smoothing where the shape optimization keeps\n"
               "                       nothing (default 10; 0: none; feature recovery and untangling run anyway)\n"
               "  --shape-optimization R  at most R rounds of shape optimization of the valid mesh (default 8; 0: off)\n"
               "  --nested-start N     a lattice of more than N hexes starts its final adjustment from the\n"
               "                       adjusted lattice at half the subdivisions (default 20000; 0: off)\n"
               "  --min-scaled-jacobian F  hexes below F are degenerate: no mesh is written (default 0.001)\n"
               "  --quality-threshold Q  the report counts the hexes below Q, beside its histogram (default 0.3)\n"
               "  --remesh-folded-cells  remesh the dual cells whose 3D maps still fold inside their faces\n"
               "                       and map them again (off by default: injective maps, but not a better mesh\n"
               "                       on every model; the run prints the map tets still inverted); without it a\n"
               "                       mesh refused for a hex below the floor is made so again\n"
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
  int NestedStartHexes = int(dsm::FinalAdjustmentOptions{}.NestedStartHexes);
  bool AllowMissingFeatures = false;
  bool RemeshFoldedCells = false;
};

// -1 to go on, else the exit code (after the usage or the bad option's message).
int Parse(int argc, char* argv[], Options& o)
{
  std::string edgeText, smoothText, subdivisionText, floorText, maxHexesText, thresholdText, localText, shapeText, nestedText;
  dsmcli::DomainLimitTexts domainTexts;
  auto options = domainTexts.Options();
  options.insert({ { "--edge-length", &edgeText }, { "--smooth", &smoothText }, { "--subdivisions", &subdivisionText },
    { "--min-scaled-jacobian", &floorText }, { "--refused-mesh", &o.RefusedPath }, { "--max-hexes", &maxHexesText },
    { "--quality-threshold", &thresholdText }, { "--local-refinement", &localText },
    { "--shape-optimization", &shapeText }, { "--nested-start", &nestedText } });
  if (const int code = dsmcli::ParseArguments(argc, argv, o.Config, o.Output, options, Usage,
        { { "--allow-missing-features", &o.AllowMissingFeatures }, { "--remesh-folded-cells", &o.RemeshFoldedCells } });
      code >= 0)
    return code;
  const bool ok = dsmcli::ParseLength(edgeText, "--edge-length", o.EdgeLength) &&
    dsmcli::ParseDomainLimits(domainTexts, o.Domain) &&
    dsmcli::ParseInteger(smoothText, "--smooth", o.Smoothing, 0, 1000) &&
    dsmcli::ParseInteger(localText, "--local-refinement", o.LocalRefinement, 0, 8) &&
    dsmcli::ParseInteger(shapeText, "--shape-optimization", o.ShapeRounds, 0, 100) &&
    dsmcli::ParseInteger(nestedText, "--nested-start", o.NestedStartHexes, 0, 2000000000) &&
    dsmcli::ParseInteger(subdivisionText, "--subdivisions", o.Subdivisions, 1, dsm::MaximumSubdivisions) &&
    dsmcli::ParseScaledJacobian(floorText, "--min-scaled-jacobian", o.Floor) &&
    dsmcli::ParseScaledJacobian(thresholdText, "--quality-threshold", o.QualityThreshold) &&
    dsmcli::ParseLimit(maxHexesText, "--max-hexes", o.MaxHexes) &&
    dsmcli::HasExtension(o.Output, { ".vtu", ".exo", ".e", ".msh", ".inp", ".cgns" }) &&
    (o.RefusedPath.empty() || dsmcli::HasExtension(o.RefusedPath, { ".vtu" }));
  return ok ? -1 : 1;
}

// The validated mesh to .vtu, or with its boundary sets to a solver format (vtkHexMeshWriter:
// Exodus II, Gmsh, Abaqus, CGNS). 0 when written.
int WriteMesh(const std::string& output, vtkHexMeshValidator* validator)
{
  if (!vtkHexMeshWriter::CanWrite(output.c_str()))
    return dsmcli::WriteGrid(output, validator->GetOutputPort()) ? 0 : 1;
  vtkNew<vtkHexMeshWriter> writer;
  writer->SetInputConnection(validator->GetOutputPort());
  writer->SetFileName(output.c_str());
  if (writer->Write() == 0 || writer->GetErrorCode() != 0)
    return 1;
  dsmcli::Say("wrote %s (%zu hexes, %lld boundary faces on %d surface patches, %d boundary groups)\n", output.c_str(),
    size_t(vtkUnstructuredGrid::SafeDownCast(validator->GetOutputDataObject(0))->GetNumberOfCells()),
    static_cast<long long>(writer->GetBoundaryFaces()), writer->GetPatches(), writer->GetGroups());
  dsmcli::Output().Report["written"].push_back(output);
  dsmcli::Output().Report["boundary"] = { { "patches", writer->GetPatches() }, { "faces", writer->GetBoundaryFaces() },
    { "groups", writer->GetGroups() } };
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
  primalize->SetNestedStartHexes(o.NestedStartHexes);
  primalize->SetMinimumScaledJacobian(o.Floor);
  primalize->SetAllowMissingFeatures(o.AllowMissingFeatures);
  primalize->SetMaximumHexes(o.MaxHexes);
  primalize->SetLocalRefinementRounds(o.LocalRefinement);
  primalize->SetRemeshFoldedCells(o.RemeshFoldedCells);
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
  if (auto* mesh = vtkUnstructuredGrid::SafeDownCast(primalize->GetOutputDataObject(0)))
    if (vtkDataArray* inverted = mesh->GetFieldData()->GetArray("InvertedMapTets"))
      dsmcli::Output().Report["maps"]["inverted_map_tets"] = static_cast<long long>(inverted->GetTuple1(0));
  if (!dsmcli::Stage("validation", validator))
    return 1;
  // The primalization's report adds the checks against the input surface and its features.
  const std::string text = *primalize->GetReport() ? primalize->GetReport() : validator->GetReport();
  dsmcli::Say("%s\n", text.c_str());
  dsmcli::ReportMesh(validator, text);
  // The validator sees the file alone; the primalization also checked it against the input.
  if (!validator->GetValid())
    return 1;
  return WriteMesh(o.Output, validator);
}
}

int main(int argc, char* argv[])
{
  return dsmcli::Finish(Run(argc, argv));
}

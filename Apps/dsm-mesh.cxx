// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-mesh: sheet configuration -> validated all-hex mesh (.vtu or Exodus II), the same filter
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

#include <vtkCellData.h>
#include <vtkExodusIIWriter.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkStringArray.h>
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
  std::cerr << "usage: dsm-mesh CONFIG.json -o MESH.vtu|MESH.exo [--edge-length H | --subdivisions N] [--tet-edge-length T]\n"
               "  Reads a dual-sheet configuration, checks it (C1-C4, D1-D5), primalizes it into an\n"
               "  all-hex mesh, validates the mesh and writes it (.vtu, or Exodus II for .exo/.e).\n"
               "  --edge-length H      subdivide every sheet side for hex edges of about H\n"
               "  --subdivisions N     N subdivisions on both sides of every sheet (default: the file's)\n"
               "  --tet-edge-length T  tet edge length of the domain (default: the file's)\n"
               "  --smooth S           S sweeps of feature-preserving smoothing (default 10; 0: none; feature\n"
               "                       recovery and untangling run anyway)\n"
               "  --min-scaled-jacobian F  hexes below F are degenerate: no mesh is written (default 0.001)\n"
               "  --allow-missing-features  write a mesh that misses feature nodes or arcs (with a warning)\n"
               "  --max-tets N         refuse a tet edge length that needs more than N tets (default 2e7)\n"
               "  --max-hexes N        refuse subdivisions that make more than N hexes (default 2e7)\n"
               "  --refused-mesh R.vtu  where the mesh is refused, write it to R.vtu to look at (cell arrays\n"
               "                       ScaledJacobian, LayoutCell, DualCell); the output is never written\n";
}
}

int main(int argc, char* argv[])
{
  std::string config, output, edgeText, tetEdgeText, smoothText, subdivisionText, floorText, refusedPath, maxTetsText,
    maxHexesText;
  bool allowMissingFeatures = false;
  if (const int code = dsmcli::ParseArguments(argc, argv, config, output,
        { { "--edge-length", &edgeText }, { "--tet-edge-length", &tetEdgeText }, { "--smooth", &smoothText },
          { "--subdivisions", &subdivisionText }, { "--min-scaled-jacobian", &floorText },
          { "--refused-mesh", &refusedPath }, { "--max-tets", &maxTetsText }, { "--max-hexes", &maxHexesText } },
        Usage, { { "--allow-missing-features", &allowMissingFeatures } });
      code >= 0)
    return code;
  double edgeLength = 0, tetEdgeLength = 0, floor = dsm::DefaultScaledJacobianFloor, maxTets = dsm::DefaultMaximumTets,
         maxHexes = dsm::DefaultMaximumHexes;
  int subdivisions = 0, smoothing = 10;
  if (!dsmcli::ParseLength(edgeText, "--edge-length", edgeLength) ||
    !dsmcli::ParseLength(tetEdgeText, "--tet-edge-length", tetEdgeLength) ||
    !dsmcli::ParseInteger(smoothText, "--smooth", smoothing, 0, 1000) ||
    !dsmcli::ParseInteger(subdivisionText, "--subdivisions", subdivisions, 1, dsm::MaximumSubdivisions) ||
    !dsmcli::ParseScaledJacobianFloor(floorText, floor) || !dsmcli::ParseLimit(maxTetsText, "--max-tets", maxTets) ||
    !dsmcli::ParseLimit(maxHexesText, "--max-hexes", maxHexes) ||
    !dsmcli::HasExtension(output, { ".vtu", ".exo", ".e" }) ||
    (!refusedPath.empty() && !dsmcli::HasExtension(refusedPath, { ".vtu" })))
    return 1;
  dsmcli::InstallMessages();

  vtkNew<vtkDualSheetConfigurationReader> reader;
  vtkNew<vtkDualSheetIntersect> intersect;
  intersect->ComputeSheetPatchesOff();
  if (const int checked = dsmcli::ReadAndCheck(config, tetEdgeLength, maxTets, reader, intersect))
    return checked;
  vtkNew<vtkHexLayoutExtract> layout;
  if (!dsmcli::RunLayout(layout, intersect))
    return 1;

  vtkNew<vtkHarmonicPrimalize> primalize;
  primalize->SetInputConnection(0, reader->GetOutputPort(0));
  primalize->SetInputConnection(1, reader->GetOutputPort(1));
  primalize->SetSubdivisionOverride(subdivisions);
  primalize->SetTargetEdgeLength(edgeLength);
  primalize->SetSmoothingIterations(smoothing);
  primalize->SetMinimumScaledJacobian(floor);
  primalize->SetAllowMissingFeatures(allowMissingFeatures);
  primalize->SetMaximumHexes(maxHexes);
  vtkNew<vtkHexMeshValidator> validator;
  validator->SetMinimumScaledJacobian(floor);
  validator->SetInputConnection(primalize->GetOutputPort());
  if (!dsmcli::Stage("primalization", primalize))
  {
    if (vtkUnstructuredGrid* refused = primalize->GetRefusedMesh(); refused && !refusedPath.empty())
    {
      vtkNew<vtkTrivialProducer> source;
      source->SetOutput(refused);
      dsmcli::WriteGrid(refusedPath, source->GetOutputPort());
    }
    return 1;
  }
  std::printf("%s", primalize->GetTimings());
  if (!dsmcli::Stage("validation", validator))
    return 1;
  // The primalization's report adds the checks against the input surface and its features.
  auto* primal = vtkUnstructuredGrid::SafeDownCast(primalize->GetOutputDataObject(0));
  auto* report = vtkStringArray::SafeDownCast(primal->GetFieldData()->GetAbstractArray("Report"));
  std::printf("%s\n", report ? report->GetValue(0).c_str() : validator->GetReport());
  // The validator sees the file alone; the primalization also checked it against the input.
  if (!validator->GetValid())
    return 1;

  bool written = false;
  if (dsmcli::EndsWith(output, ".exo") || dsmcli::EndsWith(output, ".e"))
  {
    // Exodus II holds numeric variables only: drop the code strings and the report.
    vtkNew<vtkUnstructuredGrid> numeric;
    numeric->ShallowCopy(validator->GetOutputDataObject(0));
    for (vtkDataSetAttributes* attributes : { static_cast<vtkDataSetAttributes*>(numeric->GetPointData()),
           static_cast<vtkDataSetAttributes*>(numeric->GetCellData()) })
      for (int a = attributes->GetNumberOfArrays() - 1; a >= 0; --a)
        if (!attributes->GetArray(a))
          attributes->RemoveArray(a);
    numeric->GetFieldData()->Initialize();
    written = dsmcli::WriteFile(output, [&](const std::string& name) {
      vtkNew<vtkExodusIIWriter> writer;
      writer->SetInputData(numeric);
      writer->SetFileName(name.c_str());
      writer->WriteAllTimeStepsOff();
      return writer->Write() != 0 && writer->GetErrorCode() == 0;
    });
  }
  else
    return dsmcli::WriteGrid(output, validator->GetOutputPort()) ? 0 : 1;
  if (!written)
    return 1;
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

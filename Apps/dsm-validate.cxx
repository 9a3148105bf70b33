// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-validate: the hex-mesh validator on a .vtu or Exodus II file. Exit code 0 when the mesh
// is valid (all hex, conforming, closed boundary, scaled Jacobians at least the floor), 1 otherwise.
#include "CommandLine.h"
#include "dsm/HexMeshValidator.h"
#include "vtkHexMeshValidator.h"

#include <vtkCompositeDataIterator.h>
#include <vtkExodusIIReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  dsmcli::InstallMessages();
  dsmcli::UseTheCores();
  std::string path;
  double floor = dsm::DefaultScaledJacobianFloor, threshold = dsm::DefaultQualityThreshold;
  bool usage = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if ((a == "--min-scaled-jacobian" || a == "--quality-threshold") && i + 1 < argc)
    {
      if (!dsmcli::ParseScaledJacobian(argv[++i], a.c_str(), a == "--min-scaled-jacobian" ? floor : threshold))
        return 1;
    }
    else if (a == "--json")
      dsmcli::Output().Json = true;
    else if (path.empty() && !a.empty() && a[0] != '-')
      path = a;
    else
      usage = true;
  }
  if (usage || path.empty())
  {
    std::fprintf(stderr, "usage: dsm-validate MESH.vtu|MESH.exo [--min-scaled-jacobian F] [--quality-threshold Q] [--json]\n"
                         "  Checks that the file is a valid all-hex mesh for a solver and prints the report.\n"
                         "  Hexes with a scaled Jacobian below F (default 0.001) are degenerate: not valid.\n"
                         "  The report counts the hexes below Q (default 0.3) beside the scaled Jacobian histogram.\n"
                         "  --json: the report as JSON on stdout (mesh: valid, hexes, min, percentiles, histogram, ...).\n");
    return argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help") ? 0 : 1;
  }
  dsmcli::Output().Report["tool"] = "dsm-validate";
  dsmcli::Output().Report["mesh_file"] = path;
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (path.size() > 4 && (path.substr(path.size() - 4) == ".exo" || path.substr(path.size() - 2) == ".e"))
  {
    vtkNew<vtkExodusIIReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
      dsmcli::Complain("%s: not a readable Exodus II file", path.c_str());
      return dsmcli::Finish(1);
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkCompositeDataIterator* it = reader->GetOutput()->NewIterator();
    it->InitTraversal();
    if (!it->IsDoneWithTraversal())
      grid = vtkUnstructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    it->Delete();
  }
  else
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
      dsmcli::Complain("%s: not a readable .vtu file", path.c_str());
      return dsmcli::Finish(1);
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    grid = reader->GetOutput();
  }
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    dsmcli::Complain("%s: no cells", path.c_str());
    return dsmcli::Finish(1);
  }
  vtkNew<vtkHexMeshValidator> validator;
  validator->SetMinimumScaledJacobian(floor);
  validator->SetQualityThreshold(threshold);
  validator->SetInputData(grid);
  validator->Update();
  dsmcli::Say("%s\n", validator->GetReport());
  dsmcli::ReportMesh(validator, validator->GetReport());
  return dsmcli::Finish(validator->GetValid() ? 0 : 1);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-validate: the hex-mesh validator on a .vtu or Exodus II file. Exit code 0 when the mesh
// is valid (all hex, conforming, closed boundary, positive scaled Jacobians), 1 otherwise.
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
  if (argc != 2 || std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")
  {
    std::fprintf(stderr, "usage: dsm-validate MESH.vtu|MESH.exo\n"
                         "  Checks that the file is a valid all-hex mesh for a solver and prints the report.\n");
    return argc == 2 ? 0 : 1;
  }
  const std::string path = argv[1];
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (path.size() > 4 && (path.substr(path.size() - 4) == ".exo" || path.substr(path.size() - 2) == ".e"))
  {
    vtkNew<vtkExodusIIReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
      std::fprintf(stderr, "%s: not a readable Exodus II file\n", path.c_str());
      return 1;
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
      std::fprintf(stderr, "%s: not a readable .vtu file\n", path.c_str());
      return 1;
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    grid = reader->GetOutput();
  }
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    std::fprintf(stderr, "%s: no cells\n", path.c_str());
    return 1;
  }
  vtkNew<vtkHexMeshValidator> validator;
  validator->SetInputData(grid);
  validator->Update();
  std::printf("%s\n", validator->GetReport());
  return validator->GetValid() ? 0 : 1;
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkHexMeshWriter.h"

#include "DualSheetConversion.h"
#include "HexMeshFormats.h"
#include "ParallelRuns.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

#include <cctype>
#include <string>

vtkStandardNewMacro(vtkHexMeshWriter);

namespace
{
std::string ExtensionOf(const char* fileName)
{
  const std::string name = fileName ? fileName : "";
  const size_t dot = name.find_last_of('.');
  std::string extension = dot == std::string::npos ? "" : name.substr(dot);
  for (char& c : extension)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}
}

vtkHexMeshWriter::~vtkHexMeshWriter()
{
  this->SetFileName(nullptr);
}

bool vtkHexMeshWriter::CanWrite(const char* fileName)
{
  const std::string e = ExtensionOf(fileName);
  return e == ".exo" || e == ".e" || e == ".msh" || e == ".inp" || e == ".cgns";
}

int vtkHexMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

void vtkHexMeshWriter::WriteData()
{
  this->BoundaryFaces = 0;
  this->Patches = this->Groups = 0;
  // A parallel run (ParaView runs a writer on every rank): one file, of the whole mesh, by the first.
  vtkSmartPointer<vtkDataObject> whole;
  auto* mesh = dsm::vtk::WholeOnFirstRank(vtkUnstructuredGrid::SafeDownCast(this->GetInput()), whole);
  if (!dsm::vtk::IsFirstRank())
    return;
  try
  {
    if (!this->FileName || !*this->FileName)
      throw dsm::InputError("no file name given");
    if (!CanWrite(this->FileName))
      throw dsm::InputError(std::string(this->FileName) + ": not a solver format this writer knows (.exo, .e, .msh, .inp, .cgns)");
    int otherCells = 0;
    const std::vector<std::array<int, 8>> hexes = mesh ? dsm::vtk::HexCells(mesh, &otherCells) : std::vector<std::array<int, 8>>();
    if (hexes.empty() || otherCells > 0)
      throw dsm::InputError("the input is not a hex mesh (" + std::to_string(hexes.size()) + " hexes, " +
        std::to_string(otherCells) + " other cells): save the output of Harmonic Primalize");
    const dsm::BoundaryGroups boundary = dsm::vtk::ToBoundaryGroups(mesh);
    const std::vector<dsm::Vec3> points = dsm::vtk::FromPoints(mesh->GetPoints());
    const std::string extension = ExtensionOf(this->FileName);
    if (extension == ".msh")
      dsm::WriteGmsh(this->FileName, points, hexes, boundary);
    else if (extension == ".inp")
      dsm::WriteAbaqus(this->FileName, points, hexes, boundary);
    else if (extension == ".cgns")
      dsm::vtk::WriteCgns(this->FileName, points, hexes, boundary);
    else
      dsm::vtk::WriteExodus(this->FileName, mesh, points, hexes, boundary);
    this->BoundaryFaces = vtkIdType(boundary.Faces.size());
    this->Patches = boundary.Patches;
    this->Groups = int(boundary.Groups.size());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< dsm::vtk::ErrorMessage(e));
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkHexMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "BoundaryFaces: " << this->BoundaryFaces << "\n";
  os << indent << "Patches: " << this->Patches << "\n";
  os << indent << "Groups: " << this->Groups << "\n";
}

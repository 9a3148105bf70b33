// SPDX-License-Identifier: AGPL-3.0-or-later
// Writes a hex mesh from Harmonic Primalize (or the validator after it) for a solver, with its
// boundary patches and the configuration's groups as named sets (dsm/MeshExport.h): the format
// by the file name's extension, .exo/.e Exodus II (side sets and node sets), .msh Gmsh 4.1
// (physical groups), .inp Abaqus (*SURFACE, *NSET), .cgns CGNS (boundary conditions by family).
// ParaView's Save Data offers it for those extensions. A failed write leaves an earlier file as
// it was and sets the error code.
#ifndef vtkHexMeshWriter_h
#define vtkHexMeshWriter_h

#include "DualSheetFiltersModule.h"
#include "vtkWriter.h"

class DUALSHEETFILTERS_EXPORT vtkHexMeshWriter : public vtkWriter
{
public:
  static vtkHexMeshWriter* New();
  vtkTypeMacro(vtkHexMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  // After a write: the boundary faces written and on how many patches, and the groups.
  vtkGetMacro(BoundaryFaces, vtkIdType);
  vtkGetMacro(Patches, int);
  vtkGetMacro(Groups, int);

  // Whether a file name has one of the extensions this writer knows.
  static bool CanWrite(const char* fileName);

protected:
  vtkHexMeshWriter() = default;
  ~vtkHexMeshWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  vtkIdType BoundaryFaces = 0;
  int Patches = 0;
  int Groups = 0;

private:
  vtkHexMeshWriter(const vtkHexMeshWriter&) = delete;
  void operator=(const vtkHexMeshWriter&) = delete;
};

#endif

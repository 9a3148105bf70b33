// SPDX-License-Identifier: AGPL-3.0-or-later
// The solver formats that need VTK's third-party libraries (ParaView's own exodusII and CGNS), with
// the boundary patches and groups of dsm/MeshExport.h; Gmsh and Abaqus are written by Core.
#pragma once

#include "dsm/MeshExport.h"

class vtkUnstructuredGrid;

namespace dsm
{
namespace vtk
{
// Exodus II: one element block "volume" (HEX8), per patch and group a side set and a node set by
// its name ("patch_<ID>", the group's), set IDs 1, 2, ... in NamedSets order; the grid's numeric
// point and cell arrays as nodal and element variables at one time step (0). Atomic; throws
// InputError naming the exodusII call that failed.
// `points` and `hexes` are the grid's (dsm::vtk::FromPoints, HexCells).
void WriteExodus(const std::string& path, vtkUnstructuredGrid* hexMesh, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 8>>& hexes, const BoundaryGroups& boundary);

// CGNS (unstructured zone): HEXA_8 elements, then per patch a QUAD_4 section of its boundary faces;
// per patch and group a boundary condition (BCTypeUserDefined, FaceCenter) by its name listing
// those faces. Atomic; throws InputError naming the CGNS call that failed.
void WriteCgns(const std::string& path, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const BoundaryGroups& boundary);
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Solver formats with boundary groups (ours; the paper stops at the mesh). Each boundary face of
// the hex mesh lies on the surface patch (dsm::SurfacePatches: the input surface split by the
// feature arcs) of the input triangle closest to its centroid; every patch is a named set,
// "patch_<ID>", and so is every group of patches the configuration names ("boundary_groups").
#pragma once

#include "dsm/Types.h"

#include <map>
#include <string>

namespace dsm
{
struct BoundaryGroups
{
  struct Face
  {
    int Hex = -1;
    int Face = -1; // index into HexFaces (outward)
    int Patch = -1;
  };
  std::vector<Face> Faces;
  int Patches = 0;
  std::map<std::string, std::vector<int>> Groups; // name -> patch IDs
};

// Throws InputError for a group naming a patch that does not exist (with the group's name and the
// number of patches) or a name that is not a plain identifier (letters, digits, '_', '-').
BoundaryGroups FindBoundaryGroups(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const std::vector<int>& trianglePatch,
  const std::map<std::string, std::vector<int>>& groups = {});

// Gmsh's MSH 4.1 (ASCII): the hexes in volume entity 1 (physical group "volume"), each patch's
// boundary quads in surface entity <ID + 1> whose physical groups are "patch_<ID>" and the groups
// that hold it. Written atomically; throws InputError when it cannot be.
void WriteGmsh(const std::string& path, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const BoundaryGroups& boundary);

// Abaqus input (.inp): C3D8 elements in ELSET "volume"; per patch and group an element-based
// *SURFACE of the faces (S1-S6) and a *NSET of their nodes, both by its name. Atomic, as above.
void WriteAbaqus(const std::string& path, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const BoundaryGroups& boundary);
}

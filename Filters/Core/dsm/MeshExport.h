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

// Each boundary face of the hexes with the patch of the surface triangle closest to its centroid
// (no groups yet).
BoundaryGroups FindBoundaryFaces(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const std::vector<int>& trianglePatch);

// Throws InputError for a group naming a patch that does not exist (with the group's name and the
// number of patches) or a name that is not a plain identifier (letters, digits, '_', '-').
void CheckBoundaryGroups(const std::map<std::string, std::vector<int>>& groups, int patches);

// Both, the groups checked and added.
BoundaryGroups FindBoundaryGroups(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const std::vector<int>& trianglePatch,
  const std::map<std::string, std::vector<int>>& groups = {});

// Exodus II's side of each HexFaces index (1-based: 1 = nodes 1 2 6 5, ..., 5 bottom, 6 top).
constexpr int ExodusHexSide[6] = { 5, 6, 1, 2, 3, 4 };

// The named sets in the order they are written: the patches ("patch_<ID>"), then the groups.
std::vector<std::pair<std::string, std::vector<int>>> NamedSets(const BoundaryGroups& boundary);
// The nodes of the faces on these patches, sorted, 0-based.
std::vector<int> NodesOnPatches(const BoundaryGroups& boundary, const std::vector<int>& patches,
  const std::vector<std::array<int, 8>>& hexes);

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

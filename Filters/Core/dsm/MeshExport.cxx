// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/MeshExport.h"

#include "dsm/AtomicWrite.h"
#include "dsm/HexMeshTopology.h"
#include "dsm/SurfaceDistance.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

namespace dsm
{
namespace
{
bool IsPlainName(const std::string& name)
{
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string PatchName(int patch)
{
  return "patch_" + std::to_string(patch);
}

// The boundary faces by patch and side (HexFaces index): [patch * 6 + side] -> indices into Faces.
std::vector<std::vector<size_t>> FacesBySide(const BoundaryGroups& boundary)
{
  std::vector<std::vector<size_t>> bySide(size_t(boundary.Patches) * 6);
  for (size_t i = 0; i < boundary.Faces.size(); ++i)
    bySide[size_t(boundary.Faces[i].Patch) * 6 + size_t(boundary.Faces[i].Face)].push_back(i);
  return bySide;
}

void WriteTo(const std::string& path, const std::function<void(std::ostream&)>& body)
{
  WriteAtomically(path, [&](const std::string& name) {
    std::ofstream out(name);
    out.precision(std::numeric_limits<double>::max_digits10);
    body(out);
    out.flush();
    return bool(out);
  });
}

void GmshEntities(std::ostream& out, const std::vector<Vec3>& points, const BoundaryGroups& boundary,
  const std::vector<std::pair<std::string, std::vector<int>>>& sets)
{
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const Vec3& p : points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  out << "$Entities\n0 0 " << boundary.Patches << " 1\n";
  for (int p = 0; p < boundary.Patches; ++p)
  {
    std::vector<int> tags;
    for (size_t s = 0; s < sets.size(); ++s)
      if (std::count(sets[s].second.begin(), sets[s].second.end(), p))
        tags.push_back(int(s) + 2); // physical tag 1 is the volume
    out << p + 1 << " " << low.transpose() << " " << high.transpose() << " " << tags.size();
    for (int t : tags)
      out << " " << t;
    out << " 0\n";
  }
  out << "1 " << low.transpose() << " " << high.transpose() << " 1 1 0\n$EndEntities\n";
}
}

std::vector<std::pair<std::string, std::vector<int>>> NamedSets(const BoundaryGroups& boundary)
{
  std::vector<std::pair<std::string, std::vector<int>>> sets;
  for (int p = 0; p < boundary.Patches; ++p)
    sets.push_back({ PatchName(p), { p } });
  for (const auto& [name, patches] : boundary.Groups)
    sets.push_back({ name, patches });
  return sets;
}

std::vector<int> NodesOnPatches(const BoundaryGroups& boundary, const std::vector<int>& patches,
  const std::vector<std::array<int, 8>>& hexes)
{
  const std::set<int> members(patches.begin(), patches.end());
  std::set<int> nodes;
  for (const auto& f : boundary.Faces)
    if (members.count(f.Patch))
      for (int k = 0; k < 4; ++k)
        nodes.insert(hexes[size_t(f.Hex)][size_t(HexFaces[f.Face][k])]);
  return { nodes.begin(), nodes.end() };
}

void CheckBoundaryGroups(const std::map<std::string, std::vector<int>>& groups, int patches)
{
  for (const auto& [name, members] : groups)
  {
    if (!IsPlainName(name) || name.rfind("patch_", 0) == 0 || name == "volume")
      throw InputError("boundary group '" + name +
        "': a name of letters, digits, '_' and '-', not 'volume' nor starting with 'patch_'");
    for (int p : members)
      if (p < 0 || p >= patches)
        throw InputError("boundary group '" + name + "': patch " + std::to_string(p) + " does not exist (the surface has " +
          std::to_string(patches) + " patches, 0.." + std::to_string(patches - 1) +
          "; dsm-layout --features lists them beside the arcs)");
  }
}

BoundaryGroups FindBoundaryFaces(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const std::vector<int>& trianglePatch)
{
  if (trianglePatch.size() != surface.Triangles.size())
    throw InputError("boundary groups: one patch per surface triangle is needed");
  BoundaryGroups boundary;
  for (int p : trianglePatch)
    boundary.Patches = std::max(boundary.Patches, p + 1);
  const SurfaceDistance distance(surface);
  for (const HexFaceUse& use : BoundaryFaceUses(hexes))
  {
    Vec3 centroid = Vec3::Zero();
    for (int k = 0; k < 4; ++k)
      centroid += points[size_t(hexes[size_t(use.Hex)][size_t(HexFaces[use.Face][k])])] / 4;
    boundary.Faces.push_back({ use.Hex, use.Face, trianglePatch[size_t(distance.ClosestTriangle(centroid))] });
  }
  std::sort(boundary.Faces.begin(), boundary.Faces.end(),
    [](const auto& a, const auto& b) { return std::tie(a.Patch, a.Hex, a.Face) < std::tie(b.Patch, b.Hex, b.Face); });
  return boundary;
}

BoundaryGroups FindBoundaryGroups(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const std::vector<int>& trianglePatch, const std::map<std::string, std::vector<int>>& groups)
{
  BoundaryGroups boundary = FindBoundaryFaces(points, hexes, surface, trianglePatch);
  CheckBoundaryGroups(groups, boundary.Patches);
  boundary.Groups = groups;
  return boundary;
}

void WriteGmsh(const std::string& path, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const BoundaryGroups& boundary)
{
  const auto sets = NamedSets(boundary);
  WriteTo(path, [&](std::ostream& out) {
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n" << sets.size() + 1 << "\n3 1 \"volume\"\n";
    for (size_t s = 0; s < sets.size(); ++s)
      out << "2 " << s + 2 << " \"" << sets[s].first << "\"\n";
    out << "$EndPhysicalNames\n";
    GmshEntities(out, points, boundary, sets);
    out << "$Nodes\n1 " << points.size() << " 1 " << points.size() << "\n3 1 0 " << points.size() << "\n";
    for (size_t v = 0; v < points.size(); ++v)
      out << v + 1 << "\n";
    for (const Vec3& p : points)
      out << p.transpose() << "\n";
    out << "$EndNodes\n";
    const size_t elements = hexes.size() + boundary.Faces.size();
    out << "$Elements\n" << boundary.Patches + 1 << " " << elements << " 1 " << elements << "\n3 1 5 " << hexes.size() << "\n";
    size_t tag = 1;
    for (const auto& hex : hexes)
    {
      out << tag++;
      for (int v : hex)
        out << " " << v + 1;
      out << "\n";
    }
    // The faces are sorted by patch (FindBoundaryGroups): one block per patch, in one pass.
    size_t next = 0;
    for (int p = 0; p < boundary.Patches; ++p)
    {
      size_t last = next;
      while (last < boundary.Faces.size() && boundary.Faces[last].Patch == p)
        ++last;
      out << "2 " << p + 1 << " 3 " << last - next << "\n";
      for (; next < last; ++next)
      {
        const auto& f = boundary.Faces[next];
        out << tag++;
        for (int k = 0; k < 4; ++k)
          out << " " << hexes[size_t(f.Hex)][size_t(HexFaces[f.Face][k])] + 1;
        out << "\n";
      }
    }
    out << "$EndElements\n";
  });
}

void WriteAbaqus(const std::string& path, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const BoundaryGroups& boundary)
{
  // Lists of IDs, at most 16 to a line as Abaqus reads them.
  const auto list = [](std::ostream& out, const std::vector<int>& ids) {
    for (size_t i = 0; i < ids.size(); ++i)
      out << ids[i] << (i + 1 == ids.size() || i % 16 == 15 ? "\n" : ", ");
  };
  WriteTo(path, [&](std::ostream& out) {
    out << "*HEADING\nAll-hex mesh from dual sheet meshing (dsm-mesh)\n*NODE\n";
    for (size_t v = 0; v < points.size(); ++v)
      out << v + 1 << ", " << points[v][0] << ", " << points[v][1] << ", " << points[v][2] << "\n";
    out << "*ELEMENT, TYPE=C3D8, ELSET=volume\n";
    for (size_t h = 0; h < hexes.size(); ++h)
    {
      out << h + 1;
      for (int v : hexes[h])
        out << ", " << v + 1;
      out << "\n";
    }
    // Per patch and face side (Abaqus's S1-S6 are HexFaces 0-5 of VTK's order), an element set.
    const std::vector<std::vector<size_t>> bySide = FacesBySide(boundary);
    for (int p = 0; p < boundary.Patches; ++p)
      for (int side = 0; side < 6; ++side)
      {
        std::vector<int> elements;
        for (size_t i : bySide[size_t(p) * 6 + size_t(side)])
          elements.push_back(boundary.Faces[i].Hex + 1);
        if (elements.empty())
          continue;
        out << "*ELSET, ELSET=" << PatchName(p) << "_S" << side + 1 << "\n";
        list(out, elements);
      }
    // A set with no face (a patch too small for any hex face to be closest to it) is left out:
    // Abaqus refuses empty sets.
    for (const auto& [name, patches] : NamedSets(boundary))
    {
      std::ostringstream sides;
      for (int p : patches)
        for (int side = 0; side < 6; ++side)
          if (!bySide[size_t(p) * 6 + size_t(side)].empty())
            sides << PatchName(p) << "_S" << side + 1 << ", S" << side + 1 << "\n";
      std::vector<int> nodes = NodesOnPatches(boundary, patches, hexes);
      if (nodes.empty())
        continue;
      for (int& n : nodes)
        ++n;
      out << "*SURFACE, TYPE=ELEMENT, NAME=" << name << "\n" << sides.str() << "*NSET, NSET=" << name << "\n";
      list(out, nodes);
    }
  });
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HexLayout.h"

#include "dsm/HexMeshTopology.h"

#include <map>
#include <set>

namespace dsm
{
HexLayout BuildHexLayout(const DualStructure& dual)
{
  // Where each dual cell is: the largest region of its code (C3 reports the others).
  std::map<ElementCode, const CodeRegion*> regionOfCode;
  for (const CodeRegion& r : dual.Regions)
  {
    auto& best = regionOfCode[r.VertexCode];
    if (!best || r.Points > best->Points)
      best = &r;
  }
  HexLayout layout;
  std::map<ElementCode, int> vertexOfCode;
  std::vector<Vec3> fallback; // sum of the dual vertices around a dual cell no tet point lies in
  std::vector<int> fallbackCount;
  auto vertexFor = [&](const ElementCode& code, const Vec3& triplePoint) {
    auto [it, inserted] = vertexOfCode.emplace(code, int(layout.Points.size()));
    if (inserted)
    {
      const auto region = regionOfCode.find(code);
      const bool found = region != regionOfCode.end();
      const bool boundary = found && region->second->BoundaryPoints > 0;
      layout.Points.push_back(!found ? Vec3::Zero() : boundary ? region->second->BoundaryCentroid : region->second->Centroid);
      layout.VertexCodes.push_back(code);
      layout.OnBoundary.push_back(boundary);
      fallback.push_back(Vec3::Zero());
      fallbackCount.push_back(found ? -1 : 0);
    }
    if (fallbackCount[it->second] >= 0)
    {
      fallback[it->second] += triplePoint;
      ++fallbackCount[it->second];
    }
    return it->second;
  };
  for (const TriplePoint& t : dual.TriplePoints)
  {
    // Right-handed frame (a, b, c) of the gradients; swap b and c when left-handed.
    std::array<int, 3> axes = t.Sheets;
    if (t.Orientation < 0)
      std::swap(axes[1], axes[2]);
    const auto& bits = HexCornerBits; // where VTK corner k sits
    std::array<int, 8> hex;
    for (int corner = 0; corner < 8; ++corner)
    {
      ElementCode code = t.CellCode;
      for (int k = 0; k < 3; ++k)
        code[axes[k]] = bits[corner][k] ? '+' : '-';
      hex[corner] = vertexFor(code, t.Position);
    }
    layout.Hexes.push_back(hex);
    layout.CellCodes.push_back(t.CellCode);
  }
  for (size_t v = 0; v < layout.Points.size(); ++v)
    if (fallbackCount[v] > 0)
      layout.Points[v] = fallback[v] / fallbackCount[v];
  return layout;
}

std::vector<LayoutEdge> ComputeLayoutEdges(const HexLayout& layout)
{
  std::set<EdgeKey> boundaryEdges;
  for (const auto& q : BoundaryQuads(layout.Hexes))
    for (int k = 0; k < 4; ++k)
      boundaryEdges.insert({ std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4]) });
  std::vector<LayoutEdge> edges;
  for (const auto& [key, valence] : CountHexEdges(layout.Hexes))
  {
    LayoutEdge e;
    e.Points = key;
    e.Valence = valence;
    e.OnBoundary = boundaryEdges.count(key) > 0;
    e.EdgeCode = layout.VertexCodes[key[0]];
    const ElementCode& other = layout.VertexCodes[key[1]];
    for (size_t s = 0; s < other.size(); ++s)
      if (other[s] != e.EdgeCode[s])
        e.EdgeCode[s] = '0';
    edges.push_back(std::move(e));
  }
  return edges;
}
}

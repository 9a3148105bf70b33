// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/LayoutPreview.h"

#include "dsm/HexMeshTopology.h"

#include <map>
#include <set>

namespace dsm
{
LayoutPreview PreviewLayout(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const std::vector<ElementCode>& hexDualCells, int sheet, double offset)
{
  if (hexDualCells.size() != hexes.size())
    throw InputError("the preview needs one dual-cell code per hex (" + std::to_string(hexDualCells.size()) + " codes, " +
      std::to_string(hexes.size()) + " hexes)");
  const auto centroid = [&](int h) {
    Vec3 c = Vec3::Zero();
    for (int v : hexes[h])
      c += points[v] / 8.0;
    return c;
  };
  LayoutPreview preview;
  std::set<EdgeKey> boundaryEdges;
  std::vector<std::pair<std::array<int, 4>, Vec3>> sheetQuads; // the selected sheet's, toward its front
  const HexFaceTable faces(hexes);
  for (size_t face = 0; face < faces.size(); ++face)
  {
    const HexFaceUses uses = faces.Uses(face);
    std::array<int, 4> quad;
    for (int k = 0; k < 4; ++k)
      quad[k] = hexes[uses[0].Hex][HexFaces[uses[0].Face][k]];
    if (uses.size() == 1)
    {
      preview.Quads.push_back(quad);
      preview.QuadSheet.push_back(-1);
      preview.QuadHex.push_back(uses[0].Hex);
      for (int k = 0; k < 4; ++k)
        boundaryEdges.insert({ std::min(quad[k], quad[(k + 1) % 4]), std::max(quad[k], quad[(k + 1) % 4]) });
      continue;
    }
    const ElementCode& a = hexDualCells[uses[0].Hex];
    const ElementCode& b = hexDualCells[uses[1].Hex];
    if (a.size() != b.size())
      throw InputError("the hexes' dual-cell codes have different lengths");
    int on = -1;
    for (size_t s = 0; s < a.size(); ++s)
      if (a[s] != b[s])
        on = int(s);
    if (on < 0)
      continue; // inside one dual cell
    const bool firstInFront = a[on] == '+';
    preview.Quads.push_back(quad);
    preview.QuadSheet.push_back(on);
    preview.QuadHex.push_back(uses[firstInFront ? 0 : 1].Hex);
    if (on == sheet)
    {
      const Vec3 d = centroid(uses[firstInFront ? 0 : 1].Hex) - centroid(uses[firstInFront ? 1 : 0].Hex);
      sheetQuads.push_back({ quad, d.normalized() });
    }
  }
  // The loop: the selected sheet's quad edges on the boundary, each vertex moved along the mean
  // front direction of its quads.
  std::map<int, Vec3> normal;
  std::vector<EdgeKey> loop;
  for (const auto& [quad, front] : sheetQuads)
    for (int k = 0; k < 4; ++k)
    {
      const EdgeKey e{ std::min(quad[k], quad[(k + 1) % 4]), std::max(quad[k], quad[(k + 1) % 4]) };
      if (!boundaryEdges.count(e))
        continue;
      loop.push_back(e);
      for (int v : e) // Eigen's vectors start uninitialized: operator[] alone would add to garbage
        normal.try_emplace(v, Vec3::Zero()).first->second += front;
    }
  for (int side : { +1, -1 })
  {
    std::map<int, int> copy;
    for (auto& [v, n] : normal)
    {
      copy[v] = int(preview.LoopPoints.size());
      preview.LoopPoints.push_back(points[v] + side * offset * n.normalized());
    }
    for (const EdgeKey& e : loop)
    {
      preview.LoopSegments.push_back({ copy[e[0]], copy[e[1]] });
      preview.LoopSide.push_back(side);
    }
  }
  return preview;
}
}

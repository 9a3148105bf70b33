// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HexMeshTopology.h"

#include <algorithm>

namespace dsm
{
std::map<QuadKey, std::vector<HexFaceUse>> CollectHexFaces(const std::vector<std::array<int, 8>>& hexes)
{
  std::map<QuadKey, std::vector<HexFaceUse>> faces;
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int f = 0; f < 6; ++f)
    {
      QuadKey key;
      for (int k = 0; k < 4; ++k)
        key[k] = hexes[h][HexFaces[f][k]];
      std::sort(key.begin(), key.end());
      faces[key].push_back({ int(h), f });
    }
  return faces;
}

std::vector<std::array<int, 4>> BoundaryQuads(const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<std::array<int, 4>> quads;
  for (const auto& [key, uses] : CollectHexFaces(hexes))
  {
    if (uses.size() != 1)
      continue;
    std::array<int, 4> q;
    for (int k = 0; k < 4; ++k)
      q[k] = hexes[uses[0].Hex][HexFaces[uses[0].Face][k]];
    quads.push_back(q);
  }
  return quads;
}

std::map<EdgeKey, int> CountHexEdges(const std::vector<std::array<int, 8>>& hexes)
{
  std::map<EdgeKey, int> edges;
  for (const auto& hex : hexes)
    for (const auto& e : HexEdges)
      ++edges[{ std::min(hex[e[0]], hex[e[1]]), std::max(hex[e[0]], hex[e[1]]) }];
  return edges;
}
}

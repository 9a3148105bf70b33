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

std::map<EdgeKey, int> CountHexEdges(const std::vector<std::array<int, 8>>& hexes)
{
  std::map<EdgeKey, int> edges;
  for (const auto& hex : hexes)
    for (const auto& e : HexEdges)
      ++edges[{ std::min(hex[e[0]], hex[e[1]]), std::max(hex[e[0]], hex[e[1]]) }];
  return edges;
}
}

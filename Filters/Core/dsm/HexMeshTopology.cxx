// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HexMeshTopology.h"

#include <algorithm>

namespace dsm
{
namespace
{
QuadKey KeyOfFace(const std::array<int, 8>& hex, int face)
{
  QuadKey key;
  for (int k = 0; k < 4; ++k)
    key[k] = hex[HexFaces[face][k]];
  std::sort(key.begin(), key.end());
  return key;
}
}

std::map<QuadKey, std::vector<HexFaceUse>> CollectHexFaces(const std::vector<std::array<int, 8>>& hexes)
{
  std::map<QuadKey, std::vector<HexFaceUse>> faces;
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int f = 0; f < 6; ++f)
      faces[KeyOfFace(hexes[h], f)].push_back({ int(h), f });
  return faces;
}

namespace
{
// The faces that one hex alone uses, in the order of their sorted corners: by sorting every face
// use once, not by a map of faces, whose 3.8M nodes on the O-grid at 25 per side stayed in the
// heap after it was freed (the hex stage's set-up grew the run by 0.49 GB so, 0.07 GB now).
std::vector<HexFaceUse> FacesUsedOnce(const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<std::pair<QuadKey, HexFaceUse>> faces;
  faces.reserve(6 * hexes.size());
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int f = 0; f < 6; ++f)
      faces.push_back({ KeyOfFace(hexes[h], f), { int(h), f } });
  std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<HexFaceUse> once;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].first == faces[i].first)
      ++j;
    if (j - i == 1)
      once.push_back(faces[i].second);
    i = j;
  }
  return once;
}
}

std::vector<HexFaceUse> BoundaryFaceUses(const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<HexFaceUse> boundary = FacesUsedOnce(hexes);
  std::sort(boundary.begin(), boundary.end(),
    [](const HexFaceUse& a, const HexFaceUse& b) { return a.Hex != b.Hex ? a.Hex < b.Hex : a.Face < b.Face; });
  return boundary;
}

std::vector<std::array<int, 4>> BoundaryQuads(const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<std::array<int, 4>> quads;
  for (const HexFaceUse& use : FacesUsedOnce(hexes))
  {
    std::array<int, 4> q;
    for (int k = 0; k < 4; ++k)
      q[k] = hexes[use.Hex][HexFaces[use.Face][k]];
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

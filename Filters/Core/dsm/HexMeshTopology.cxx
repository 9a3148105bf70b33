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

HexFaceTable::HexFaceTable(const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<std::pair<QuadKey, HexFaceUse>> faces;
  faces.reserve(6 * hexes.size());
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int f = 0; f < 6; ++f)
      faces.push_back({ KeyOfFace(hexes[h], f), { int(h), f } });
  // Corner by corner, then by hex and face (std::array's own comparison calls memcmp).
  std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) {
    for (int k = 0; k < 4; ++k)
      if (a.first[k] != b.first[k])
        return a.first[k] < b.first[k];
    return a.second.Hex != b.second.Hex ? a.second.Hex < b.second.Hex : a.second.Face < b.second.Face;
  });
  UseList.reserve(faces.size());
  for (size_t i = 0; i < faces.size(); ++i)
  {
    if (i == 0 || faces[i].first != faces[i - 1].first)
    {
      Keys.push_back(faces[i].first);
      Start.push_back(i);
    }
    UseList.push_back(faces[i].second);
  }
  Start.push_back(faces.size());
}

namespace
{
// The faces that one hex alone uses, in the order of their sorted corners.
std::vector<HexFaceUse> FacesUsedOnce(const std::vector<std::array<int, 8>>& hexes)
{
  const HexFaceTable faces(hexes);
  std::vector<HexFaceUse> once;
  for (size_t f = 0; f < faces.size(); ++f)
    if (faces.Uses(f).size() == 1)
      once.push_back(faces.Uses(f)[0]);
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

std::vector<std::pair<EdgeKey, int>> CountHexEdges(const std::vector<std::array<int, 8>>& hexes)
{
  // Each edge as one 64-bit number, smaller point first: sorted as numbers, in the edges' order.
  std::vector<unsigned long long> uses;
  uses.reserve(12 * hexes.size());
  for (const auto& hex : hexes)
    for (const auto& e : HexEdges)
    {
      const auto [a, b] = std::minmax(hex[e[0]], hex[e[1]]);
      uses.push_back((static_cast<unsigned long long>(static_cast<unsigned int>(a)) << 32) | static_cast<unsigned int>(b));
    }
  std::sort(uses.begin(), uses.end());
  std::vector<std::pair<EdgeKey, int>> edges;
  for (size_t i = 0; i < uses.size(); ++i)
    if (i == 0 || uses[i] != uses[i - 1])
      edges.push_back({ EdgeKey{ int(uses[i] >> 32), int(uses[i] & 0xffffffffull) }, 1 });
    else
      ++edges.back().second;
  return edges;
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HexMeshTopology.h"

#include <algorithm>

namespace dsm
{
namespace
{
// One more than the largest point ID the hexes use: the buckets of a counting sort by point.
int PointCount(const std::vector<std::array<int, 8>>& hexes)
{
  int points = 0;
  for (const auto& hex : hexes)
    points = std::max(points, *std::max_element(hex.begin(), hex.end()) + 1);
  return points;
}

QuadKey KeyOfFace(const std::array<int, 8>& hex, int face)
{
  QuadKey key;
  for (int k = 0; k < 4; ++k)
    key[k] = hex[HexFaces[face][k]];
  std::sort(key.begin(), key.end());
  return key;
}
}

// Bucketed by smallest corner (a counting sort, linear), then each small bucket sorted: the same
// order as one sort of every use, in a third of the time on the O-grid at 25 per side.
HexFaceTable::HexFaceTable(const std::vector<std::array<int, 8>>& hexes)
{
  const int points = PointCount(hexes);
  std::vector<size_t> bucket(size_t(points) + 1, 0);
  for (const auto& hex : hexes)
    for (const auto& face : HexFaces) // a face's smallest corner
      ++bucket[size_t(std::min({ hex[face[0]], hex[face[1]], hex[face[2]], hex[face[3]] })) + 1];
  for (size_t i = 1; i < bucket.size(); ++i)
    bucket[i] += bucket[i - 1];
  std::vector<std::pair<QuadKey, HexFaceUse>> faces(6 * hexes.size());
  std::vector<size_t> fill(bucket.begin(), bucket.end() - 1);
  for (size_t h = 0; h < hexes.size(); ++h) // in hex and face order, so ties stay in that order
    for (int f = 0; f < 6; ++f)
    {
      const QuadKey key = KeyOfFace(hexes[h], f);
      faces[fill[size_t(key[0])]++] = { key, { int(h), f } };
    }
  for (size_t b = 0; b + 1 < bucket.size(); ++b)
    std::stable_sort(faces.begin() + std::ptrdiff_t(bucket[b]), faces.begin() + std::ptrdiff_t(bucket[b + 1]),
      [](const auto& x, const auto& y) {
        for (int k = 1; k < 4; ++k)
          if (x.first[k] != y.first[k])
            return x.first[k] < y.first[k];
        return false;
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
  // Bucketed by the smaller point (a counting sort), then each bucket sorted.
  const int points = PointCount(hexes);
  std::vector<size_t> bucket(size_t(points) + 1, 0);
  for (const auto& hex : hexes)
    for (const auto& e : HexEdges)
      ++bucket[size_t(std::min(hex[e[0]], hex[e[1]])) + 1];
  for (size_t i = 1; i < bucket.size(); ++i)
    bucket[i] += bucket[i - 1];
  std::vector<unsigned long long> uses(12 * hexes.size());
  std::vector<size_t> fill(bucket.begin(), bucket.end() - 1);
  for (const auto& hex : hexes)
    for (const auto& e : HexEdges)
    {
      const auto [a, b] = std::minmax(hex[e[0]], hex[e[1]]);
      uses[fill[size_t(a)]++] =
        (static_cast<unsigned long long>(static_cast<unsigned int>(a)) << 32) | static_cast<unsigned int>(b);
    }
  for (size_t b = 0; b + 1 < bucket.size(); ++b)
    std::sort(uses.begin() + std::ptrdiff_t(bucket[b]), uses.begin() + std::ptrdiff_t(bucket[b + 1]));
  std::vector<std::pair<EdgeKey, int>> edges;
  for (size_t i = 0; i < uses.size(); ++i)
    if (i == 0 || uses[i] != uses[i - 1])
      edges.push_back({ EdgeKey{ int(uses[i] >> 32), int(uses[i] & 0xffffffffull) }, 1 });
    else
      ++edges.back().second;
  return edges;
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Faces and edges of a hex mesh in VTK_HEXAHEDRON order, shared by the layout and the validator.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace dsm
{
// Quad faces of a VTK hexahedron, outward for a positively oriented hex.
constexpr int HexFaces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };
constexpr int HexEdges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 }, { 6, 7 }, { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
// Where each VTK hex corner sits in the unit cube: (x, y, z) bits, 0:000 1:100 2:110 3:010 ...
constexpr int HexCornerBits[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };

// Corner k and its three edges' ends, ordered so that a positive hex gives a positive
// determinant: the corner tets of the scaled Jacobian.
constexpr int HexCorners[8][4] = { { 0, 1, 3, 4 }, { 1, 2, 0, 5 }, { 2, 3, 1, 6 }, { 3, 0, 2, 7 }, { 4, 7, 5, 0 },
  { 5, 4, 6, 1 }, { 6, 5, 7, 2 }, { 7, 6, 4, 3 } };

using QuadKey = std::array<int, 4>; // sorted point IDs
using EdgeKey = std::array<int, 2>; // sorted point IDs

struct HexFaceUse
{
  int Hex;
  int Face;
};

// The uses of one face of the hexes (one on the boundary, two inside, more where the mesh is
// broken).
struct HexFaceUses
{
  const HexFaceUse* First;
  size_t Count;
  size_t size() const { return Count; }
  const HexFaceUse& operator[](size_t i) const { return First[i]; }
};

// Every face of the hexes with its uses, in the order of the faces' sorted corners: by sorting
// every face use once, not by a map of faces (on the O-grid at 25 per side a map's 3.8M nodes
// took most of the validation's 6 s, and stayed in the heap after it was freed).
class HexFaceTable
{
public:
  explicit HexFaceTable(const std::vector<std::array<int, 8>>& hexes);
  size_t size() const { return Keys.size(); }
  const QuadKey& Key(size_t face) const { return Keys[face]; }
  HexFaceUses Uses(size_t face) const { return { UseList.data() + Start[face], Start[face + 1] - Start[face] }; }

private:
  std::vector<QuadKey> Keys;
  std::vector<HexFaceUse> UseList;
  std::vector<size_t> Start; // face f's uses: [Start[f], Start[f + 1])
};

// The faces used by one hex only (the boundary), sorted by hex and face.
std::vector<HexFaceUse> BoundaryFaceUses(const std::vector<std::array<int, 8>>& hexes);
// The quads used by one hex, outward, as point IDs.
std::vector<std::array<int, 4>> BoundaryQuads(const std::vector<std::array<int, 8>>& hexes);
// Every edge of the hexes with the count of hexes around it, sorted by the edge (by sorting).
std::vector<std::pair<EdgeKey, int>> CountHexEdges(const std::vector<std::array<int, 8>>& hexes);
}

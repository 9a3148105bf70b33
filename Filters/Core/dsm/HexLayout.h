// SPDX-License-Identifier: AGPL-3.0-or-later
// The hex layout (paper section 3): one hex per dual vertex, one vertex per dual cell, built
// from element codes (section 5.2). The final hex mesh subdivides its cells regularly.
#pragma once

#include "dsm/TopologyExtraction.h"

namespace dsm
{
struct HexLayout
{
  std::vector<Vec3> Points;             // one per dual cell
  std::vector<ElementCode> VertexCodes; // per point
  std::vector<char> OnBoundary;         // per point: its dual cell touches the boundary
  std::vector<std::array<int, 8>> Hexes; // VTK_HEXAHEDRON order
  std::vector<ElementCode> CellCodes;   // per hex
};

// Vertices are placed for a preview: a boundary dual cell at the centroid of its part of the
// boundary, an interior one at its centroid. Hexes are ordered so that corner 0->1 crosses the
// first of the three sheets, 0->3 the second, 0->4 the third, in a right-handed frame of the
// sheets' gradients.
HexLayout BuildHexLayout(const DualStructure& dual);

struct LayoutEdge
{
  std::array<int, 2> Points;
  ElementCode EdgeCode; // the dual face of this primal edge
  int Valence = 0;      // incident hexes
  bool OnBoundary = false;
  // Regular: 4 hexes inside the volume, 2 on the boundary.
  bool Singular() const { return OnBoundary ? Valence != 2 : Valence != 4; }
};

std::vector<LayoutEdge> ComputeLayoutEdges(const HexLayout& layout);
}

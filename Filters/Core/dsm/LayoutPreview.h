// SPDX-License-Identifier: AGPL-3.0-or-later
// Layout preview (paper section 4.2) from a hex mesh: the quads that lie on the dual sheets and
// on the boundary, whose edges are the final hex edges drawn on the sheets and the boundary, and
// one sheet's boundary loop drawn twice, offset to the sheet's front and to its back, so that the
// side whose subdivisions are being edited can be told apart.
#pragma once

#include "dsm/ElementCode.h"
#include "dsm/Types.h"

namespace dsm
{
struct LayoutPreview
{
  std::vector<std::array<int, 4>> Quads; // point IDs of the hex mesh
  std::vector<int> QuadSheet;            // the sheet (code position) a quad lies on; -1: the boundary
  std::vector<int> QuadHex;              // the hex it bounds (for a sheet quad, the one in front): colors the layout cells
  std::vector<Vec3> LoopPoints;
  std::vector<std::array<int, 2>> LoopSegments; // into LoopPoints
  std::vector<int> LoopSide;                    // per segment: +1 the front copy, -1 the back copy
};

// `hexDualCells`: each hex's dual cell (its vertex code, as Harmonic Primalize records it);
// `sheet`: the selected sheet's position in the codes, or -1 for no loop; `offset`: how far the
// two copies of the loop are from the sheet. Throws InputError when the codes do not fit the hexes.
LayoutPreview PreviewLayout(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const std::vector<ElementCode>& hexDualCells, int sheet, double offset);
}

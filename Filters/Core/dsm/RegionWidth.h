// SPDX-License-Identifier: AGPL-3.0-or-later
// How wide each region between the sheets (a dual cell, one vertex code) is against the tets
// that must resolve it, and how close each feature node is to a sheet: what makes a valid
// configuration a slow or failed primalization (thin layers, a node squeezed against a sheet),
// measured before the long run (ours; the design-help warnings of the checks).
#pragma once

#include "dsm/ElementCode.h"
#include "dsm/TopologyExtraction.h"

namespace dsm
{
struct RegionWidth
{
  ElementCode Code;
  // Its thinnest extent where it is widest: the largest sum, over its points, of the distances
  // along tet edges to the nearest wall and to the nearest other wall (walls: where a sheet's sign
  // changes, interpolated on the edge, and the boundary); a slab's thickness, a box's smallest side.
  double Width = 0;
  Vec3 Center = Vec3::Zero(); // that point
  // The two walls there: sheet indices, -1 for the boundary (one where only one bounds it).
  std::vector<int> Walls;
};

// Per vertex code of the domain's points, in code order; `pointCodes`: the dual structure's
// (DualStructure::PointCodes), each point's side of every sheet.
std::vector<RegionWidth> MeasureRegionWidths(const TetMesh& mesh, const SheetValues& values,
  const std::vector<ElementCode>& pointCodes);

// Per point of the mesh given, the distance to where each sheet's sign changes on its tet edges
// (the sheet's crossing nearest to it), infinity for a sheet no edge at the point crosses.
std::vector<std::vector<double>> DistancesToSheets(const TetMesh& mesh, const SheetValues& values,
  const std::vector<int>& points);
}

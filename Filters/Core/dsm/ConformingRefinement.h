// SPDX-License-Identifier: AGPL-3.0-or-later
// The refined tet mesh that conforms to every sheet and every intersection of sheets (paper
// section 7.1): a PLC whose facets are the tets' cross-sections by the sheets, split by the
// other sheets with the recursive polygon splitting of Algorithm 1, plus the boundary triangles
// split the same way; TetGen tetrahedralizes it with one region attribute per dual cell.
#pragma once

#include "dsm/TopologyExtraction.h"

#include <functional>

namespace dsm
{
// A PLC facet: a convex polygon on a sheet (Sheet >= 0) or on the boundary (Sheet = -1).
struct PlcFacet
{
  std::vector<int> Points;
  int Sheet;
  ElementCode Code; // edge code on a sheet; the vertex code of the dual cell on the boundary
};

struct ConformingPlc
{
  std::vector<Vec3> Points;
  SheetValues Values; // per sheet, per PLC point; exactly 0 on the sheets a point lies on
  std::vector<PlcFacet> Facets;
};

struct RefinedMesh
{
  TetMesh Tets;                    // the PLC's points come first, then TetGen's Steiner points
  std::vector<int> TetDualCell;    // per tet: index into DualCellCodes
  std::vector<ElementCode> DualCellCodes;
  std::vector<std::array<int, 3>> FacetTriangles; // triangles on PLC facets
  std::vector<int> FacetTriangleFacet;             // per facet triangle: index into Plc.Facets
  ConformingPlc Plc;
};

struct RefinementOptions
{
  // Crossings closer to a tet vertex than this fraction of the edge snap to the vertex, which
  // then lies exactly on the sheet (no slivers, no near-duplicate PLC points).
  double SnapFraction = 0.02;
  double RadiusEdgeRatio = 0; // > 0: TetGen quality refinement (-q)
  // TetGen may not split the facets (-Y): no Steiner points on the sheets and the boundary.
  bool KeepFacets = false;
  // > 0: TetGen is stopped after this long (InputError). 0: automatic, 2 ms per PLC point (at
  // least 30 s; TetGen takes about 0.1 ms), and a stopped attempt counts as a crash (below).
  double TimeLimitSeconds = 0;
};

// Algorithm 1 over every tet and the boundary. Throws InputError if the sheets make no region.
ConformingPlc BuildConformingPlc(const TetMesh& mesh, const SheetValues& values, const RefinementOptions& options = {});

// The PLC tetrahedralized by TetGen; every tet lies in one dual cell. TetGen 1.5 crashes on some
// PLCs, in its facet recovery (fillcavity) when it may split facets and in flip22 when it may
// not, and the two rarely fail on the same PLC; it can also loop forever (the automatic time
// limit stops it). The PLC is then rebuilt with wider snapping (0.1, then 0.2 of an edge), which
// removes the near-degenerate pieces it trips on, and if all three fail, they are tried again
// with -Y. The same ladder serves a refined mesh the caller refuses (a dual face that is not a
// disk: near-degenerate pieces pinch it, and wider snapping removes them).
// `accept` (optional) may refuse a refined mesh by throwing InputError; the next attempt is
// then made, and if none is accepted, the first refusal is thrown (a ResolutionError with the
// places of every attempt's, if the first refusal was one).
RefinedMesh RefineConforming(const TetMesh& mesh, const SheetValues& values, const RefinementOptions& options = {},
  const ProgressCallback& progress = {}, const std::function<void(const RefinedMesh&)>& accept = {});
}

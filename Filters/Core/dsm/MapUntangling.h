// SPDX-License-Identifier: AGPL-3.0-or-later
// Folds of the piecewise-linear harmonic maps. In 3D a harmonic map need not be bijective (the
// paper's section 8 leaves the fix to future work), and in 2D neither is the map of a boundary
// dual face whose feature arcs (section 6.4) cut the polygon into pieces that are not convex.
// Each free vertex of a folded simplex moves in the parameter domain (compass search) to raise
// the worst signed volume (area) of the simplices around it, never folding one that was not.
#pragma once

#include "dsm/Types.h"

namespace dsm
{
// `image`: the map's values per vertex; `fixed`: vertices with boundary values. Returns the
// number of simplices still folded (signed measure <= 0 with at least one free vertex).
template <int D>
int UntangleMap(std::vector<Eigen::Matrix<double, D, 1>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed);
}

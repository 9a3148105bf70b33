// SPDX-License-Identifier: AGPL-3.0-or-later
// Volume tetrahedralization with TetGen (paper section 4: preprocessing).
#pragma once

#include "dsm/Types.h"

namespace dsm
{
struct TetrahedralizeOptions
{
  double TargetEdgeLength = 0; // <= 0: the bounding-box diagonal / 25
  double RadiusEdgeRatio = 1.5;
};

// Boundary preserved: the input surface points come first and in order; TetGen may split
// boundary triangles (Steiner points) for quality. Throws InputError when TetGen rejects the
// surface.
TetMesh Tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeOptions& options = {});

// Makes every tet positively oriented and sets the outward boundary triangles.
void OrientAndFindBoundary(TetMesh& mesh);

double BoundingBoxDiagonal(const std::vector<Vec3>& points);
double MeanEdgeLength(const TetMesh& mesh);
}

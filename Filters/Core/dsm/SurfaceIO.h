// SPDX-License-Identifier: AGPL-3.0-or-later
// OFF reading and writing. STL, OBJ, PLY and VTP are read by VTK's readers in the VTK layer.
#pragma once

#include "dsm/Types.h"

#include <iosfwd>

namespace dsm
{
// Polygons with more than three corners are fan-triangulated. Throws InputError naming the
// line that is malformed.
// Throws InputError unless `path` is a regular file (naming a folder, a loop of symbolic links,
// a missing file as such).
void CheckReadableFile(const std::string& path);

SurfaceMesh ReadOFF(const std::string& path);
SurfaceMesh ReadOFF(std::istream& in, const std::string& name);
void WriteOFF(const SurfaceMesh& mesh, const std::string& path);

// The surface without the vertices no triangle uses (a tet mesh's boundary holds every tet
// point). The used vertices keep their order, so IDs below the first unused vertex (the input
// surface's, which feature edits name) stay the same.
SurfaceMesh WithoutUnusedVertices(const SurfaceMesh& mesh);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// TetGen on plain arrays, run in its own program, dsm-tetgen (dsm/Isolated.h): a TetGen crash
// or abort on a hard PLC is an InputError, never a crashed ParaView; it ends with its parent and
// within the caller's time limit.
#pragma once

#include "dsm/Types.h"

namespace dsm
{
struct TetGenInput
{
  std::vector<Vec3> Points;
  std::vector<std::vector<int>> Facets; // one polygon each
  std::vector<int> FacetMarkers;        // empty, or one per facet
  std::vector<std::array<double, 5>> Regions; // seed x y z, attribute, max volume (-1: none)
  std::vector<double> PointSizes;       // empty, or per point the tet edge wanted there (switch m)
};

struct TetGenOutput
{
  std::vector<Vec3> Points; // the input points first, in order
  std::vector<std::array<int, 4>> Tets; // positively oriented
  std::vector<double> TetAttributes;    // one per tet with regions, else empty
  std::vector<std::array<int, 3>> Faces; // faces on facets
  std::vector<int> FaceMarkers;
};

// TetGen dropped or moved points of the input (points closer than its tolerance): this input
// cannot be meshed as given, another (a PLC snapped otherwise) may be.
class TetGenMovedPoints : public InputError
{
public:
  using InputError::InputError;
};

// Throws InputError naming `what` when TetGen fails, crashes, drops or moves an input point
// (TetGenMovedPoints) or runs past `timeLimitSeconds` (> 0). `whileWaiting`: see RunProgram (an
// Aborted it throws stops TetGen).
TetGenOutput RunTetGen(const TetGenInput& input, const std::string& switches, const std::string& what,
  double timeLimitSeconds = 0, const std::function<void()>& whileWaiting = {});

// What dsm-tetgen runs on a request RunTetGen sends.
std::vector<char> RunTetGenHere(const std::vector<char>& request);

// dsm-tetgen: the DSM_TETGEN_PROGRAM environment variable, else the one built with this code.
std::string TetGenProgram();
}

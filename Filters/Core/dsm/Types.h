// SPDX-License-Identifier: AGPL-3.0-or-later
// Plain types shared by the dual-sheet-meshing algorithms (no VTK).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsm
{
using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// Reported for bad input (files, surfaces, configurations): the message names the defect and
// where it is, so that a caller can show it as it is.
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// A run stopped on request: a progress callback throws it (the filters, when ParaView's abort
// is set) and it passes every stage unchanged; not an error of the input.
class Aborted : public std::runtime_error
{
public:
  Aborted()
    : std::runtime_error("aborted on request")
  {
  }
};

// An element the tets cannot represent (a dual face that is not a disk): ours, not the design's,
// when the sheets themselves are fine there. `Where` are points near the defect, around which the
// domain may be refined (ComputePrimalizationMaps' LocalRefinement).
class ResolutionError : public InputError
{
public:
  ResolutionError(const std::string& what, std::vector<Vec3> where)
    : InputError(what)
    , Where(std::move(where))
  {
  }
  std::vector<Vec3> Where;
};

// "(x, y, z)" with 4 significant digits, for messages.
inline std::string FormatPoint(const Vec3& p)
{
  std::ostringstream s;
  s.precision(4);
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

// A triangle's vertex IDs in increasing order: the same key from either side.
inline std::array<int, 3> SortedFace(std::array<int, 3> t)
{
  std::sort(t.begin(), t.end());
  return t;
}

// The most subdivisions of a sheet side: 64 per side gives up to 64^3 hexes per regular
// subregion, beyond any mesh this tool is for (the filter's Subdivision Override has the same
// range, the configuration's "subdivisions" key too).
constexpr int MaximumSubdivisions = 64;

// Called with a fraction in [0, 1]; may be empty.
using ProgressCallback = std::function<void(double)>;

// A closed triangle surface: the input boundary of the volume.
struct SurfaceMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
};

// A tetrahedral mesh of the volume. Points [0, NumberOfSurfacePoints) are the input surface's
// vertices in their input order, so feature-graph vertex IDs index the tet mesh directly.
// Edges of a tet, and its faces, each outward for a positively oriented tet.
constexpr int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
constexpr int TetFaces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

struct TetMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 4>> Tets;
  std::vector<std::array<int, 3>> BoundaryTriangles; // outward oriented
  int NumberOfSurfacePoints = 0;
};

// Parallel loop over [begin, end). The VTK layer installs vtkSMPTools here so that the
// algorithms follow ParaView's SMP backend; the default runs serially. An exception thrown by
// `body` in any chunk is thrown again by ParallelFor after all chunks ran.
using ParallelForFunction =
  std::function<void(long long begin, long long end, const std::function<void(long long, long long)>&)>;
void SetParallelFor(ParallelForFunction function);
void ParallelFor(long long begin, long long end, const std::function<void(long long, long long)>& body);

// The same with `progress` (the fraction of [begin, end) done) called on the caller's thread
// as each further 1/`steps` of the items is done (on whichever threads the backend runs them;
// with an installed backend the loop runs on a thread of its own while the caller reports, so
// steps done close together are reported once), and 1 at the end; an Aborted it throws stops
// the items not yet begun and comes out here. `progress` is never called on another thread.
// `progress` mapped onto [from, to] of a caller's range (empty if it is).
inline ProgressCallback ProgressPart(const ProgressCallback& progress, double from, double to)
{
  if (!progress)
    return {};
  return [progress, from, to](double p) { progress(from + (to - from) * p); };
}

void ParallelForWithProgress(long long begin, long long end, const std::function<void(long long, long long)>& body,
  const ProgressCallback& progress, int steps = 20);
}

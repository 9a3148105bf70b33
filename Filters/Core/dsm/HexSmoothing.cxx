// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HexSmoothing.h"

#include "dsm/HexMeshTopology.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/SurfaceDistance.h"
#include "dsm/Tetrahedralize.h"

#include <set>

namespace dsm
{
namespace
{
enum class Kind
{
  Interior,
  Surface,
  Arc,
  Fixed
};

// The closest point on a polyline.
Vec3 OnPolyline(const std::vector<Vec3>& line, const Vec3& x)
{
  Vec3 best = line.front();
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const Vec3 d = line[i + 1] - line[i];
    const double t = std::clamp((x - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const Vec3 p = line[i] + t * d;
    if ((p - x).norm() < (best - x).norm())
      best = p;
  }
  return best;
}
}

SmoothingResult SmoothHexMesh(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features, int iterations, const std::vector<int>& only)
{
  const size_t n = points.size();
  const double tolerance = 1e-7 * BoundingBoxDiagonal(surface.Points);
  std::vector<std::set<int>> neighbors(n), boundaryNeighbors(n);
  std::vector<std::vector<int>> hexesOf(n);
  for (size_t h = 0; h < hexes.size(); ++h)
  {
    for (int v : hexes[h])
      hexesOf[v].push_back(int(h));
    for (const auto& e : HexEdges)
    {
      neighbors[hexes[h][e[0]]].insert(hexes[h][e[1]]);
      neighbors[hexes[h][e[1]]].insert(hexes[h][e[0]]);
    }
  }
  std::vector<Kind> kind(n, Kind::Interior);
  for (const auto& q : BoundaryQuads(hexes))
    for (int k = 0; k < 4; ++k)
    {
      kind[q[k]] = Kind::Surface;
      boundaryNeighbors[q[k]].insert(q[(k + 1) % 4]);
      boundaryNeighbors[q[(k + 1) % 4]].insert(q[k]);
    }
  std::vector<std::vector<Vec3>> arcs;
  for (const auto& arc : features.Arcs)
  {
    arcs.emplace_back();
    for (int v : arc)
      arcs.back().push_back(surface.Points[v]);
  }
  std::vector<int> arcOf(n, -1);
  for (size_t v = 0; v < n; ++v)
  {
    if (kind[v] != Kind::Surface)
      continue;
    for (int node : features.Nodes)
      if ((points[v] - surface.Points[node]).norm() <= tolerance)
        kind[v] = Kind::Fixed;
    for (size_t a = 0; a < arcs.size() && kind[v] == Kind::Surface; ++a)
      if ((OnPolyline(arcs[a], points[v]) - points[v]).norm() <= tolerance)
      {
        kind[v] = Kind::Arc;
        arcOf[v] = int(a);
      }
  }
  std::vector<char> movable(n, only.empty() ? 1 : 0);
  for (int v : only)
    movable[v] = 1;
  const SurfaceDistance distance(surface);
  auto worst = [&](int v) {
    double q = 1;
    for (int h : hexesOf[v])
    {
      std::array<Vec3, 8> c;
      for (int k = 0; k < 8; ++k)
        c[k] = points[hexes[h][k]];
      q = std::min(q, HexScaledJacobian(c));
    }
    return q;
  };
  SmoothingResult result;
  result.MinScaledJacobianBefore = ValidateHexMesh(points, hexes).MinScaledJacobian;
  for (int it = 0; it < iterations; ++it)
    for (size_t v = 0; v < n; ++v)
    {
      if (!movable[v] || kind[v] == Kind::Fixed)
        continue;
      // Average over the neighbours of the same kind of place (along an arc: its arc neighbours).
      Vec3 sum = Vec3::Zero();
      int count = 0;
      for (int w : kind[v] == Kind::Interior ? neighbors[v] : boundaryNeighbors[v])
      {
        if (kind[v] == Kind::Arc && !(kind[w] == Kind::Fixed || (kind[w] == Kind::Arc && arcOf[w] == arcOf[v])))
          continue;
        sum += points[w];
        ++count;
      }
      if (count == 0)
        continue;
      Vec3 target = sum / count;
      if (kind[v] == Kind::Surface)
        target = distance.Closest(target);
      else if (kind[v] == Kind::Arc)
        target = OnPolyline(arcs[arcOf[v]], target);
      const Vec3 old = points[v];
      const double before = worst(int(v));
      points[v] = target;
      if (worst(int(v)) < before)
      {
        points[v] = old;
        ++result.RejectedMoves;
      }
      else
        ++result.AcceptedMoves;
    }
  result.MinScaledJacobianAfter = ValidateHexMesh(points, hexes).MinScaledJacobian;
  return result;
}
}

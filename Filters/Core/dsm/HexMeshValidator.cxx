// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HexMeshValidator.h"

#include "dsm/HexMeshTopology.h"
#include "dsm/Polyline.h"
#include "dsm/SurfaceDistance.h"
#include "dsm/Tetrahedralize.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace dsm
{
double HexScaledJacobian(const std::array<Vec3, 8>& p)
{
  double result = std::numeric_limits<double>::max();
  for (const auto& c : HexCorners)
  {
    Vec3 a = p[c[1]] - p[c[0]], b = p[c[2]] - p[c[0]], d = p[c[3]] - p[c[0]];
    if (a.norm() == 0 || b.norm() == 0 || d.norm() == 0)
      return 0;
    result = std::min(result, a.normalized().dot(b.normalized().cross(d.normalized())));
  }
  // Principal axes at the center.
  Vec3 x = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  Vec3 y = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  Vec3 z = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  if (x.norm() == 0 || y.norm() == 0 || z.norm() == 0)
    return 0;
  result = std::min(result, x.normalized().dot(y.normalized().cross(z.normalized())));
  return result;
}

double HexScaledJacobian(const std::vector<Vec3>& points, const std::array<int, 8>& hex)
{
  std::array<Vec3, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[k] = points[hex[k]];
  return HexScaledJacobian(corners);
}

std::vector<double> HexScaledJacobians(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<double> quality(hexes.size());
  ParallelFor(0, static_cast<long long>(hexes.size()), [&](long long first, long long end) {
    for (long long h = first; h < end; ++h)
      quality[size_t(h)] = HexScaledJacobian(points, hexes[size_t(h)]);
  });
  return quality;
}

int HexMeshReport::SingularInteriorEdges() const
{
  int n = 0;
  for (const auto& [valence, count] : InteriorEdgeValences)
    n += valence != 4 ? count : 0;
  return n;
}

int HexMeshReport::SingularBoundaryEdges() const
{
  int n = 0;
  for (const auto& [valence, count] : BoundaryEdgeValences)
    n += valence != 2 ? count : 0;
  return n;
}

std::string HistogramBinLabel(int bin)
{
  if (bin <= 0)
    return "<=0";
  std::ostringstream s;
  s << (bin - 1) / 10.0 << "-" << bin / 10.0;
  return s.str();
}

std::string HexMeshReport::Describe() const
{
  std::ostringstream s;
  s << (Valid() ? "VALID" : "INVALID") << " hex mesh: " << Cells << " hexes, " << Points << " points\n";
  s << "  non-hex cells " << NonHexCells << ", duplicate points " << DuplicatePoints << ", unused points "
    << UnusedPoints << ", degenerate cells " << DegenerateCells << "\n";
  s << "  faces shared by >2 cells " << OverSharedFaces << ", misoriented shared faces " << MisorientedFaces
    << ", boundary faces " << BoundaryFaces << ", non-manifold boundary edges " << NonManifoldBoundaryEdges << "\n";
  s << "  scaled Jacobian min " << MinScaledJacobian << ", mean " << MeanScaledJacobian << ", 1st percentile "
    << Percentile1ScaledJacobian << ", inverted " << InvertedCells << ", below the floor " << ScaledJacobianFloor
    << " " << BelowFloorCells << "\n";
  s << "  scaled Jacobian histogram:";
  for (int b = 0; b < HistogramBins; ++b)
    s << (b ? " | " : " ") << HistogramBinLabel(b) << " " << ScaledJacobianHistogram[size_t(b)];
  s << "; 5th percentile " << Percentile5ScaledJacobian << ", below " << QualityThreshold << " "
    << BelowQualityThreshold << "\n";
  s << "  interior edge valences:";
  for (const auto& [v, c] : InteriorEdgeValences)
    s << " " << v << ":" << c;
  s << "  boundary edge valences:";
  for (const auto& [v, c] : BoundaryEdgeValences)
    s << " " << v << ":" << c;
  if (BoundaryDistance >= 0)
    s << "\n  boundary distance / diagonal " << BoundaryDistance << " (surface to hex boundary " << SurfaceCoverage
      << "), feature nodes missing " << FeatureNodesMissing
      << " of " << FeatureNodes << ", feature arcs missing " << FeatureArcsMissing << " of " << FeatureArcs;
  auto list = [&](const char* what, const std::vector<int>& ids) {
    if (ids.empty())
      return;
    s << "\n  missing " << what << ":";
    for (size_t i = 0; i < ids.size() && i < 20; ++i)
      s << " " << ids[i];
    if (ids.size() > 20)
      s << " ...";
  };
  if (!MissingFeatureNodes.empty())
  {
    s << "\n  missing feature nodes (node ID: surface vertex ID):";
    for (size_t i = 0; i < MissingFeatureNodes.size() && i < 20; ++i)
      s << " " << (i < MissingFeatureNodeIds.size() ? MissingFeatureNodeIds[i] : -1) << ":" << MissingFeatureNodes[i];
    if (MissingFeatureNodes.size() > 20)
      s << " ...";
  }
  list("feature arcs (IDs in the feature graph)", MissingFeatureArcs);
  return s.str();
}

HexMeshReport ValidateHexMesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  double scaledJacobianFloor, double qualityThreshold)
{
  if (!(scaledJacobianFloor >= 0 && scaledJacobianFloor < 1))
    throw InputError("the minimum scaled Jacobian must be in [0, 1), not " + std::to_string(scaledJacobianFloor));
  if (!(qualityThreshold >= 0 && qualityThreshold < 1))
    throw InputError("the quality threshold must be in [0, 1), not " + std::to_string(qualityThreshold));
  HexMeshReport r;
  r.ScaledJacobianFloor = scaledJacobianFloor;
  r.QualityThreshold = qualityThreshold;
  r.Cells = int(hexes.size());
  r.Points = int(points.size());
  std::vector<char> used(points.size(), 0);
  for (const auto& hex : hexes)
  {
    std::array<int, 8> sorted = hex;
    for (int k = 0; k < 8; ++k)
    {
      if (hex[k] < 0 || hex[k] >= r.Points)
        throw InputError("hex point index " + std::to_string(hex[k]) + " out of range");
      used[hex[k]] = 1;
    }
    std::sort(sorted.begin(), sorted.end());
    r.DegenerateCells += std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() ? 1 : 0;
  }
  const std::vector<double> quality = HexScaledJacobians(points, hexes);
  for (const double q : quality)
  {
    r.InvertedCells += q <= 0 ? 1 : 0;
    r.BelowFloorCells += q > 0 && q < scaledJacobianFloor ? 1 : 0;
    r.BelowQualityThreshold += q < qualityThreshold ? 1 : 0;
    ++r.ScaledJacobianHistogram[size_t(q <= 0 ? 0 : std::clamp(int(std::ceil(q * 10 - 1e-12)), 1, HistogramBins - 1))];
  }
  r.UnusedPoints = int(std::count(used.begin(), used.end(), 0));
  if (!quality.empty())
  {
    r.MinScaledJacobian = *std::min_element(quality.begin(), quality.end());
    r.MeanScaledJacobian = std::accumulate(quality.begin(), quality.end(), 0.0) / quality.size();
    std::vector<double> sorted = quality;
    auto percentile = [&](size_t p) {
      const size_t k = std::min(sorted.size() - 1, sorted.size() * p / 100);
      std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
      return sorted[k];
    };
    r.Percentile1ScaledJacobian = percentile(1);
    r.Percentile5ScaledJacobian = percentile(5);
  }
  // Duplicate points: equal positions up to a tolerance relative to the mesh size.
  {
    const double tolerance = 1e-10 * std::max(1e-300, BoundingBoxDiagonal(points));
    std::vector<int> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return points[a][0] < points[b][0]; });
    for (size_t i = 0; i < order.size(); ++i)
      for (size_t j = i + 1; j < order.size() && points[order[j]][0] - points[order[i]][0] <= tolerance; ++j)
        if ((points[order[i]] - points[order[j]]).norm() <= tolerance)
        {
          ++r.DuplicatePoints;
          break;
        }
  }
  std::map<EdgeKey, int> boundaryEdgeUse;
  const HexFaceTable faces(hexes);
  for (size_t face = 0; face < faces.size(); ++face)
  {
    const HexFaceUses uses = faces.Uses(face);
    if (uses.size() > 2)
      ++r.OverSharedFaces;
    else if (uses.size() == 2)
    {
      // Two positively oriented neighbours traverse the shared quad in opposite directions.
      auto cyclic = [&](const HexFaceUse& u) {
        std::array<int, 4> q;
        for (int k = 0; k < 4; ++k)
          q[k] = hexes[u.Hex][HexFaces[u.Face][k]];
        return q;
      };
      const auto a = cyclic(uses[0]), b = cyclic(uses[1]);
      const int start = int(std::find(b.begin(), b.end(), a[0]) - b.begin());
      if (b[(start + 1) % 4] == a[1])
        ++r.MisorientedFaces;
    }
    else
    {
      ++r.BoundaryFaces;
      const auto& hex = hexes[uses[0].Hex];
      const int* f = HexFaces[uses[0].Face];
      for (int k = 0; k < 4; ++k)
      {
        const int a = hex[f[k]], b = hex[f[(k + 1) % 4]];
        ++boundaryEdgeUse[{ std::min(a, b), std::max(a, b) }];
      }
    }
  }
  for (const auto& [edge, count] : boundaryEdgeUse)
    r.NonManifoldBoundaryEdges += count != 2 ? 1 : 0;
  for (const auto& [edge, valence] : CountHexEdges(hexes))
    ++(boundaryEdgeUse.count(edge) ? r.BoundaryEdgeValences : r.InteriorEdgeValences)[valence];
  return r;
}
}

namespace dsm
{
void CheckFeatures(HexMeshReport& report, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features)
{
  const double tolerance = 1e-7 * BoundingBoxDiagonal(surface.Points);
  std::vector<EdgeKey> boundaryEdges;
  std::set<int> boundaryPoints;
  for (const auto& q : BoundaryQuads(hexes))
    for (int k = 0; k < 4; ++k)
    {
      const int a = q[k], b = q[(k + 1) % 4];
      boundaryPoints.insert(a);
      boundaryEdges.push_back({ std::min(a, b), std::max(a, b) });
    }
  std::sort(boundaryEdges.begin(), boundaryEdges.end());
  boundaryEdges.erase(std::unique(boundaryEdges.begin(), boundaryEdges.end()), boundaryEdges.end());
  report.FeatureNodes = int(features.Nodes.size());
  report.MissingFeatureNodes.clear();
  report.MissingFeatureNodeIds.clear();
  report.MissingFeatureArcs.clear();
  for (size_t id = 0; id < features.Nodes.size(); ++id)
  {
    const int node = features.Nodes[id];
    bool found = false;
    for (int p : boundaryPoints)
      found |= (points[p] - surface.Points[node]).norm() <= tolerance;
    if (!found)
    {
      report.MissingFeatureNodes.push_back(node);
      report.MissingFeatureNodeIds.push_back(int(id));
    }
  }
  report.FeatureNodesMissing = int(report.MissingFeatureNodes.size());
  // An arc is present when hex boundary edges join points on it all along its length (curved
  // arcs: the edges are chords between points on the arc).
  auto arcParameter = [&](const std::vector<int>& arc, const Vec3& x) {
    double along = 0;
    for (size_t i = 0; i + 1 < arc.size(); ++i)
    {
      const Vec3 a = surface.Points[arc[i]], d = surface.Points[arc[i + 1]] - a;
      const double t = ClosestOnSegment(a, Vec3(a + d), x);
      if ((a + t * d - x).norm() <= tolerance)
        return along + t * d.norm();
      along += d.norm();
    }
    return -1.0;
  };
  report.FeatureArcs = int(features.Arcs.size());
  for (size_t arcId = 0; arcId < features.Arcs.size(); ++arcId)
  {
    const auto& arc = features.Arcs[arcId];
    double length = 0;
    for (size_t i = 0; i + 1 < arc.size(); ++i)
      length += (surface.Points[arc[i + 1]] - surface.Points[arc[i]]).norm();
    const bool closed = arc.front() == arc.back();
    std::vector<std::pair<double, double>> spans;
    for (const auto& [a, b] : boundaryEdges)
    {
      double sa = arcParameter(arc, points[a]), sb = arcParameter(arc, points[b]);
      if (sa < 0 || sb < 0)
        continue;
      if (sa > sb)
        std::swap(sa, sb);
      if (closed && sb - sa > length / 2) // the span across the loop's start
      {
        spans.push_back({ sb, length });
        spans.push_back({ 0, sa });
      }
      else
        spans.push_back({ sa, sb });
    }
    std::sort(spans.begin(), spans.end());
    double covered = 0, reach = 0;
    for (const auto& [from, to] : spans)
    {
      covered += std::max(0.0, to - std::max(from, reach));
      reach = std::max(reach, to);
    }
    if (covered < (1 - 1e-6) * length)
      report.MissingFeatureArcs.push_back(int(arcId));
  }
  report.FeatureArcsMissing = int(report.MissingFeatureArcs.size());
}

void CheckAgainstSurface(HexMeshReport& report, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 8>>& hexes, const SurfaceMesh& surface, const FeatureGraph& features)
{
  const double diagonal = BoundingBoxDiagonal(surface.Points);
  std::set<int> boundaryPoints;
  SurfaceMesh hexBoundary{ points, {} };
  for (const auto& q : BoundaryQuads(hexes))
  {
    boundaryPoints.insert(q.begin(), q.end());
    hexBoundary.Triangles.push_back({ q[0], q[1], q[2] });
    hexBoundary.Triangles.push_back({ q[0], q[2], q[3] });
  }
  const SurfaceDistance distance(surface);
  report.BoundaryDistance = 0;
  for (int p : boundaryPoints)
    report.BoundaryDistance = std::max(report.BoundaryDistance, distance.Distance(points[p]) / diagonal);
  report.SurfaceCoverage = 0;
  if (!hexBoundary.Triangles.empty())
  {
    const SurfaceDistance toHexes(hexBoundary);
    auto cover = [&](const Vec3& x) { report.SurfaceCoverage = std::max(report.SurfaceCoverage, toHexes.Distance(x) / diagonal); };
    // Triangle corners and centers only: the surface may share its points with a tet mesh.
    std::vector<char> covered(surface.Points.size(), 0);
    for (const auto& t : surface.Triangles)
    {
      for (int v : t)
        if (!covered[v])
        {
          covered[v] = 1;
          cover(surface.Points[v]);
        }
      cover((surface.Points[t[0]] + surface.Points[t[1]] + surface.Points[t[2]]) / 3);
    }
  }
  CheckFeatures(report, points, hexes, surface, features);
}
}

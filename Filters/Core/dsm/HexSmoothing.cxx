// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HexSmoothing.h"

#include "dsm/CompassSearch.h"
#include "dsm/CompressedRows.h"
#include "dsm/HexMeshTopology.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/Polyline.h"
#include "dsm/SurfaceDistance.h"
#include "dsm/Tetrahedralize.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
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

double SecondsSince(const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Vec3 OnPolyline(const std::vector<Vec3>& line, const Vec3& x)
{
  return ClosestOnPolyline(line, x).Point;
}

// The scaled Jacobian as the optimizations see it: a hex with a collapsed edge scores -1, not
// the validator's 0, so that collapsing an edge never looks better than a slightly inverted
// corner (the validator reports the collapse as a duplicate point and the hex as inverted).
double MoveQuality(const std::vector<Vec3>& points, const std::array<int, 8>& hex)
{
  double total = 0, shortest = std::numeric_limits<double>::infinity();
  for (const auto& e : HexEdges)
  {
    const double length = (points[hex[e[1]]] - points[hex[e[0]]]).norm();
    total += length;
    shortest = std::min(shortest, length);
  }
  return shortest <= 1e-9 * total ? -1 : HexScaledJacobian(points, hex);
}

// Where each hex-mesh vertex may go: anywhere, on the surface, along one arc, or nowhere.
struct VertexPlaces
{
  // Neighbors: along hex edges; BoundaryNeighbors: along boundary quads' edges (both sorted,
  // without repeats); HexesOf: in the hexes' order.
  CompressedRows Neighbors, BoundaryNeighbors, HexesOf;
  std::vector<char> OnBoundary;
  std::vector<Kind> Places;
  std::vector<std::vector<Vec3>> Arcs;
  std::vector<int> ArcOf;  // for Kind::Arc
  std::vector<int> NodeOf; // for Kind::Fixed: the node's surface vertex
  double Tolerance = 0;

  VertexPlaces(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, const SurfaceMesh& surface,
    const FeatureGraph& features)
  {
    const size_t n = points.size();
    Tolerance = 1e-7 * BoundingBoxDiagonal(surface.Points);
    HexesOf = CompressedRows(n, [&hexes](const auto& emit) {
      for (size_t h = 0; h < hexes.size(); ++h)
        for (int v : hexes[h])
          emit(v, int(h));
    }, false);
    Neighbors = CompressedRows(n, [&hexes](const auto& emit) {
      for (const auto& hex : hexes)
        for (const auto& e : HexEdges)
        {
          emit(hex[e[0]], hex[e[1]]);
          emit(hex[e[1]], hex[e[0]]);
        }
    }, true);
    const std::vector<std::array<int, 4>> quads = BoundaryQuads(hexes);
    BoundaryNeighbors = CompressedRows(n, [&quads](const auto& emit) {
      for (const auto& q : quads)
        for (int k = 0; k < 4; ++k)
        {
          emit(q[k], q[(k + 1) % 4]);
          emit(q[(k + 1) % 4], q[k]);
        }
    }, true);
    OnBoundary.assign(n, 0);
    for (const auto& q : quads)
      for (int v : q)
        OnBoundary[v] = 1;
    for (const auto& arc : features.Arcs)
    {
      Arcs.emplace_back();
      for (int v : arc)
        Arcs.back().push_back(surface.Points[v]);
    }
    Classify(points, surface, features);
  }

  // The places from the positions: a boundary vertex at a node is fixed, one on an arc slides
  // along it.
  void Classify(const std::vector<Vec3>& points, const SurfaceMesh& surface, const FeatureGraph& features)
  {
    const size_t n = points.size();
    Places.assign(n, Kind::Interior);
    ArcOf.assign(n, -1);
    NodeOf.assign(n, -1);
    for (size_t v = 0; v < n; ++v)
    {
      if (!OnBoundary[v])
        continue;
      Places[v] = Kind::Surface;
      for (int node : features.Nodes)
        if ((points[v] - surface.Points[node]).norm() <= Tolerance)
        {
          Places[v] = Kind::Fixed;
          NodeOf[v] = node;
        }
      for (size_t a = 0; a < Arcs.size() && Places[v] == Kind::Surface; ++a)
        if ((OnPolyline(Arcs[a], points[v]) - points[v]).norm() <= Tolerance)
        {
          Places[v] = Kind::Arc;
          ArcOf[v] = int(a);
        }
    }
  }

  // x moved onto the place of v.
  Vec3 Constrain(int v, const Vec3& x, const SurfaceDistance& distance) const
  {
    switch (Places[v])
    {
      case Kind::Surface: return distance.Closest(x);
      case Kind::Arc: return OnPolyline(Arcs[ArcOf[v]], x);
      default: return x;
    }
  }

  double Worst(int v, const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes) const
  {
    double q = 1;
    for (int h : HexesOf[v])
      q = std::min(q, MoveQuality(points, hexes[h]));
    return q;
  }
};
}

namespace
{
double MinScaledJacobian(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes)
{
  double q = 1;
  for (const double hex : HexScaledJacobians(points, hexes))
    q = std::min(q, hex);
  return q;
}

// What the untangling and the choice between meshes compare: hexes below the floor first, then
// the worst scaled Jacobian.
struct MeshQuality
{
  int Below = 0;
  double Minimum = 1;
  double Mean = 0;
  bool BetterThan(const MeshQuality& other) const
  {
    return Below < other.Below || (Below == other.Below && Minimum > other.Minimum);
  }
};

// From each hex's scaled Jacobian, summed in hex order.
MeshQuality QualityOf(const std::vector<double>& hexQuality, double floor)
{
  MeshQuality quality;
  for (const double q : hexQuality)
  {
    quality.Below += q < floor ? 1 : 0;
    quality.Minimum = std::min(quality.Minimum, q);
    quality.Mean += q;
  }
  if (!hexQuality.empty())
    quality.Mean /= double(hexQuality.size());
  return quality;
}

MeshQuality QualityOf(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, double floor)
{
  return QualityOf(HexScaledJacobians(points, hexes), floor);
}

// The rest shapes of the hex stage: a box whose edges have the hex's mean lengths along its three
// directions (the energy then asks for right angles and keeps thin layers thin instead of making
// every hex a cube), per hex; each corner tet's shape follows from them (CornerTetShapes).
std::vector<Vec3> BoxLengths(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<Vec3> lengths;
  lengths.reserve(hexes.size());
  for (const auto& hex : hexes)
  {
    Vec3 length = Vec3::Zero();
    for (const auto& e : HexEdges)
    {
      int axis = 0;
      while (HexCornerBits[e[0]][axis] == HexCornerBits[e[1]][axis])
        ++axis;
      length[axis] += 0.25 * (points[hex[e[1]]] - points[hex[e[0]]]).norm();
    }
    const double mean = length.mean();
    for (int a = 0; a < 3; ++a) // a collapsed direction would give a flat rest shape
      length[a] = std::max(length[a], 0.05 * mean);
    lengths.push_back(length);
  }
  return lengths;
}

// Each hex as its eight corner tets, tet 8 h + k being corner k of hex h.
std::vector<std::array<int, 4>> CornerTets(const std::vector<std::array<int, 8>>& hexes)
{
  std::vector<std::array<int, 4>> tets;
  tets.reserve(8 * hexes.size());
  for (const auto& hex : hexes)
    for (const auto& c : HexCorners)
      tets.push_back({ hex[c[0]], hex[c[1]], hex[c[2]], hex[c[3]] });
  return tets;
}

}

PatternShapes<3> CornerTetShapes(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes)
{
  PatternShapes<3> shapes;
  for (const auto& c : HexCorners)
  {
    SimplexShape<3> unit;
    for (int k = 1; k <= 3; ++k)
      for (int a = 0; a < 3; ++a)
        unit(a, k - 1) = HexCornerBits[c[k]][a] - HexCornerBits[c[0]][a];
    shapes.Patterns.push_back(unit);
  }
  shapes.Lengths = BoxLengths(points, hexes);
  return shapes;
}

namespace
{

// Moves vertex v by a compass search, on its place, to raise the worst scaled Jacobian of the
// hexes around it plus `meanWeight` times their mean, never lowering that worst value and never
// making a valid hex invalid. Returns whether it moved.
bool ImproveAroundVertex(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const VertexPlaces& places, const SurfaceDistance& distance, int v, double meanWeight)
{
  const auto& around = places.HexesOf[v];
  std::vector<double> before(around.size());
  double worstBefore = 1;
  for (size_t i = 0; i < around.size(); ++i)
    worstBefore = std::min(worstBefore, before[i] = MoveQuality(points, hexes[around[i]]));
  auto score = [&](const Vec3& x) {
    const Vec3 old = points[v];
    points[v] = x;
    double worst = 1, sum = 0;
    bool invalidated = false;
    for (size_t i = 0; i < around.size(); ++i)
    {
      const double q = MoveQuality(points, hexes[around[i]]);
      invalidated |= before[i] > 0 && q <= 0;
      worst = std::min(worst, q);
      sum += q;
    }
    points[v] = old;
    if (invalidated || worst < worstBefore)
      return -std::numeric_limits<double>::infinity();
    return worst + meanWeight * sum / double(around.size());
  };
  double step = 0;
  for (int w : places.Neighbors[v])
    step += (points[w] - points[v]).norm() / double(places.Neighbors[v].size());
  Vec3 x = points[v];
  if (!CompassSearch(x, 0.5 * step, score, [&](const Vec3& y) { return places.Constrain(v, y, distance); }, 1e-4))
    return false;
  points[v] = x;
  return true;
}

// Step 5 (see the header), untangling and worst-element improvement after the Laplacian sweeps,
// which cannot repair a folded map (harmonic maps in 3D need not be injective, paper section 8):
// each vertex of a hex below `target` moves to raise the worst scaled Jacobian around it plus
// `meanWeight` times the mean of the hexes around it, never lowering that worst value.
void OptimizeWorstHexes(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const VertexPlaces& places, const SurfaceDistance& distance, const std::vector<char>& movable, double target,
  double meanWeight, SmoothingResult& result)
{
  // Later passes revisit only vertices with a hex around them that changed in the pass before
  // (for the others the search would find what it found).
  std::vector<char> changed(points.size(), 1);
  for (int pass = 0; pass < 30; ++pass)
  {
    std::set<int> candidates;
    const std::vector<double> quality = HexScaledJacobians(points, hexes);
    for (size_t h = 0; h < hexes.size(); ++h)
      if (quality[h] < target)
        for (int v : hexes[h])
        {
          if (!movable[v] || places.Places[v] == Kind::Fixed || candidates.count(v))
            continue;
          bool touched = false;
          for (int around : places.HexesOf[v])
            for (int w : hexes[around])
              touched |= changed[w] != 0;
          if (touched)
            candidates.insert(v);
        }
    std::fill(changed.begin(), changed.end(), 0);
    int moved = 0;
    for (int v : candidates)
      if (ImproveAroundVertex(points, hexes, places, distance, v, meanWeight))
      {
        changed[v] = 1;
        ++moved;
        ++result.AcceptedMoves;
      }
    if (moved == 0)
      break;
  }
}

// The cheapest run of hex boundary edges from vertex `from` to `to` (length plus distance to
// arc a), through vertices on no feature (and, with `throughArc`, on arc a), its inner vertices
// spread by length over the arc from arc length sFrom to sTo (beyond Total() a closed loop
// wraps). Nothing moves if a run vertex is further from the arc than an edge, the edge measured
// as the run's median spacing: the folds being repaired squeeze the edges around single
// vertices, and the untangling after this repairs what the snap bends.
bool RecoverArcRun(std::vector<Vec3>& points, VertexPlaces& places, const std::vector<double>& spacing, int a,
  int from, int to, bool throughArc, double sFrom, double sTo)
{
  const auto& arc = places.Arcs[size_t(a)];
  auto off = [&](int v) { return (OnPolyline(arc, points[v]) - points[v]).norm(); };
  std::map<int, double> cost{ { from, 0.0 } };
  std::map<int, int> previous;
  std::set<std::pair<double, int>> queue{ { 0.0, from } };
  while (!queue.empty())
  {
    const auto [d, v] = *queue.begin();
    queue.erase(queue.begin());
    if (v == to)
      break;
    for (int w : places.BoundaryNeighbors[v])
    {
      const Kind place = places.Places[w];
      if (w != to && (place == Kind::Fixed || (place == Kind::Arc && (!throughArc || places.ArcOf[w] != a))))
        continue;
      const double c = d + (points[w] - points[v]).norm() + 4 * (off(v) + off(w));
      auto it = cost.find(w);
      if (it != cost.end() && it->second <= c)
        continue;
      if (it != cost.end())
        queue.erase({ it->second, w });
      cost[w] = c;
      previous[w] = v;
      queue.insert({ c, w });
    }
  }
  if (!previous.count(to))
    return false;
  std::vector<int> path{ to };
  while (path.back() != from)
    path.push_back(previous[path.back()]);
  std::reverse(path.begin(), path.end());
  std::vector<double> spacings;
  for (int v : path)
    spacings.push_back(spacing[size_t(v)]);
  std::nth_element(spacings.begin(), spacings.begin() + spacings.size() / 2, spacings.end());
  const double edge = spacings[spacings.size() / 2];
  for (int v : path)
    if (off(v) >= edge)
      return false;
  std::vector<double> along{ 0 };
  for (size_t i = 1; i < path.size(); ++i)
    along.push_back(along.back() + (points[path[i]] - points[path[i - 1]]).norm());
  const ArcLength<Vec3> arcLength(arc);
  for (size_t i = 1; i + 1 < path.size(); ++i)
  {
    const double s = sFrom + (sTo - sFrom) * along[i] / along.back();
    points[path[i]] = arcLength.At(s > arcLength.Total() ? s - arcLength.Total() : s);
    places.Places[path[i]] = Kind::Arc;
    places.ArcOf[path[i]] = a;
  }
  return true;
}

// A closed loop has no nodes to run between: its gaps are runs between hex vertices that lie
// on it, next to each other along it, and are not joined by a hex edge (a vertex at the
// loop's crossing of a sheet pushed off it by a fold, random cylinder seed 44).
void RecoverClosedLoop(std::vector<Vec3>& points, VertexPlaces& places, const std::vector<double>& spacing, int a)
{
  const auto& arc = places.Arcs[size_t(a)];
  const ArcLength<Vec3> arcLength(arc);
  std::vector<std::pair<double, int>> onLoop;
  for (size_t v = 0; v < points.size(); ++v)
    if (places.Places[v] == Kind::Arc && places.ArcOf[v] == a)
    {
      const auto closest = ClosestOnPolyline(arc, points[v]);
      onLoop.emplace_back(arcLength.AtSegment(closest.Segment, closest.T), int(v));
    }
  std::sort(onLoop.begin(), onLoop.end());
  if (onLoop.size() < 2)
    return;
  for (size_t i = 0; i < onLoop.size(); ++i) // the vertices on it before any run is recovered
  {
    const auto [sFrom, from] = onLoop[i];
    auto [sTo, to] = onLoop[(i + 1) % onLoop.size()];
    const auto& around = places.BoundaryNeighbors[size_t(from)];
    if (std::binary_search(around.begin(), around.end(), to))
      continue;
    if (sTo <= sFrom)
      sTo += arcLength.Total();
    RecoverArcRun(points, places, spacing, a, from, to, false, sFrom, sTo);
  }
}

// Boundary and feature recovery: section 6.4 puts every feature node on a lattice vertex and
// every arc on lattice edges, but a fold of a map near a feature moves them off (by a fraction
// of an edge), and can leave boundary vertices off the surface.
// Each missing node takes its nearest hex boundary vertex; each missing arc between two nodes
// takes the cheapest run of hex boundary edges between their vertices, a missing closed loop
// such runs across its gaps (RecoverArcRun). A vertex further than half its edges' length, on
// another node, or (for an arc) on another feature is left alone (the validator then reports
// the feature missing).
void RecoverFeatures(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, VertexPlaces& places,
  const SurfaceMesh& surface, const FeatureGraph& features, const SurfaceDistance& distance)
{
  const size_t n = points.size();
  // Every boundary vertex onto the surface (the smoothing after this repairs what that bends).
  for (size_t v = 0; v < n; ++v)
    if (places.OnBoundary[v])
      points[v] = distance.Closest(points[v]);
  HexMeshReport report;
  CheckFeatures(report, points, hexes, surface, features);
  if (report.MissingFeatureNodes.empty() && report.MissingFeatureArcs.empty())
    return;
  places.Classify(points, surface, features);
  const auto& boundaryNeighbors = places.BoundaryNeighbors;
  std::vector<double> spacing(n, 0);
  for (size_t v = 0; v < n; ++v)
    for (int w : boundaryNeighbors[v])
      spacing[v] += (points[w] - points[v]).norm() / double(boundaryNeighbors[v].size());
  for (int node : report.MissingFeatureNodes)
  {
    const Vec3& x = surface.Points[node];
    int best = -1;
    for (size_t v = 0; v < n; ++v)
      if (places.OnBoundary[v] && places.Places[v] != Kind::Fixed &&
        (best < 0 || (points[v] - x).norm() < (points[best] - x).norm()))
        best = int(v);
    if (best >= 0 && (points[best] - x).norm() < 0.5 * spacing[best])
    {
      points[best] = x;
      places.Places[best] = Kind::Fixed;
      places.NodeOf[best] = node;
    }
  }
  std::map<int, int> vertexOfNode;
  for (size_t v = 0; v < n; ++v)
    if (places.NodeOf[v] >= 0)
      vertexOfNode[places.NodeOf[v]] = int(v);
  for (int a : report.MissingFeatureArcs)
  {
    if (features.IsClosedLoop(size_t(a)))
    {
      RecoverClosedLoop(points, places, spacing, a);
      continue;
    }
    const auto from = vertexOfNode.find(features.Arcs[a].front()), to = vertexOfNode.find(features.Arcs[a].back());
    if (from != vertexOfNode.end() && to != vertexOfNode.end())
      RecoverArcRun(points, places, spacing, a, from->second, to->second, true, 0,
        ArcLength<Vec3>(places.Arcs[size_t(a)]).Total());
  }
}

// A folded corner tet with every vertex on the boundary can lie flat on one face of the model
// (a hex folded against the surface along an arc): in tangent planes it would stay flat. Its
// vertices on the surface move freely for the round, and the projection after it can put them
// on the face across the arc.
void ReleaseFlatCorners(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets,
  const VertexPlaces& places, double minimumQuality, std::vector<Freedom<3>>& freedom)
{
  for (const auto& t : tets)
  {
    bool boundary = true;
    for (int v : t)
      boundary &= places.Places[v] != Kind::Interior;
    if (!boundary)
      continue;
    if (!IsFolded<3>(points, t, minimumQuality))
      continue;
    for (int v : t)
      if (places.Places[v] == Kind::Surface)
        freedom[v].setIdentity();
  }
}

// Step 2 (see the header): global untangling of the hexes below the floor.
// The directions vertex v may move in at x: anywhere, the surface's tangent plane, the arc's
// tangent line, none.
Freedom<3> SlidingDirection(const VertexPlaces& places, const SurfaceDistance& distance, int v, const Vec3& x)
{
  switch (places.Places[size_t(v)])
  {
    case Kind::Interior: return Freedom<3>::Identity();
    case Kind::Fixed: return Freedom<3>::Zero();
    case Kind::Surface:
    {
      const Vec3 normal = distance.Normal(x);
      return Freedom<3>::Identity() - normal * normal.transpose();
    }
    case Kind::Arc:
    {
      const Vec3 t = ClosestOnPolyline(places.Arcs[size_t(places.ArcOf[size_t(v)])], x).Direction;
      return t * t.transpose();
    }
  }
  return Freedom<3>::Zero();
}

std::vector<Freedom<3>> SlidingDirections(
  const std::vector<Vec3>& points, const VertexPlaces& places, const SurfaceDistance& distance)
{
  std::vector<Freedom<3>> freedom(points.size());
  for (size_t v = 0; v < points.size(); ++v)
    freedom[v] = SlidingDirection(places, distance, int(v), points[v]);
  return freedom;
}

// The surface and arcs as the untangler sees them (SlidingPlaces): a vertex released for the
// round (ReleaseFlatCorners) moves freely and is put back on the closest point of the surface.
class HexVertexPlaces final : public SlidingPlaces<3>
{
public:
  HexVertexPlaces(const VertexPlaces& places, const SurfaceDistance& distance, const std::vector<Freedom<3>>& freedom)
    : Places(places)
    , Distance(distance)
    , Released(freedom.size(), 0)
  {
    for (size_t v = 0; v < freedom.size(); ++v)
      Released[v] = Places.Places[v] == Kind::Surface && freedom[v].trace() > 2.5;
  }
  Vec3 Project(int v, const Vec3& x) const override { return Places.Constrain(v, x, Distance); }
  Freedom<3> Directions(int v, const Vec3& x) const override
  {
    return Released[size_t(v)] ? Freedom<3>::Identity() : SlidingDirection(Places, Distance, v, x);
  }

private:
  const VertexPlaces& Places;
  const SurfaceDistance& Distance;
  std::vector<char> Released;
};

void UntangleHexes(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, const VertexPlaces& places,
  const SurfaceDistance& distance, const FinalAdjustmentOptions& options, SmoothingResult& result)
{
  MeshQuality best = QualityOf(points, hexes, options.ScaledJacobianFloor);
  result.BelowFloorBefore = result.BelowFloorAfterUntangling = best.Below;
  if (best.Below == 0)
    return;
  const std::vector<std::array<int, 4>> tets = CornerTets(hexes);
  const PatternShapes<3> shapes = CornerTetShapes(points, hexes);
  const size_t n = points.size();
  std::vector<char> fixed(n, 0);
  for (size_t v = 0; v < n; ++v)
    fixed[v] = places.Places[v] == Kind::Fixed;
  UntanglingOptions untangling = options.Untangling;
  untangling.MinimumQuality = options.ScaledJacobianFloor;
  // The best round is kept (fewest hexes below the floor, then the best worst one): putting the
  // vertices back on curved places can undo a round.
  std::vector<Vec3> bestPoints = points;
  int stalled = 0; // rounds since the count below the floor last fell
  for (int round = 0; round < options.UntanglingRounds && best.Below > 0; ++round)
  {
    std::vector<Freedom<3>> freedom = SlidingDirections(points, places, distance);
    ReleaseFlatCorners(points, tets, places, untangling.MinimumQuality, freedom);
    const HexVertexPlaces onPlaces(places, distance, freedom);
    const UntanglingResult untangled = UntangleMap<3>(points, tets, fixed, shapes, untangling, freedom, &onPlaces);
    result.UntangledVertices = std::max(result.UntangledVertices, untangled.Moved);
    ++result.UntanglingRounds;
    // Back onto the surface and arcs: the planes and lines are tangent only where they touch.
    for (size_t v = 0; v < n; ++v)
      points[v] = places.Constrain(int(v), points[v], distance);
    const MeshQuality quality = QualityOf(points, hexes, options.ScaledJacobianFloor);
    stalled = quality.Below < best.Below ? 0 : stalled + 1;
    if (quality.BetterThan(best))
    {
      best = quality;
      bestPoints = points;
    }
    if (stalled >= options.UntanglingStallRounds)
      break;
  }
  points = std::move(bestPoints);
  result.BelowFloorAfterUntangling = best.Below;
}

// The nested start's moves, each vertex kept on its place (a node stays); not taken where they
// leave more hexes below the floor than there were.
bool TakeStartMoves(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, const VertexPlaces& places,
  const SurfaceDistance& distance, std::vector<Vec3> moves, double floor)
{
  if (moves.empty())
    return false;
  for (size_t v = 0; v < points.size(); ++v)
    moves[v] = places.Places[v] == Kind::Fixed ? points[v] : places.Constrain(int(v), points[v] + moves[v], distance);
  if (QualityOf(moves, hexes, floor).Below > QualityOf(points, hexes, floor).Below)
    return false;
  points = std::move(moves);
  return true;
}

// The hexes that a move of all vertices left below `worst` (the worst before it) get their eight
// vertices back from `kept`, until none is below it: the worst hex of a mesh bound by its
// geometry (fandisk's corners of 177 degrees) stays as it was, and the rest keep the move.
void KeepTheWorstFromDropping(std::vector<Vec3>& points, const std::vector<Vec3>& kept,
  const std::vector<std::array<int, 8>>& hexes, double worst)
{
  for (bool reverted = true; reverted;)
  {
    reverted = false;
    for (const auto& hex : hexes)
      if (MoveQuality(points, hex) < worst)
        for (int v : hex)
          if (points[v] != kept[v])
          {
            points[v] = kept[v];
            reverted = true;
          }
  }
}

// Step 3 (see the header): shape optimization of the valid mesh by the untangler's energy.
// The hexes below `target` (with a vertex not `settled`, where that is given) and those within
// `rings` rings of hexes around them: their vertices move (but for the fixed ones), the other
// hexes' vertices stay. Empty when no hex is below it.
std::vector<std::array<int, 8>> HexesToOptimize(size_t points, const std::vector<std::array<int, 8>>& hexes,
  const std::vector<double>& quality, double target, int rings, const std::vector<char>& settled,
  std::vector<char>& moves)
{
  moves.assign(points, 0);
  const auto unsettled = [&](const std::array<int, 8>& hex) {
    return settled.empty() || std::any_of(hex.begin(), hex.end(), [&](int v) { return !settled[size_t(v)]; });
  };
  for (size_t h = 0; h < hexes.size(); ++h)
    if (quality[h] < target && unsettled(hexes[h]))
      for (int v : hexes[h])
        moves[v] = 1;
  const auto touched = [&](const std::array<int, 8>& hex) {
    return std::any_of(hex.begin(), hex.end(), [&](int v) { return moves[v] != 0; });
  };
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<char> grown = moves;
    for (const auto& hex : hexes)
      if (touched(hex))
        for (int v : hex)
          grown[v] = 1;
    moves = std::move(grown);
  }
  std::vector<std::array<int, 8>> near;
  std::copy_if(hexes.begin(), hexes.end(), std::back_inserter(near), touched);
  return near;
}

void OptimizeShapes(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, const VertexPlaces& places,
  const SurfaceDistance& distance, const FinalAdjustmentOptions& options, SmoothingResult& result,
  const ProgressCallback& progress, const std::vector<char>& settled)
{
  std::vector<double> quality = HexScaledJacobians(points, hexes); // each round's start
  MeshQuality before = QualityOf(quality, options.ScaledJacobianFloor);
  result.MeanBeforeShapeOptimization = result.MeanAfterShapeOptimization = before.Mean;
  std::vector<char> moves;
  int budget = options.ShapeOptimizationIterations; // halved after a round that went too far
  for (int round = 0; round < options.ShapeOptimizationRounds; ++round)
  {
    if (before.Below > 0)
      return; // not valid: what the untangler could not open, this does not touch
    std::vector<std::array<int, 8>> some = HexesToOptimize(
      points.size(), hexes, quality, options.ShapeOptimizationTarget, options.ShapeOptimizationRings, settled, moves);
    if (some.empty())
      return;
    const bool all = some.size() == hexes.size();
    if (all) // the first round on a fine mesh: no second copy of the hexes beside the energy
      std::vector<std::array<int, 8>>().swap(some);
    const std::vector<std::array<int, 8>>& near = all ? hexes : some;
    std::vector<char> fixed(points.size(), 0);
    // Only the moving vertices' directions are used: the others' stay zero (no surface queries).
    std::vector<Freedom<3>> freedom(points.size(), Freedom<3>::Zero());
    for (size_t v = 0; v < points.size(); ++v)
    {
      fixed[v] = !moves[v] || places.Places[v] == Kind::Fixed;
      if (!fixed[v])
        freedom[v] = SlidingDirection(places, distance, int(v), points[v]);
    }
    const std::vector<Vec3> kept = points;
    const std::vector<std::array<int, 4>> tets = CornerTets(near);
    const PatternShapes<3> shapes = CornerTetShapes(points, near);
    const HexVertexPlaces onPlaces(places, distance, freedom);
    const int iterations =
      SmoothMap<3>(points, tets, fixed, shapes, options.Untangling, freedom, &onPlaces, budget);
    result.ShapeIterations += iterations;
    result.ShapeHexesMoved += static_cast<long long>(near.size());
    if (iterations == 0)
    {
      points = kept;
      return;
    }
    for (size_t v = 0; v < points.size(); ++v)
      if (!fixed[v])
        points[v] = places.Constrain(int(v), points[v], distance);
    KeepTheWorstFromDropping(points, kept, near, before.Minimum); // only `near` has moved vertices
    std::vector<double> afterQuality = HexScaledJacobians(points, hexes);
    const MeshQuality after = QualityOf(afterQuality, options.ScaledJacobianFloor);
    if (after.Below > 0 || after.Minimum < before.Minimum || after.Mean <= result.MeanAfterShapeOptimization)
    {
      points = kept;
      if (iterations < budget || options.ShapeOptimizationFewestIterations <= 0 ||
        budget / 2 < options.ShapeOptimizationFewestIterations)
        return;
      budget /= 2;
      ++result.ShapeRoundsHalved;
      continue;
    }
    result.MeanAfterShapeOptimization = after.Mean;
    before = after;
    quality = std::move(afterQuality);
    ++result.ShapeRoundsKept;
    if (progress)
      progress(double(round + 1) / options.ShapeOptimizationRounds);
  }
}

// Steps 3 to 5 (see the header) on the vertices `only` (all if empty); step 3, the shape
// optimization, only with `shapes` (the whole mesh's final adjustment). Where it keeps a round,
// the Laplacian sweeps are left out: after it they lower what it raised (fandisk at 2 per side:
// mean 0.92 -> 0.90, 1st percentile 0.33 -> 0.17), and before it they leave it a worse start
// (mean 0.90 instead of 0.92).
SmoothingResult Smooth(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const VertexPlaces& places, const SurfaceDistance& distance, int iterations, const std::vector<int>& only,
  const FinalAdjustmentOptions& options, SmoothingResult& result, bool shapes = false,
  const ProgressCallback& progress = {}, const std::vector<char>& settled = {})
{
  const size_t n = points.size();
  std::vector<char> movable(n, only.empty() ? 1 : 0);
  for (int v : only)
    movable[v] = 1;
  auto worst = [&](int v) { return places.Worst(v, points, hexes); };
  auto start = std::chrono::steady_clock::now();
  if (shapes)
    OptimizeShapes(points, hexes, places, distance, options, result, ProgressPart(progress, 0, 0.9), settled);
  result.ShapeSeconds += SecondsSince(start);
  start = std::chrono::steady_clock::now();
  // A start taken from an adjusted lattice (nested or warm) is such a result already, even where
  // no round improves on it.
  const bool shaped = result.ShapeRoundsKept > 0 || (shapes && result.StartMovesTaken && options.ShapeOptimizationRounds > 0);
  const int sweeps = shaped ? 0 : iterations;
  for (int it = 0; it < sweeps; ++it)
    for (size_t v = 0; v < n; ++v)
    {
      if (!movable[v] || places.Places[v] == Kind::Fixed)
        continue;
      // Average over the neighbours of the same kind of place (along an arc: its arc neighbours).
      Vec3 sum = Vec3::Zero();
      int count = 0;
      const auto& kind = places.Places;
      for (int w : kind[v] == Kind::Interior ? places.Neighbors[v] : places.BoundaryNeighbors[v])
      {
        if (kind[v] == Kind::Arc && !(kind[w] == Kind::Fixed || (kind[w] == Kind::Arc && places.ArcOf[w] == places.ArcOf[v])))
          continue;
        sum += points[w];
        ++count;
      }
      if (count == 0)
        continue;
      const Vec3 target = places.Constrain(int(v), sum / count, distance);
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
  OptimizeWorstHexes(points, hexes, places, distance, movable, options.WorstHexTarget, 1e-3, result);
  OptimizeWorstHexes(
    points, hexes, places, distance, movable, options.NeighbourRecoveryTarget, options.NeighbourRecoveryMeanWeight, result);
  result.MinScaledJacobianAfter = MinScaledJacobian(points, hexes);
  result.SmoothingSeconds += SecondsSince(start);
  return result;
}
}

UntanglingOptions HexUntangling()
{
  UntanglingOptions options;
  options.MaximumRings = 9;
  return options;
}

SmoothingResult SmoothHexMesh(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features, const FinalAdjustmentOptions& options,
  const ProgressCallback& progress, AdjustmentStart from)
{
  if ((!from.Moves.empty() && from.Moves.size() != points.size()) ||
    (!from.Settled.empty() && from.Settled.size() != points.size()))
    throw std::logic_error("SmoothHexMesh: a start for another mesh");
  if (options.SmoothingIterations < 0 || options.UntanglingRounds < 0 || options.UntanglingStallRounds < 1 ||
    !(options.ScaledJacobianFloor >= 0) ||
    !(options.ScaledJacobianFloor < 1))
    throw InputError("final adjustment: smoothing iterations and untangling rounds must be >= 0, stall rounds >= 1 and the scaled "
                     "Jacobian floor in [0, 1)");
  auto start = std::chrono::steady_clock::now();
  const SurfaceDistance distance(surface);
  VertexPlaces places(points, hexes, surface, features);
  SmoothingResult result;
  result.MinScaledJacobianBefore = MinScaledJacobian(points, hexes);
  RecoverFeatures(points, hexes, places, surface, features, distance);
  places.Classify(points, surface, features);
  result.StartMovesGiven = !from.Moves.empty();
  result.StartMovesTaken = TakeStartMoves(points, hexes, places, distance, std::move(from.Moves), options.ScaledJacobianFloor);
  std::vector<char>& settled = from.Settled;
  if (!result.StartMovesTaken)
    settled.clear();
  const std::vector<Vec3> recovered = points;
  result.RecoverySeconds = SecondsSince(start);
  if (progress)
    progress(0.05);
  start = std::chrono::steady_clock::now();
  UntangleHexes(points, hexes, places, distance, options, result);
  result.UntanglingSeconds = SecondsSince(start);
  if (progress)
    progress(0.15);
  for (size_t v = 0; v < settled.size(); ++v)
    settled[v] = settled[v] && points[v] == recovered[v]; // what the untangling moved is not
  Smooth(points, hexes, places, distance, options.SmoothingIterations, {}, options, result, true,
    ProgressPart(progress, 0.15, 0.9), settled);
  const MeshQuality untangled = QualityOf(points, hexes, options.ScaledJacobianFloor);
  // The shape optimization runs on a valid mesh only: where the untangling left hexes below the
  // floor and the one-by-one moves after it opened them, it runs now, and the worst hexes' moves
  // after it.
  if (untangled.Below == 0 && result.BelowFloorAfterUntangling > 0 && result.ShapeRoundsKept == 0 &&
    options.ShapeOptimizationRounds > 0)
    Smooth(points, hexes, places, distance, 0, {}, options, result, true, {}, settled);
  if (untangled.Below == 0 || result.UntanglingRounds == 0)
    return result;
  // Where the untangling left hexes below the floor, steps 3 and 4 alone are tried from the
  // recovered lattice too, and the better mesh is kept: the one-by-one moves go through the
  // closest point on the surface, so they can take a vertex across an arc onto the next face,
  // which the untangling's tangent planes cannot (a corner lying flat on one face).
  std::vector<Vec3> alone = recovered;
  SmoothingResult other = result;
  Smooth(alone, hexes, places, distance, options.SmoothingIterations, {}, options, other, true,
    ProgressPart(progress, 0.9, 1), settled);
  result.ShapeSeconds = other.ShapeSeconds; // both tries, whichever is kept
  result.ShapeIterations = other.ShapeIterations;
  result.ShapeHexesMoved = other.ShapeHexesMoved;
  result.SmoothingSeconds = other.SmoothingSeconds;
  if (QualityOf(alone, hexes, options.ScaledJacobianFloor).BetterThan(untangled))
  {
    points = std::move(alone);
    other.UntanglingKept = false;
    return other;
  }
  return result;
}

SmoothingResult SmoothHexMesh(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes,
  const SurfaceMesh& surface, const FeatureGraph& features, int iterations, const std::vector<int>& only)
{
  FinalAdjustmentOptions options;
  options.SmoothingIterations = iterations;
  if (only.empty())
    return SmoothHexMesh(points, hexes, surface, features, options);
  const SurfaceDistance distance(surface);
  const VertexPlaces places(points, hexes, surface, features);
  SmoothingResult result;
  result.MinScaledJacobianBefore = MinScaledJacobian(points, hexes);
  return Smooth(points, hexes, places, distance, iterations, only, options, result);
}
VertexMove MoveHexVertex(std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes, int vertex,
  const Vec3& target, const SurfaceMesh& surface, const FeatureGraph& features, double minimumScaledJacobian,
  int localSmoothing)
{
  if (vertex < 0 || vertex >= int(points.size()))
    throw InputError("hex vertex " + std::to_string(vertex) + " does not exist (the mesh has " +
      std::to_string(points.size()) + " points)");
  const VertexPlaces places(points, hexes, surface, features);
  const SurfaceDistance distance(surface);
  VertexMove move;
  move.Fixed = places.Places[vertex] == Kind::Fixed;
  if (move.Fixed)
    return move;
  const Vec3 start = points[vertex];
  const Vec3 goal = places.Constrain(vertex, target, distance);
  // The hexes around the vertex may not get worse than the bound (nor than they are).
  const double bound = std::min(minimumScaledJacobian, places.Worst(vertex, points, hexes));
  auto acceptable = [&](double t) {
    points[vertex] = places.Constrain(vertex, start + t * (goal - start), distance);
    return places.Worst(vertex, points, hexes) >= bound;
  };
  double good = 0, bad = 1; // bisection on the fraction of the way
  if (acceptable(1))
    good = 1;
  else
    for (int i = 0; i < 30; ++i)
    {
      const double t = 0.5 * (good + bad);
      (acceptable(t) ? good : bad) = t;
    }
  acceptable(good);
  move.Fraction = good;
  if (localSmoothing > 0 && good > 0)
  {
    std::vector<int> ring(places.Neighbors[vertex].begin(), places.Neighbors[vertex].end());
    SmoothingResult ignored;
    Smooth(points, hexes, places, distance, localSmoothing, ring, FinalAdjustmentOptions(), ignored);
  }
  move.Reached = points[vertex];
  return move;
}
}


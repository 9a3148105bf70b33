// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/DualFaceParameterization.h"

#include "dsm/DirichletSystem.h"
#include "dsm/MapShares.h"
#include "dsm/MapUntangling.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace dsm
{
namespace
{
using EdgeKey = std::pair<int, int>;

EdgeKey Undirected(int a, int b)
{
  return { std::min(a, b), std::max(a, b) };
}

Vec2 Corner(int k, int n)
{
  const double a = 2 * M_PI * k / n;
  return { std::cos(a), std::sin(a) };
}

// Cotangent of the angle at p opposite the edge (a, b).
double Cotangent(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 u = a - p, v = b - p;
  const double s = u.cross(v).norm();
  return s > 0 ? u.dot(v) / s : 0;
}

enum class Weights
{
  Cotangent,
  MeanValue
};

// Solves the Laplace equation on the face's triangles with the fixed boundary values; fills
// face.Points and face.UV and returns the number of folded triangles.
int SolveHarmonic(const std::vector<Vec3>& points, const std::unordered_map<int, Vec2>& fixed, DualFaceMap& face,
  Weights weights)
{
  std::unordered_map<int, int> local;
  face.Points.clear();
  for (const auto& t : face.Triangles)
    for (int v : t)
      if (local.emplace(v, int(face.Points.size())).second)
        face.Points.push_back(v);
  DirichletSystem<2> system(face.Points, fixed);
  auto add = [&](int p, int q, double w) { system.Add(local[p], local[q], w); };
  for (const auto& t : face.Triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (weights == Weights::Cotangent)
      {
        const double w = 0.5 * Cotangent(points[c], points[a], points[b]);
        add(a, b, w);
        add(b, a, w);
      }
      else
      {
        // At corner a: tan(angle / 2) / length for both edges leaving a.
        const Vec3 u = points[b] - points[a], v = points[c] - points[a];
        const double angle = std::atan2(u.cross(v).norm(), u.dot(v));
        const double t2 = std::tan(angle / 2);
        add(a, b, t2 / u.norm());
        add(a, c, t2 / v.norm());
      }
    }
  face.UV = system.Solve("dual face " + face.Code);
  int flipped = 0;
  for (const auto& t : face.Triangles)
  {
    const Vec2 a = face.UV[local[t[0]]], b = face.UV[local[t[1]]], c = face.UV[local[t[2]]];
    // Zero area is no fold: an ear with all three corners on one straight side.
    flipped += (b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0] < -1e-14 ? 1 : 0;
  }
  return flipped;
}

int UntangleFace(const std::vector<Vec3>& points, DualFaceMap& face, const std::unordered_map<int, Vec2>& fixed,
  const UntanglingOptions& options)
{
  std::unordered_map<int, int> local;
  std::vector<char> isFixed(face.Points.size());
  for (size_t i = 0; i < face.Points.size(); ++i)
  {
    local.emplace(face.Points[i], int(i));
    isFixed[i] = fixed.count(face.Points[i]) ? 1 : 0;
  }
  std::vector<std::array<int, 3>> triangles;
  for (const auto& t : face.Triangles)
    triangles.push_back({ local.at(t[0]), local.at(t[1]), local.at(t[2]) });
  // The rest shapes are the triangles as they lie on the sheet: the map keeps their shapes
  // where it can.
  return UntangleMap<2>(face.UV, triangles, isFixed, TriangleShapes(points, face.Triangles), options).Folded;
}
}

std::vector<std::vector<int>> RefinedFeatureArcs(const RefinedMesh& refined, const FeatureGraph& features)
{
  const auto& points = refined.Tets.Points;
  std::unordered_map<int, std::set<int>> adjacent; // along boundary facet triangles
  for (size_t t = 0; t < refined.FacetTriangles.size(); ++t)
  {
    if (refined.Plc.Facets[refined.FacetTriangleFacet[t]].Sheet >= 0)
      continue;
    const auto& tri = refined.FacetTriangles[t];
    for (int k = 0; k < 3; ++k)
    {
      adjacent[tri[k]].insert(tri[(k + 1) % 3]);
      adjacent[tri[(k + 1) % 3]].insert(tri[k]);
    }
  }
  std::vector<std::vector<int>> arcs;
  for (const auto& arc : features.Arcs)
  {
    std::vector<int> refinedArc{ arc.front() };
    for (size_t i = 0; i + 1 < arc.size(); ++i)
    {
      // Walk from u to v along refined boundary edges on the segment u-v.
      const Vec3 a = points[arc[i]], b = points[arc[i + 1]];
      const Vec3 d = b - a;
      const double length2 = d.squaredNorm();
      int current = arc[i];
      double along = 0;
      while (current != arc[i + 1])
      {
        int best = -1;
        double bestAlong = 2;
        for (int w : adjacent[current])
        {
          const double t = (points[w] - a).dot(d) / length2;
          const double off = (points[w] - a - t * d).norm();
          if (t > along + 1e-12 && t <= 1 + 1e-12 && off <= 1e-9 * std::sqrt(length2) && t < bestAlong)
          {
            best = w;
            bestAlong = t;
          }
        }
        if (best < 0)
          throw InputError("feature arc edge (" + std::to_string(arc[i]) + ", " + std::to_string(arc[i + 1]) +
            ") is not an edge path of the refined boundary");
        refinedArc.push_back(best);
        current = best;
        along = bestAlong;
      }
    }
    arcs.push_back(std::move(refinedArc));
  }
  return arcs;
}

namespace
{
// The refined mesh as the steps of one dual face's map look it up.
struct FaceMesh
{
  const RefinedMesh& Refined;
  const FeatureGraph& Features;
  std::map<EdgeKey, std::vector<int>> TrianglesOfEdge; // facet triangles at each edge
  std::vector<std::vector<int>> Arcs;                  // the feature arcs, refined
  std::unordered_set<int> OnFeature;                   // the points of those arcs
  const std::vector<Vec3>& Points() const { return Refined.Tets.Points; }
};

// Runs of one carrier along the loop are the dual edges: [first loop edge, end edge).
using Runs = std::vector<std::pair<size_t, size_t>>;

// The facet triangles grouped into dual faces, oriented toward the sheet's front (a boundary
// dual face: outward).
std::vector<DualFaceMap> GroupIntoDualFaces(const RefinedMesh& refined)
{
  const auto& points = refined.Tets.Points;
  const auto& triangles = refined.FacetTriangles;
  // The tets at each point, in tet order (offsets into one list), to find the first tet beside
  // each facet triangle, which orients it: a search around its first point, not a hash of every
  // tet face (that took half a second on fandisk).
  const auto& tets = refined.Tets.Tets;
  std::vector<int> first(points.size() + 1, 0), tetsAt(4 * tets.size());
  for (const auto& tet : tets)
    for (int v : tet)
      ++first[size_t(v) + 1];
  for (size_t p = 0; p < points.size(); ++p)
    first[p + 1] += first[p];
  std::vector<int> next(first.begin(), first.end() - 1);
  for (size_t t = 0; t < tets.size(); ++t)
    for (int v : tets[t])
      tetsAt[size_t(next[size_t(v)]++)] = int(t);
  const auto tetBeside = [&](const std::array<int, 3>& tri) {
    for (int i = first[size_t(tri[0])]; i < first[size_t(tri[0]) + 1]; ++i)
    {
      const auto& tet = tets[size_t(tetsAt[size_t(i)])];
      const auto has = [&tet](int v) { return std::find(tet.begin(), tet.end(), v) != tet.end(); };
      if (has(tri[1]) && has(tri[2]))
        return tetsAt[size_t(i)];
    }
    return -1;
  };
  std::map<std::pair<int, ElementCode>, DualFaceMap> faces;
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const PlcFacet& facet = refined.Plc.Facets[refined.FacetTriangleFacet[t]];
    DualFaceMap& face = faces[{ facet.Sheet, facet.Code }];
    face.Sheet = facet.Sheet;
    face.Code = facet.Code;
    std::array<int, 3> tri = triangles[t];
    const Vec3 normal = (points[tri[1]] - points[tri[0]]).cross(points[tri[2]] - points[tri[0]]);
    if (const int tet = tetBeside(tri); tet >= 0)
    {
      const bool front = facet.Sheet < 0 || refined.DualCellCodes[refined.TetDualCell[tet]][facet.Sheet] == '+';
      const auto& v = refined.Tets.Tets[tet];
      const Vec3 centroid = (points[v[0]] + points[v[1]] + points[v[2]] + points[v[3]]) / 4;
      const double side = normal.dot(centroid - points[tri[0]]);
      // The normal points into a front tet, away from a back tet or the one boundary tet.
      const bool intoTet = facet.Sheet >= 0 && front;
      if (intoTet ? side < 0 : side > 0)
        std::swap(tri[1], tri[2]);
    }
    face.Triangles.push_back(tri);
  }
  std::vector<DualFaceMap> all;
  for (auto& kv : faces)
    all.push_back(std::move(kv.second));
  return all;
}

// The face's boundary loop: its directed edges without their reverse. Empty for a closed sheet
// piece without dual edges. A face that is not a disk throws ResolutionError at the points where
// it is pinched or where its other boundary pieces are: the domain may be refined there.
std::vector<int> BoundaryLoop(const DualFaceMap& face, const std::vector<Vec3>& points)
{
  std::map<EdgeKey, int> directed;
  for (const auto& t : face.Triangles)
    for (int k = 0; k < 3; ++k)
      ++directed[{ t[k], t[(k + 1) % 3] }];
  std::map<int, int> next;
  for (const auto& [e, count] : directed)
    if (!directed.count({ e.second, e.first }))
    {
      if (next.count(e.first))
        throw ResolutionError("dual face " + face.Code + " is not a disk (its boundary touches itself at " +
            FormatPoint(points[e.first]) + ")",
          { points[e.first] });
      next[e.first] = e.second;
    }
  if (next.empty())
    return {};
  std::vector<int> loop{ next.begin()->first };
  while (true)
  {
    const auto it = next.find(loop.back());
    if (it == next.end()) // triangles oriented against each other, or edges of three faces
      throw InputError("dual face " + face.Code + " has a broken boundary (its boundary edges end at a vertex without going on)");
    const int n = it->second;
    if (n == loop.front())
      break;
    loop.push_back(n);
    if (loop.size() > next.size())
      throw InputError("dual face " + face.Code + " has a broken boundary");
  }
  if (loop.size() != next.size())
  {
    const std::set<int> onLoop(loop.begin(), loop.end());
    std::vector<Vec3> off;
    for (const auto& [from, to] : next)
      if (!onLoop.count(from))
        off.push_back(points[from]);
    throw ResolutionError("dual face " + face.Code + " is not a disk (" + std::to_string(next.size() - loop.size()) +
        " boundary edges off its outer loop, one at " + FormatPoint(off.front()) + ")",
      off);
  }
  return loop;
}

// What each loop edge lies on: another sheet (the smallest ID of several), or the boundary (-1).
std::vector<int> LoopCarriers(const FaceMesh& mesh, const DualFaceMap& face, const std::vector<int>& loop)
{
  const size_t m = loop.size();
  std::vector<int> carrier(m);
  for (size_t k = 0; k < m; ++k)
  {
    int sheet = -2;
    bool boundary = false;
    for (int t : mesh.TrianglesOfEdge.at(Undirected(loop[k], loop[(k + 1) % m])))
    {
      const int s = mesh.Refined.Plc.Facets[mesh.Refined.FacetTriangleFacet[t]].Sheet;
      if (s == face.Sheet)
        continue;
      if (s < 0)
        boundary = true;
      else if (sheet == -2 || s < sheet)
        sheet = s;
    }
    carrier[k] = face.Sheet >= 0 && boundary ? -1 : sheet;
    if (carrier[k] == -2)
      throw InputError("dual face " + face.Code + ": a boundary edge lies on no sheet and not on the boundary");
  }
  return carrier;
}

Runs FindRuns(const std::vector<int>& carrier)
{
  Runs runs;
  for (size_t k = 0; k < carrier.size(); ++k)
    if (k == 0 || carrier[k] != carrier[k - 1])
      runs.push_back({ k, carrier.size() });
  for (size_t r = 0; r + 1 < runs.size(); ++r)
    runs[r].second = runs[r + 1].first;
  return runs;
}

// Rotates the loop to start a dual edge, with the boundary dual edge last (paper Fig. 13), and
// sets the face's Sides and TouchesBoundary. False: one dual edge all around (a sheet loop).
bool ArrangeDualEdges(DualFaceMap& face, std::vector<int>& loop, std::vector<int>& carrier, Runs& runs)
{
  const size_t m = loop.size();
  size_t start = 0;
  while (start < m && carrier[start] == carrier[(start + m - 1) % m])
    ++start;
  if (start == m)
    return false;
  std::rotate(loop.begin(), loop.begin() + start, loop.end());
  std::rotate(carrier.begin(), carrier.begin() + start, carrier.end());
  runs = FindRuns(carrier);
  int boundaryRuns = 0;
  for (const auto& r : runs)
    boundaryRuns += carrier[r.first] == -1 ? 1 : 0;
  if (boundaryRuns > 1)
    throw InputError("dual face " + face.Code + " touches the boundary " + std::to_string(boundaryRuns) +
      " times; a sheet must cross the boundary between those places");
  face.TouchesBoundary = boundaryRuns == 1;
  face.Sides = int(runs.size()); // with the boundary run: N = valence + 2
  if (face.Sides < 3)
    throw InputError("dual face " + face.Code + " has only " + std::to_string(face.Sides) + " sides");
  if (face.TouchesBoundary)
  {
    size_t b = 0;
    while (carrier[runs[b].first] != -1)
      ++b;
    const size_t shift = runs[b].second % m;
    std::rotate(loop.begin(), loop.begin() + shift, loop.end());
    std::rotate(carrier.begin(), carrier.begin() + shift, carrier.end());
    runs = FindRuns(carrier);
  }
  return true;
}

// The reference polygon's polyline each run maps onto, and the face's CornerPoints and
// DualEdgeSheets. Interior faces: run r -> side P_r P_r+1. Boundary faces: the boundary run goes
// from mid(P_N-1 P_0) through the origin to mid(P_1 P_2); the runs next to it map to the half
// sides, the others to full sides.
std::vector<std::vector<Vec2>> PolygonSides(
  DualFaceMap& face, const std::vector<int>& loop, const std::vector<int>& carrier, const Runs& runs)
{
  const int N = face.Sides;
  // Corner k's point: the start of run k (interior faces). With the boundary run last, run 0
  // starts at the boundary dual vertex standing for P_1, the boundary run at the one for P_0,
  // and run r (1 <= r < N - 1) at P_r+1.
  face.CornerPoints.assign(N, -1);
  for (size_t r = 0; r < runs.size(); ++r)
  {
    const int point = loop[runs[r].first];
    if (!face.TouchesBoundary)
      face.CornerPoints[r] = point;
    else if (r == 0)
      face.CornerPoints[1] = point;
    else if (r + 1 == runs.size())
      face.CornerPoints[0] = point;
    else
      face.CornerPoints[r + 1] = point;
  }
  std::vector<std::vector<Vec2>> sides(runs.size());
  for (size_t r = 0; r < runs.size(); ++r)
  {
    if (!face.TouchesBoundary)
      sides[r] = { Corner(int(r), N), Corner(int(r) + 1, N) };
    else if (r == 0) // after the boundary: mid(P_1 P_2) -> P_2
      sides[r] = { 0.5 * (Corner(1, N) + Corner(2, N)), Corner(2, N) };
    else if (r + 2 == runs.size()) // before the boundary: P_N-1 -> mid(P_N-1 P_0)
      sides[r] = { Corner(N - 1, N), 0.5 * (Corner(N - 1, N) + Corner(0, N)) };
    else if (r + 1 == runs.size()) // the boundary dual edge
      sides[r] = { 0.5 * (Corner(N - 1, N) + Corner(0, N)), Vec2::Zero(), 0.5 * (Corner(1, N) + Corner(2, N)) };
    else // full sides P_r+1 -> P_r+2
      sides[r] = { Corner(int(r) + 1, N), Corner(int(r) + 2, N) };
    face.DualEdgeSheets.push_back(carrier[runs[r].first]);
  }
  return sides;
}

// The arc length at each point of `piece`, from its first.
std::vector<double> LengthsAlong(const std::vector<Vec3>& points, const std::vector<int>& piece)
{
  std::vector<double> length{ 0 };
  for (size_t k = 1; k < piece.size(); ++k)
    length.push_back(length.back() + (points[piece[k]] - points[piece[k - 1]]).norm());
  return length;
}

// The points of `piece` spread over `line` by arc length: fixed values (the first value a
// point gets stays). The arithmetic is the one the maps were tuned and measured with: fandisk's
// figures move with rounding-level changes here (ArcLength's gives min 0.017 instead of 0.018).
void SpreadByArcLength(const std::vector<Vec3>& points, const std::vector<int>& piece, const std::vector<Vec2>& line,
  std::unordered_map<int, Vec2>& fixed)
{
  const std::vector<double> length = LengthsAlong(points, piece);
  std::vector<double> lineLength{ 0 };
  for (size_t k = 1; k < line.size(); ++k)
    lineLength.push_back(lineLength.back() + (line[k] - line[k - 1]).norm());
  for (size_t k = 0; k < piece.size(); ++k)
  {
    const double at = length[k] / length.back() * lineLength.back();
    size_t seg = 1;
    while (seg + 1 < line.size() && lineLength[seg] < at)
      ++seg;
    const double t = (at - lineLength[seg - 1]) / (lineLength[seg] - lineLength[seg - 1]);
    fixed.emplace(piece[k], line[seg - 1] + t * (line[seg] - line[seg - 1]));
  }
}

struct LoopValues
{
  std::unordered_map<int, Vec2> Fixed;
  std::unordered_map<int, size_t> RunOfPoint; // the loop's points inside a run
};

// Dirichlet values on the loop by arc length along each run's polyline; a boundary run crossed
// by a feature arc is split there and its halves mapped separately, the crossing to the
// polyline's middle (the origin for a sheet face, the side's midpoint otherwise; section 6.4).
LoopValues ValuesOnTheLoop(const FaceMesh& mesh, const DualFaceMap& face, const std::vector<int>& loop,
  const std::vector<int>& carrier, const Runs& runs, const std::vector<std::vector<Vec2>>& sides)
{
  LoopValues values;
  const size_t m = loop.size();
  for (size_t r = 0; r < runs.size(); ++r)
  {
    const auto& poly = sides[r];
    std::vector<int> runPoints;
    for (size_t k = runs[r].first; k <= runs[r].second; ++k)
      runPoints.push_back(loop[k % m]);
    for (size_t k = 1; k + 1 < runPoints.size(); ++k)
      values.RunOfPoint[runPoints[k]] = r;
    size_t split = 0;
    const bool boundaryRun = face.Sheet < 0 || carrier[runs[r].first] == -1;
    for (size_t k = 1; boundaryRun && k + 1 < runPoints.size() && !split; ++k)
      split = mesh.OnFeature.count(runPoints[k]) ? k : 0;
    if (!split)
    {
      SpreadByArcLength(mesh.Points(), runPoints, poly, values.Fixed);
      continue;
    }
    const Vec2 middle = poly.size() == 3 ? poly[1] : Vec2(0.5 * (poly[0] + poly[1]));
    SpreadByArcLength(mesh.Points(), { runPoints.begin(), runPoints.begin() + split + 1 }, { poly.front(), middle },
      values.Fixed);
    SpreadByArcLength(mesh.Points(), { runPoints.begin() + split, runPoints.end() }, { middle, poly.back() }, values.Fixed);
  }
  return values;
}

// Of the inner vertices of a polyline with these arc lengths from its start (at least three),
// the one nearest its middle.
size_t MiddleVertex(const std::vector<double>& length)
{
  size_t middle = 1;
  for (size_t k = 2; k + 1 < length.size(); ++k)
    if (std::abs(length[k] - 0.5 * length.back()) < std::abs(length[middle] - 0.5 * length.back()))
      middle = k;
  return middle;
}

// Inside a boundary dual face: a feature node goes to the origin, each arc piece to the segments
// between the origin and the midpoints of the sides it crosses (paper Fig. 18b, c).
void FeatureValuesInside(const FaceMesh& mesh, const DualFaceMap& face, const std::vector<std::vector<Vec2>>& sides,
  LoopValues& values)
{
  std::unordered_set<int> inFace;
  for (const auto& t : face.Triangles)
    inFace.insert(t.begin(), t.end());
  const auto onLoop = [&](int p) { return values.RunOfPoint.count(p) > 0; };
  const auto sideMidpoint = [&](int crossing) {
    const auto& poly = sides[values.RunOfPoint.at(crossing)];
    return Vec2(0.5 * (poly.front() + poly.back()));
  };
  for (int node : mesh.Features.Nodes)
    if (inFace.count(node) && !onLoop(node) && !values.Fixed.count(node))
      values.Fixed[node] = Vec2::Zero();
  for (size_t a = 0; a < mesh.Arcs.size(); ++a)
  {
    const std::vector<int>& arc = mesh.Arcs[a]; // features.Arcs[a], refined
    // Maximal runs of the arc inside this face, cut at the face's boundary loop.
    std::vector<std::vector<int>> pieces{ {} };
    for (int p : arc)
    {
      if (!inFace.count(p))
      {
        if (!pieces.back().empty())
          pieces.push_back({});
        continue;
      }
      pieces.back().push_back(p);
      if (onLoop(p) && pieces.back().size() > 1)
        pieces.push_back({ p });
    }
    // A closed loop without a node starts its polyline at a point that is no node: where that
    // lies inside the face, the run through it is one piece, not two ending there (which would
    // put the face's center at that point; the cylinder O-grid's top rim, hexes of 0.06 at 12 per
    // side). The last piece then ends at that point, which is the first piece's start.
    if (mesh.Features.IsClosedLoop(a) && inFace.count(arc.front()) && !onLoop(arc.front()) && pieces.size() > 1)
    {
      pieces.back().insert(pieces.back().end(), pieces.front().begin() + 1, pieces.front().end());
      pieces.front().clear();
    }
    for (const auto& piece : pieces)
    {
      if (piece.size() < 2)
        continue;
      const bool startsOnLoop = onLoop(piece.front()), endsOnLoop = onLoop(piece.back());
      if (!startsOnLoop && !endsOnLoop)
        continue; // an arc that never reaches the loop: D4, reported by the checks
      const std::vector<double> length = LengthsAlong(mesh.Points(), piece);
      // A run-through arc is split at its vertex nearest the middle, which goes to the origin.
      // The paper (Fig. 18c) splits it at the exact middle, inside an edge, so no vertex lands
      // on the origin: the edge there is a chord across the corner of the two segments, and the
      // layout vertex at the origin (the center of the face) falls off the arc.
      const size_t middle = MiddleVertex(length);
      for (size_t k = 0; k < piece.size(); ++k)
      {
        if (onLoop(piece[k]))
          continue; // loop points keep their boundary values
        const double s = length[k] / length.back();
        const auto ratio = [](double part, double whole) { return whole > 0 ? part / whole : 0.0; };
        if (startsOnLoop && endsOnLoop && k <= middle) // runs through: split at its middle
          values.Fixed[piece[k]] = (1 - ratio(length[k], length[middle])) * sideMidpoint(piece.front());
        else if (startsOnLoop && endsOnLoop)
          values.Fixed[piece[k]] =
            ratio(length[k] - length[middle], length.back() - length[middle]) * sideMidpoint(piece.back());
        else if (startsOnLoop) // crossing -> node
          values.Fixed[piece[k]] = (1 - s) * sideMidpoint(piece.front());
        else // node -> crossing
          values.Fixed[piece[k]] = s * sideMidpoint(piece.back());
      }
    }
  }
}

// The harmonic map with cotangent weights; where it folds, mean-value weights, which map onto a
// convex polygon bijectively [Floater 2003]; what still folds (pieces between feature arcs need
// not be convex) is untangled.
void SolveFaceMap(const std::vector<Vec3>& points, const std::unordered_map<int, Vec2>& fixed, DualFaceMap& face,
  const UntanglingOptions& untangling)
{
  face.FlippedTriangles = SolveHarmonic(points, fixed, face, Weights::Cotangent);
  if (face.FlippedTriangles > 0)
  {
    face.FlippedTriangles = SolveHarmonic(points, fixed, face, Weights::MeanValue);
    face.MeanValueWeights = true;
  }
  if (face.FlippedTriangles > 0)
    face.FlippedTriangles = UntangleFace(points, face, fixed, untangling);
}

// One dual face onto its reference polygon (section 6.1); false for a piece with nothing to map.
bool ParameterizeDualFace(const FaceMesh& mesh, DualFaceMap& face, const UntanglingOptions& untangling)
{
  std::vector<int> loop = BoundaryLoop(face, mesh.Points());
  if (loop.empty())
    return false;
  std::vector<int> carrier = LoopCarriers(mesh, face, loop);
  Runs runs;
  if (!ArrangeDualEdges(face, loop, carrier, runs))
    return false;
  const auto sides = PolygonSides(face, loop, carrier, runs);
  LoopValues values = ValuesOnTheLoop(mesh, face, loop, carrier, runs, sides);
  if (face.Sheet < 0)
    FeatureValuesInside(mesh, face, sides, values);
  SolveFaceMap(mesh.Points(), values.Fixed, face, untangling);
  return true;
}
}

DualFaceAttempts GroupDualFaces(const RefinedMesh& refined)
{
  DualFaceAttempts attempts;
  attempts.Faces = GroupIntoDualFaces(refined);
  const size_t n = attempts.Faces.size();
  attempts.Kept.assign(n, 0);
  attempts.Errors.assign(n, {});
  attempts.Unresolved.assign(n, {});
  return attempts;
}

void MapEachDualFace(DualFaceAttempts& attempts, const RefinedMesh& refined, const FeatureGraph& features,
  const std::vector<char>& mine, const ProgressCallback& progress, const UntanglingOptions& untangling)
{
  FaceMesh mesh{ refined, features, {}, RefinedFeatureArcs(refined, features), {} };
  for (size_t t = 0; t < refined.FacetTriangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      mesh.TrianglesOfEdge[Undirected(refined.FacetTriangles[t][k], refined.FacetTriangles[t][(k + 1) % 3])].push_back(
        int(t));
  for (const auto& arc : mesh.Arcs)
    mesh.OnFeature.insert(arc.begin(), arc.end());
  std::vector<size_t> todo;
  for (size_t f = 0; f < attempts.Faces.size(); ++f)
    if (mine.empty() || (f < mine.size() && mine[f]))
      todo.push_back(f);
  // Dual faces are independent: both cores (vtkSMPTools through dsm::ParallelFor), with
  // progress as they are done.
  ParallelForWithProgress(0, static_cast<long long>(todo.size()), [&](long long begin, long long end) {
    for (long long i = begin; i < end; ++i)
    {
      const size_t f = todo[size_t(i)];
      try
      {
        attempts.Kept[f] = ParameterizeDualFace(mesh, attempts.Faces[f], untangling);
      }
      catch (const ResolutionError& e)
      {
        attempts.Errors[f] = e.what();
        attempts.Unresolved[f] = e.Where;
      }
      catch (const InputError& e)
      {
        attempts.Errors[f] = e.what();
      }
    }
  }, progress, 10);
}

std::vector<DualFaceMap> CombineDualFaces(DualFaceAttempts&& attempts)
{
  // The first error; if it is a resolution error, with the places of every face's.
  const auto& errors = attempts.Errors;
  const auto failed = std::find_if(errors.begin(), errors.end(), [](const std::string& e) { return !e.empty(); });
  if (failed != errors.end())
  {
    const size_t first = size_t(failed - errors.begin());
    if (attempts.Unresolved[first].empty())
      throw InputError(*failed);
    std::vector<Vec3> where;
    for (const auto& places : attempts.Unresolved)
      where.insert(where.end(), places.begin(), places.end());
    throw ResolutionError(*failed, where);
  }
  std::vector<DualFaceMap> result;
  for (size_t f = 0; f < attempts.Faces.size(); ++f)
    if (attempts.Kept[f])
      result.push_back(std::move(attempts.Faces[f]));
  return result;
}

std::vector<DualFaceMap> ParameterizeDualFaces(const RefinedMesh& refined, const FeatureGraph& features,
  const ProgressCallback& progress, const UntanglingOptions& untangling)
{
  DualFaceAttempts attempts = GroupDualFaces(refined);
  MapEachDualFace(attempts, refined, features, {}, progress, untangling);
  return CombineDualFaces(std::move(attempts));
}

namespace
{
// What a share holds per dual face (writing: ByteWriter, const; reading: ByteReader): the whole
// map, or why there is none.
template <class Archive, class Face, class Flag, class Text, class Places>
void ShareFields(Archive& a, Face& face, Flag& kept, Text& error, Places& unresolved)
{
  a.Field(kept);
  a.Field(error);
  a.Field(unresolved);
  a.Field(face.Sheet);
  a.Field(face.Code);
  a.Field(face.Triangles);
  a.Field(face.Points);
  a.Field(face.UV);
  a.Field(face.Sides);
  a.Field(face.TouchesBoundary);
  a.Field(face.DualEdgeSheets);
  a.Field(face.CornerPoints);
  a.Field(face.FlippedTriangles);
  a.Field(face.MeanValueWeights);
}

void CheckReadFace(const DualFaceMap& face, size_t points)
{
  const auto inside = [points](int p) { return p >= 0 && size_t(p) < points; };
  bool fits = face.UV.size() == face.Points.size() && std::all_of(face.Points.begin(), face.Points.end(), inside);
  for (const auto& t : face.Triangles)
    fits = fits && std::all_of(t.begin(), t.end(), inside);
  for (int p : face.CornerPoints)
    fits = fits && (p == -1 || inside(p));
  if (!fits)
    throw InputError("a share of dual-face maps has a face with points outside the refined mesh");
}
}

std::string WriteFaceMaps(const DualFaceAttempts& attempts, const std::vector<char>& which, const RefinedMesh& refined)
{
  const uint64_t fingerprint = share::Fingerprint(refined);
  return share::WrittenBytes([&](share::ByteWriter& out) {
    out.Put(fingerprint);
    out.Put(uint64_t(attempts.Faces.size()));
    for (size_t f = 0; f < attempts.Faces.size(); ++f)
      if (f < which.size() && which[f])
      {
        out.Put(uint64_t(f));
        ShareFields(out, attempts.Faces[f], attempts.Kept[f], attempts.Errors[f], attempts.Unresolved[f]);
      }
  });
}

std::vector<int> ReadFaceMaps(DualFaceAttempts& attempts, const std::string& bytes, const RefinedMesh& refined)
{
  share::ByteReader in{ bytes, "dual-face maps" };
  if (in.Get<uint64_t>() != share::Fingerprint(refined))
    throw InputError("a share of dual-face maps was solved on another refined mesh");
  if (in.Get<uint64_t>() != attempts.Faces.size())
    throw InputError("a share of dual-face maps has another number of dual faces");
  DualFaceAttempts read; // all of it first: nothing is filled from a share that fails
  std::vector<int> filled;
  while (in.At < bytes.size())
  {
    const uint64_t f = in.Get<uint64_t>();
    if (f >= attempts.Faces.size())
      throw InputError("a share of dual-face maps names dual face " + std::to_string(f) + " of " +
        std::to_string(attempts.Faces.size()));
    read.Faces.emplace_back();
    read.Kept.emplace_back();
    read.Errors.emplace_back();
    read.Unresolved.emplace_back();
    ShareFields(in, read.Faces.back(), read.Kept.back(), read.Errors.back(), read.Unresolved.back());
    CheckReadFace(read.Faces.back(), refined.Tets.Points.size());
    filled.push_back(int(f));
  }
  for (size_t i = 0; i < filled.size(); ++i)
  {
    const size_t f = size_t(filled[i]);
    attempts.Faces[f] = std::move(read.Faces[i]);
    attempts.Kept[f] = read.Kept[i];
    attempts.Errors[f] = std::move(read.Errors[i]);
    attempts.Unresolved[f] = std::move(read.Unresolved[i]);
  }
  return filled;
}
}

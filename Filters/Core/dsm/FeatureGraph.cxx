// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/FeatureGraph.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <iomanip>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>

namespace dsm
{
int FeatureGraph::NodeOfVertex(int vertex) const
{
  const auto it = std::lower_bound(Nodes.begin(), Nodes.end(), vertex);
  return it != Nodes.end() && *it == vertex ? static_cast<int>(it - Nodes.begin()) : -1;
}

namespace
{
using Edge = std::pair<int, int>;

Edge KeyOf(int a, int b)
{
  return { std::min(a, b), std::max(a, b) };
}

// Each undirected surface edge's triangles.
std::map<Edge, std::vector<int>> TrianglesOfEdges(const SurfaceMesh& surface)
{
  std::map<Edge, std::vector<int>> edgeFaces;
  for (size_t t = 0; t < surface.Triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      edgeFaces[KeyOf(surface.Triangles[t][k], surface.Triangles[t][(k + 1) % 3])].push_back(int(t));
  return edgeFaces;
}

Vec3 NormalOf(const SurfaceMesh& surface, int t)
{
  const auto& tri = surface.Triangles[size_t(t)];
  const Vec3& a = surface.Points[size_t(tri[0])];
  return (surface.Points[size_t(tri[1])] - a).cross(surface.Points[size_t(tri[2])] - a).normalized();
}

// The graph with the edges `removed` (of removed arcs) taken out of the sharp ones.
FeatureGraph Extract(const SurfaceMesh& surface, double featureAngleDegrees, const FeatureGraphEdits& edits,
  const std::set<Edge>& removed)
{
  const int nv = static_cast<int>(surface.Points.size());
  auto requireVertex = [&](int v, const char* what) {
    if (v < 0 || v >= nv)
    {
      throw InputError(std::string("feature graph edit: ") + what + " " + std::to_string(v) +
        " is not a surface vertex (0.." + std::to_string(nv - 1) + ")");
    }
  };
  const auto key = KeyOf;

  const std::map<Edge, std::vector<int>> edgeFaces = TrianglesOfEdges(surface);
  std::vector<Vec3> normals(surface.Triangles.size());
  for (size_t t = 0; t < surface.Triangles.size(); ++t)
    normals[t] = NormalOf(surface, int(t));
  const double cosThreshold = std::cos(featureAngleDegrees * M_PI / 180.0);
  std::set<Edge> sharp;
  for (const auto& [edge, faces] : edgeFaces)
  {
    if (faces.size() == 2 && normals[faces[0]].dot(normals[faces[1]]) < cosThreshold)
    {
      sharp.insert(edge);
    }
  }
  for (const auto& e : edits.AddedArcEdges)
  {
    requireVertex(e[0], "edge vertex");
    requireVertex(e[1], "edge vertex");
    if (!edgeFaces.count(key(e[0], e[1])))
    {
      throw InputError("feature graph edit: (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) +
        ") is not an edge of the surface");
    }
    sharp.insert(key(e[0], e[1]));
  }
  for (const Edge& e : removed)
    sharp.erase(e);

  std::vector<std::vector<int>> adjacent(nv);
  for (const auto& [a, b] : sharp)
  {
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
  }
  std::set<int> nodes;
  for (int v = 0; v < nv; ++v)
  {
    if (!adjacent[v].empty() && adjacent[v].size() != 2)
      nodes.insert(v);
  }
  for (int v : edits.AddedNodes)
  {
    requireVertex(v, "node");
    if (adjacent[v].empty())
      throw InputError("feature graph edit: vertex " + std::to_string(v) +
        " is on no feature arc; list it under isolated_nodes instead");
    nodes.insert(v);
  }
  for (int v : edits.IsolatedNodes)
  {
    requireVertex(v, "isolated node");
    nodes.insert(v);
  }
  for (int v : edits.RemovedNodes)
  {
    requireVertex(v, "removed node");
    if (!nodes.count(v) || adjacent[v].size() != 2)
      throw InputError("feature graph edit: vertex " + std::to_string(v) +
        " is not a node of exactly two arcs, so it cannot be removed");
    nodes.erase(v);
  }

  FeatureGraph graph;
  graph.Nodes.assign(nodes.begin(), nodes.end());
  std::set<Edge> visited;
  auto walk = [&](int start, int next) {
    std::vector<int> arc{ start };
    int previous = start, current = next;
    visited.insert(key(start, next));
    while (true)
    {
      arc.push_back(current);
      if (nodes.count(current) || current == start)
        break;
      int following = -1;
      for (int w : adjacent[current])
      {
        if (w != previous && !visited.count(key(current, w)))
        {
          following = w;
          break;
        }
      }
      if (following < 0)
        break;
      visited.insert(key(current, following));
      previous = current;
      current = following;
    }
    graph.Arcs.push_back(std::move(arc));
  };
  for (int node : graph.Nodes)
  {
    for (int w : adjacent[node])
    {
      if (!visited.count(key(node, w)))
        walk(node, w);
    }
  }
  for (const auto& [a, b] : sharp) // what is left forms closed loops without nodes
  {
    if (!visited.count({ a, b }))
      walk(a, b);
  }
  return graph;
}
}

FeatureGraph ExtractFeatureGraph(const SurfaceMesh& surface, double featureAngleDegrees,
  const FeatureGraphEdits& edits)
{
  if (edits.RemovedArcs.empty() && edits.RemovedArcEdges.empty())
    return Extract(surface, featureAngleDegrees, edits, {});
  FeatureGraphEdits others = edits;
  others.RemovedArcs.clear();
  others.RemovedArcEdges.clear();
  const FeatureGraph before = Extract(surface, featureAngleDegrees, others, {});
  std::set<Edge> removed;
  std::map<Edge, int> arcOfEdge;
  for (size_t a = 0; a < before.Arcs.size(); ++a)
    for (size_t i = 0; i + 1 < before.Arcs[a].size(); ++i)
      arcOfEdge[KeyOf(before.Arcs[a][i], before.Arcs[a][i + 1])] = int(a);
  std::vector<int> arcs = edits.RemovedArcs;
  for (const auto& [u, v] : edits.RemovedArcEdges)
  {
    const auto found = arcOfEdge.find(KeyOf(u, v));
    if (found == arcOfEdge.end())
      throw InputError("feature graph edit: removed arc edge (" + std::to_string(u) + ", " + std::to_string(v) +
        ") is not an edge of a feature arc");
    arcs.push_back(found->second);
  }
  for (int a : arcs)
  {
    if (a < 0 || size_t(a) >= before.Arcs.size())
      throw InputError("feature graph edit: removed arc " + std::to_string(a) + " is not an arc (0.." +
        std::to_string(int(before.Arcs.size()) - 1) + ", as dsm-layout --features lists them)");
    const auto& arc = before.Arcs[size_t(a)];
    for (size_t i = 0; i + 1 < arc.size(); ++i)
      removed.insert(KeyOf(arc[i], arc[i + 1]));
  }
  return Extract(surface, featureAngleDegrees, edits, removed);
}

namespace
{
// Each arc as the surface's edges along it, in order (u -> w): the arc's own edges on the input
// surface; on a finer triangulation of it (the domain's boundary, where TetGen put points on the
// arcs' edges) the runs of edges through the points on each of them. Throws InputError for an arc
// edge that no run of surface edges follows.
std::vector<std::vector<Edge>> ArcPaths(const SurfaceMesh& surface, const FeatureGraph& features)
{
  std::map<int, std::set<int>> neighbors;
  for (const auto& tri : surface.Triangles)
    for (int k = 0; k < 3; ++k)
    {
      neighbors[tri[k]].insert(tri[(k + 1) % 3]);
      neighbors[tri[(k + 1) % 3]].insert(tri[k]);
    }
  // A point on the edge: off its line by a rounding error of its length (TetGen's points on it).
  constexpr double OnEdge = 1e-9;
  std::vector<std::vector<Edge>> paths(features.Arcs.size());
  for (size_t a = 0; a < features.Arcs.size(); ++a)
    for (size_t i = 0; i + 1 < features.Arcs[a].size(); ++i)
    {
      const int u = features.Arcs[a][i], v = features.Arcs[a][i + 1];
      const Vec3 from = surface.Points[size_t(u)], along = surface.Points[size_t(v)] - from;
      const double length2 = along.squaredNorm();
      for (int at = u; at != v;)
      {
        const double reached = (surface.Points[size_t(at)] - from).dot(along) / length2;
        int next = -1;
        double nearest = 2;
        for (int w : neighbors[at])
        {
          const Vec3 d = surface.Points[size_t(w)] - from;
          const double t = w == v ? 1 : d.dot(along) / length2;
          if (t > reached && t < nearest && (w == v || (d - t * along).squaredNorm() < OnEdge * OnEdge * length2))
          {
            next = w;
            nearest = t;
          }
        }
        if (next < 0)
          throw InputError("feature arc " + std::to_string(a) + ": its edge from vertex " + std::to_string(u) + " to " +
            std::to_string(v) + " is not along the surface's edges, so the surface patches beside it are not known");
        paths[a].push_back({ at, next });
        at = next;
      }
    }
  return paths;
}

// The third vertex of triangle t, across edge (a, b).
int Opposite(const SurfaceMesh& surface, int t, int a, int b)
{
  for (int v : surface.Triangles[size_t(t)])
    if (v != a && v != b)
      return v;
  return -1;
}
}

// The triangles left and right of the surface edge u -> v (the left one has u -> v in its order);
// -1 -1 unless the edge has exactly two.
std::array<int, 2> SidesOf(const SurfaceMesh& surface, const std::map<Edge, std::vector<int>>& edgeFaces, int u, int v)
{
  const auto it = edgeFaces.find(KeyOf(u, v));
  if (it == edgeFaces.end() || it->second.size() != 2)
    return { -1, -1 };
  std::array<int, 2> sides{ it->second[0], it->second[1] };
  const auto& tri = surface.Triangles[size_t(sides[0])];
  bool forward = false;
  for (int k = 0; k < 3; ++k)
    forward |= tri[k] == u && tri[(k + 1) % 3] == v;
  if (!forward)
    std::swap(sides[0], sides[1]);
  return sides;
}

// Patches as flood fill finds them, renumbered by where they first touch the arcs (left, then
// right of each arc's first edge, arcs in ID order), then those beside no arc by their smallest
// vertex: numbers that do not depend on the triangles' order or on points TetGen added.
std::vector<int> SurfacePatches(const SurfaceMesh& surface, const FeatureGraph& features)
{
  const auto edgeFaces = TrianglesOfEdges(surface);
  const std::vector<std::vector<Edge>> paths = ArcPaths(surface, features);
  std::set<Edge> arcEdges;
  for (const auto& path : paths)
    for (const Edge& e : path)
      arcEdges.insert(KeyOf(e.first, e.second));
  std::vector<int> patch(surface.Triangles.size(), -1);
  int patches = 0;
  for (size_t seed = 0; seed < surface.Triangles.size(); ++seed)
  {
    if (patch[seed] >= 0)
      continue;
    std::vector<int> front{ int(seed) };
    patch[seed] = patches;
    while (!front.empty())
    {
      const int t = front.back();
      front.pop_back();
      const auto& tri = surface.Triangles[size_t(t)];
      for (int k = 0; k < 3; ++k)
      {
        const Edge e = KeyOf(tri[k], tri[(k + 1) % 3]);
        if (arcEdges.count(e))
          continue;
        for (int n : edgeFaces.at(e))
          if (patch[size_t(n)] < 0)
          {
            patch[size_t(n)] = patches;
            front.push_back(n);
          }
      }
    }
    ++patches;
  }
  using Key = std::pair<long long, long long>; // (first arc side, smallest vertex)
  std::vector<Key> keys(size_t(patches), { std::numeric_limits<long long>::max(), std::numeric_limits<long long>::max() });
  for (size_t a = 0; a < paths.size(); ++a)
    if (!paths[a].empty())
    {
      const auto sides = SidesOf(surface, edgeFaces, paths[a][0].first, paths[a][0].second);
      for (int s = 0; s < 2; ++s)
        if (sides[size_t(s)] >= 0)
        {
          Key& key = keys[size_t(patch[size_t(sides[size_t(s)])])];
          key.first = std::min(key.first, static_cast<long long>(2 * a + size_t(s)));
        }
    }
  for (size_t t = 0; t < surface.Triangles.size(); ++t)
    for (int v : surface.Triangles[t])
      keys[size_t(patch[t])].second = std::min(keys[size_t(patch[t])].second, static_cast<long long>(v));
  std::vector<int> order(static_cast<size_t>(patches));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return keys[size_t(a)] < keys[size_t(b)]; });
  std::vector<int> renumbered(static_cast<size_t>(patches));
  for (int i = 0; i < patches; ++i)
    renumbered[size_t(order[size_t(i)])] = i;
  for (int& p : patch)
    p = renumbered[size_t(p)];
  return patch;
}

FeatureSummary SummarizeFeatures(const SurfaceMesh& surface, const FeatureGraph& features)
{
  FeatureSummary summary;
  summary.TrianglePatch = SurfacePatches(surface, features);
  for (int p : summary.TrianglePatch)
    summary.Patches = std::max(summary.Patches, p + 1);
  const auto edgeFaces = TrianglesOfEdges(surface);
  summary.Nodes.resize(features.Nodes.size());
  for (size_t n = 0; n < features.Nodes.size(); ++n)
  {
    summary.Nodes[n].Vertex = features.Nodes[n];
    summary.Nodes[n].Position = surface.Points[size_t(features.Nodes[n])];
  }
  for (size_t a = 0; a < features.Arcs.size(); ++a)
  {
    const auto& arc = features.Arcs[a];
    FeatureSummary::Arc out;
    out.Start = surface.Points[size_t(arc.front())];
    out.End = surface.Points[size_t(arc.back())];
    if (!features.IsClosedLoop(a))
      out.Nodes = { features.NodeOfVertex(arc.front()), features.NodeOfVertex(arc.back()) };
    for (int n : out.Nodes)
      if (n >= 0)
        summary.Nodes[size_t(n)].Arcs.push_back(int(a));
    out.MinCreaseDegrees = std::numeric_limits<double>::infinity();
    out.MaxCreaseDegrees = -std::numeric_limits<double>::infinity();
    double weighted = 0;
    for (size_t i = 0; i + 1 < arc.size(); ++i)
    {
      const int u = arc[i], v = arc[i + 1];
      const double length = (surface.Points[size_t(v)] - surface.Points[size_t(u)]).norm();
      out.Length += length;
      ++out.Edges;
      const auto [left, right] = SidesOf(surface, edgeFaces, u, v);
      if (left < 0)
        continue;
      const Vec3 n0 = NormalOf(surface, left), n1 = NormalOf(surface, right);
      double angle = std::atan2(n0.cross(n1).norm(), n0.dot(n1)) * 180 / M_PI;
      // Concave where the right triangle's far vertex lies outside (above) the left one's plane.
      const int far = Opposite(surface, right, u, v);
      if (far >= 0 && n0.dot(surface.Points[size_t(far)] - surface.Points[size_t(u)]) > 0)
        angle = -angle;
      out.MinCreaseDegrees = std::min(out.MinCreaseDegrees, angle);
      out.MaxCreaseDegrees = std::max(out.MaxCreaseDegrees, angle);
      weighted += angle * length;
      if (i == 0)
        out.Patches = { summary.TrianglePatch[size_t(left)], summary.TrianglePatch[size_t(right)] };
    }
    if (out.Length > 0)
      out.MeanCreaseDegrees = weighted / out.Length;
    if (!(out.MinCreaseDegrees <= out.MaxCreaseDegrees))
      out.MinCreaseDegrees = out.MaxCreaseDegrees = 0;
    summary.Arcs.push_back(out);
  }
  return summary;
}

std::string DescribeFeatures(const FeatureSummary& summary)
{
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(4);
  text << summary.Nodes.size() << " feature nodes, " << summary.Arcs.size() << " feature arcs, " << summary.Patches
       << " surface patches\n";
  text << "node  surface vertex  position                          arcs\n";
  for (size_t n = 0; n < summary.Nodes.size(); ++n)
  {
    const auto& node = summary.Nodes[n];
    text << std::setw(4) << n << "  " << std::setw(14) << node.Vertex << "  (" << std::setw(8) << node.Position[0] << ", "
         << std::setw(8) << node.Position[1] << ", " << std::setw(8) << node.Position[2] << ")  ";
    for (size_t i = 0; i < node.Arcs.size(); ++i)
      text << (i ? " " : "") << node.Arcs[i];
    text << "\n";
  }
  text << "arc  nodes      length  edges  crease angle min / mean / max [deg]  patches\n";
  text.precision(1);
  for (size_t a = 0; a < summary.Arcs.size(); ++a)
  {
    const auto& arc = summary.Arcs[a];
    std::ostringstream nodes;
    if (arc.Nodes[0] < 0 && arc.Nodes[1] < 0)
      nodes << "loop";
    else
      nodes << arc.Nodes[0] << "-" << arc.Nodes[1];
    text << std::setw(3) << a << "  " << std::left << std::setw(9) << nodes.str() << std::right << std::setprecision(4)
         << std::setw(7) << arc.Length << "  " << std::setw(5) << arc.Edges << "  " << std::setprecision(1) << std::setw(7)
         << arc.MinCreaseDegrees << " / " << std::setw(6) << arc.MeanCreaseDegrees << " / " << std::setw(6)
         << arc.MaxCreaseDegrees << "            " << arc.Patches[0] << " | " << arc.Patches[1] << "\n";
  }
  return text.str();
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/FeatureGraph.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace dsm
{
int FeatureGraph::NodeOfVertex(int vertex) const
{
  const auto it = std::lower_bound(Nodes.begin(), Nodes.end(), vertex);
  return it != Nodes.end() && *it == vertex ? static_cast<int>(it - Nodes.begin()) : -1;
}

FeatureGraph ExtractFeatureGraph(const SurfaceMesh& surface, double featureAngleDegrees,
  const FeatureGraphEdits& edits)
{
  const int nv = static_cast<int>(surface.Points.size());
  auto requireVertex = [&](int v, const char* what) {
    if (v < 0 || v >= nv)
    {
      throw InputError(std::string("feature graph edit: ") + what + " " + std::to_string(v) +
        " is not a surface vertex (0.." + std::to_string(nv - 1) + ")");
    }
  };
  using Edge = std::pair<int, int>;
  auto key = [](int a, int b) { return Edge{ std::min(a, b), std::max(a, b) }; };

  std::map<Edge, std::vector<int>> edgeFaces;
  std::vector<Vec3> normals(surface.Triangles.size());
  for (size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    const auto& tri = surface.Triangles[t];
    const Vec3& a = surface.Points[tri[0]];
    normals[t] = (surface.Points[tri[1]] - a).cross(surface.Points[tri[2]] - a).normalized();
    for (int k = 0; k < 3; ++k)
      edgeFaces[key(tri[k], tri[(k + 1) % 3])].push_back(static_cast<int>(t));
  }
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

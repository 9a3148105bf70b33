// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/RegionWidth.h"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace dsm
{
namespace
{
std::vector<std::array<int, 2>> EdgesOf(const TetMesh& mesh)
{
  std::vector<std::array<int, 2>> edges;
  edges.reserve(6 * mesh.Tets.size());
  for (const auto& t : mesh.Tets)
    for (const auto& e : TetEdges)
      edges.push_back({ std::min(t[e[0]], t[e[1]]), std::max(t[e[0]], t[e[1]]) });
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Where on the edge a -> b the sheet's sign changes, as a fraction from a; -1 if it does not.
double Crossing(double a, double b)
{
  if (SignOf(a) == SignOf(b))
    return -1;
  return a == b ? 0.5 : std::clamp(a / (a - b), 0.0, 1.0);
}
}

std::vector<RegionWidth> MeasureRegionWidths(const TetMesh& mesh, const SheetValues& values,
  const std::vector<ElementCode>& code)
{
  const size_t n = mesh.Points.size();
  // Each point's distance to its nearest wall and to the nearest other wall, along the edges
  // inside its region: Dijkstra from every wall at once, each point settled for two walls.
  struct Item
  {
    double Distance;
    int Point, Wall;
    bool operator>(const Item& o) const { return Distance > o.Distance; }
  };
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<std::vector<std::pair<int, double>>> inside(n); // same-code neighbors, edge lengths
  for (const auto& [a, b] : EdgesOf(mesh))
  {
    const double length = (mesh.Points[size_t(a)] - mesh.Points[size_t(b)]).norm();
    if (code[size_t(a)] == code[size_t(b)])
    {
      inside[size_t(a)].push_back({ b, length });
      inside[size_t(b)].push_back({ a, length });
      continue;
    }
    for (size_t s = 0; s < values.size(); ++s)
      if (const double t = Crossing(values[s][size_t(a)], values[s][size_t(b)]); t >= 0)
      {
        queue.push({ t * length, a, int(s) });
        queue.push({ (1 - t) * length, b, int(s) });
      }
  }
  for (const auto& tri : mesh.BoundaryTriangles)
    for (int p : tri)
      queue.push({ 0, p, -1 });
  std::vector<std::array<std::pair<double, int>, 2>> nearest(n, { { { -1, -2 }, { -1, -2 } } });
  std::vector<int> settled(n, 0);
  while (!queue.empty())
  {
    const Item item = queue.top();
    queue.pop();
    int& count = settled[size_t(item.Point)];
    if (count == 2 || (count == 1 && nearest[size_t(item.Point)][0].second == item.Wall))
      continue;
    nearest[size_t(item.Point)][size_t(count++)] = { item.Distance, item.Wall };
    for (const auto& [q, length] : inside[size_t(item.Point)])
      if (settled[size_t(q)] < 2)
        queue.push({ item.Distance + length, q, item.Wall });
  }
  // Per region, the point where the two nearest walls are farthest apart.
  std::map<ElementCode, std::pair<double, int>> widest;
  for (size_t p = 0; p < n; ++p)
  {
    if (settled[p] == 0)
      continue;
    const double width = settled[p] == 2 ? nearest[p][0].first + nearest[p][1].first : 2 * nearest[p][0].first;
    auto [it, added] = widest.emplace(code[p], std::pair<double, int>{ width, int(p) });
    if (!added && width > it->second.first)
      it->second = { width, int(p) };
  }
  std::vector<RegionWidth> widths;
  for (const auto& [c, w] : widest)
  {
    const auto& two = nearest[size_t(w.second)];
    std::vector<int> walls{ two[0].second };
    if (settled[size_t(w.second)] == 2)
      walls.push_back(two[1].second);
    std::sort(walls.begin(), walls.end());
    widths.push_back({ c, w.first, mesh.Points[size_t(w.second)], walls });
  }
  return widths;
}

std::vector<std::vector<double>> DistancesToSheets(const TetMesh& mesh, const SheetValues& values, const std::vector<int>& points)
{
  std::map<int, size_t> index; // point -> its row
  for (size_t i = 0; i < points.size(); ++i)
    index.emplace(points[i], i);
  std::vector<std::set<int>> neighbors(points.size());
  for (const auto& t : mesh.Tets) // one pass for all the points
    for (int v : t)
      if (const auto it = index.find(v); it != index.end())
        neighbors[it->second].insert(t.begin(), t.end());
  std::vector<std::vector<double>> nearest(points.size(), std::vector<double>(values.size(), std::numeric_limits<double>::infinity()));
  for (size_t i = 0; i < points.size(); ++i)
    for (int q : neighbors[i])
    {
      if (q == points[i])
        continue;
      const double length = (mesh.Points[size_t(points[i])] - mesh.Points[size_t(q)]).norm();
      for (size_t s = 0; s < values.size(); ++s)
        if (const double t = Crossing(values[s][size_t(points[i])], values[s][size_t(q)]); t >= 0)
          nearest[i][s] = std::min(nearest[i][s], t * length);
    }
  return nearest;
}
}

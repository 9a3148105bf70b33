// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/CellRefinement.h"

#include "dsm/TetGen.h"
#include "dsm/Tetrahedralize.h"

#include <map>
#include <set>
#include <sstream>

namespace dsm
{
namespace
{
using Edge = std::array<int, 2>;

Edge Sorted(int a, int b)
{
  return { std::min(a, b), std::max(a, b) };
}

// Of `candidates`, those on the cell's boundary: an edge of a triangle that only one tet uses.
// Around an edge each of its triangles is a third point, which an inner triangle has twice.
std::set<Edge> OnTheBoundary(const std::set<Edge>& candidates, const std::vector<std::array<int, 4>>& tets)
{
  std::map<Edge, std::vector<int>> thirdPoints;
  for (const Edge& e : candidates)
    thirdPoints[e];
  for (const auto& t : tets)
    for (const auto& e : TetEdges)
    {
      const auto found = thirdPoints.find(Sorted(t[e[0]], t[e[1]]));
      if (found == thirdPoints.end())
        continue;
      for (int k = 0; k < 4; ++k)
        if (k != e[0] && k != e[1])
          found->second.push_back(t[k]);
    }
  std::set<Edge> boundary;
  for (auto& [edge, points] : thirdPoints)
  {
    std::sort(points.begin(), points.end());
    for (size_t i = 0; i < points.size(); ++i)
      if ((i == 0 || points[i - 1] != points[i]) && (i + 1 == points.size() || points[i + 1] != points[i]))
      {
        boundary.insert(edge);
        break;
      }
  }
  return boundary;
}

// Splits each edge at its middle; every tet around it becomes two (a by m in one, b by m in the
// other), every other edge of those tets stays an edge, so the edges to split are still there
// when their turn comes. The new points are appended in the order of `edges`.
void SplitEdgesAtMidpoints(std::vector<Vec3>& xyz, std::vector<std::array<int, 4>>& tets, const std::set<Edge>& edges)
{
  std::vector<std::vector<int>> tetsOf(xyz.size());
  for (size_t t = 0; t < tets.size(); ++t)
    for (int p : tets[t])
      tetsOf[p].push_back(int(t));
  for (const auto& [a, b] : edges)
  {
    std::vector<int> around;
    for (int t : tetsOf[a])
      if (std::find(tets[t].begin(), tets[t].end(), b) != tets[t].end())
        around.push_back(t);
    const int m = int(xyz.size());
    xyz.push_back(0.5 * (xyz[a] + xyz[b]));
    tetsOf.emplace_back();
    for (int t : around)
    {
      std::array<int, 4> other = tets[t];
      std::replace(tets[t].begin(), tets[t].end(), a, m); // keeps b
      std::replace(other.begin(), other.end(), b, m);     // keeps a
      const int added = int(tets.size());
      tets.push_back(other);
      tetsOf[a].erase(std::find(tetsOf[a].begin(), tetsOf[a].end(), t));
      tetsOf[m].push_back(t);
      for (int p : other)
        tetsOf[p].push_back(added);
    }
  }
}
}

int SplitInteriorEdgesBetweenBoundaryPoints(std::vector<Vec3>& xyz, std::vector<char>& onBoundary,
  std::vector<std::array<int, 4>>& tets, const std::vector<char>& where)
{
  std::set<Edge> split;
  for (size_t i = 0; i < tets.size(); ++i)
    for (const auto& e : TetEdges)
    {
      if (!where.empty() && !where[i])
        break;
      const auto& t = tets[i];
      const Edge edge = Sorted(t[e[0]], t[e[1]]);
      if (onBoundary[edge[0]] && onBoundary[edge[1]])
        split.insert(edge);
    }
  for (const Edge& edge : OnTheBoundary(split, tets))
    split.erase(edge);
  const int before = int(xyz.size());
  SplitEdgesAtMidpoints(xyz, tets, split);
  onBoundary.resize(xyz.size(), 0);
  return int(xyz.size()) - before;
}

namespace
{
using Triangle = std::array<int, 3>;

// The faces that one tet uses, outward (OrientAndFindBoundary).
std::vector<Triangle> BoundaryTrianglesOf(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets)
{
  TetMesh mesh{ points, tets, {}, 0 };
  OrientAndFindBoundary(mesh);
  return std::move(mesh.BoundaryTriangles);
}

std::set<Triangle> SortedTriangles(const std::vector<Triangle>& triangles)
{
  std::set<Triangle> sorted;
  for (const Triangle& t : triangles)
    sorted.insert(SortedFace(t));
  return sorted;
}
}

RemeshedCell RemeshCellInterior(const std::vector<Vec3>& xyz, const std::vector<std::array<int, 4>>& tets,
  double minimumDihedralDegrees)
{
  const std::vector<Triangle> boundary = BoundaryTrianglesOf(xyz, tets);
  RemeshedCell cell;
  std::vector<int> newIndex(xyz.size(), -1);
  TetGenInput in;
  for (const Triangle& t : boundary)
  {
    std::vector<int> facet;
    for (int p : t)
    {
      if (newIndex[p] < 0)
      {
        newIndex[p] = int(cell.Kept.size());
        cell.Kept.push_back(p);
        in.Points.push_back(xyz[p]);
      }
      facet.push_back(newIndex[p]);
    }
    in.Facets.push_back(facet);
  }
  // The radius-edge bound is left out (1e3): it would add points all over the cell.
  std::ostringstream switches;
  switches << "pYzQq1000/" << minimumDihedralDegrees;
  const double limit = std::max(10.0, 2e-3 * double(in.Points.size()));
  TetGenOutput out = RunTetGen(in, switches.str(), "remeshing a dual cell", limit);
  std::vector<Triangle> kept;
  for (const Triangle& t : boundary)
    kept.push_back({ newIndex[t[0]], newIndex[t[1]], newIndex[t[2]] });
  if (SortedTriangles(BoundaryTrianglesOf(out.Points, out.Tets)) != SortedTriangles(kept))
    throw InputError("remeshing a dual cell (TetGen) changed its boundary triangles");
  cell.XYZ = std::move(out.Points);
  cell.Tets = std::move(out.Tets);
  return cell;
}

int RefineDomainAround(TetMesh& mesh, const std::vector<Vec3>& where, double reach)
{
  std::set<Edge> boundary;
  for (const auto& tri : mesh.BoundaryTriangles)
    for (int k = 0; k < 3; ++k)
      boundary.insert(Sorted(tri[k], tri[(k + 1) % 3]));
  std::set<Edge> split;
  const double reach2 = reach * reach;
  for (const auto& t : mesh.Tets)
  {
    const Vec3 centroid = (mesh.Points[t[0]] + mesh.Points[t[1]] + mesh.Points[t[2]] + mesh.Points[t[3]]) / 4;
    if (std::none_of(where.begin(), where.end(), [&](const Vec3& w) { return (w - centroid).squaredNorm() <= reach2; }))
      continue;
    for (const auto& e : TetEdges)
      if (const Edge edge = Sorted(t[e[0]], t[e[1]]); !boundary.count(edge))
        split.insert(edge);
  }
  const int before = int(mesh.Points.size());
  SplitEdgesAtMidpoints(mesh.Points, mesh.Tets, split);
  return int(mesh.Points.size()) - before;
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/ReferencePolyhedron.h"

#include <map>
#include <set>

namespace dsm
{
PolyhedronAdjacency Adjacency(const ReferencePolyhedron& polyhedron)
{
  PolyhedronAdjacency adjacency;
  adjacency.Neighbors.resize(polyhedron.Corners.size());
  for (size_t f = 0; f < polyhedron.Faces.size(); ++f)
  {
    const auto& face = polyhedron.Faces[f];
    for (size_t k = 0; k < face.size(); ++k)
    {
      const int a = face[k], b = face[(k + 1) % face.size()];
      adjacency.Neighbors[a].insert(b);
      adjacency.Neighbors[b].insert(a);
      adjacency.FacesOfEdge[{ std::min(a, b), std::max(a, b) }].push_back(int(f));
    }
  }
  return adjacency;
}

ReferencePolyhedron RelaxReferencePolyhedron(const std::vector<std::vector<int>>& faces,
  const std::vector<Vec3>& initial, int iterations)
{
  const size_t n = initial.size();
  std::map<std::pair<int, int>, int> directed;
  std::vector<std::set<int>> neighbors(n);
  for (const auto& f : faces)
    for (size_t k = 0; k < f.size(); ++k)
    {
      const int a = f[k], b = f[(k + 1) % f.size()];
      if (++directed[{ a, b }] > 1)
        throw InputError("reference polyhedron: edge (" + std::to_string(a) + ", " + std::to_string(b) +
          ") is used twice in one direction (faces not consistently oriented)");
      neighbors[a].insert(b);
      neighbors[b].insert(a);
    }
  for (const auto& [e, count] : directed)
    if (!directed.count({ e.second, e.first }))
      throw InputError("reference polyhedron: edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) +
        ") has one face only (the dual cell is not closed)");
  for (size_t v = 0; v < n; ++v)
    if (neighbors[v].size() != 3)
      throw InputError("reference polyhedron: corner " + std::to_string(v) + " has degree " +
        std::to_string(neighbors[v].size()) + ", not 3 (four or more sheets meet there)");

  ReferencePolyhedron p;
  p.Faces = faces;
  p.Corners = initial;
  auto normalize = [&] {
    Vec3 c = Vec3::Zero();
    for (const Vec3& x : p.Corners)
      c += x / double(n);
    double length = 0;
    int edges = 0;
    for (size_t v = 0; v < n; ++v)
      for (int w : neighbors[v])
      {
        length += (p.Corners[v] - p.Corners[w]).norm();
        ++edges;
      }
    length /= edges;
    for (Vec3& x : p.Corners)
      x = (x - c) / length;
  };
  normalize();
  // Each corner moves to the mean of its neighbours plus unit vectors toward it: the fixed
  // point has unit edges; recentring and rescaling keep the iteration from drifting.
  for (int it = 0; it < iterations; ++it)
  {
    std::vector<Vec3> next(n);
    for (size_t v = 0; v < n; ++v)
    {
      Vec3 sum = Vec3::Zero();
      for (int w : neighbors[v])
      {
        Vec3 d = p.Corners[v] - p.Corners[w];
        if (d.norm() == 0)
          d = Vec3(1e-3 * (v + 1), 0, 0);
        sum += p.Corners[w] + d.normalized();
      }
      next[v] = 0.5 * (p.Corners[v] + sum / double(neighbors[v].size()));
    }
    p.Corners = next;
    normalize();
  }
  for (const auto& f : faces)
  {
    Vec3 c = Vec3::Zero();
    for (int v : f)
      c += p.Corners[v] / double(f.size());
    p.FaceCentroids.push_back(c);
    if (f.size() >= 3 && f.size() <= 5)
      ++p.Signature[f.size() - 3];
    else
      ++p.OtherFaces;
  }
  return p;
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/SurfaceCheck.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

namespace dsm
{
const char* ToString(SurfaceDefectType type)
{
  switch (type)
  {
    case SurfaceDefectType::Empty: return "empty surface";
    case SurfaceDefectType::InvalidIndex: return "invalid vertex index";
    case SurfaceDefectType::DegenerateTriangle: return "degenerate triangle";
    case SurfaceDefectType::OpenBoundaryEdge: return "open surface (boundary edge)";
    case SurfaceDefectType::NonManifoldEdge: return "non-manifold edge";
    case SurfaceDefectType::NonManifoldVertex: return "non-manifold vertex";
    case SurfaceDefectType::InconsistentOrientation: return "inconsistently oriented triangles";
    case SurfaceDefectType::SelfIntersection: return "self-intersecting triangles";
  }
  return "unknown defect";
}

namespace
{
std::string JoinIds(const std::vector<int>& ids)
{
  std::ostringstream s;
  for (size_t i = 0; i < ids.size(); ++i)
  {
    s << (i ? ", " : "") << ids[i];
  }
  return s.str();
}

int FindRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void FindSelfIntersections(const SurfaceMesh& mesh, SurfaceCheckReport& report)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  Mesh cgalMesh;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(mesh.Points.size());
  for (const Vec3& p : mesh.Points)
  {
    vertices.push_back(cgalMesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  }
  std::vector<int> faceToTriangle;
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    if (cgalMesh.add_face(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]) != Mesh::null_face())
    {
      faceToTriangle.push_back(static_cast<int>(t));
    }
  }
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(cgalMesh, std::back_inserter(pairs));
  for (const auto& [a, b] : pairs)
  {
    SurfaceDefect d{ SurfaceDefectType::SelfIntersection, { faceToTriangle[a], faceToTriangle[b] }, {} };
    const auto& ta = mesh.Triangles[d.Triangles[0]];
    d.Location = (mesh.Points[ta[0]] + mesh.Points[ta[1]] + mesh.Points[ta[2]]) / 3.0;
    report.Defects.push_back(std::move(d));
  }
}
}

std::string SurfaceDefect::Describe() const
{
  std::ostringstream s;
  s << ToString(Type);
  if (!Triangles.empty())
  {
    s << ", triangles [" << JoinIds(Triangles) << "]";
  }
  if (!Vertices.empty())
  {
    s << ", vertices [" << JoinIds(Vertices) << "]";
  }
  s << " at (" << Location[0] << ", " << Location[1] << ", " << Location[2] << ")";
  return s.str();
}

std::string SurfaceCheckReport::Describe(size_t maxDefects) const
{
  std::ostringstream s;
  s << Defects.size() << " defect(s)";
  for (size_t i = 0; i < Defects.size() && i < maxDefects; ++i)
  {
    s << "\n  " << Defects[i].Describe();
  }
  if (Defects.size() > maxDefects)
  {
    s << "\n  ... and " << Defects.size() - maxDefects << " more";
  }
  return s.str();
}

SurfaceCheckReport CheckSurface(const SurfaceMesh& mesh)
{
  SurfaceCheckReport report;
  const int nv = static_cast<int>(mesh.Points.size());
  if (mesh.Triangles.empty() || nv == 0)
  {
    report.Defects.push_back({ SurfaceDefectType::Empty, {}, {} });
    return report;
  }
  const Vec3 lo = [&] { Vec3 m = mesh.Points[0]; for (auto& p : mesh.Points) m = m.cwiseMin(p); return m; }();
  const Vec3 hi = [&] { Vec3 m = mesh.Points[0]; for (auto& p : mesh.Points) m = m.cwiseMax(p); return m; }();
  // Relative to the model's size (|cross|^2 scales as length^4): at unit size, as before.
  const double areaTolerance = std::pow(1e-7 * (hi - lo).squaredNorm(), 2);

  // Directed edges: an oriented closed 2-manifold uses each undirected edge exactly twice,
  // once in each direction.
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces; // key (min, max)
  for (int t = 0; t < static_cast<int>(mesh.Triangles.size()); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    if (std::any_of(tri.begin(), tri.end(), [&](int v) { return v < 0 || v >= nv; }))
    {
      report.Defects.push_back({ SurfaceDefectType::InvalidIndex, { t }, {} });
      continue;
    }
    const Vec3& a = mesh.Points[tri[0]];
    const Vec3 centroid = (a + mesh.Points[tri[1]] + mesh.Points[tri[2]]) / 3.0;
    const double area2 = (mesh.Points[tri[1]] - a).cross(mesh.Points[tri[2]] - a).squaredNorm();
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || area2 <= areaTolerance)
    {
      report.Defects.push_back({ SurfaceDefectType::DegenerateTriangle, { t }, { tri[0], tri[1], tri[2] }, centroid });
      continue;
    }
    report.SignedVolume += a.dot(mesh.Points[tri[1]].cross(mesh.Points[tri[2]])) / 6.0;
    for (int k = 0; k < 3; ++k)
    {
      const int u = tri[k], v = tri[(k + 1) % 3];
      edgeFaces[{ std::min(u, v), std::max(u, v) }].push_back(t);
    }
  }
  auto directedUse = [&](int t, int u, int v) {
    const auto& tri = mesh.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      if (tri[k] == u && tri[(k + 1) % 3] == v)
      {
        return 1;
      }
    }
    return -1;
  };
  std::vector<int> parent(mesh.Triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [edge, faces] : edgeFaces)
  {
    const Vec3 mid = 0.5 * (mesh.Points[edge.first] + mesh.Points[edge.second]);
    const std::vector<int> ends{ edge.first, edge.second };
    if (faces.size() == 1)
    {
      report.Defects.push_back({ SurfaceDefectType::OpenBoundaryEdge, faces, ends, mid });
    }
    else if (faces.size() > 2)
    {
      report.Defects.push_back({ SurfaceDefectType::NonManifoldEdge, faces, ends, mid });
    }
    else
    {
      if (directedUse(faces[0], edge.first, edge.second) == directedUse(faces[1], edge.first, edge.second))
      {
        report.Defects.push_back({ SurfaceDefectType::InconsistentOrientation, faces, ends, mid });
      }
      parent[FindRoot(parent, faces[0])] = FindRoot(parent, faces[1]);
    }
  }
  // A manifold vertex has one fan of triangles around it; two fans touching at the vertex
  // (e.g. two cubes sharing a corner) pass the edge test but are not a 2-manifold.
  {
    std::vector<std::vector<int>> vertexFaces(nv);
    for (int t = 0; t < static_cast<int>(mesh.Triangles.size()); ++t)
    {
      for (int v : mesh.Triangles[t])
      {
        if (v >= 0 && v < nv)
        {
          vertexFaces[v].push_back(t);
        }
      }
    }
    for (int v = 0; v < nv; ++v)
    {
      const auto& faces = vertexFaces[v];
      if (faces.size() < 2)
      {
        continue;
      }
      // Union the triangles of the fan that share an edge through v.
      std::map<int, int> fanParent;
      for (int t : faces) fanParent[t] = t;
      auto root = [&](int t) { while (fanParent[t] != t) t = fanParent[t]; return t; };
      std::map<int, int> otherToFace;
      for (int t : faces)
      {
        for (int w : mesh.Triangles[t])
        {
          if (w == v) continue;
          auto [it, inserted] = otherToFace.emplace(w, t);
          if (!inserted) fanParent[root(t)] = root(it->second);
        }
      }
      int fans = 0;
      for (int t : faces) fans += root(t) == t ? 1 : 0;
      if (fans > 1)
      {
        report.Defects.push_back({ SurfaceDefectType::NonManifoldVertex, faces, { v }, mesh.Points[v] });
      }
    }
  }
  for (int t = 0; t < static_cast<int>(parent.size()); ++t)
  {
    report.Components += FindRoot(parent, t) == t ? 1 : 0;
  }
  if (report.Ok())
  {
    FindSelfIntersections(mesh, report);
  }
  return report;
}

void RequireValidSurface(SurfaceMesh& mesh, const std::string& name)
{
  const SurfaceCheckReport report = CheckSurface(mesh);
  if (!report.Ok())
  {
    throw InputError(name + ": the surface does not bound a volume: " + report.Describe());
  }
  if (report.SignedVolume < 0)
  {
    for (auto& t : mesh.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
}
}

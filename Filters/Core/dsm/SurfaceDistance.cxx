// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/SurfaceDistance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dsm
{
struct SurfaceDistance::Tree
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  // Distances over the triangles as a soup: a non-manifold surface (a broken hex boundary the
  // validator measures) would lose faces in a Surface_mesh. The mesh is only for inside tests.
  using Triangles = std::vector<Kernel::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
  using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Mesh Surface;
  Triangles Soup;
  AabbTree Aabb;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> Side;
};

SurfaceDistance::SurfaceDistance(const SurfaceMesh& surface, Queries queries)
  : Tree_(std::make_unique<Tree>())
{
  auto point = [&](int v) { return Tree::Kernel::Point_3(surface.Points[v][0], surface.Points[v][1], surface.Points[v][2]); };
  for (const auto& t : surface.Triangles)
    Tree_->Soup.emplace_back(point(t[0]), point(t[1]), point(t[2]));
  Tree_->Aabb.insert(Tree_->Soup.begin(), Tree_->Soup.end());
  Tree_->Aabb.accelerate_distance_queries();
  if (queries == Queries::DistanceAndInside)
  {
    std::vector<Tree::Mesh::Vertex_index> vertices;
    for (size_t v = 0; v < surface.Points.size(); ++v)
      vertices.push_back(Tree_->Surface.add_vertex(point(int(v))));
    for (const auto& t : surface.Triangles)
      Tree_->Surface.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    Tree_->Side = std::make_unique<CGAL::Side_of_triangle_mesh<Tree::Mesh, Tree::Kernel>>(Tree_->Surface);
  }
  // CGAL builds its trees on the first query; do it here so that queries are thread-safe.
  if (!surface.Points.empty())
  {
    Distance(surface.Points[0]);
    if (Tree_->Side)
      Inside(surface.Points[0]);
  }
}

SurfaceDistance::~SurfaceDistance() = default;

double SurfaceDistance::Distance(const Vec3& p) const
{
  return std::sqrt(Tree_->Aabb.squared_distance(Tree::Kernel::Point_3(p[0], p[1], p[2])));
}

Vec3 SurfaceDistance::Closest(const Vec3& p) const
{
  const auto c = Tree_->Aabb.closest_point(Tree::Kernel::Point_3(p[0], p[1], p[2]));
  return { c.x(), c.y(), c.z() };
}

int SurfaceDistance::ClosestTriangle(const Vec3& p) const
{
  const auto hit = Tree_->Aabb.closest_point_and_primitive(Tree::Kernel::Point_3(p[0], p[1], p[2]));
  return int(hit.second - Tree_->Soup.cbegin());
}

Vec3 SurfaceDistance::Normal(const Vec3& p) const
{
  const auto hit = Tree_->Aabb.closest_point_and_primitive(Tree::Kernel::Point_3(p[0], p[1], p[2]));
  const auto n = hit.second->supporting_plane().orthogonal_vector();
  const Vec3 normal(n.x(), n.y(), n.z());
  return normal.norm() > 0 ? Vec3(normal.normalized()) : normal;
}

bool SurfaceDistance::Inside(const Vec3& p) const
{
  if (!Tree_->Side)
    throw std::logic_error("SurfaceDistance::Inside without Queries::DistanceAndInside");
  return (*Tree_->Side)(Tree::Kernel::Point_3(p[0], p[1], p[2])) != CGAL::ON_UNBOUNDED_SIDE;
}

double SurfaceDistance::RayDistance(const Vec3& origin, const Vec3& direction, int skip) const
{
  using K = Tree::Kernel;
  const K::Point_3 from(origin[0], origin[1], origin[2]);
  const K::Ray_3 ray(from, K::Vector_3(direction[0], direction[1], direction[2]));
  const auto first = Tree_->Soup.cbegin();
  const auto hit = Tree_->Aabb.first_intersection(ray, [&](Tree::Triangles::const_iterator t) { return t - first == skip; });
  if (!hit)
    return std::numeric_limits<double>::infinity();
  if (const K::Point_3* at = boost::get<K::Point_3>(&hit->first))
    return std::sqrt(CGAL::squared_distance(from, *at));
  if (const K::Segment_3* along = boost::get<K::Segment_3>(&hit->first)) // the ray in a triangle's plane
    return std::sqrt(std::min(CGAL::squared_distance(from, along->source()), CGAL::squared_distance(from, along->target())));
  return std::numeric_limits<double>::infinity();
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/OrientationField.h"

#include <Eigen/Geometry>

#include <set>

namespace dsm
{
namespace
{
// The pair of representatives of two 4-RoSy crosses that are closest (Instant Meshes'
// extrinsic compatibility for the 4-fold symmetry).
std::pair<Vec3, Vec3> Compatible(const Vec3& q0, const Vec3& n0, const Vec3& q1, const Vec3& n1)
{
  const Vec3 a[2] = { q0, n0.cross(q0) };
  const Vec3 b[2] = { q1, n1.cross(q1) };
  double best = -1;
  std::pair<Vec3, Vec3> result{ q0, q1 };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
    {
      const double d = a[i].dot(b[j]);
      if (std::abs(d) > best)
      {
        best = std::abs(d);
        result = { a[i], d < 0 ? Vec3(-b[j]) : b[j] };
      }
    }
  return result;
}

Vec3 AnyTangent(const Vec3& n)
{
  const Vec3 axis = std::abs(n[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (axis - n * n.dot(axis)).normalized();
}
}

Vec3 OrientationField::ClosestDirection(int vertex, const Vec3& reference) const
{
  const Vec3& d = Directions[vertex];
  const Vec3 e = Normals[vertex].cross(d);
  Vec3 best = d;
  for (const Vec3& c : { d, e, Vec3(-d), Vec3(-e) })
  {
    if (c.dot(reference) > best.dot(reference))
      best = c;
  }
  return best;
}

OrientationField ComputeOrientationField(const SurfaceMesh& surface, const FeatureGraph& features, int iterations)
{
  const size_t nv = surface.Points.size();
  OrientationField field;
  field.Normals.assign(nv, Vec3::Zero());
  std::vector<std::set<int>> neighbors(nv);
  for (const auto& t : surface.Triangles)
  {
    const Vec3 n = (surface.Points[t[1]] - surface.Points[t[0]]).cross(surface.Points[t[2]] - surface.Points[t[0]]);
    for (int k = 0; k < 3; ++k)
    {
      field.Normals[t[k]] += n; // area weighted
      neighbors[t[k]].insert(t[(k + 1) % 3]);
      neighbors[t[k]].insert(t[(k + 2) % 3]);
    }
  }
  for (Vec3& n : field.Normals)
    n = n.norm() > 0 ? n.normalized() : Vec3::UnitZ();

  // Vertices inside arcs follow the arc's tangent; nodes, where arcs meet at any angle, are
  // left to the smoothing.
  std::vector<char> fixed(nv, 0);
  field.Directions.resize(nv);
  for (size_t v = 0; v < nv; ++v)
    field.Directions[v] = AnyTangent(field.Normals[v]);
  for (const auto& arc : features.Arcs)
  {
    for (size_t i = 0; i + 1 < arc.size(); ++i)
    {
      const Vec3 t = surface.Points[arc[i + 1]] - surface.Points[arc[i]];
      for (int v : { arc[i], arc[i + 1] })
      {
        const Vec3& n = field.Normals[v];
        const Vec3 tangent = t - n * n.dot(t);
        if (fixed[v] || features.NodeOfVertex(v) >= 0 || tangent.norm() == 0)
          continue;
        field.Directions[v] = tangent.normalized();
        fixed[v] = 1;
      }
    }
  }
  for (int it = 0; it < iterations; ++it)
  {
    for (size_t v = 0; v < nv; ++v)
    {
      if (fixed[v])
        continue;
      const Vec3& n = field.Normals[v];
      Vec3 sum = field.Directions[v];
      double weight = 0;
      for (int w : neighbors[v])
      {
        const auto [a, b] = Compatible(sum, n, field.Directions[w], field.Normals[w]);
        sum = a * weight + b;
        sum -= n * n.dot(sum);
        weight += 1;
        if (sum.norm() > 0)
          sum.normalize();
      }
      if (sum.norm() > 0)
        field.Directions[v] = sum;
    }
  }
  return field;
}
}

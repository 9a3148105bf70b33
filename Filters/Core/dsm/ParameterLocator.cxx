// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/ParameterLocator.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace dsm
{
namespace
{
// Calls visit(bucket index) for the buckets exactly `radius` rings (Chebyshev distance) from
// bucket b of a resolution^3 grid.
template <class Visit>
void ForBucketsInRing(const std::array<int, 3>& b, int radius, int resolution, Visit&& visit)
{
  for (int i = std::max(0, b[0] - radius); i <= std::min(resolution - 1, b[0] + radius); ++i)
    for (int j = std::max(0, b[1] - radius); j <= std::min(resolution - 1, b[1] + radius); ++j)
      for (int k = std::max(0, b[2] - radius); k <= std::min(resolution - 1, b[2] + radius); ++k)
        if (std::max({ std::abs(i - b[0]), std::abs(j - b[1]), std::abs(k - b[2]) }) == radius)
          visit((size_t(i) * resolution + j) * resolution + k);
}

// Barycentric coordinates of the point of triangle abc closest to p (Ericson, Real-Time
// Collision Detection, 5.1.5).
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return { 1, 0, 0 };
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return { 0, 1, 0 };
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return { 1 - v, v, 0 };
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return { 0, 0, 1 };
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return { 1 - w, 0, w };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { 0, 1 - w, w };
  }
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0)) // a flat triangle: its nearest corner
  {
    const double da = ap.squaredNorm(), db = bp.squaredNorm(), dc = cp.squaredNorm();
    return da <= db && da <= dc ? Vec3(1, 0, 0) : db <= dc ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
  }
  const double v = vb / denominator, w = vc / denominator;
  return { 1 - v - w, v, w };
}
}

ParameterLocator::ParameterLocator(const std::vector<Vec3>& uvw, const std::vector<std::array<int, 4>>& tets,
  const std::vector<int>& points, std::string name)
{
  P.Name = std::move(name);
  if (uvw.empty() || tets.empty())
    throw InputError(P.Name + ": no tets to locate points in");
  P.Lo = P.Hi = uvw[0];
  for (const Vec3& p : uvw)
  {
    P.Lo = P.Lo.cwiseMin(p);
    P.Hi = P.Hi.cwiseMax(p);
  }
  P.Resolution = std::max(1, int(std::cbrt(double(tets.size()))));
  const Vec3 pad = 1e-9 * (P.Hi - P.Lo + Vec3::Ones());
  P.Lo -= pad;
  P.Hi += pad;
  P.Buckets.resize(size_t(P.Resolution) * P.Resolution * P.Resolution);
  P.Inverse.resize(tets.size());
  P.TetPoints.resize(tets.size());
  for (size_t t = 0; t < tets.size(); ++t)
  {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c)
    {
      m.col(c) << uvw[tets[t][c]], 1.0;
      P.TetPoints[t][c] = points[tets[t][c]];
    }
    P.Inverse[t] = m.fullPivLu().inverse();
    Vec3 lo = uvw[tets[t][0]], hi = lo;
    for (int v : tets[t])
    {
      lo = lo.cwiseMin(uvw[v]);
      hi = hi.cwiseMax(uvw[v]);
    }
    const auto a = Bucket(lo), b = Bucket(hi);
    for (int i = a[0]; i <= b[0]; ++i)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int k = a[2]; k <= b[2]; ++k)
          P.Buckets[(size_t(i) * P.Resolution + j) * P.Resolution + k].push_back(int(t));
  }
  // The image's boundary: faces of one tet (sorted by their corners, as a map of them would be;
  // a sort is several times faster than a map on a cell's thousands of tets).
  std::vector<std::pair<std::array<int, 3>, std::array<int, 3>>> all;
  all.reserve(4 * tets.size());
  for (const auto& t : tets)
    for (const auto& f : TetFaces)
    {
      std::array<int, 3> face{ t[f[0]], t[f[1]], t[f[2]] }, key = face;
      std::sort(key.begin(), key.end());
      all.emplace_back(key, face);
    }
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::array<int, 3>> once; // an odd count is a boundary face (the last of them)
  for (size_t i = 0; i < all.size();)
  {
    size_t j = i;
    while (j < all.size() && all[j].first == all[i].first)
      ++j;
    if ((j - i) % 2 == 1)
      once.push_back(all[j - 1].second);
    i = j;
  }
  P.SurfaceBuckets.resize(P.Buckets.size());
  for (const auto& face : once)
  {
    P.SurfaceUVW.push_back({ uvw[face[0]], uvw[face[1]], uvw[face[2]] });
    P.SurfacePoints.push_back({ points[face[0]], points[face[1]], points[face[2]] });
    const Vec3 lo = P.SurfaceUVW.back()[0].cwiseMin(P.SurfaceUVW.back()[1]).cwiseMin(P.SurfaceUVW.back()[2]);
    const Vec3 hi = P.SurfaceUVW.back()[0].cwiseMax(P.SurfaceUVW.back()[1]).cwiseMax(P.SurfaceUVW.back()[2]);
    const auto a = Bucket(lo), b = Bucket(hi);
    for (int i = a[0]; i <= b[0]; ++i)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int k = a[2]; k <= b[2]; ++k)
          P.SurfaceBuckets[(size_t(i) * P.Resolution + j) * P.Resolution + k].push_back(int(P.SurfaceUVW.size() - 1));
  }
}

std::array<int, 3> ParameterLocator::Bucket(const Vec3& p) const
{
  std::array<int, 3> b;
  for (int k = 0; k < 3; ++k)
    b[k] = std::clamp(int((p[k] - P.Lo[k]) / (P.Hi[k] - P.Lo[k]) * P.Resolution), 0, P.Resolution - 1);
  return b;
}

Vec3 ParameterLocator::Locate(const Vec3& uvw, const std::vector<Vec3>& xyz) const
{
  const auto b = Bucket(uvw);
  double best = -1e300;
  Eigen::Vector4d bestLambda(0.25, 0.25, 0.25, 0.25);
  int bestTet = -1;
  // Rings of buckets around the point until a tet holds it (or two rings found a nearest one).
  for (int radius = 0; radius <= P.Resolution && (bestTet < 0 || best < -1e-9); ++radius)
  {
    ForBucketsInRing(b, radius, P.Resolution, [&](size_t bucket) {
      for (int t : P.Buckets[bucket])
      {
        const Eigen::Vector4d lambda = P.Inverse[t] * Eigen::Vector4d(uvw[0], uvw[1], uvw[2], 1);
        if (lambda.allFinite() && lambda.minCoeff() > best)
        {
          best = lambda.minCoeff();
          bestLambda = lambda;
          bestTet = t;
        }
      }
    });
    if (radius >= 2 && bestTet >= 0)
      break;
  }
  if (bestTet < 0)
    throw InputError(P.Name + ": a lattice point is outside the cell's parameterization");
  Eigen::Vector4d lambda = bestLambda.cwiseMax(0.0);
  lambda /= lambda.sum();
  Vec3 p = Vec3::Zero();
  for (int c = 0; c < 4; ++c)
    p += lambda[c] * xyz[P.TetPoints[bestTet][c]];
  return p;
}

Vec3 ParameterLocator::LocateOnSurface(const Vec3& uvw, const std::vector<Vec3>& xyz) const
{
  if (P.SurfaceUVW.empty())
    return Locate(uvw, xyz);
  const auto b = Bucket(uvw);
  const double bucketWidth = ((P.Hi - P.Lo) / P.Resolution).minCoeff();
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestLambda = Vec3::Zero();
  int bestTriangle = -1;
  // Rings of buckets until the nearest triangle found is closer than any in the next ring: a
  // bucket `radius` rings out is at least radius - 1 bucket widths from the point.
  for (int radius = 0; radius <= P.Resolution && !(bestTriangle >= 0 && best <= (radius - 1) * bucketWidth); ++radius)
    ForBucketsInRing(b, radius, P.Resolution, [&](size_t bucket) {
      for (int t : P.SurfaceBuckets[bucket])
      {
        const auto& c = P.SurfaceUVW[t];
        const Vec3 lambda = ClosestOnTriangle(uvw, c[0], c[1], c[2]);
        const double d = (lambda[0] * c[0] + lambda[1] * c[1] + lambda[2] * c[2] - uvw).norm();
        if (d < best)
        {
          best = d;
          bestLambda = lambda;
          bestTriangle = t;
        }
      }
    });
  if (bestTriangle < 0)
    return Locate(uvw, xyz);
  Vec3 p = Vec3::Zero();
  for (int c = 0; c < 3; ++c)
    p += bestLambda[c] * xyz[P.SurfacePoints[bestTriangle][c]];
  return p;
}
}

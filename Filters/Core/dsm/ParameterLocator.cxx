// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/ParameterLocator.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace dsm
{
ParameterLocator::ParameterLocator(const std::vector<Vec3>& uvw, const std::vector<std::array<int, 4>>& tets,
  const std::vector<int>& points, std::string name)
  : Name(std::move(name))
{
  if (uvw.empty() || tets.empty())
    throw InputError(Name + ": no tets to locate points in");
  Lo = Hi = uvw[0];
  for (const Vec3& p : uvw)
  {
    Lo = Lo.cwiseMin(p);
    Hi = Hi.cwiseMax(p);
  }
  Resolution = std::max(1, int(std::cbrt(double(tets.size()))));
  const Vec3 pad = 1e-9 * (Hi - Lo + Vec3::Ones());
  Lo -= pad;
  Hi += pad;
  Buckets.resize(size_t(Resolution) * Resolution * Resolution);
  Inverse.resize(tets.size());
  TetPoints.resize(tets.size());
  for (size_t t = 0; t < tets.size(); ++t)
  {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c)
    {
      m.col(c) << uvw[tets[t][c]], 1.0;
      TetPoints[t][c] = points[tets[t][c]];
    }
    Inverse[t] = m.fullPivLu().inverse();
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
          Buckets[(size_t(i) * Resolution + j) * Resolution + k].push_back(int(t));
  }
}

std::array<int, 3> ParameterLocator::Bucket(const Vec3& p) const
{
  std::array<int, 3> b;
  for (int k = 0; k < 3; ++k)
    b[k] = std::clamp(int((p[k] - Lo[k]) / (Hi[k] - Lo[k]) * Resolution), 0, Resolution - 1);
  return b;
}

Vec3 ParameterLocator::Locate(const Vec3& uvw, const std::vector<Vec3>& xyz) const
{
  const auto b = Bucket(uvw);
  double best = -1e300;
  Eigen::Vector4d bestLambda(0.25, 0.25, 0.25, 0.25);
  int bestTet = -1;
  // Rings of buckets around the point until a tet holds it (or two rings found a nearest one).
  for (int radius = 0; radius <= Resolution && (bestTet < 0 || best < -1e-9); ++radius)
  {
    for (int i = std::max(0, b[0] - radius); i <= std::min(Resolution - 1, b[0] + radius); ++i)
      for (int j = std::max(0, b[1] - radius); j <= std::min(Resolution - 1, b[1] + radius); ++j)
        for (int k = std::max(0, b[2] - radius); k <= std::min(Resolution - 1, b[2] + radius); ++k)
          for (int t : Buckets[(size_t(i) * Resolution + j) * Resolution + k])
          {
            const Eigen::Vector4d lambda = Inverse[t] * Eigen::Vector4d(uvw[0], uvw[1], uvw[2], 1);
            if (lambda.allFinite() && lambda.minCoeff() > best)
            {
              best = lambda.minCoeff();
              bestLambda = lambda;
              bestTet = t;
            }
          }
    if (radius >= 2 && bestTet >= 0)
      break;
  }
  if (bestTet < 0)
    throw InputError(Name + ": a lattice point is outside the cell's parameterization");
  Eigen::Vector4d lambda = bestLambda.cwiseMax(0.0);
  lambda /= lambda.sum();
  Vec3 p = Vec3::Zero();
  for (int c = 0; c < 4; ++c)
    p += lambda[c] * xyz[TetPoints[bestTet][c]];
  return p;
}
}

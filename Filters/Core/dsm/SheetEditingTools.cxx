// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/SheetEditingTools.h"

#include "dsm/Polyline.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace dsm
{
Vec3 FieldDirectionAt(const std::array<Vec3, 3>& directions, const std::array<Vec3, 3>& normals,
  const Vec3& weights, const Vec3& reference)
{
  const Vec3 ref = reference.squaredNorm() > 0 ? reference : directions[0];
  Vec3 blended = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
  for (int c = 0; c < 3; ++c)
  {
    const Vec3 d = directions[c];
    const Vec3 e = normals[c].cross(d);
    // The 4-RoSy symmetry: each corner contributes its rotation closest to the reference.
    Vec3 best = d;
    for (const Vec3& candidate : { Vec3(e), Vec3(-d), Vec3(-e) })
      if (candidate.dot(ref) > best.dot(ref))
        best = candidate;
    blended += weights[c] * best;
    normal += weights[c] * normals[c];
  }
  if (normal.squaredNorm() > 0)
    normal.normalize();
  const Vec3 tangent = blended - blended.dot(normal) * normal;
  return tangent.squaredNorm() > 0 ? tangent.normalized() : directions[0];
}

Vec3 RotateAbout(const Vec3& v, const Vec3& axis, double radians)
{
  return Eigen::AngleAxisd(radians, axis.normalized()) * v;
}

std::optional<Vec3> FirstZeroCrossing(
  const std::function<double(const Vec3&)>& f, const Vec3& from, const Vec3& to, int samples)
{
  double t0 = 0;
  double f0 = f(from);
  for (int k = 1; k <= samples; ++k)
  {
    const double t1 = double(k) / samples;
    const double f1 = f(from + t1 * (to - from));
    if (!std::isfinite(f0) || !std::isfinite(f1))
      return std::nullopt;
    if ((f0 <= 0) != (f1 <= 0))
    {
      double a = t0;
      double b = t1;
      for (int i = 0; i < 50; ++i)
      {
        const double m = 0.5 * (a + b);
        ((f(from + m * (to - from)) <= 0) == (f0 <= 0) ? a : b) = m;
      }
      return Vec3(from + 0.5 * (a + b) * (to - from));
    }
    t0 = t1;
    f0 = f1;
  }
  return std::nullopt;
}

Circle2 FitCircle(const std::vector<Vec2>& stroke)
{
  if (stroke.size() < 3)
    throw InputError("a circle needs a stroke of at least 3 points; got " + std::to_string(stroke.size()));
  // Algebraic fit: x^2 + y^2 + D x + E y + F = 0, in coordinates centered on the mean for
  // conditioning.
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : stroke)
    mean += p;
  mean /= double(stroke.size());
  Eigen::MatrixXd A(stroke.size(), 3);
  Eigen::VectorXd b(stroke.size());
  for (size_t i = 0; i < stroke.size(); ++i)
  {
    const Vec2 q = stroke[i] - mean;
    A.row(i) << q.x(), q.y(), 1;
    b[i] = -q.squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  if (s[2] <= 1e-9 * s[0])
    throw InputError("the stroke is straight or a single point: no circle fits it");
  const Eigen::Vector3d x = svd.solve(b);
  Circle2 circle;
  circle.Center = Vec2(-x[0] / 2, -x[1] / 2);
  const double r2 = circle.Center.squaredNorm() - x[2];
  if (!(r2 > 0))
    throw InputError("the stroke is straight or a single point: no circle fits it");
  circle.Radius = std::sqrt(r2);
  // Gauss-Newton on the geometric residuals |p - c| - r.
  for (int iteration = 0; iteration < 20; ++iteration)
  {
    Eigen::MatrixXd J(stroke.size(), 3);
    Eigen::VectorXd r(stroke.size());
    for (size_t i = 0; i < stroke.size(); ++i)
    {
      const Vec2 d = stroke[i] - mean - circle.Center;
      const double n = std::max(d.norm(), 1e-300);
      J.row(i) << -d.x() / n, -d.y() / n, -1;
      r[i] = n - circle.Radius;
    }
    const Eigen::Vector3d step = J.colPivHouseholderQr().solve(-r);
    circle.Center += step.head<2>();
    circle.Radius += step[2];
    if (step.norm() < 1e-12 * std::max(1.0, circle.Radius))
      break;
  }
  circle.Center += mean;
  circle.Radius = std::abs(circle.Radius);
  return circle;
}

std::vector<StrokeConstraint> StrokeConstraints(const std::vector<Vec2>& stroke, int count)
{
  if (count < 2)
    throw InputError("a sketch needs at least 2 constraints; asked for " + std::to_string(count));
  const ArcLength<Vec2> length(stroke);
  if (stroke.size() < 2 || !(length.Total() > 0))
    throw InputError("the stroke has no length: draw a line, not a point");
  const double total = length.Total();
  // A hand-drawn stroke jitters: the tangent is taken over half the spacing on either side.
  const double h = 0.5 * total / (count - 1);
  std::vector<StrokeConstraint> constraints;
  for (int k = 0; k < count; ++k)
  {
    const double s = total * k / (count - 1);
    const Vec2 tangent = (length.At(s + h) - length.At(s - h)).normalized();
    constraints.push_back({ length.At(s), Vec2(-tangent.y(), tangent.x()) });
  }
  return constraints;
}

int NearestCorner(const std::array<Vec3, 3>& corners, const Vec3& x)
{
  int best = 0;
  for (int c = 1; c < 3; ++c)
    if ((corners[c] - x).squaredNorm() < (corners[best] - x).squaredNorm())
      best = c;
  return best;
}

int NearestEdge(const std::array<Vec3, 3>& corners, const Vec3& x)
{
  const auto distance = [&](int k) {
    const Vec3& a = corners[k];
    const Vec3& b = corners[(k + 1) % 3];
    return (a + ClosestOnSegment(a, b, x) * (b - a) - x).squaredNorm();
  };
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (distance(k) < distance(best))
      best = k;
  return best;
}
}

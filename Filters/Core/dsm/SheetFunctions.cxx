// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/SheetFunctions.h"

#include "dsm/SurfaceDistance.h"


#include <Eigen/Geometry>

#include <cmath>

namespace dsm
{
namespace
{
Vec3 Unit(const Vec3& v, const char* what)
{
  if (!(v.norm() > 0) || !v.allFinite())
  {
    throw InputError(std::string(what) + " must be a non-zero vector");
  }
  return v.normalized();
}
}

PlaneSheet::PlaneSheet(const Vec3& origin, const Vec3& normal)
  : Origin_(origin)
  , Normal_(Unit(normal, "a plane's normal"))
{
}

SphereSheet::SphereSheet(const Vec3& center, double radius)
  : Center_(center)
  , Radius_(radius)
{
  if (!(radius > 0))
  {
    throw InputError("a sphere's radius must be positive");
  }
}

CylinderSheet::CylinderSheet(const Vec3& center, const Vec3& axis, double radius)
  : Center_(center)
  , Axis_(Unit(axis, "a cylinder's axis"))
  , Radius_(radius)
{
  if (!(radius > 0))
  {
    throw InputError("a cylinder's radius must be positive");
  }
}

double CylinderSheet::Value(const Vec3& x) const
{
  const Vec3 d = x - Center_;
  return (d - Axis_ * Axis_.dot(d)).norm() - Radius_;
}

HermiteRBFSheet::HermiteRBFSheet(std::vector<HermiteRBF<3>::Constraint> constraints)
  : Rbf_(std::move(constraints))
{
}

SketchSheet::SketchSheet(const Vec3& origin, const Vec3& normal, const Vec3& up,
  std::vector<HermiteRBF<2>::Constraint> constraints)
  : Origin_(origin)
  , Rbf_(std::move(constraints))
{
  const Vec3 n = Unit(normal, "a sketch canvas's normal");
  const Vec3 v = up - n * n.dot(up);
  V_ = Unit(v, "a sketch canvas's up vector (not parallel to the normal)");
  U_ = V_.cross(n);
}

Vec2 SketchSheet::ToCanvas(const Vec3& x) const
{
  const Vec3 d = x - Origin_;
  return { U_.dot(d), V_.dot(d) };
}

Vec3 SketchSheet::Gradient(const Vec3& x) const
{
  const Vec2 g = Rbf_.Gradient(ToCanvas(x));
  return g[0] * U_ + g[1] * V_;
}

Vec3 SketchSheet::FromCanvas(const Vec2& uv) const
{
  return Origin_ + uv[0] * U_ + uv[1] * V_;
}

BoundaryOffsetSheet::BoundaryOffsetSheet(const SurfaceMesh& boundary, double distance)
  : Boundary_(std::make_unique<SurfaceDistance>(boundary, SurfaceDistance::Queries::DistanceAndInside))
  , Distance_(distance)
{
  if (!(distance > 0))
  {
    throw InputError("an offset sheet's distance must be positive");
  }
}

BoundaryOffsetSheet::~BoundaryOffsetSheet() = default;

double BoundaryOffsetSheet::Value(const Vec3& x) const
{
  const double d = Boundary_->Distance(x);
  return Distance_ - (Boundary_->Inside(x) ? d : -d);
}

std::vector<double> EvaluateSheet(const SheetFunction& function, const std::vector<Vec3>& points)
{
  std::vector<double> values(points.size());
  ParallelFor(0, static_cast<long long>(points.size()), [&](long long begin, long long end) {
    for (long long i = begin; i < end; ++i)
      values[i] = function.Value(points[i]);
  });
  return values;
}
}

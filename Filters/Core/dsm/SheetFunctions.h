// SPDX-License-Identifier: AGPL-3.0-or-later
// Dual sheets as zero sets of implicit functions (paper sections 1 and 4.1). The sign of a
// sheet's function tells its front (positive) from its back (negative) side.
#pragma once

#include "dsm/HermiteRBF.h"
#include "dsm/Types.h"

#include <memory>

namespace dsm
{
class SurfaceDistance;

class SheetFunction
{
public:
  virtual ~SheetFunction() = default;
  virtual double Value(const Vec3& x) const = 0;
};

// Front: along the normal.
class PlaneSheet : public SheetFunction
{
public:
  PlaneSheet(const Vec3& origin, const Vec3& normal);
  double Value(const Vec3& x) const override { return Normal_.dot(x - Origin_); }

private:
  Vec3 Origin_, Normal_;
};

// Front: away from the center.
class SphereSheet : public SheetFunction
{
public:
  SphereSheet(const Vec3& center, double radius);
  double Value(const Vec3& x) const override { return (x - Center_).norm() - Radius_; }

private:
  Vec3 Center_;
  double Radius_;
};

// Infinite cylinder. Front: away from the axis.
class CylinderSheet : public SheetFunction
{
public:
  CylinderSheet(const Vec3& center, const Vec3& axis, double radius);
  double Value(const Vec3& x) const override;

private:
  Vec3 Center_, Axis_;
  double Radius_;
};

// Freeform sheet [MGV11]. Front: along the gradients.
class HermiteRBFSheet : public SheetFunction
{
public:
  explicit HermiteRBFSheet(std::vector<HermiteRBF<3>::Constraint> constraints);
  double Value(const Vec3& x) const override { return Rbf_.Value(x); }
  Vec3 Gradient(const Vec3& x) const { return Rbf_.Gradient(x); }

private:
  HermiteRBF<3> Rbf_;
};

// 2D Hermite RBF on a canvas plane, extruded along the plane's normal. Canvas coordinates
// (u, v) run along U = Up x Normal and V = Up (made orthogonal to the normal).
class SketchSheet : public SheetFunction
{
public:
  SketchSheet(const Vec3& origin, const Vec3& normal, const Vec3& up,
    std::vector<HermiteRBF<2>::Constraint> constraints);
  double Value(const Vec3& x) const override { return Rbf_.Value(ToCanvas(x)); }
  Vec3 Gradient(const Vec3& x) const;
  Vec2 ToCanvas(const Vec3& x) const;
  Vec3 FromCanvas(const Vec2& uv) const;

private:
  Vec3 Origin_, U_, V_;
  HermiteRBF<2> Rbf_;
};

// Sheet at a given distance inside the boundary: distance - signed distance (positive inside).
// Front: toward the boundary.
class BoundaryOffsetSheet : public SheetFunction
{
public:
  BoundaryOffsetSheet(const SurfaceMesh& boundary, double distance);
  ~BoundaryOffsetSheet() override;
  double Value(const Vec3& x) const override;
  double Distance() const { return Distance_; }

private:
  std::unique_ptr<SurfaceDistance> Boundary_;
  double Distance_;
};

// A dual sheet: its function plus what the user sees of it. Subdivisions are the numbers of
// layout-edge subdivisions on the front and back sides (paper section 4.2).
struct DualSheet
{
  int Id = 0;
  std::string Name;
  int FrontSubdivisions = 1;
  int BackSubdivisions = 1;
  std::shared_ptr<const SheetFunction> Function;
};

// The piecewise-linear discretization over a mesh: the function at every point (paper
// section 5.2).
std::vector<double> EvaluateSheet(const SheetFunction& function, const std::vector<Vec3>& points);
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Hermite radial basis function implicit surface [MGV11] with the triharmonic kernel r^3: the
// zero set passes through each constraint position with the given gradient there. Used by the
// Freeform tool in 3D and by the 2D Sketch tool on its canvas (paper section 4.1).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace dsm
{
template <int D>
class HermiteRBF
{
public:
  using Point = Eigen::Matrix<double, D, 1>;
  struct Constraint
  {
    Point Position;
    Point Gradient;
  };

  HermiteRBF() = default;
  // Throws InputError when there is no constraint, a gradient is zero, or two constraints
  // share a position.
  explicit HermiteRBF(std::vector<Constraint> constraints);

  double Value(const Point& x) const;
  Point Gradient(const Point& x) const;
  const std::vector<Constraint>& Constraints() const { return Constraints_; }

private:
  std::vector<Constraint> Constraints_;
  Eigen::VectorXd Alpha_;
  Eigen::Matrix<double, D, Eigen::Dynamic> Beta_;
  Point A_ = Point::Zero();
  double B_ = 0;
};

extern template class HermiteRBF<2>;
extern template class HermiteRBF<3>;
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HermiteRBF.h"

#include "dsm/Types.h"

#include <Eigen/LU>

namespace dsm
{
namespace
{
// phi(r) = r^3, its gradient and Hessian at x (as functions of x).
template <int D>
Eigen::Matrix<double, D, 1> KernelGradient(const Eigen::Matrix<double, D, 1>& x)
{
  return 3.0 * x.norm() * x;
}

template <int D>
Eigen::Matrix<double, D, D> KernelHessian(const Eigen::Matrix<double, D, 1>& x)
{
  const double r = x.norm();
  Eigen::Matrix<double, D, D> h = Eigen::Matrix<double, D, D>::Zero();
  if (r > 0)
  {
    h = 3.0 * (r * Eigen::Matrix<double, D, D>::Identity() + x * x.transpose() / r);
  }
  return h;
}
}

// f(x) = sum_j alpha_j phi(x - x_j) - beta_j . grad phi(x - x_j) + a . x + b, with
// sum_j alpha_j = 0 and sum_j alpha_j x_j + beta_j = 0 (the symmetric system of [MGV11]).
template <int D>
HermiteRBF<D>::HermiteRBF(std::vector<Constraint> constraints)
  : Constraints_(std::move(constraints))
{
  const int n = static_cast<int>(Constraints_.size());
  if (n == 0)
  {
    throw InputError("a Hermite RBF sheet needs at least one constraint");
  }
  for (int i = 0; i < n; ++i)
  {
    if (!(Constraints_[i].Gradient.norm() > 0) || !Constraints_[i].Position.allFinite())
    {
      throw InputError("Hermite constraint " + std::to_string(i) + " has a zero or invalid gradient or position");
    }
    for (int j = 0; j < i; ++j)
    {
      if ((Constraints_[i].Position - Constraints_[j].Position).norm() == 0)
      {
        throw InputError("Hermite constraints " + std::to_string(j) + " and " + std::to_string(i) +
          " are at the same position");
      }
    }
  }
  const int size = (D + 1) * n + D + 1;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  // Unknowns: alpha (n), beta (D n), a (D), b (1). Rows: values (n), gradients (D n), side (D + 1).
  const int betaCol = n, aCol = (D + 1) * n, bCol = aCol + D;
  for (int i = 0; i < n; ++i)
  {
    const Point& xi = Constraints_[i].Position;
    const int gradRow = n + D * i;
    for (int j = 0; j < n; ++j)
    {
      const Point d = xi - Constraints_[j].Position;
      const double r = d.norm();
      const Point g = KernelGradient<D>(d);
      const auto h = KernelHessian<D>(d);
      m(i, j) = r * r * r;
      m.block(i, betaCol + D * j, 1, D) = -g.transpose();
      m.block(gradRow, j, D, 1) = g;
      m.block(gradRow, betaCol + D * j, D, D) = -h;
    }
    m.block(i, aCol, 1, D) = xi.transpose();
    m(i, bCol) = 1;
    m.block(gradRow, aCol, D, D) = Eigen::Matrix<double, D, D>::Identity();
    rhs.segment(gradRow, D) = Constraints_[i].Gradient;
    // Side conditions (orthogonality to linear polynomials).
    m.block(aCol, i, D, 1) = xi;
    m.block(aCol, betaCol + D * i, D, D) = Eigen::Matrix<double, D, D>::Identity();
    m(bCol, i) = 1;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  if (!lu.isInvertible())
  {
    throw InputError("the Hermite constraints are degenerate (the RBF system is singular)");
  }
  const Eigen::VectorXd x = lu.solve(rhs);
  Alpha_ = x.head(n);
  Beta_ = Eigen::Map<const Eigen::Matrix<double, D, Eigen::Dynamic>>(x.data() + betaCol, D, n);
  A_ = x.segment(aCol, D);
  B_ = x(bCol);
}

template <int D>
double HermiteRBF<D>::Value(const Point& x) const
{
  double f = A_.dot(x) + B_;
  for (size_t j = 0; j < Constraints_.size(); ++j)
  {
    const Point d = x - Constraints_[j].Position;
    const double r = d.norm();
    f += Alpha_[j] * r * r * r - Beta_.col(j).dot(KernelGradient<D>(d));
  }
  return f;
}

template <int D>
typename HermiteRBF<D>::Point HermiteRBF<D>::Gradient(const Point& x) const
{
  Point g = A_;
  for (size_t j = 0; j < Constraints_.size(); ++j)
  {
    const Point d = x - Constraints_[j].Position;
    g += Alpha_[j] * KernelGradient<D>(d) - KernelHessian<D>(d) * Beta_.col(j);
  }
  return g;
}

template class HermiteRBF<2>;
template class HermiteRBF<3>;
}

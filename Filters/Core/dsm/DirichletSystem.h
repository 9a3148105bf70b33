// SPDX-License-Identifier: AGPL-3.0-or-later
// The linear system of a harmonic map with fixed boundary values (paper sections 6.1 and 6.3):
// one row per free point, weighted edges to its neighbours, the fixed neighbours moved to the
// right-hand side. Cotangent weights give a symmetric positive definite system, solved by sparse
// Cholesky (LDLT); other weights (the mean-value fallback) by sparse LU.
#pragma once

#include "dsm/Types.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <unordered_map>

namespace dsm
{
template <int D>
class DirichletSystem
{
public:
  using Value = Eigen::Matrix<double, D, 1>;

  // `points`: the domain's mesh point IDs (local index = position); `fixed`: boundary values by ID.
  DirichletSystem(const std::vector<int>& points, const std::unordered_map<int, Value>& fixed)
    : Points(points)
    , Fixed(fixed)
    , Unknown(points.size(), -1)
  {
    for (size_t i = 0; i < points.size(); ++i)
      if (!fixed.count(points[i]))
        Unknown[i] = Free++;
    Rhs = Eigen::MatrixXd::Zero(Free, D);
  }

  // Weight w on the edge from local point a to local point b, in a's row.
  void Add(int a, int b, double w)
  {
    const int row = Unknown[a];
    if (row < 0)
      return;
    Entries.emplace_back(row, row, w);
    if (Unknown[b] >= 0)
      Entries.emplace_back(row, Unknown[b], -w);
    else
      Rhs.row(row) += w * Fixed.at(Points[b]).transpose();
  }

  // The value at every local point. Throws InputError naming `what` for a singular system.
  std::vector<Value> Solve(const std::string& what) const
  {
    std::vector<Value> values(Points.size(), Value::Zero());
    if (Free > 0)
    {
      Eigen::SparseMatrix<double> laplacian(Free, Free);
      laplacian.setFromTriplets(Entries.begin(), Entries.end());
      Eigen::MatrixXd x;
      const Eigen::SparseMatrix<double> transposed = laplacian.transpose();
      if ((laplacian - transposed).norm() <= 1e-12 * laplacian.norm())
      {
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky(laplacian);
        if (cholesky.info() == Eigen::Success)
          x = cholesky.solve(Rhs);
      }
      if (x.size() == 0)
      {
        Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(laplacian);
        if (lu.info() != Eigen::Success)
          throw InputError(what + ": the harmonic system is singular");
        x = lu.solve(Rhs);
      }
      for (size_t i = 0; i < Points.size(); ++i)
        if (Unknown[i] >= 0)
          values[i] = x.row(Unknown[i]).transpose();
    }
    for (size_t i = 0; i < Points.size(); ++i)
      if (Unknown[i] < 0)
        values[i] = Fixed.at(Points[i]);
    return values;
  }

private:
  const std::vector<int>& Points;
  const std::unordered_map<int, Value>& Fixed;
  std::vector<int> Unknown;
  int Free = 0;
  std::vector<Eigen::Triplet<double>> Entries;
  Eigen::MatrixXd Rhs;
};
}

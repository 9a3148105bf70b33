// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/MapUntangling.h"

#include "dsm/CompassSearch.h"

#include <cmath>
#include <limits>
#include <set>

namespace dsm
{
namespace
{
// Signed measure (times D!): positive when oriented like the input. Untangling maximizes the
// worst one around a vertex; a scale-free quality would instead improve as a folded vertex runs
// off to infinity (its simplices become needles of quality -> 0).
template <int D>
double SignedMeasure(const std::vector<Eigen::Matrix<double, D, 1>>& x, const std::array<int, D + 1>& s)
{
  Eigen::Matrix<double, D, D> edges;
  for (int k = 1; k <= D; ++k)
    edges.col(k - 1) = x[s[k]] - x[s[0]];
  return edges.determinant();
}
}

template <int D>
int UntangleMap(std::vector<Eigen::Matrix<double, D, 1>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed)
{
  using Vec = Eigen::Matrix<double, D, 1>;
  std::vector<std::vector<int>> around(image.size());
  for (size_t s = 0; s < simplices.size(); ++s)
    for (int v : simplices[s])
      around[v].push_back(int(s));
  auto folded = [&](const std::array<int, D + 1>& s) {
    bool free = false;
    for (int v : s)
      free |= !fixed[v];
    return free && SignedMeasure<D>(image, s) <= 0;
  };
  for (int pass = 0; pass < 20; ++pass)
  {
    std::set<int> candidates;
    for (const auto& s : simplices)
      if (folded(s))
        for (int v : s)
          if (!fixed[v])
            candidates.insert(v);
    if (candidates.empty())
      break;
    int moved = 0;
    for (int v : candidates)
    {
      std::vector<double> before;
      double step = 0;
      int edges = 0;
      for (int s : around[v])
      {
        before.push_back(SignedMeasure<D>(image, simplices[s]));
        for (int w : simplices[s])
          if (w != v)
          {
            step += (image[w] - image[v]).norm();
            ++edges;
          }
      }
      auto score = [&](const Vec& x) {
        const Vec old = image[v];
        image[v] = x;
        double worst = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < around[v].size(); ++i)
        {
          const double q = SignedMeasure<D>(image, simplices[around[v][i]]);
          worst = std::min(worst, before[i] > 0 && q <= 0 ? -std::numeric_limits<double>::infinity() : q);
        }
        image[v] = old;
        return worst;
      };
      Vec x = image[v];
      if (edges > 0 && CompassSearch(x, 0.5 * step / edges, score, [](const Vec& y) { return y; }))
      {
        image[v] = x;
        ++moved;
      }
    }
    if (moved == 0)
      break;
  }
  int remaining = 0;
  for (const auto& s : simplices)
    remaining += folded(s) ? 1 : 0;
  return remaining;
}

template int UntangleMap<2>(std::vector<Vec2>&, const std::vector<std::array<int, 3>>&, const std::vector<char>&);
template int UntangleMap<3>(std::vector<Vec3>&, const std::vector<std::array<int, 4>>&, const std::vector<char>&);
}

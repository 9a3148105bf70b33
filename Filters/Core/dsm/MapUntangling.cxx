// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/MapUntangling.h"

#include <Eigen/LU>
#include <LBFGS.h>

#include "dsm/CompassSearch.h"
#include "dsm/CompressedRows.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace dsm
{
namespace
{
template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
template <int D>
using Mat = Eigen::Matrix<double, D, D>;

template <int D>
Mat<D> ImageEdges(const std::vector<Vec<D>>& x, const std::array<int, D + 1>& s)
{
  Mat<D> edges;
  for (int k = 1; k <= D; ++k)
    edges.col(k - 1) = x[s[k]] - x[s[0]];
  return edges;
}

// The signed measure over the product of the edge lengths from corner 0: in [-1, 1], whatever
// the size (for a hex's corner tet, the scaled Jacobian at that corner); -1 for a collapsed edge.
template <int D>
double SignedQuality(const std::vector<Vec<D>>& x, const std::array<int, D + 1>& s)
{
  const Mat<D> edges = ImageEdges<D>(x, s);
  double lengths = 1;
  for (int k = 0; k < D; ++k)
    lengths *= edges.col(k).norm();
  return lengths > 0 ? edges.determinant() / lengths : -1.0;
}

// d det(J) / dJ.
Mat<2> Cofactor(const Mat<2>& j)
{
  Mat<2> c;
  c << j(1, 1), -j(1, 0), -j(0, 1), j(0, 0);
  return c;
}

Mat<3> Cofactor(const Mat<3>& j)
{
  Mat<3> c;
  c.col(0) = j.col(1).cross(j.col(2));
  c.col(1) = j.col(2).cross(j.col(0));
  c.col(2) = j.col(0).cross(j.col(1));
  return c;
}

template <int D>
Mat<D> RegularSimplex()
{
  Mat<D> shape;
  if constexpr (D == 2)
    shape << 1, 0.5, 0, std::sqrt(3.0) / 2;
  else
    shape << 1, 0.5, 0.5, 0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 6, 0, 0, std::sqrt(2.0 / 3.0);
  return shape;
}

// The article's regularized determinant: chi(d, eps) -> d for d >> eps, > 0 for every d.
double Chi(double det, double eps)
{
  const double r = std::sqrt(eps * eps + det * det);
  return det > 0 ? 0.5 * (det + r) : 0.5 * eps * eps / (r - det);
}

double ChiDerivative(double det, double eps)
{
  return 0.5 + det / (2 * std::sqrt(eps * eps + det * det));
}

// The simplices at each vertex, in their order.
template <int D>
CompressedRows SimplicesAround(size_t vertices, const std::vector<std::array<int, D + 1>>& simplices)
{
  return CompressedRows(
    vertices,
    [&simplices](const auto& emit) {
      for (size_t s = 0; s < simplices.size(); ++s)
        for (int v : simplices[s])
          emit(v, int(s));
    },
    false);
}

// L-BFGS stopping at a gradient norm of `epsilon`, a relative energy change of `delta` over one
// iteration, or after `iterations`.
LBFGSpp::LBFGSParam<double> SolverParameters(double epsilon, double delta, int iterations)
{
  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = epsilon;
  param.epsilon_rel = 0;
  param.past = 1;
  param.delta = delta;
  param.max_iterations = iterations;
  return param;
}

// The energy of the free vertices of one region; the others stay where they are.
template <int D>
class RegionEnergy
{
public:
  RegionEnergy(std::vector<Vec<D>>& image, const std::vector<std::array<int, D + 1>>& simplices,
    const std::vector<int>& region, const std::vector<int>& variableOf, const std::vector<int>& involved,
    const RestShapes<D>& shapes, const std::vector<Freedom<D>>& sliding, const UntanglingOptions& options)
    : Image(image)
    , Simplices(simplices)
    , Region(region)
    , VariableOf(variableOf)
    , Involved(involved)
    , Slide(sliding)
    , Theta(options.VolumeWeight)
    , MinimumQuality(options.MinimumQuality)
    , Patterned(shapes.Patterned)
  {
    // Rest shapes scaled so that their total measure is the image's: det J is 1 on average.
    const auto restShape = [&](int s) {
      Mat<D> rest = shapes.PerSimplex ? (*shapes.PerSimplex)[size_t(s)] : RegularSimplex<D>();
      const double size = rest.colwise().norm().mean();
      if (!(rest.determinant() > 1e-15 * std::pow(size, D))) // a flat shape has no inverse
        rest = size * RegularSimplex<D>();
      return rest;
    };
    const auto restDeterminant = [&](int s) {
      if (!Patterned)
        return restShape(s).determinant();
      const size_t n = Patterned->Patterns.size();
      return Patterned->Patterns[size_t(s) % n].determinant() * Patterned->Lengths[size_t(s) / n].prod();
    };
    double restTotal = 0, imageSigned = 0, imageAbsolute = 0;
    for (const int s : involved)
    {
      restTotal += restDeterminant(s);
      const double m = ImageEdges<D>(Image, Simplices[s]).determinant();
      imageSigned += m;
      imageAbsolute += std::abs(m);
    }
    const double target = imageSigned > 0 ? imageSigned : imageAbsolute;
    const double scale = restTotal > 0 && target > 0 ? std::pow(target / restTotal, 1.0 / D) : 1.0;
    if (Patterned)
    {
      // Only the patterns' inverses: (scale diag(l) P)^-1 = P^-1 diag(l)^-1 / scale.
      for (const auto& pattern : Patterned->Patterns)
      {
        PatternInverse.push_back(pattern.inverse() / scale);
        PatternWeight.push_back(pattern.determinant() / restTotal);
      }
      return;
    }
    // Each rest shape is asked for twice rather than kept: on a large mesh a second copy of
    // them all would be most of the optimization's memory.
    Weight.reserve(involved.size());
    InverseRest.reserve(involved.size());
    for (const int s : involved)
    {
      const Mat<D> rest = restShape(s);
      Weight.push_back(rest.determinant() / restTotal);
      InverseRest.push_back((scale * rest).inverse());
    }
  }

  Eigen::VectorXd Variables() const
  {
    Eigen::VectorXd x(D * Region.size());
    for (size_t i = 0; i < Region.size(); ++i)
      x.template segment<D>(D * i) = Image[Region[i]];
    return x;
  }

  void Apply(const Eigen::VectorXd& x)
  {
    for (size_t i = 0; i < Region.size(); ++i)
      Image[Region[i]] = x.template segment<D>(D * i);
  }

  int Folded() const
  {
    int folded = 0;
    for (int s : Involved)
      folded += IsFolded<D>(Image, Simplices[s], MinimumQuality) ? 1 : 0;
    return folded;
  }

  // The smallest det J over the region's simplices.
  double MinimumDeterminant() const
  {
    double worst = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < Involved.size(); ++i)
    {
      double weight = 0;
      worst = std::min(worst, (ImageEdges<D>(Image, Simplices[Involved[i]]) * InverseRestOf(i, weight)).determinant());
    }
    return worst;
  }

  // The energy and its gradient, in blocks of simplices over the cores (dsm::ParallelFor), each
  // block with a gradient of its own over the variables it touches, summed after in block order:
  // the blocks follow the count of simplices, not of cores, so a run gives the same result
  // whatever the cores.
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)
  {
    Apply(x);
    const long long count = static_cast<long long>(Involved.size());
    const int blocks = int(std::min<long long>(8, 1 + count / 4096));
    if (BlockVariables.size() != size_t(blocks))
      FindBlockVariables(blocks);
    std::vector<Eigen::VectorXd> blockGradient(static_cast<size_t>(blocks));
    std::vector<double> blockEnergy(size_t(blocks), 0.0);
    ParallelFor(0, blocks, [&](long long first, long long end) {
      for (long long b = first; b < end; ++b)
      {
        const auto [from, to] = BlockVariables[size_t(b)];
        blockGradient[size_t(b)] = Eigen::VectorXd::Zero(D * std::max(0, to - from));
        blockEnergy[size_t(b)] =
          AddSimplices(count * b / blocks, count * (b + 1) / blocks, blockGradient[size_t(b)], from);
      }
    });
    gradient = Eigen::VectorXd::Zero(x.size());
    double energy = 0;
    for (int b = 0; b < blocks; ++b)
    {
      const auto [from, to] = BlockVariables[size_t(b)];
      if (to > from)
        gradient.segment(D * from, D * (to - from)) += blockGradient[size_t(b)];
      energy += blockEnergy[size_t(b)];
    }
    if (!Slide.empty())
      for (size_t i = 0; i < Region.size(); ++i)
        gradient.template segment<D>(D * i) = Slide[Region[i]] * gradient.template segment<D>(D * i);
    if (energy < Best)
    {
      Best = energy;
      BestX = x;
    }
    return energy;
  }

  // The energy of the involved simplices [first, end), their gradient added to `gradient`, whose
  // first entries are those of variable vertex `offset`.
  double AddSimplices(long long first, long long end, Eigen::VectorXd& gradient, int offset) const
  {
    double energy = 0;
    for (long long i = first; i < end; ++i)
    {
      const auto& s = Simplices[Involved[size_t(i)]];
      double weight = 0;
      const Mat<D> inverseRest = InverseRestOf(size_t(i), weight);
      const Mat<D> j = ImageEdges<D>(Image, s) * inverseRest;
      const double det = j.determinant(), chi = Chi(det, Eps), dchi = ChiDerivative(det, Eps);
      const double frobenius = j.squaredNorm(), chiPower = std::pow(chi, 2.0 / D);
      const double shape = frobenius / chiPower, volume = (det * det + 1) / chi;
      energy += weight * ((1 - Theta) * shape + Theta * volume);
      const Mat<D> cofactor = Cofactor(j);
      const Mat<D> dShape = 2 * j / chiPower - (2.0 / D) * shape / chi * dchi * cofactor;
      const Mat<D> dVolume = (2 * det / chi - volume / chi * dchi) * cofactor;
      const Mat<D> dEdges =
        weight * ((1 - Theta) * dShape + Theta * dVolume) * inverseRest.transpose();
      const Vec<D> sum = dEdges.rowwise().sum();
      if (VariableOf[s[0]] >= 0)
        gradient.template segment<D>(D * (VariableOf[s[0]] - offset)) -= sum;
      for (int k = 1; k <= D; ++k)
        if (VariableOf[s[k]] >= 0)
          gradient.template segment<D>(D * (VariableOf[s[k]] - offset)) += dEdges.col(k - 1);
    }
    return energy;
  }

  // Each block's range [from, to) of variable vertices (a block's simplices lie close together
  // in the mesh's order, so its gradient is a short segment, not a vector of all variables).
  void FindBlockVariables(int blocks)
  {
    const long long count = static_cast<long long>(Involved.size());
    BlockVariables.assign(size_t(blocks), { std::numeric_limits<int>::max(), 0 });
    for (int b = 0; b < blocks; ++b)
    {
      auto& [from, to] = BlockVariables[size_t(b)];
      for (long long i = count * b / blocks; i < count * (b + 1) / blocks; ++i)
        for (int v : Simplices[Involved[size_t(i)]])
          if (VariableOf[v] >= 0)
          {
            from = std::min(from, VariableOf[v]);
            to = std::max(to, VariableOf[v] + 1);
          }
      from = std::min(from, to);
    }
  }

  double Eps = 1e-6;
  double Best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd BestX;

private:
  // Involved simplex i's inverse rest shape, scaled, and its weight.
  Mat<D> InverseRestOf(size_t i, double& weight) const
  {
    if (!Patterned)
    {
      weight = Weight[i];
      return InverseRest[i];
    }
    const size_t s = size_t(Involved[i]), n = PatternInverse.size();
    const Vec<D>& length = Patterned->Lengths[s / n];
    weight = PatternWeight[s % n] * length.prod();
    return PatternInverse[s % n] * length.cwiseInverse().asDiagonal();
  }

  std::vector<Vec<D>>& Image;
  const std::vector<std::array<int, D + 1>>& Simplices;
  const std::vector<int>& Region;
  const std::vector<int>& VariableOf;
  const std::vector<int>& Involved;
  const std::vector<Freedom<D>>& Slide;
  double Theta, MinimumQuality;
  const PatternShapes<D>* Patterned;
  std::vector<double> Weight, PatternWeight;
  std::vector<Mat<D>> InverseRest, PatternInverse;
  std::vector<std::pair<int, int>> BlockVariables;
};

// Minimizes the region's energy with the article's decreasing regularization; returns the steps.
// Stops when the map is injective and the energy settles (the article's test), or when for
// `options.StallSteps` steps the folded simplices have not become fewer nor the worst det J
// risen by 2%: boundary values that admit no injective map (a rim through a fold) would
// otherwise run every step.
template <int D>
int OptimizeRegion(RegionEnergy<D>& energy, const UntanglingOptions& options, int maximumSteps,
  const std::function<void(Eigen::VectorXd&)>& retract)
{
  const LBFGSpp::LBFGSParam<double> param = SolverParameters(1e-10, 1e-12, options.MaximumIterationsPerStep);
  LBFGSpp::LBFGSSolver<double> solver(param); // it keeps a reference to `param`
  Eigen::VectorXd x = energy.Variables(), gradient;
  double minDet = energy.MinimumDeterminant();
  energy.Eps = std::sqrt(1e-12 + 0.04 * std::pow(std::min(minDet, 0.0), 2));
  int fewestFolded = energy.Folded(), stalled = 0, step = 0;
  double worstDet = minDet;
  while (step < maximumSteps)
  {
    ++step;
    const double before = energy(x, gradient);
    energy.Best = before;
    energy.BestX = x;
    double fx = before;
    try
    {
      solver.minimize(energy, x, fx);
    }
    catch (const std::exception&)
    {
      // The line search gave up (a flat or a steep valley): keep the best point it evaluated.
    }
    x = energy.BestX;
    if (retract)
      retract(x);
    const double after = energy(x, gradient);
    minDet = energy.MinimumDeterminant();
    if (minDet > 0 && std::abs(before - after) <= 1e-5 * after)
      break;
    const int folded = energy.Folded();
    const bool progress = folded < fewestFolded || minDet > worstDet + 0.02 * std::abs(worstDet);
    stalled = progress ? 0 : stalled + 1;
    fewestFolded = std::min(fewestFolded, folded);
    worstDet = std::max(worstDet, minDet);
    if (stalled >= options.StallSteps)
      break;
    const double sigma = std::max(1 - after / before, 0.1);
    const double mu = (1 - sigma) * Chi(minDet, energy.Eps);
    energy.Eps = minDet < mu ? 2 * std::sqrt(mu * (mu - minDet)) : 1e-10;
  }
  energy.Apply(x);
  return step;
}

// A region's variables: each vertex's index among them (-1: not in the region) and the
// simplices that touch the region.
struct RegionIndex
{
  std::vector<int> VariableOf, Involved;
};

// Each involved simplex comes after those of the region's earlier vertices (the energy's sum
// follows this order, and with it the last digits of the result); found by counting per vertex,
// without lists of the simplices around each (0.17 GB on the O-grid at 25 per side).
template <int D>
RegionIndex IndexRegion(size_t vertices, const std::vector<std::array<int, D + 1>>& simplices, const std::vector<int>& region)
{
  RegionIndex index{ std::vector<int>(vertices, -1), {} };
  for (size_t i = 0; i < region.size(); ++i)
    index.VariableOf[region[i]] = int(i);
  const auto firstVariable = [&](const std::array<int, D + 1>& simplex) {
    int first = -1;
    for (int v : simplex)
      if (index.VariableOf[v] >= 0 && (first < 0 || index.VariableOf[v] < first))
        first = index.VariableOf[v];
    return first;
  };
  std::vector<size_t> next(region.size() + 1, 0);
  for (const auto& simplex : simplices)
    if (const int first = firstVariable(simplex); first >= 0)
      ++next[size_t(first) + 1];
  for (size_t i = 0; i < region.size(); ++i)
    next[i + 1] += next[i];
  index.Involved.resize(next.back());
  for (size_t s = 0; s < simplices.size(); ++s)
    if (const int first = firstVariable(simplices[s]); first >= 0)
      index.Involved[next[size_t(first)]++] = int(s);
  return index;
}

// Puts the region's sliding vertices back on their places and takes their directions anew
// (none without places).
template <int D>
std::function<void(Eigen::VectorXd&)> Retraction(
  const std::vector<int>& region, const SlidingPlaces<D>* places, std::vector<Freedom<D>>& sliding)
{
  if (!places)
    return {};
  return [&region, places, &sliding](Eigen::VectorXd& x) {
    for (size_t i = 0; i < region.size(); ++i)
    {
      const int v = region[i];
      x.template segment<D>(D * i) = places->Project(v, x.template segment<D>(D * i));
      if (!sliding.empty())
        sliding[v] = places->Directions(v, x.template segment<D>(D * i));
    }
  };
}

// Free vertices within `rings` simplex rings of the folded simplices.
template <int D>
std::vector<int> GrowRegion(const std::vector<Vec<D>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed, const CompressedRows& around, int rings, double minimumQuality)
{
  std::vector<char> in(image.size(), 0);
  std::vector<int> front;
  for (const auto& s : simplices)
  {
    bool free = false;
    for (int v : s)
      free |= !fixed[v];
    if (free && IsFolded<D>(image, s, minimumQuality))
      for (int v : s)
        if (!in[v])
        {
          in[v] = 1;
          front.push_back(v);
        }
  }
  for (int r = 0; r < rings && !front.empty(); ++r)
  {
    std::vector<int> next;
    for (int v : front)
      for (int s : around[v])
        for (int w : simplices[s])
          if (!in[w])
          {
            in[w] = 1;
            next.push_back(w);
          }
    front.swap(next);
  }
  std::vector<int> region;
  for (size_t v = 0; v < image.size(); ++v)
    if (in[v] && !fixed[v])
      region.push_back(int(v));
  return region;
}

// Vertex by vertex: each free vertex of a folded simplex moves (compass search) to raise the
// worst SignedQuality around it, never folding a simplex that was not, within its freedom and
// the ball of its neighbours. Unbounded, the search can run off: the raw signed measure grows
// as a vertex moves away from the faces opposite it, and one vertex's run widens its
// neighbours' search steps, pass after pass (fandisk at 3 per side: a hex vertex sent to 4e15).
template <int D>
void RepairFoldsLocally(std::vector<Vec<D>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed, const CompressedRows& around, const std::vector<Freedom<D>>& sliding,
  const SlidingPlaces<D>* places, double minimumQuality)
{
  for (int pass = 0; pass < 20; ++pass)
  {
    std::vector<char> candidate(image.size(), 0);
    for (const auto& s : simplices)
      if (IsFolded<D>(image, s, minimumQuality))
        for (int v : s)
          candidate[v] = candidate[v] || !fixed[v];
    int moved = 0;
    for (size_t v = 0; v < image.size(); ++v)
    {
      if (!candidate[v])
        continue;
      std::vector<char> wasFolded;
      double step = 0;
      int edges = 0;
      Vec<D> center = Vec<D>::Zero();
      for (int s : around[v])
      {
        wasFolded.push_back(IsFolded<D>(image, simplices[s], minimumQuality));
        for (int w : simplices[s])
          if (w != int(v))
          {
            step += (image[w] - image[v]).norm();
            center += image[w];
            ++edges;
          }
      }
      if (edges == 0)
        continue;
      // An injective place lies among the neighbours: the search stays in their ball.
      center /= double(edges);
      double reach = 0;
      for (int s : around[v])
        for (int w : simplices[s])
          if (w != int(v))
            reach = std::max(reach, (image[w] - center).norm());
      auto score = [&](const Vec<D>& x) {
        if ((x - center).norm() > reach)
          return -std::numeric_limits<double>::infinity();
        const Vec<D> old = image[v];
        image[v] = x;
        double worst = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < around[v].size(); ++i)
        {
          const auto& simplex = simplices[around[v][i]];
          const bool folds = !wasFolded[i] && IsFolded<D>(image, simplex, minimumQuality);
          worst = std::min(worst, folds ? -std::numeric_limits<double>::infinity() : SignedQuality<D>(image, simplex));
        }
        image[v] = old;
        return worst;
      };
      const Vec<D> start = image[v];
      auto project = [&](const Vec<D>& y) -> Vec<D> {
        if (places)
          return places->Project(int(v), y);
        return sliding.empty() ? y : Vec<D>(start + sliding[v] * (y - start));
      };
      Vec<D> x = image[v];
      if (CompassSearch(x, 0.5 * step / edges, score, project))
      {
        image[v] = x;
        ++moved;
      }
    }
    if (moved == 0)
      break;
  }
}
}

template <int D>
bool IsFolded(const std::vector<Vec<D>>& x, const std::array<int, D + 1>& s, double minimumQuality)
{
  if (minimumQuality <= 0)
    return ImageEdges<D>(x, s).determinant() <= 0;
  return SignedQuality<D>(x, s) <= minimumQuality;
}

std::vector<SimplexShape<3>> TetShapes(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets)
{
  std::vector<SimplexShape<3>> shapes;
  shapes.reserve(tets.size());
  for (const auto& t : tets)
  {
    SimplexShape<3> m = ImageEdges<3>(points, t);
    if (m.determinant() < 0) // the mirror image: the map is to keep the simplices' vertex order
      m.row(0) *= -1;
    shapes.push_back(m);
  }
  return shapes;
}

std::vector<SimplexShape<2>> TriangleShapes(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<SimplexShape<2>> shapes;
  shapes.reserve(triangles.size());
  for (const auto& t : triangles)
  {
    const Vec3 a = points[t[1]] - points[t[0]], b = points[t[2]] - points[t[0]];
    const double la = a.norm();
    SimplexShape<2> m;
    if (la > 0)
    {
      const Vec3 x = a / la, n = a.cross(b), y = n.cross(a).normalized();
      m << la, b.dot(x), 0, n.norm() > 0 ? b.dot(y) : 0;
    }
    else
      m.setZero();
    shapes.push_back(m);
  }
  return shapes;
}

UntanglingOptions FaceMapUntangling()
{
  return UntanglingOptions{};
}

UntanglingOptions CellMapUntangling(bool remeshFoldedCells)
{
  UntanglingOptions options;
  options.Optimize = false;
  options.RemeshFoldedCells = remeshFoldedCells;
  return options;
}

template <int D>
int CountFolded(const std::vector<Eigen::Matrix<double, D, 1>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed, double minimumQuality)
{
  int folded = 0;
  for (const auto& s : simplices)
  {
    bool free = false;
    for (int v : s)
      free |= !fixed[v];
    folded += free && IsFolded<D>(image, s, minimumQuality) ? 1 : 0;
  }
  return folded;
}

template <int D>
UntanglingResult UntangleMap(std::vector<Eigen::Matrix<double, D, 1>>& image,
  const std::vector<std::array<int, D + 1>>& simplices, const std::vector<char>& fixed,
  const RestShapes<D>& shapes, const UntanglingOptions& options, const std::vector<Freedom<D>>& slidingAtStart,
  const SlidingPlaces<D>* places)
{
  std::vector<Freedom<D>> sliding = slidingAtStart; // taken anew where vertices move on their places
  const double quality = options.MinimumQuality;
  UntanglingResult result;
  result.Folded = result.FoldedBefore = CountFolded<D>(image, simplices, fixed, quality);
  if (result.Folded == 0)
    return result;
  const CompressedRows around = SimplicesAround<D>(image.size(), simplices);
  // Mild folds (a vertex or two past a neighbour) go by moving single vertices, which leaves the
  // harmonic map as it is everywhere else.
  RepairFoldsLocally<D>(image, simplices, fixed, around, sliding, places, quality);
  result.Folded = CountFolded<D>(image, simplices, fixed, quality);
  if (result.Folded == 0 || !options.Optimize || !options.Feasible)
    return result;
  size_t freeVertices = 0;
  for (char f : fixed)
    freeVertices += f ? 0 : 1;
  // A region's result is kept when it has fewer folds, and the whole map's only when it has
  // none: partial attempts change the map near its folds only, where a failed whole-map
  // attempt would have distorted all of it.
  std::vector<Vec<D>> best = image;
  std::vector<Freedom<D>> bestSliding = sliding; // the directions where `best` has its vertices
  size_t previous = 0;
  for (int rings = std::max(1, options.InitialRings);; rings *= 3)
  {
    if (options.MaximumRings > 0 && rings > options.MaximumRings)
      break;
    const std::vector<int> region = GrowRegion<D>(image, simplices, fixed, around, rings, quality);
    if (region.empty() || region.size() == previous) // the folds' component is all in
      break;
    previous = region.size();
    const bool whole = region.size() == freeVertices;
    const RegionIndex index = IndexRegion<D>(image.size(), simplices, region);
    RegionEnergy<D> energy(image, simplices, region, index.VariableOf, index.Involved, shapes, sliding, options);
    const std::function<void(Eigen::VectorXd&)> retract = Retraction<D>(region, places, sliding);
    result.Steps +=
      OptimizeRegion<D>(energy, options, whole ? options.MaximumSteps : options.StepsPerPartialRegion, retract);
    result.Moved = int(region.size());
    const int folded = CountFolded<D>(image, simplices, fixed, quality);
    if (folded < result.Folded && (!whole || folded == 0))
    {
      result.Folded = folded;
      best = image;
      bestSliding = sliding;
    }
    else
    {
      image = best;
      sliding = bestSliding;
    }
    if (result.Folded == 0 || whole)
      break;
  }
  return result;
}

template <int D>
int SmoothMap(std::vector<Eigen::Matrix<double, D, 1>>& image, const std::vector<std::array<int, D + 1>>& simplices,
  const std::vector<char>& fixed, const RestShapes<D>& shapes, const UntanglingOptions& options,
  const std::vector<Freedom<D>>& sliding, const SlidingPlaces<D>* places, int iterations)
{
  // Every free vertex of a simplex moves.
  std::vector<char> inMesh(image.size(), 0);
  for (const auto& simplex : simplices)
    for (int v : simplex)
      inMesh[v] = 1;
  std::vector<int> region;
  for (size_t v = 0; v < image.size(); ++v)
    if (!fixed[v] && inMesh[v])
      region.push_back(int(v));
  if (region.empty() || CountFolded<D>(image, simplices, fixed, 0) > 0)
    return 0;
  const RegionIndex index = IndexRegion<D>(image.size(), simplices, region);
  RegionEnergy<D> energy(image, simplices, region, index.VariableOf, index.Involved, shapes, sliding, options);
  // The regularization at its floor: chi(det) is det where the map is injective, and the
  // energy's barrier at det = 0 keeps it so.
  energy.Eps = 1e-10;
  const LBFGSpp::LBFGSParam<double> param = SolverParameters(1e-8, 1e-9, iterations);
  LBFGSpp::LBFGSSolver<double> solver(param); // it keeps a reference to `param`
  Eigen::VectorXd x = energy.Variables(), gradient;
  double fx = energy(x, gradient); // also the best point so far
  int used = 0;
  try
  {
    used = solver.minimize(energy, x, fx);
  }
  catch (const std::exception&)
  {
    // The line search gave up: keep the best point it evaluated.
  }
  x = energy.BestX;
  std::vector<Freedom<D>> noDirections; // the caller takes them anew: no copy of them all here
  if (const auto retract = Retraction<D>(region, places, noDirections))
    retract(x);
  energy.Apply(x);
  return used;
}

template UntanglingResult UntangleMap<2>(std::vector<Vec2>&, const std::vector<std::array<int, 3>>&,
  const std::vector<char>&, const RestShapes<2>&, const UntanglingOptions&, const std::vector<Freedom<2>>&,
  const SlidingPlaces<2>*);
template UntanglingResult UntangleMap<3>(std::vector<Vec3>&, const std::vector<std::array<int, 4>>&,
  const std::vector<char>&, const RestShapes<3>&, const UntanglingOptions&, const std::vector<Freedom<3>>&,
  const SlidingPlaces<3>*);
template int SmoothMap<3>(std::vector<Vec3>&, const std::vector<std::array<int, 4>>&, const std::vector<char>&,
  const RestShapes<3>&, const UntanglingOptions&, const std::vector<Freedom<3>>&, const SlidingPlaces<3>*, int);
template int CountFolded<2>(const std::vector<Vec2>&, const std::vector<std::array<int, 3>>&, const std::vector<char>&, double);
template int CountFolded<3>(const std::vector<Vec3>&, const std::vector<std::array<int, 4>>&, const std::vector<char>&, double);
template bool IsFolded<2>(const std::vector<Vec2>&, const std::array<int, 3>&, double);
template bool IsFolded<3>(const std::vector<Vec3>&, const std::array<int, 4>&, double);
}

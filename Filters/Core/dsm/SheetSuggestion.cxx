// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/SheetSuggestion.h"

#include "dsm/Tetrahedralize.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace dsm
{
namespace
{
// The unit direction within `degrees` of which the most of `lengths` runs (the sign does not
// matter): the candidates are the directions themselves.
Vec3 DominantDirection(const std::vector<Vec3>& directions, const std::vector<double>& lengths, double degrees)
{
  const double within = std::cos(degrees * M_PI / 180);
  Vec3 best = Vec3::Zero();
  double bestScore = -1;
  // A sample of the candidates keeps this quadratic loop short on dense surfaces.
  const size_t stride = std::max<size_t>(1, directions.size() / 400);
  for (size_t c = 0; c < directions.size(); c += stride)
  {
    double score = 0;
    Vec3 sum = Vec3::Zero();
    for (size_t i = 0; i < directions.size(); ++i)
    {
      const double cosine = directions[c].dot(directions[i]);
      if (std::abs(cosine) >= within)
      {
        score += lengths[i];
        sum += (cosine < 0 ? -1.0 : 1.0) * lengths[i] * directions[i];
      }
    }
    if (score > bestScore)
    {
      bestScore = score;
      best = sum.normalized();
    }
  }
  return best;
}

// The points' eigen-decomposed covariance (eigenvalues ascending) and their mean.
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> Spread(const std::vector<Vec3>& points, Vec3& mean)
{
  mean = Vec3::Zero();
  for (const Vec3& p : points)
    mean += p;
  mean /= double(std::max<size_t>(1, points.size()));
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points)
    covariance += (p - mean) * (p - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance);
}

std::array<Vec3, 3> PrincipalAxes(const std::vector<Vec3>& points)
{
  Vec3 mean;
  const auto solver = Spread(points, mean);
  const Vec3 a = solver.eigenvectors().col(2), b = solver.eigenvectors().col(1);
  return { a, b, a.cross(b) };
}

// A closed feature arc as a circle: center, unit normal, radius, and how far its points are from
// that circle at most (relative to the radius).
struct Circle
{
  Vec3 Center = Vec3::Zero(), Normal = Vec3::UnitZ();
  double Radius = 0, Deviation = 1;
};

Circle FitCircle(const SurfaceMesh& surface, const std::vector<int>& arc)
{
  Circle c;
  std::vector<Vec3> points;
  for (size_t i = 0; i + 1 < arc.size(); ++i) // a closed loop repeats its first vertex last
    points.push_back(surface.Points[size_t(arc[i])]);
  if (points.size() < 4)
    return c;
  c.Normal = Spread(points, c.Center).eigenvectors().col(0);
  for (const Vec3& p : points)
    c.Radius += (p - c.Center).norm() / double(points.size());
  double worst = 0;
  for (const Vec3& p : points)
  {
    const Vec3 d = p - c.Center;
    const Vec3 inPlane = d - c.Normal * c.Normal.dot(d);
    worst = std::max({ worst, std::abs(inPlane.norm() - c.Radius), std::abs(c.Normal.dot(d)) });
  }
  c.Deviation = c.Radius > 0 ? worst / c.Radius : 1;
  return c;
}

// Where the sheets are checked: the domain's tets, the values of the sheets on them.
struct Checker
{
  const Domain& D;
  const ConfigurationThresholds& Thresholds;

  std::vector<Diagnostic> operator()(const std::vector<SheetSpec>& specs) const
  {
    std::vector<DualSheet> sheets;
    ConfigurationThresholds thresholds = Thresholds;
    thresholds.SheetNames.clear();
    for (const SheetSpec& spec : specs)
    {
      sheets.push_back(MakeDualSheet(spec, D.Surface));
      thresholds.SheetNames.push_back(spec.Name);
    }
    const SheetValues values = EvaluateSheets(sheets, D.Tets.Points);
    return CheckConfiguration(D.Tets, values, SheetIds(sheets), D.Features, thresholds);
  }
};

class Designer
{
public:
  Designer(const Domain& domain, const SuggestionOptions& options)
    : D(domain)
    , Options(options)
    , Edge(MeanEdgeLength(domain.Tets))
  {
  }

  // `everyGap`: the first planes lie between every two feature-node levels along each axis, not
  // only in the middle one.
  SuggestionResult Run(const ProgressCallback& progress, bool everyGap)
  {
    AddFirstSheets(everyGap);
    Improve(progress);
    if (progress)
      progress(1);
    return std::move(Result);
  }

private:
  // The frame, the sheets around circular rims, and planes across the axes not yet cut.
  void AddFirstSheets(bool everyGap)
  {
    Result.Frame = FeatureFrame(D.Surface, D.Features);
    AddRevolutionSheets();
    for (int axis = 0; axis < 3; ++axis)
      for (double level : Levels(Result.Frame[axis], everyGap))
      {
        if (!everyGap && HasPlaneAlong(Result.Frame[axis]))
          continue;
        std::ostringstream why;
        why.precision(4);
        why << "across axis " << axis << " at " << level << ", between feature levels";
        AddPlane(Result.Frame[axis], Result.Frame[axis] * level, why.str());
      }
  }

  // Round after round, one suggested sheet more (or one turned): of the first CandidatesPerRound
  // suggestions not yet tried, the one that leaves the fewest violations (then the fewest
  // ThinRegion and NodeNearSheet warnings) is taken, as long as it leaves no more violations than
  // there were: one that leaves as many splits the boundary so that the next ones can do more.
  // A suggestion that leaves more is not suggested again (an acute angle, four sheets in one
  // place, a region without a layout vertex: what it opens costs more than what it closes).
  void Improve(const ProgressCallback& progress)
  {
    Score current;
    if (!CheckFirstSheets(current))
      return;
    while (!current.Violations.empty() && Result.Rounds < Options.MaximumRounds)
    {
      if (progress)
        progress(double(Result.Rounds) / Options.MaximumRounds);
      if (int(Result.Sheets.size()) >= Options.MaximumSheets)
      {
        Result.Steps.push_back("at the most sheets, " + std::to_string(Options.MaximumSheets));
        break;
      }
      std::vector<Change> candidates = Candidates(current.Violations);
      if (candidates.empty())
      {
        Result.Steps.push_back("no further suggestion helps: " + std::to_string(current.Violations.size()) + " violation(s) left");
        break;
      }
      std::optional<std::pair<Change, Score>> best;
      std::vector<std::pair<Change, Score>> refused;
      for (const Change& change : candidates)
      {
        if (Result.Rounds >= Options.MaximumRounds)
          break;
        std::optional<Score> score = Evaluate(Applied(change));
        if (!score || score->Violations.size() > current.Violations.size())
        {
          TakenBack.push_back(change.Sheet);
          Result.Steps.push_back("tried " + change.Step + ": " +
            (score ? std::to_string(score->Violations.size()) + " violation(s) with it, " : std::string("it made the sheets impossible to check, ")) +
            std::to_string(current.Violations.size()) + " without");
          if (score)
            refused.emplace_back(change, std::move(*score));
          continue;
        }
        if (!best || score->Better(best->second))
          best.emplace(change, std::move(*score));
      }
      if (!best)
      {
        // Each was refused, and is not suggested again: two steps at once, else the next ones.
        TakeTwoSteps(refused, current);
        continue;
      }
      if (best->first.Replaces >= 0)
        TakenBack.push_back(Result.Sheets[size_t(best->first.Replaces)]);
      Result.Sheets = Applied(best->first);
      Result.Steps.push_back(best->first.Step + " (" + std::to_string(best->second.Violations.size()) + " violation(s) left)");
      current = std::move(best->second);
    }
    Result.Diagnostics = current.Diagnostics;
  }

  // What a check leaves: its diagnostics, the violations and the design warnings among them.
  struct Score
  {
    std::vector<Diagnostic> Diagnostics, Violations;
    size_t DesignWarnings = 0;
    bool Better(const Score& other) const
    {
      return Violations.size() != other.Violations.size() ? Violations.size() < other.Violations.size()
                                                          : DesignWarnings < other.DesignWarnings;
    }
  };

  // One sheet added, or one in place of another (C1's turn); what the step says.
  struct Change
  {
    SheetSpec Sheet;
    int Replaces = -1;
    std::string Step;
  };

  // A suggestion that leaves more violations can open the way for one that leaves fewer than
  // there were before both (a plane that splits a boundary face in two, each of which the next
  // plane makes clean). Of the round's refused suggestions the least bad is taken with each of
  // the first CandidatesPerRound suggestions it leaves; the best pair is kept if it leaves fewer
  // violations than the round began with. Returns whether one was.
  bool TakeTwoSteps(const std::vector<std::pair<Change, Score>>& refused, Score& current)
  {
    if (!Options.TwoSteps || refused.empty())
      return false;
    const auto first = std::min_element(refused.begin(), refused.end(),
      [](const auto& a, const auto& b) { return a.second.Better(b.second); });
    const std::vector<SheetSpec> before = Result.Sheets;
    Result.Sheets = Applied(first->first);
    std::optional<std::pair<Change, Score>> best;
    for (const Change& next : Candidates(first->second.Violations))
    {
      if (Result.Rounds >= Options.MaximumRounds)
        break;
      std::optional<Score> score = Evaluate(Applied(next));
      if (score && score->Violations.size() < current.Violations.size() && (!best || score->Better(best->second)))
        best.emplace(next, std::move(*score));
    }
    if (!best)
    {
      Result.Sheets = before;
      return false;
    }
    if (first->first.Replaces >= 0)
      TakenBack.push_back(before[size_t(first->first.Replaces)]);
    if (best->first.Replaces >= 0)
      TakenBack.push_back(Result.Sheets[size_t(best->first.Replaces)]);
    Result.Sheets = Applied(best->first);
    Result.Steps.push_back(first->first.Step + ", then " + best->first.Step + " (" +
      std::to_string(best->second.Violations.size()) + " violation(s) left)");
    current = std::move(best->second);
    return true;
  }

  std::optional<Score> Evaluate(const std::vector<SheetSpec>& sheets)
  {
    ++Result.Rounds;
    Score score;
    try
    {
      score.Diagnostics = Checker{ D, Options.Thresholds }(sheets);
    }
    catch (const InputError& e)
    {
      Result.Steps.push_back(std::string("the sheets cannot be checked: ") + e.what());
      return std::nullopt;
    }
    score.Violations = Violations(score.Diagnostics);
    for (const Diagnostic& d : score.Diagnostics)
      score.DesignWarnings += d.Type == DiagnosticType::ThinRegion || d.Type == DiagnosticType::NodeNearSheet;
    return score;
  }

  // The first sheets checked; where they cannot be, the last of them is left out, once.
  bool CheckFirstSheets(Score& score)
  {
    for (int attempt = 0; attempt < 2 && !Result.Sheets.empty(); ++attempt)
    {
      if (std::optional<Score> s = Evaluate(Result.Sheets))
      {
        score = std::move(*s);
        return true;
      }
      Result.Steps.push_back("left out sheet " + std::to_string(Result.Sheets.back().Id) + " '" + Result.Sheets.back().Name + "'");
      Result.Sheets.pop_back();
    }
    Result.Sheets.clear();
    return false;
  }

  std::vector<SheetSpec> Applied(const Change& change) const
  {
    std::vector<SheetSpec> sheets = Result.Sheets;
    if (change.Replaces >= 0)
      sheets[size_t(change.Replaces)] = change.Sheet;
    else
    {
      sheets.push_back(change.Sheet);
      sheets.back().Id = int(sheets.size()) - 1;
    }
    return sheets;
  }

  // Where planes across `axis` go: halfway between two feature-node levels (and the surface's
  // extremes) SmallestGapTets tet edges apart or more; every such gap, or only the one nearest
  // the middle of the extent (the middle itself without one).
  std::vector<double> Levels(const Vec3& axis, bool everyGap) const
  {
    const std::vector<double> levels = FeatureLevels(axis);
    const double middle = 0.5 * (levels.end()[-2] + levels.back());
    const std::vector<double> all = Gaps(levels);
    if (all.empty())
      return { middle };
    if (everyGap)
      return all;
    return { *std::min_element(all.begin(), all.end(),
      [middle](double a, double b) { return std::abs(a - middle) < std::abs(b - middle); }) };
  }

  bool HasPlaneAlong(const Vec3& normal) const
  {
    return std::any_of(Result.Sheets.begin(), Result.Sheets.end(), [&](const SheetSpec& s) {
      return s.Type == "plane" && std::abs(s.Normal.normalized().dot(normal)) > std::cos(M_PI / 180);
    });
  }

  // The circular rims (closed arcs within 5% of a circle) grouped by their axis (a body of
  // revolution, a hole's two ends): per group, planes square to the axis between the rims'
  // levels, cylinders between their radii, and two planes through the axis, square to each
  // other, that cross every rim (D4). What a designer does for a part turned on a lathe.
  void AddRevolutionSheets()
  {
    std::vector<Circle> circles;
    for (size_t a = 0; a < D.Features.Arcs.size(); ++a)
      if (D.Features.IsClosedLoop(a))
        if (const Circle c = FitCircle(D.Surface, D.Features.Arcs[a]); c.Deviation < 0.05 && c.Radius > 2 * Edge)
          circles.push_back(c);
    std::vector<char> grouped(circles.size(), 0);
    for (size_t i = 0; i < circles.size(); ++i)
    {
      if (grouped[i])
        continue;
      const Vec3 axis = circles[i].Normal, base = circles[i].Center;
      std::vector<double> levels, radii;
      for (size_t j = i; j < circles.size(); ++j)
      {
        const Vec3 offset = circles[j].Center - base;
        if (grouped[j] || std::abs(circles[j].Normal.dot(axis)) < std::cos(5 * M_PI / 180) ||
          (offset - axis * axis.dot(offset)).norm() > 2 * Edge)
          continue;
        grouped[j] = 1;
        levels.push_back(axis.dot(offset));
        radii.push_back(circles[j].Radius);
      }
      std::ostringstream what;
      what.precision(4);
      what << "the rims around (" << base.x() << ", " << base.y() << ", " << base.z() << ")";
      std::sort(levels.begin(), levels.end());
      const double at = axis.dot(base);
      const std::vector<double> alongAxis = FeatureLevels(axis);
      for (size_t k = 1; k < levels.size(); ++k)
      {
        const double low = at + levels[k - 1], high = at + levels[k];
        if (high - low < Options.SmallestGapTets * Edge || HasPlaneBetween(axis, low, high))
          continue;
        const double moved = GapMiddleNear(alongAxis, 0.5 * (low + high), low, high);
        AddPlane(axis, base + axis * (moved - at), "square to " + what.str() + ", between their levels");
      }
      const std::vector<double> between = Gaps(radii);
      for (double radius : between)
        AddCylinderSheet(base, axis, radius, "between the radii of " + what.str());
      if (between.empty())
        AddWallCylinder(base, axis, radii.front(), at + levels.front(), at + levels.back(), what.str());
      int across = 0;
      for (int a = 1; a < 3; ++a)
        if (std::abs(Result.Frame[a].dot(axis)) < std::abs(Result.Frame[across].dot(axis)))
          across = a;
      const Vec3 u = (Result.Frame[across] - axis * axis.dot(Result.Frame[across])).normalized(), v = axis.cross(u);
      const double reach = *std::min_element(radii.begin(), radii.end()) *
        std::cos(Options.AxisPlaneCrossingDegrees * M_PI / 180);
      for (const Vec3& n : { u, v })
      {
        const double moved = GapMiddleNear(FeatureLevels(n), n.dot(base), n.dot(base) - reach, n.dot(base) + reach);
        const Vec3 origin = base + n * (moved - n.dot(base));
        if (!Known(n, origin))
          AddPlane(n, origin, "through the axis of " + what.str());
      }
    }
  }

  // Where a plane near `offset` goes: the middle of the gap between `levels` (FeatureLevels along
  // its normal) nearest to `offset`, if one lies in [low, high]; else `offset` itself.
  double GapMiddleNear(const std::vector<double>& levels, double offset, double low, double high) const
  {
    double best = offset, distance = std::numeric_limits<double>::infinity();
    for (double middle : Gaps(levels))
      if (middle >= low && middle <= high && std::abs(middle - offset) < distance)
      {
        distance = std::abs(middle - offset);
        best = middle;
      }
    return best;
  }

  // The feature nodes' levels along `normal` and the surface's extremes.
  std::vector<double> FeatureLevels(const Vec3& normal) const { return Extremes(normal, NodeLevels(normal)); }

  // The feature nodes' levels along `normal`.
  std::vector<double> NodeLevels(const Vec3& normal) const
  {
    std::vector<double> levels;
    for (int v : D.Features.Nodes)
      levels.push_back(normal.dot(D.Surface.Points[size_t(v)]));
    return levels;
  }

  // `levels` and the surface's extremes along `normal` (the last two).
  std::vector<double> Extremes(const Vec3& normal, std::vector<double> levels) const
  {
    double first = std::numeric_limits<double>::infinity(), last = -first;
    for (const Vec3& p : D.Surface.Points)
    {
      first = std::min(first, normal.dot(p));
      last = std::max(last, normal.dot(p));
    }
    levels.push_back(first);
    levels.push_back(last);
    return levels;
  }

  // A plane through `origin` that would pass nearer a feature node than NodeNearSheet allows
  // moves to the middle of the nearest gap between node levels (a layer that thin squeezes the
  // node's boundary dual face: joint's plane 0.009 from the nodes of arc 17 left flat hexes at 3
  // per side).
  Vec3 AwayFromNodes(const Vec3& normal, const Vec3& origin) const
  {
    std::vector<double> levels = NodeLevels(normal);
    const double offset = normal.dot(origin), near = Options.Thresholds.NodeNearSheetTets * Edge;
    if (std::none_of(levels.begin(), levels.end(), [&](double level) { return std::abs(level - offset) < near; }))
      return origin;
    const double inf = std::numeric_limits<double>::infinity();
    return origin + normal * (GapMiddleNear(Extremes(normal, std::move(levels)), offset, -inf, inf) - offset);
  }

  // A plane square to `normal` whose offset lies in (low, high).
  bool HasPlaneBetween(const Vec3& normal, double low, double high) const
  {
    return std::any_of(Result.Sheets.begin(), Result.Sheets.end(), [&](const SheetSpec& s) {
      const double offset = normal.dot(s.Origin);
      return s.Type == "plane" && std::abs(s.Normal.normalized().dot(normal)) > std::cos(M_PI / 180) &&
        offset > low && offset < high;
    });
  }

  // A rim of one radius is a hole's (the boundary's normals there point to the axis) or a boss's
  // edge: a cylinder goes in the middle of the wall around it, between the rim's radius and the
  // nearest other boundary on the material's side within the rims' levels (the axis itself for a
  // solid boss), as a designer puts an O-grid's ring around a hole.
  void AddWallCylinder(const Vec3& base, const Vec3& axis, double radius, double low, double high, const std::string& what)
  {
    const auto& tets = D.Tets;
    double side = 0, nearest = std::numeric_limits<double>::infinity(), inner = 0;
    for (const auto& t : tets.BoundaryTriangles)
    {
      const Vec3 &a = tets.Points[size_t(t[0])], &b = tets.Points[size_t(t[1])], &c = tets.Points[size_t(t[2])];
      const Vec3 centroid = (a + b + c) / 3, normal = (b - a).cross(c - a);
      const double level = axis.dot(centroid);
      if (level <= low + 0.5 * Edge || level >= high - 0.5 * Edge)
        continue;
      const Vec3 radial = centroid - base - axis * axis.dot(centroid - base);
      const double rho = radial.norm();
      if (std::abs(rho - radius) < 0.5 * Edge)
        side += normal.dot(radial) / std::max(rho, 1e-12);
      else if (rho > radius)
        nearest = std::min(nearest, rho);
      else
        inner = std::max(inner, rho);
    }
    const bool hole = side < 0;
    const double wall = hole ? nearest : inner;
    if (!std::isfinite(wall) || std::abs(wall - radius) < Options.SmallestGapTets * Edge)
      return;
    AddCylinderSheet(base, axis, 0.5 * (radius + wall),
      std::string("in the wall ") + (hole ? "around the hole of " : "inside the boss of ") + what);
  }

  // The middles of the gaps of at least two tet edges between sorted values.
  std::vector<double> Gaps(std::vector<double> values) const
  {
    std::sort(values.begin(), values.end());
    std::vector<double> middles;
    for (size_t k = 1; k < values.size(); ++k)
      if (values[k] - values[k - 1] >= Options.SmallestGapTets * Edge)
        middles.push_back(0.5 * (values[k] + values[k - 1]));
    return middles;
  }

  // The normal turned onto the nearest frame axis where it is within SnapDegrees of it.
  Vec3 Snapped(const Vec3& normal, int& axisOut) const
  {
    axisOut = -1;
    double bestCosine = std::cos(Options.SnapDegrees * M_PI / 180);
    Vec3 result = normal.normalized();
    for (int a = 0; a < 3; ++a)
    {
      const double c = normal.normalized().dot(Result.Frame[a]);
      if (std::abs(c) >= bestCosine)
      {
        bestCosine = std::abs(c);
        result = c < 0 ? Vec3(-Result.Frame[a]) : Result.Frame[a];
        axisOut = a;
      }
    }
    return result;
  }

  // A plane already there or tried before: the same normal (within a degree) and offset (within
  // half a tet edge).
  bool Known(const Vec3& normal, const Vec3& origin) const
  {
    return KnownAs([&](const SheetSpec& s) {
      return s.Type == "plane" && std::abs(s.Normal.normalized().dot(normal)) > std::cos(M_PI / 180) &&
        std::abs(s.Normal.normalized().dot(origin - s.Origin)) < 0.5 * Edge;
    });
  }

  // The same for a cylinder: radius within half a tet edge, axis within 5 degrees and a tet edge.
  bool KnownCylinder(const Vec3& center, const Vec3& axis, double radius) const
  {
    return KnownAs([&](const SheetSpec& s) {
      const Vec3 offset = s.Origin - center;
      return s.Type == "cylinder" && std::abs(s.Radius - radius) < 0.5 * Edge &&
        std::abs(s.Axis.normalized().dot(axis)) > std::cos(5 * M_PI / 180) &&
        (offset - axis * axis.dot(offset)).norm() < Edge;
    });
  }

  template <class Same>
  bool KnownAs(const Same& same) const
  {
    return std::any_of(Result.Sheets.begin(), Result.Sheets.end(), same) ||
      std::any_of(TakenBack.begin(), TakenBack.end(), same);
  }

  SheetSpec Cylinder(const Vec3& center, const Vec3& axis, double radius, const std::string& why) const
  {
    SheetSpec cylinder;
    cylinder.Type = "cylinder";
    cylinder.Id = int(Result.Sheets.size());
    cylinder.Origin = center;
    cylinder.Axis = axis;
    cylinder.Radius = radius;
    std::ostringstream name;
    name.precision(4);
    name << "cylinder r=" << radius << " " << why;
    cylinder.Name = name.str();
    return cylinder;
  }

  SheetSpec Plane(const Vec3& normal, const Vec3& origin, const std::string& why) const
  {
    SheetSpec plane;
    plane.Type = "plane";
    plane.Id = int(Result.Sheets.size());
    plane.Normal = normal.normalized();
    plane.Origin = origin;
    std::ostringstream name;
    name.precision(4);
    name << "plane " << why;
    plane.Name = name.str();
    return plane;
  }

  void AddCylinderSheet(const Vec3& center, const Vec3& axis, double radius, const std::string& why)
  {
    Push(Cylinder(center, axis, radius, why));
  }

  void AddPlane(const Vec3& normal, const Vec3& origin, const std::string& why) { Push(Plane(normal, origin, why)); }

  void Push(const SheetSpec& sheet)
  {
    Result.Sheets.push_back(sheet);
    Result.Steps.push_back("added sheet " + std::to_string(sheet.Id) + ": " + sheet.Name);
  }

  Change Added(const SheetSpec& sheet) const
  {
    return { sheet, -1, "added sheet " + std::to_string(sheet.Id) + ": " + sheet.Name };
  }

  // Closed arcs that are circles cannot be told from their surroundings by planes: two concentric
  // ones in a plane (a tube's end) get a cylinder between them, on their axis; a single one (a
  // hole's rim, a boss) a coaxial cylinder half a radius outside it, else inside it. The first
  // not yet there nor tried.
  std::optional<Change> CylinderFor(const Diagnostic& d) const
  {
    std::vector<Circle> circles;
    for (int a : d.Arcs)
      if (D.Features.IsClosedLoop(size_t(a)))
        if (const Circle c = FitCircle(D.Surface, D.Features.Arcs[size_t(a)]); c.Deviation < 0.05)
          circles.push_back(c);
    std::vector<std::pair<Circle, double>> candidates; // circle, radius
    for (size_t i = 0; i < circles.size(); ++i)
      for (size_t j = i + 1; j < circles.size(); ++j)
      {
        const Circle &a = circles[i], &b = circles[j];
        const double gap = std::abs(a.Radius - b.Radius);
        if (std::abs(a.Normal.dot(b.Normal)) > std::cos(5 * M_PI / 180) && (a.Center - b.Center).norm() < 0.5 * gap &&
          gap >= Options.SmallestGapTets * Edge)
          candidates.emplace_back(a, 0.5 * (a.Radius + b.Radius));
      }
    for (const Circle& c : circles)
      for (double factor : { 1.5, 0.5 })
        if (std::abs(factor - 1) * c.Radius >= Options.SmallestGapTets * Edge)
          candidates.emplace_back(c, factor * c.Radius);
    for (const auto& [circle, radius] : candidates)
    {
      if (KnownCylinder(circle.Center, circle.Normal, radius))
        continue;
      std::ostringstream why;
      why << "around arcs";
      for (int arc : d.Arcs)
        why << " " << arc;
      why << ", for " << ToString(d.Type);
      return Added(Cylinder(circle.Center, circle.Normal, radius, why.str()));
    }
    return std::nullopt;
  }

  // The violation's suggested plane, turned onto the frame where it is near it; on the frame,
  // also moved away from the feature-node levels it would pass too near (AwayFromNodes).
  std::vector<Change> PlanesFor(const Diagnostic& d) const
  {
    SheetSpec suggested = ParseSheetSpec(d.SuggestedSheet, 0);
    if (d.ReplacesSheet >= 0)
    {
      if (size_t(d.ReplacesSheet) >= Result.Sheets.size() || Known(suggested.Normal, suggested.Origin))
        return {};
      const SheetSpec& old = Result.Sheets[size_t(d.ReplacesSheet)];
      suggested.Id = old.Id;
      suggested.Name = old.Name + ", turned for C1";
      return { { suggested, d.ReplacesSheet,
        "turned sheet " + std::to_string(old.Id) + " '" + old.Name + "' about its line with the other sheet of a C1" } };
    }
    int axis = -1;
    const Vec3 normal = Snapped(suggested.Normal, axis);
    std::vector<Vec3> origins{ suggested.Origin };
    if (axis >= 0)
      origins.push_back(AwayFromNodes(normal, suggested.Origin));
    std::vector<Change> changes;
    for (const Vec3& origin : origins)
    {
      if (Known(normal, origin) || (!changes.empty() && std::abs(normal.dot(origin - changes.front().Sheet.Origin)) < 0.5 * Edge))
        continue;
      std::ostringstream why;
      why.precision(4);
      if (axis >= 0)
        why << "across axis " << axis << " at " << normal.dot(origin) * (normal.dot(Result.Frame[axis]) < 0 ? -1 : 1) << ", ";
      why << "for " << ToString(d.Type);
      for (int a : d.Arcs)
        why << " arc " << a;
      for (int n : d.Nodes)
        why << " node " << n;
      changes.push_back(Added(Plane(normal, origin, why.str())));
    }
    return changes;
  }

  // The first CandidatesPerRound distinct suggestions not yet there nor tried: cylinders around
  // circular arcs first, then each violation's suggested sheet, in the order of the violations
  // (the probable cause first).
  std::vector<Change> Candidates(const std::vector<Diagnostic>& violations) const
  {
    std::vector<Change> candidates;
    const auto same = [](const SheetSpec& a, const SheetSpec& b) {
      return a.Type == b.Type && (a.Origin - b.Origin).norm() < 1e-9 && (a.Normal - b.Normal).norm() < 1e-9 &&
        (a.Axis - b.Axis).norm() < 1e-9 && std::abs(a.Radius - b.Radius) < 1e-9;
    };
    const auto add = [&](const Change& c) {
      if (int(candidates.size()) < Options.CandidatesPerRound &&
        std::none_of(candidates.begin(), candidates.end(), [&](const Change& o) { return same(o.Sheet, c.Sheet); }))
        candidates.push_back(c);
    };
    for (const Diagnostic& d : violations)
      if (d.Type != DiagnosticType::D4)
        if (const std::optional<Change> c = CylinderFor(d))
          add(*c);
    for (const Diagnostic& d : violations)
      if (!d.SuggestedSheet.empty())
        for (const Change& c : PlanesFor(d))
          add(c);
    return candidates;
  }

  const Domain& D;
  const SuggestionOptions& Options;
  const double Edge;
  SuggestionResult Result;
  std::vector<SheetSpec> TakenBack; // tried and refused, or replaced: not suggested again
};
}

std::array<Vec3, 3> FeatureFrame(const SurfaceMesh& surface, const FeatureGraph& features)
{
  std::vector<Vec3> directions;
  std::vector<double> lengths;
  for (const auto& arc : features.Arcs)
    for (size_t i = 1; i < arc.size(); ++i)
    {
      const Vec3 e = surface.Points[size_t(arc[i])] - surface.Points[size_t(arc[i - 1])];
      if (e.norm() > 0)
      {
        directions.push_back(e.normalized());
        lengths.push_back(e.norm());
      }
    }
  if (directions.empty())
    return PrincipalAxes(surface.Points);
  const Vec3 first = DominantDirection(directions, lengths, 5);
  // The rest, square to the first within 10 degrees, projected onto the plane square to it.
  std::vector<Vec3> square;
  std::vector<double> squareLengths;
  for (size_t i = 0; i < directions.size(); ++i)
  {
    const Vec3 p = directions[i] - first * first.dot(directions[i]);
    if (std::abs(first.dot(directions[i])) < std::sin(10 * M_PI / 180) && p.norm() > 0)
    {
      square.push_back(p.normalized());
      squareLengths.push_back(lengths[i]);
    }
  }
  Vec3 second = square.empty() ? Vec3::Zero() : DominantDirection(square, squareLengths, 5);
  second = second - first * first.dot(second);
  if (!(second.norm() > 1e-6))
  {
    // No edge square to the first: the principal axes of the points, square to it.
    const auto axes = PrincipalAxes(surface.Points);
    second = axes[0] - first * first.dot(axes[0]);
    if (!(second.norm() > 1e-6))
      second = axes[1] - first * first.dot(axes[1]);
  }
  second.normalize();
  return { first, second, first.cross(second) };
}

SuggestionResult SuggestSheets(const Domain& domain, const SuggestionOptions& options, const ProgressCallback& progress)
{
  // The middle planes first (fewer hexes); where they lead to no valid design, every gap.
  SuggestionResult middle = Designer(domain, options).Run(ProgressPart(progress, 0, 0.5), false);
  if (middle.Valid())
    return middle;
  SuggestionResult every = Designer(domain, options).Run(ProgressPart(progress, 0.5, 1), true);
  const auto count = [](const SuggestionResult& r) { return Violations(r.Diagnostics).size(); };
  if (every.Valid() || count(every) < count(middle))
  {
    every.Steps.insert(every.Steps.begin(), "with a plane in the middle gap of each axis: " + std::to_string(count(middle)) +
        " violation(s) left; so a plane in every gap:");
    every.Rounds += middle.Rounds;
    return every;
  }
  middle.Rounds += every.Rounds;
  return middle;
}
}

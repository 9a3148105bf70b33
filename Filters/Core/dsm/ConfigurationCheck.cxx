// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/ConfigurationCheck.h"

#include "dsm/HexLayout.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/HexMeshTopology.h"
#include "dsm/RegionWidth.h"
#include "dsm/SheetConfiguration.h"

#include "dsm/Tetrahedralize.h"

#include <Eigen/LU>

#include <algorithm>
#include <optional>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <iomanip>
#include <sstream>

namespace dsm
{
const char* ToString(DiagnosticType type)
{
  switch (type)
  {
    case DiagnosticType::C1: return "C1";
    case DiagnosticType::C2: return "C2";
    case DiagnosticType::C3: return "C3";
    case DiagnosticType::C4: return "C4";
    case DiagnosticType::D1: return "D1";
    case DiagnosticType::D2: return "D2";
    case DiagnosticType::D3: return "D3";
    case DiagnosticType::D4: return "D4";
    case DiagnosticType::D5: return "D5";
    case DiagnosticType::D6: return "D6";
    case DiagnosticType::SheetOutsideVolume: return "SheetOutsideVolume";
    case DiagnosticType::SheetOnBoundary: return "SheetOnBoundary";
    case DiagnosticType::ThinRegion: return "ThinRegion";
    case DiagnosticType::NodeNearSheet: return "NodeNearSheet";
  }
  return "?";
}

namespace
{
std::string FormatIds(const char* what, const std::vector<int>& ids)
{
  std::ostringstream s;
  s << what << (ids.size() == 1 ? " " : "s ");
  for (size_t i = 0; i < ids.size(); ++i)
    s << (i ? ", " : "") << ids[i];
  return s.str();
}

class Checker
{
public:
  Checker(const TetMesh& mesh, const SheetValues& values, const std::vector<int>& ids, const DualStructure& dual,
    const FeatureGraph& features, const ConfigurationThresholds& thresholds)
    : Mesh(mesh), Values(values), Ids(ids), Dual(dual), Features(features), Thresholds(thresholds)
  {
  }

  std::vector<Diagnostic> Run()
  {
    CheckSheetsCutVolume();
    CheckSheetsOnBoundary();
    CheckAngles();
    CheckCrowdedIntersections();
    CheckRegionsHaveVertices();
    CheckRepeatedTriplets();
    CheckRepeatedBoundaryPairs();
    CheckClosedBoundaryCurves();
    CheckRegionWidths();
    if (!Thresholds.FeaturesKnown)
    {
      MarkProbableCause();
      return std::move(Result);
    }
    if (!Features.Nodes.empty() || !Features.Arcs.empty())
      CheckFeatures();
    CheckCornersOnSmoothBoundary();
    CheckNodesNearSheets();
    MarkProbableCause();
    return std::move(Result);
  }

private:
  const TetMesh& Mesh;
  const SheetValues& Values;
  const std::vector<int>& Ids;
  const DualStructure& Dual;
  const FeatureGraph& Features;
  const ConfigurationThresholds& Thresholds;
  std::vector<Diagnostic> Result;
  std::set<ElementCode> CrossedDualEdges; // boundary dual edges that feature arcs cross

  // Where C2-C4 hold, each code names one element of the dual structure.
  bool CodesNameOneElement() const
  {
    return std::none_of(Result.begin(), Result.end(), [](const Diagnostic& d) {
      return !d.Warning && (d.Type == DiagnosticType::C2 || d.Type == DiagnosticType::C3 || d.Type == DiagnosticType::C4);
    });
  }

  static std::vector<int> Sorted(std::vector<int> indices)
  {
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    return indices;
  }

  // "sheets 0 'boss wall', 3 'slab'" (IDs, and names where the thresholds give them).
  std::string SheetList(const std::vector<int>& sortedIndices) const
  {
    std::ostringstream s;
    s << (sortedIndices.size() == 1 ? "sheet " : "sheets ");
    for (size_t k = 0; k < sortedIndices.size(); ++k)
    {
      const size_t i = size_t(sortedIndices[k]);
      s << (k ? ", " : "") << Ids[i];
      if (i < Thresholds.SheetNames.size() && !Thresholds.SheetNames[i].empty())
        s << " '" << Thresholds.SheetNames[i] << "'";
    }
    return s.str();
  }

  void Add(DiagnosticType type, const Vec3& location, std::vector<int> sheetIndices, std::vector<int> arcs,
    std::vector<int> nodes, const std::string& what, bool warning = false)
  {
    const std::vector<int> indices = Sorted(std::move(sheetIndices));
    std::vector<int> ids;
    for (int i : indices)
      ids.push_back(Ids[size_t(i)]);
    Diagnostic d{ type, location, ids, std::move(arcs), std::move(nodes), {}, warning };
    std::ostringstream s;
    s << ToString(type) << (warning ? " warning: " : ": ") << what;
    if (!d.Sheets.empty()) s << "; " << SheetList(indices);
    if (!d.Arcs.empty()) s << "; " << FormatIds("feature arc", d.Arcs);
    if (!d.Nodes.empty()) s << "; " << FormatIds("feature node", d.Nodes);
    s << "; at " << FormatPoint(location);
    d.Message = s.str();
    Result.push_back(std::move(d));
  }

  // A sheet on a boundary face (a plane through a cube's face) has its function 0 there: the
  // sign extraction takes such points to one side, so the sheet neither cuts the volume there nor
  // bounds a region, whatever the user meant. Warned per sheet, with the area and its middle.
  void CheckSheetsOnBoundary()
  {
    for (size_t s = 0; s < Values.size(); ++s)
    {
      const auto& v = Values[s];
      double largest = 0;
      for (double x : v)
        largest = std::max(largest, std::abs(x));
      const double tolerance = Thresholds.OnBoundaryTolerance * largest;
      double area = 0;
      Vec3 weighted = Vec3::Zero();
      int triangles = 0;
      for (const auto& tri : Mesh.BoundaryTriangles)
      {
        if (!(std::abs(v[size_t(tri[0])]) <= tolerance && std::abs(v[size_t(tri[1])]) <= tolerance &&
              std::abs(v[size_t(tri[2])]) <= tolerance))
          continue;
        const Vec3 &a = Mesh.Points[size_t(tri[0])], &b = Mesh.Points[size_t(tri[1])], &c = Mesh.Points[size_t(tri[2])];
        const double at = 0.5 * (b - a).cross(c - a).norm();
        area += at;
        weighted += at * (a + b + c) / 3;
        ++triangles;
      }
      if (triangles == 0)
        continue;
      std::ostringstream what;
      what << "the sheet lies on the boundary over " << triangles << " boundary triangles (area " << area
           << "): there it neither cuts the volume nor bounds a region; move it inside by a tet edge or more, or "
              "remove it if that face needs no layer of its own";
      Add(DiagnosticType::SheetOnBoundary, area > 0 ? Vec3(weighted / area) : Mesh.Points[size_t(Mesh.BoundaryTriangles[0][0])],
        { int(s) }, {}, {}, what.str(), true);
    }
  }

  // The suggested sheet of the last diagnostic added: a plane through `origin` with this normal
  // (one that separates two points: through their middle, along their difference).
  void SuggestPlane(const Vec3& origin, const Vec3& normal)
  {
    if (!(normal.norm() > 0) || Result.empty())
      return;
    SheetSpec plane;
    plane.Type = "plane";
    plane.Id = Ids.empty() ? 0 : *std::max_element(Ids.begin(), Ids.end()) + 1;
    plane.Name = std::string("suggested for ") + ToString(Result.back().Type);
    plane.Origin = origin;
    plane.Normal = normal.normalized();
    Diagnostic& d = Result.back();
    d.SuggestedSheet = WriteSheetSpec(plane);
    d.Message += "; suggested sheet: " + d.SuggestedSheet;
  }
  void SuggestBetween(const Vec3& a, const Vec3& b) { SuggestPlane(0.5 * (a + b), b - a); }

  // The gradient of sheet `s`'s values, linear on tet `t`.
  Vec3 GradientIn(int s, int t) const
  {
    const auto& tet = Mesh.Tets[size_t(t)];
    Eigen::Matrix3d edges;
    Eigen::Vector3d rise;
    for (int k = 1; k < 4; ++k)
    {
      edges.row(k - 1) = (Mesh.Points[size_t(tet[k])] - Mesh.Points[size_t(tet[0])]).transpose();
      rise[k - 1] = Values[size_t(s)][size_t(tet[k])] - Values[size_t(s)][size_t(tet[0])];
    }
    return edges.fullPivLu().solve(rise);
  }

  // Whether sheet `s`'s values are affine over the domain (a plane's: its gradient in tet `t`
  // predicts them at every point), so that a plane can take its place.
  bool IsPlanar(int s, int t) const
  {
    const Vec3 g = GradientIn(s, t);
    const auto& values = Values[size_t(s)];
    const size_t p0 = size_t(Mesh.Tets[size_t(t)][0]);
    double scale = 0;
    for (double v : values)
      scale = std::max(scale, std::abs(v));
    const size_t stride = std::max<size_t>(1, values.size() / 64);
    for (size_t p = 0; p < values.size(); p += stride)
      if (std::abs(values[p0] + g.dot(Mesh.Points[p] - Mesh.Points[p0]) - values[p]) > 1e-6 * scale)
        return false;
    return true;
  }

  // C1 (the last diagnostic added): one of the two sheets as a plane through `where`, turned about
  // their intersection line (their tangent planes in tet `t`) until the two meet at 90 degrees, in
  // place of it. The one turned is a plane itself, the later one if both are; none where neither
  // is (a plane in place of a curved sheet would be another design).
  void SuggestTurn(int first, int second, int t, const Vec3& where)
  {
    const int turned = IsPlanar(second, t) ? second : IsPlanar(first, t) ? first : -1;
    if (turned < 0)
      return;
    const int kept = turned == second ? first : second;
    const Vec3 a = GradientIn(kept, t), b = GradientIn(turned, t);
    if (!(a.norm() > 0) || !(b.norm() > 0))
      return;
    const Vec3 n = b.normalized() - a.normalized() * a.normalized().dot(b.normalized());
    if (!(n.norm() > 1e-9))
      return;
    SheetSpec plane;
    plane.Type = "plane";
    plane.Id = Ids[size_t(turned)];
    plane.Name = "sheet " + std::to_string(plane.Id) + " turned to meet sheet " + std::to_string(Ids[size_t(kept)]) +
      " at 90 degrees";
    plane.Origin = where;
    plane.Normal = n.normalized();
    Diagnostic& d = Result.back();
    d.SuggestedSheet = WriteSheetSpec(plane);
    d.ReplacesSheet = plane.Id;
    d.Message += "; suggested sheet, in place of " + SheetList({ turned }) + ": " + d.SuggestedSheet;
  }

  // The arc's middle by length and its direction there.
  std::pair<Vec3, Vec3> MiddleOfArc(const std::vector<int>& arc) const
  {
    double length = 0;
    for (size_t i = 0; i + 1 < arc.size(); ++i)
      length += (Mesh.Points[size_t(arc[i + 1])] - Mesh.Points[size_t(arc[i])]).norm();
    double walked = 0;
    for (size_t i = 0; i + 1 < arc.size(); ++i)
    {
      const Vec3 a = Mesh.Points[size_t(arc[i])], b = Mesh.Points[size_t(arc[i + 1])];
      const double step = (b - a).norm();
      if (walked + step >= 0.5 * length && step > 0)
        return { a + (0.5 * length - walked) / step * (b - a), b - a };
      walked += step;
    }
    return { Mesh.Points[size_t(arc.front())], Vec3::Zero() };
  }

  // One sheet in most violations (at least 3, half of them, weighing more than any other sheet) is their
  // probable cause (a cylinder too large cuts everything): its violations come first, the first
  // saying so at its end and the others marked as going with it (the type stays first).
  void MarkProbableCause()
  {
    // A violation counts for each sheet it names, by 1 / the sheets it names: the one sheet a
    // region's bounding sheets all share is not the cause because it bounds everything.
    std::map<int, int> count;
    std::map<int, double> score;
    int violations = 0;
    for (const Diagnostic& d : Result)
      if (!d.Warning)
      {
        ++violations;
        for (int id : d.Sheets)
        {
          ++count[id];
          score[id] += 1.0 / double(d.Sheets.size());
        }
      }
    int cause = -1;
    double best = 0, second = 0;
    for (const auto& [id, s] : score)
      if (s > best)
      {
        second = best;
        best = s;
        cause = id;
      }
      else
        second = std::max(second, s);
    const int most = cause >= 0 ? count[cause] : 0;
    if (most < 3 || 2 * most < violations || !(best > second + 1e-9))
      return;
    const auto index = size_t(std::find(Ids.begin(), Ids.end(), cause) - Ids.begin());
    const std::string name = SheetList({ int(index) });
    std::stable_partition(Result.begin(), Result.end(), [&](const Diagnostic& d) {
      return !d.Warning && std::count(d.Sheets.begin(), d.Sheets.end(), cause);
    });
    for (int i = 0; i < most; ++i)
    {
      Diagnostic& d = Result[size_t(i)];
      d.Cause = cause;
      d.Message += i == 0 ? "; probable cause: " + name + ", in " + std::to_string(most) + " of " +
          std::to_string(violations) + " violations (fix it first; those marked as with it may follow from it)"
                          : "; with the probable cause, " + name;
    }
  }

  std::string Spelled(const ElementCode& code) const { return SpellCode(code, Ids, Thresholds.SheetNames); }

  // "sheets 0 'top' and 3", "sheet 0 'top' and the boundary" (sheet indices, -1 the boundary).
  std::string WallList(const std::vector<int>& walls) const
  {
    std::vector<int> sheets;
    std::copy_if(walls.begin(), walls.end(), std::back_inserter(sheets), [](int w) { return w >= 0; });
    if (sheets.empty())
      return "the boundary";
    std::string list = SheetList(Sorted(sheets));
    if (const size_t comma = list.rfind(", "); sheets.size() == 2 && comma != std::string::npos)
      list.replace(comma, 2, " and ");
    return list + (sheets.size() < walls.size() ? " and the boundary" : "");
  }

  // ThinRegion: the maps of a region fewer than two tets wide fold and its hexes come out flat.
  // One warning per pair of walls (a layer the other sheets cut into many regions is one cause),
  // at its thinnest region.
  void CheckRegionWidths()
  {
    if (!(Thresholds.ThinRegionTets > 0))
      return;
    const double tet = MeanEdgeLength(Mesh), limit = Thresholds.ThinRegionTets * tet;
    std::map<std::vector<int>, std::vector<RegionWidth>> byWalls;
    for (RegionWidth& r : MeasureRegionWidths(Mesh, Values, Dual.PointCodes))
      if (r.Width < limit)
        byWalls[r.Walls].push_back(std::move(r));
    for (const auto& [walls, regions] : byWalls)
    {
      const RegionWidth& thinnest = *std::min_element(
        regions.begin(), regions.end(), [](const RegionWidth& a, const RegionWidth& b) { return a.Width < b.Width; });
      std::vector<int> sheets;
      std::copy_if(walls.begin(), walls.end(), std::back_inserter(sheets), [](int w) { return w >= 0; });
      std::ostringstream what;
      what.precision(3);
      what << "the layer between " << WallList(walls) << " is " << thinnest.Width << " wide ("
           << regions.size() << (regions.size() == 1 ? " region" : " regions") << " between the sheets, the thinnest with code "
           << Spelled(thinnest.Code) << "), less than " << Thresholds.ThinRegionTets << " tet edges (" << limit << "): move "
           << (sheets.size() == 2 ? "one of the sheets" : "the sheet") << " at least " << limit - thinnest.Width
           << " farther, or use a tet edge of " << thinnest.Width / Thresholds.ThinRegionTets
           << " or less (target_edge_length, --tet-edge-length)";
      const auto [arcs, nodes] = FeaturesIn(regions);
      if (!arcs.empty() || !nodes.empty())
        what << "; the feature arcs and nodes named lie in the layer (their boundary dual faces are as thin)";
      Add(DiagnosticType::ThinRegion, thinnest.Center, sheets, arcs, nodes, what.str(), true);
    }
  }

  // The feature arcs with a vertex, and the nodes, inside the regions given: what a thin layer
  // squeezes (the boundary dual faces there are as thin as the layer).
  std::pair<std::vector<int>, std::vector<int>> FeaturesIn(const std::vector<RegionWidth>& regions) const
  {
    std::set<ElementCode> codes;
    for (const RegionWidth& r : regions)
      codes.insert(r.Code);
    std::vector<int> arcs, nodes;
    for (size_t n = 0; n < Features.Nodes.size(); ++n)
      if (codes.count(Dual.PointCodes[size_t(Features.Nodes[n])]))
        nodes.push_back(int(n));
    for (size_t a = 0; a < Features.Arcs.size(); ++a)
      if (std::any_of(Features.Arcs[a].begin(), Features.Arcs[a].end(), [&](int v) { return codes.count(Dual.PointCodes[size_t(v)]) > 0; }))
        arcs.push_back(int(a));
    return { arcs, nodes };
  }


  // NodeNearSheet: a node a sheet passes within a tet edge of leaves its dual face no tets
  // between the node and the sheet.
  void CheckNodesNearSheets()
  {
    if (!(Thresholds.NodeNearSheetTets > 0))
      return;
    const double tet = MeanEdgeLength(Mesh), limit = Thresholds.NodeNearSheetTets * tet;
    const auto distances = DistancesToSheets(Mesh, Values, Features.Nodes);
    for (size_t n = 0; n < Features.Nodes.size(); ++n)
    {
      const std::vector<double>& near = distances[n];
      for (size_t s = 0; s < near.size(); ++s)
      {
        if (!(near[s] < limit))
          continue;
        std::ostringstream what;
        what.precision(3);
        what << "feature node " << n << " is " << near[s] << " from " << SheetList({ int(s) })
             << ", less than " << Thresholds.NodeNearSheetTets << " tet edge (" << limit << "): move the sheet at least "
             << limit - near[s] << " away from the node, or use a tet edge of " << near[s] / Thresholds.NodeNearSheetTets
             << " or less there";
        Add(DiagnosticType::NodeNearSheet, Mesh.Points[size_t(Features.Nodes[n])], { int(s) }, {}, { int(n) }, what.str(), true);
      }
    }
  }

  void CheckSheetsCutVolume()
  {
    for (size_t s = 0; s < Values.size(); ++s)
    {
      if (Dual.SheetCutsVolume[s])
        continue;
      const auto& v = Values[s];
      const size_t closest = std::min_element(v.begin(), v.end(), [](double a, double b) {
        return std::abs(a) < std::abs(b);
      }) - v.begin();
      Add(DiagnosticType::SheetOutsideVolume, v.empty() ? Vec3::Zero() : Mesh.Points[closest], { int(s) }, {}, {},
        std::string("the sheet does not cut the volume (its function is ") +
          (v.empty() || v[closest] >= 0 ? "positive" : "negative") +
          " everywhere inside; the location is its closest approach)");
    }
  }

  // C1: the smallest angle along each pair's intersection curve.
  void CheckAngles()
  {
    std::map<std::array<int, 2>, const CurveSegment*> worst;
    for (const CurveSegment& c : Dual.Curves)
    {
      auto& w = worst[c.Sheets];
      if (!w || c.AngleDegrees < w->AngleDegrees)
        w = &c;
    }
    for (const auto& [pair, segment] : worst)
    {
      if (segment->AngleDegrees < Thresholds.MinimumAngleDegrees)
      {
        std::ostringstream what;
        what.precision(3);
        what << "two sheets intersect at " << segment->AngleDegrees << " degrees, below the "
             << Thresholds.MinimumAngleDegrees << "-degree minimum";
        const Vec3 where = 0.5 * (segment->Ends[0] + segment->Ends[1]);
        Add(DiagnosticType::C1, where, { pair[0], pair[1] }, {}, {}, what.str());
        SuggestTurn(pair[0], pair[1], segment->Tet, where);
      }
    }
  }

  // C2: dual vertices of different triplets closer than the threshold, clustered.
  void CheckCrowdedIntersections()
  {
    const double limit = Thresholds.C2Distance > 0 ? Thresholds.C2Distance : Dual.MeanEdgeLength;
    const auto& t = Dual.TriplePoints;
    std::vector<int> parent(t.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
    std::vector<char> crowded(t.size(), 0);
    for (size_t i = 0; i < t.size(); ++i)
      for (size_t j = i + 1; j < t.size(); ++j)
        if (t[i].Sheets != t[j].Sheets && (t[i].Position - t[j].Position).norm() < limit)
        {
          parent[root(int(i))] = root(int(j));
          crowded[i] = crowded[j] = 1;
        }
    std::map<int, std::vector<int>> clusters;
    for (size_t i = 0; i < t.size(); ++i)
      if (crowded[i])
        clusters[root(int(i))].push_back(int(i));
    for (const auto& [r, members] : clusters)
    {
      std::set<int> sheets;
      Vec3 center = Vec3::Zero();
      for (int i : members)
      {
        sheets.insert(t[i].Sheets.begin(), t[i].Sheets.end());
        center += t[i].Position / double(members.size());
      }
      if (sheets.size() < 4)
        continue;
      std::ostringstream what;
      what << sheets.size() << " sheets intersect at almost the same location (" << members.size()
           << " dual vertices within " << limit << ")";
      Add(DiagnosticType::C2, center, { sheets.begin(), sheets.end() }, {}, {}, what.str());
    }
  }

  // C3: every region of one vertex code must be a corner of some dual vertex, the only region of
  // its code, and meet the boundary in one piece at most: its layout vertex is one boundary
  // vertex, whose boundary dual face (section 6.1) is one disk.
  void CheckRegionsHaveVertices()
  {
    std::set<ElementCode> corners;
    for (const TriplePoint& t : Dual.TriplePoints)
      for (int corner = 0; corner < 8; ++corner)
      {
        ElementCode code = t.CellCode;
        for (int k = 0; k < 3; ++k)
          code[t.Sheets[k]] = (corner >> k) & 1 ? '+' : '-';
        corners.insert(code);
      }
    std::map<ElementCode, std::vector<int>> regionsOfCode;
    for (size_t r = 0; r < Dual.Regions.size(); ++r)
      regionsOfCode[Dual.Regions[r].VertexCode].push_back(int(r));
    for (const auto& [code, regions] : regionsOfCode)
    {
      const int largest = *std::max_element(regions.begin(), regions.end(),
        [&](int a, int b) { return Dual.Regions[a].Points < Dual.Regions[b].Points; });
      for (int r : regions)
      {
        const CodeRegion& region = Dual.Regions[r];
        if (!corners.count(code))
          Add(DiagnosticType::C3, region.Centroid, region.BoundingSheets, {}, {},
            "a region bounded by sheets (code " + Spelled(code) + ") is the corner of no layout hex");
        else if (r != largest)
          Add(DiagnosticType::C3, region.Centroid, region.BoundingSheets, {}, {},
            "a region bounded by sheets (code " + Spelled(code) + ") shares its layout vertex with " +
              std::to_string(regions.size() - 1) + " other region(s)");
        if (region.BoundaryPieces.size() > 1)
        {
          std::string where;
          for (const Vec3& p : region.BoundaryPieces)
            where += (where.empty() ? "" : ", ") + FormatPoint(p);
          Add(DiagnosticType::C3, region.BoundaryPieces.front(), region.BoundingSheets, {}, {},
            "a region bounded by sheets (code " + Spelled(code) + ") meets the boundary in " +
              std::to_string(region.BoundaryPieces.size()) + " separate pieces (" + where +
              "), which its one layout vertex cannot join; add a sheet that separates them");
          SuggestBetween(region.BoundaryPieces[0], region.BoundaryPieces[1]);
        }
      }
    }
  }

  // C4: one cell code, more than one dual vertex.
  void CheckRepeatedTriplets()
  {
    std::map<ElementCode, std::vector<const TriplePoint*>> byCode;
    for (const TriplePoint& t : Dual.TriplePoints)
      byCode[t.CellCode].push_back(&t);
    for (const auto& [code, points] : byCode)
    {
      if (points.size() < 2)
        continue;
      std::string where;
      for (const TriplePoint* t : points)
        where += (where.empty() ? "" : ", ") + FormatPoint(t->Position);
      Add(DiagnosticType::C4, points[0]->Position, { points[0]->Sheets.begin(), points[0]->Sheets.end() }, {}, {},
        "the same three sheets intersect at " + std::to_string(points.size()) +
          " locations with no other sheet between them (" + where + ")");
      SuggestBetween(points[0]->Position, points[1]->Position);
    }
  }

  // C4 on the boundary: two sheets and the boundary are three surfaces too. Where two sheets meet
  // the boundary at two places with no sheet between, both points have one code, and the layout
  // makes one boundary quad of two (random cube seed 899: a sphere sheet poking through a face
  // and a plane across it make a boundary dual face of 2 sides, found only after the refinement).
  // The points are found on the boundary triangles (the sheets are linear in each). Checked where
  // C2-C4 hold otherwise.
  void CheckRepeatedBoundaryPairs()
  {
    if (!CodesNameOneElement()) // a repeated triplet repeats its pairs too: not reported again
      return;
    const double tolerance = 1e-9 * BoundingBoxDiagonal(Mesh.Points); // one point found in two triangles
    std::map<ElementCode, std::vector<Vec3>> byCode;
    for (const auto& tri : Mesh.BoundaryTriangles)
    {
      std::vector<int> crossing;
      for (size_t k = 0; k < Values.size(); ++k)
        if (Dual.PointCodes[tri[0]][k] != Dual.PointCodes[tri[1]][k] || Dual.PointCodes[tri[0]][k] != Dual.PointCodes[tri[2]][k])
          crossing.push_back(int(k));
      for (size_t a = 0; a < crossing.size(); ++a)
        for (size_t b = a + 1; b < crossing.size(); ++b)
          if (const auto point = BoundaryPairPoint(tri, crossing[a], crossing[b]))
          {
            auto& points = byCode[point->first];
            const bool known = std::any_of(points.begin(), points.end(),
              [&](const Vec3& q) { return (q - point->second).norm() <= tolerance; });
            if (!known)
              points.push_back(point->second);
          }
    }
    for (const auto& [code, points] : byCode)
    {
      if (points.size() < 2)
        continue;
      std::string where;
      for (const Vec3& q : points)
        where += (where.empty() ? "" : ", ") + FormatPoint(q);
      std::vector<int> sheets;
      for (size_t k = 0; k < code.size(); ++k)
        if (code[k] == '0')
          sheets.push_back(int(k));
      Add(DiagnosticType::C4, points[0], sheets, {}, {},
        "the same two sheets meet the boundary at " + std::to_string(points.size()) +
          " locations with no other sheet between them (code " + Spelled(code) + "; at " + where +
          "), so one boundary layout quad would stand for both");
    }
  }

  // Where a sheet meets the boundary: the boundary edges its sign changes on, joined through the
  // boundary triangles (each crossed on two edges) into closed curves.
  struct BoundaryCurve
  {
    bool Crossed = false; // a triangle of it changes sign in another sheet too
    int Triangles = 0;
    Vec3 Center = Vec3::Zero(), Far = Vec3::Zero(), Normal = Vec3::Zero();
  };
  std::vector<BoundaryCurve> BoundaryCurvesOf(size_t sheet) const
  {
    const auto& tris = Mesh.BoundaryTriangles;
    const auto positive = [&](size_t s, int p) { return Dual.PointCodes[size_t(p)][s] == '+'; };
    std::map<std::pair<int, int>, int> edgeIndex;
    std::vector<std::pair<size_t, std::array<int, 2>>> crossed; // (triangle, its two crossed edges)
    for (size_t t = 0; t < tris.size(); ++t)
    {
      std::vector<int> edges;
      for (int k = 0; k < 3; ++k)
        if (positive(sheet, tris[t][k]) != positive(sheet, tris[t][(k + 1) % 3]))
          edges.push_back(edgeIndex.emplace(std::minmax(tris[t][k], tris[t][(k + 1) % 3]), int(edgeIndex.size())).first->second);
      if (edges.size() == 2)
        crossed.push_back({ t, { edges[0], edges[1] } });
    }
    std::vector<int> parent(edgeIndex.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int e) {
      while (parent[size_t(e)] != e)
        e = parent[size_t(e)] = parent[size_t(parent[size_t(e)])];
      return e;
    };
    for (const auto& [t, pair] : crossed)
      parent[size_t(find(pair[0]))] = find(pair[1]);
    std::map<int, BoundaryCurve> curves;
    std::map<int, std::vector<Vec3>> points;
    for (const auto& [t, pair] : crossed)
    {
      const int root = find(pair[0]);
      BoundaryCurve& c = curves[root];
      const auto& tri = tris[t];
      const Vec3 &a = Mesh.Points[size_t(tri[0])], &b = Mesh.Points[size_t(tri[1])], &d = Mesh.Points[size_t(tri[2])];
      ++c.Triangles;
      c.Center += (a + b + d) / 3;
      c.Normal += (b - a).cross(d - a);
      points[root].push_back((a + b + d) / 3);
      for (size_t other = 0; other < Values.size() && !c.Crossed; ++other)
        c.Crossed = other != sheet &&
          (positive(other, tri[1]) != positive(other, tri[0]) || positive(other, tri[2]) != positive(other, tri[0]));
    }
    std::vector<BoundaryCurve> result;
    for (auto& [root, c] : curves)
    {
      c.Center /= c.Triangles;
      c.Far = *std::max_element(points[root].begin(), points[root].end(), [&](const Vec3& x, const Vec3& y) {
        return (x - c.Center).squaredNorm() < (y - c.Center).squaredNorm();
      });
      result.push_back(c);
    }
    return result;
  }

  // C3 on the boundary: where a sheet meets the boundary in a closed curve that no other sheet
  // crosses, no boundary layout vertex lies on it: the boundary dual face inside it has no
  // corner, the one around it is not a disk (random cube seed 6472: a sphere poking through a
  // face with no sheet across the cap, refused after 4.5 minutes of refinement). Checked where
  // C2-C4 hold otherwise (a region a sheet cuts off, a C3 already, makes such a curve too). The
  // suggested plane goes through the curve's middle along the surface's normal there.
  void CheckClosedBoundaryCurves()
  {
    if (!CodesNameOneElement())
      return;
    for (size_t sheet = 0; sheet < Values.size(); ++sheet)
      for (const BoundaryCurve& c : BoundaryCurvesOf(sheet))
      {
        if (c.Crossed)
          continue;
        std::ostringstream what;
        what.precision(4);
        what << "a sheet meets the boundary in a closed curve that no other sheet crosses (around "
             << FormatPoint(c.Center) << ", across " << c.Triangles << " boundary triangles): no boundary layout vertex lies "
             << "on it, so the boundary dual face inside it has no corner and the one around it is not a disk; add a sheet "
             << "that crosses the curve, or move the sheet off the boundary there";
        Add(DiagnosticType::C3, c.Far, { int(sheet) }, {}, {}, what.str());
        SuggestPlane(c.Center, c.Normal.normalized().cross(c.Far - c.Center));
      }
  }

  // Where sheets s and t both vanish inside the boundary triangle, with that point's code.
  std::optional<std::pair<ElementCode, Vec3>> BoundaryPairPoint(const std::array<int, 3>& tri, int s, int t) const
  {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      m.col(i) << Values[size_t(s)][size_t(tri[i])], Values[size_t(t)][size_t(tri[i])], 1.0;
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
    if (!lu.isInvertible())
      return std::nullopt;
    const Vec3 lambda = lu.solve(Vec3(0, 0, 1));
    if (lambda.minCoeff() < -1e-12)
      return std::nullopt;
    ElementCode code(Values.size(), '0');
    for (size_t k = 0; k < Values.size(); ++k)
      if (int(k) != s && int(k) != t)
        code[k] = SignOf(lambda[0] * Values[k][size_t(tri[0])] + lambda[1] * Values[k][size_t(tri[1])] +
          lambda[2] * Values[k][size_t(tri[2])]);
    return std::make_pair(code,
      Vec3(lambda[0] * Mesh.Points[size_t(tri[0])] + lambda[1] * Mesh.Points[size_t(tri[1])] + lambda[2] * Mesh.Points[size_t(tri[2])]));
  }

  // The hex layout, built once for D5 and D6 (where the codes name one element each).
  const HexLayout& Layout()
  {
    if (!LayoutBuilt)
      BuiltLayout = BuildHexLayout(Dual);
    LayoutBuilt = true;
    return BuiltLayout;
  }
  HexLayout BuiltLayout;
  bool LayoutBuilt = false;

  struct Crossing
  {
    size_t Edge; // arc edge (Arc[Edge], Arc[Edge + 1])
    double T;
    int Sheet;
    Vec3 Position;
    ElementCode EdgeCode;  // of the boundary dual edge crossed
    ElementCode CodeAfter; // vertex code of the boundary dual face entered
  };

  struct ArcPiece
  {
    ElementCode Code;
    bool Through; // between two crossings of the arc
    Vec3 Location;
  };

  // The code where sheet `s` crosses the segment from point a to point b at parameter u: the
  // other sheets' signs there, '0' on s (a boundary dual edge's code, where a and b lie on the
  // boundary).
  ElementCode CodeAtCrossing(int a, int b, double u, size_t s) const
  {
    ElementCode code(Values.size(), '0');
    for (size_t k = 0; k < Values.size(); ++k)
      if (k != s)
        code[k] = SignOf(Values[k][a] + u * (Values[k][b] - Values[k][a]));
    return code;
  }

  std::vector<Crossing> Crossings(const std::vector<int>& arc) const
  {
    std::vector<Crossing> result;
    for (size_t i = 0; i + 1 < arc.size(); ++i)
    {
      const int a = arc[i], b = arc[i + 1];
      std::vector<Crossing> here;
      for (size_t s = 0; s < Values.size(); ++s)
      {
        const double fa = Values[s][a], fb = Values[s][b];
        if (SignOf(fa) == SignOf(fb))
          continue;
        Crossing c{ i, fa / (fa - fb), int(s), {}, {}, {} };
        c.Position = Mesh.Points[a] + c.T * (Mesh.Points[b] - Mesh.Points[a]);
        c.EdgeCode = CodeAtCrossing(a, b, c.T, s);
        c.CodeAfter = c.EdgeCode;
        c.CodeAfter[s] = SignOf(fb);
        here.push_back(c);
      }
      std::sort(here.begin(), here.end(), [](const Crossing& x, const Crossing& y) { return x.T < y.T; });
      // Crossings on one tet edge are seen in order along it; later ones inherit earlier signs.
      for (size_t k = 1; k < here.size(); ++k)
        for (size_t j = 0; j < k; ++j)
        {
          here[k].EdgeCode[here[j].Sheet] = here[j].CodeAfter[here[j].Sheet];
          here[k].CodeAfter[here[j].Sheet] = here[j].CodeAfter[here[j].Sheet];
        }
      result.insert(result.end(), here.begin(), here.end());
    }
    return result;
  }

  std::vector<ArcPiece> Pieces(const std::vector<int>& arc, const std::vector<Crossing>& crossings, bool closed) const
  {
    auto middleVertex = [&](size_t firstVertex, size_t lastVertex, const Vec3& fallback) {
      return firstVertex <= lastVertex ? Mesh.Points[arc[(firstVertex + lastVertex) / 2]] : fallback;
    };
    std::vector<ArcPiece> pieces;
    if (crossings.empty())
    {
      pieces.push_back({ Dual.PointCodes[arc[0]], false, Mesh.Points[arc[arc.size() / 2]] });
      return pieces;
    }
    if (!closed)
      pieces.push_back({ Dual.PointCodes[arc[0]], false, middleVertex(0, crossings[0].Edge, crossings[0].Position) });
    for (size_t k = 0; k + 1 < crossings.size(); ++k)
      pieces.push_back({ crossings[k].CodeAfter, true,
        middleVertex(crossings[k].Edge + 1, crossings[k + 1].Edge, 0.5 * (crossings[k].Position + crossings[k + 1].Position)) });
    const Crossing& last = crossings.back();
    pieces.push_back({ last.CodeAfter, closed && crossings.size() >= 2,
      middleVertex(last.Edge + 1, arc.size() - 1, last.Position) });
    return pieces;
  }

  void CheckFeatures()
  {
    const auto& arcs = Features.Arcs;
    std::map<ElementCode, std::vector<int>> nodesOfFace;
    for (size_t n = 0; n < Features.Nodes.size(); ++n)
      nodesOfFace[Dual.PointCodes[Features.Nodes[n]]].push_back(int(n));

    // D1
    for (const auto& [code, nodes] : nodesOfFace)
      if (nodes.size() > 1)
      {
        Add(DiagnosticType::D1, Mesh.Points[Features.Nodes[nodes[0]]], {}, {}, nodes,
          "a boundary dual face (code " + Spelled(code) + ") encloses " + std::to_string(nodes.size()) + " feature nodes");
        SuggestBetween(Mesh.Points[size_t(Features.Nodes[size_t(nodes[0])])], Mesh.Points[size_t(Features.Nodes[size_t(nodes[1])])]);
      }

    std::vector<std::vector<ArcPiece>> pieces(arcs.size());
    std::vector<std::vector<Crossing>> crossingsOf(arcs.size());
    // Per boundary dual edge, its crossings by arcs: (arc, where).
    std::map<ElementCode, std::vector<std::pair<int, Vec3>>> crossingsOfEdge;
    for (size_t a = 0; a < arcs.size(); ++a)
    {
      const auto& crossings = crossingsOf[a] = Crossings(arcs[a]);
      for (const Crossing& c : crossings)
      {
        crossingsOfEdge[c.EdgeCode].emplace_back(int(a), c.Position);
        CrossedDualEdges.insert(c.EdgeCode);
      }
      pieces[a] = Pieces(arcs[a], crossings, Features.IsClosedLoop(a));
      // D4
      if (crossings.empty())
      {
        Add(DiagnosticType::D4, pieces[a][0].Location, {}, { int(a) }, {},
          "a feature arc is crossed by no sheet, so no layout edge can follow it");
        const auto [middle, along] = MiddleOfArc(arcs[a]);
        SuggestPlane(middle, along);
      }
    }
    // D2: every crossing of a boundary dual edge maps to its middle (section 6.4), so two
    // crossings, of two arcs or of one arc that leaves and comes back, would share it. Where C2-C4
    // fail, one code can name two dual edges (a plane through a rim twice): one arc's crossings
    // of them are those violations' doing, not reported again.
    const bool codesNameOneElement = CodesNameOneElement();
    for (const auto& [code, crossing] : crossingsOfEdge)
    {
      if (crossing.size() < 2)
        continue;
      std::set<int> arcIds;
      for (const auto& kv : crossing)
        arcIds.insert(kv.first);
      if (arcIds.size() == 1 && !codesNameOneElement)
        continue;
      const int sheet = int(code.find('0'));
      const std::string what = arcIds.size() == 1
        ? "is crossed " + std::to_string(crossing.size()) + " times by feature arc " + std::to_string(*arcIds.begin())
        : "is crossed by " + std::to_string(arcIds.size()) + " feature arcs";
      Add(DiagnosticType::D2, crossing.front().second, { sheet }, { arcIds.begin(), arcIds.end() }, {},
        "a boundary dual edge (code " + Spelled(code) + ") " + what);
      SuggestBetween(crossing[0].second, crossing[1].second);
    }
    // D3
    std::map<ElementCode, std::set<int>> arcsOfFace;
    for (size_t a = 0; a < arcs.size(); ++a)
      for (const ArcPiece& p : pieces[a])
        arcsOfFace[p.Code].insert(int(a));
    for (size_t a = 0; a < arcs.size(); ++a)
      for (const ArcPiece& p : pieces[a])
      {
        if (!p.Through)
          continue;
        std::vector<int> others;
        for (int b : arcsOfFace[p.Code])
          if (b != int(a))
            others.push_back(b);
        const auto nodes = nodesOfFace.count(p.Code) ? nodesOfFace.at(p.Code) : std::vector<int>{};
        if (others.empty() && nodes.empty())
          continue;
        others.insert(others.begin(), int(a));
        Add(DiagnosticType::D3, p.Location, {}, others, nodes,
          "feature arc " + std::to_string(a) + " runs through a boundary dual face (code " + Spelled(p.Code) +
            ") that also holds other feature arcs or nodes");
        Vec3 other = p.Location;
        if (!nodes.empty())
          other = Mesh.Points[size_t(Features.Nodes[size_t(nodes[0])])];
        else
          for (const ArcPiece& q : pieces[size_t(others[0])])
            if (q.Code == p.Code)
              other = q.Location;
        SuggestBetween(p.Location, other);
      }
    CheckArcsAlongQuadCorners(crossingsOf);
  }

  // A boundary layout edge with one hex has two of that hex's faces on the boundary, one on each
  // side of it; where no feature arc crosses the edge's boundary dual edge, it follows no crease
  // (section 6.4). Such edges, each with its hex.
  std::vector<std::pair<LayoutEdge, int>> SmoothEdgesOfOneHex(const HexLayout& layout) const
  {
    std::map<EdgeKey, int> hexOfEdge;
    for (size_t h = 0; h < layout.Hexes.size(); ++h)
      for (const auto& edge : HexEdges)
      {
        const int a = layout.Hexes[h][edge[0]], b = layout.Hexes[h][edge[1]];
        hexOfEdge[{ std::min(a, b), std::max(a, b) }] = int(h);
      }
    std::vector<std::pair<LayoutEdge, int>> smooth;
    for (const LayoutEdge& e : ComputeLayoutEdges(layout))
      if (e.OnBoundary && e.Valence == 1 && !CrossedDualEdges.count(e.EdgeCode))
        smooth.emplace_back(e, hexOfEdge.at({ std::min(e.Points[0], e.Points[1]), std::max(e.Points[0], e.Points[1]) }));
    return smooth;
  }

  // The sheets of a layout hex (the three its cell code has on '0').
  static std::vector<int> SheetsOfHex(const ElementCode& cellCode)
  {
    std::vector<int> sheets;
    for (size_t s = 0; s < cellCode.size(); ++s)
      if (cellCode[s] == '0')
        sheets.push_back(int(s));
    return sheets;
  }

  // D6 at corners: a layout vertex with three smooth edges of one hex is that hex's corner with
  // three faces on a smooth part of the boundary: its three edges there lie in the tangent
  // plane, so a subdivided hex's corner has a scaled Jacobian of the order of its edge length
  // over the curvature radius, 0 in the limit (random sphere seed 30044: 0.15 with one
  // subdivision per side, 1e-14 with one more). Single edges: CheckSmoothEdgesOfOneHex.
  void CheckCornersOnSmoothBoundary()
  {
    if (!CodesNameOneElement() || Dual.TriplePoints.empty())
      return;
    const HexLayout& layout = Layout();
    const auto smooth = SmoothEdgesOfOneHex(layout);
    std::set<EdgeKey> smoothEdgesOfOneHex;
    for (const auto& [e, hex] : smooth)
      smoothEdgesOfOneHex.insert(e.Points);
    for (size_t h = 0; h < layout.Hexes.size(); ++h)
      for (int corner = 0; corner < 8; ++corner)
      {
        const auto& hex = layout.Hexes[h];
        int smoothAtCorner = 0;
        for (const auto& edge : HexEdges)
          if (edge[0] == corner || edge[1] == corner)
            smoothAtCorner += smoothEdgesOfOneHex.count({ std::min(hex[edge[0]], hex[edge[1]]), std::max(hex[edge[0]], hex[edge[1]]) })
              ? 1 : 0;
        if (smoothAtCorner < 3)
          continue;
        const ElementCode& code = layout.VertexCodes[hex[corner]];
        Add(DiagnosticType::D6, layout.Points[hex[corner]], SheetsOfHex(layout.CellCodes[h]), {}, {},
          "the layout vertex of boundary dual cell " + Spelled(code) + " is a corner of one hex (code " + Spelled(layout.CellCodes[h]) +
            ") with three faces on a smooth part of the boundary, so its subdivisions there flatten (a scaled "
            "Jacobian that tends to 0 as they get finer); "
            "add a sheet that cuts this corner off (the vertex then has more hexes), or move these three so that "
            "they meet farther inside");
      }
    CheckSmoothEdgesOfOneHex(layout, smooth);
  }

  // Per boundary dual edge (its code: '0' on its sheet), the normals of the boundary triangles
  // it runs through and where it crosses their edges.
  struct BoundaryDualEdgeTrace
  {
    std::vector<Vec3> Normals, Points;
  };
  std::map<ElementCode, BoundaryDualEdgeTrace> TraceBoundaryDualEdges(const std::set<ElementCode>& wanted) const
  {
    std::map<ElementCode, BoundaryDualEdgeTrace> traces;
    for (const auto& t : Mesh.BoundaryTriangles)
    {
      std::set<ElementCode> here;
      for (int k = 0; k < 3; ++k)
      {
        const int a = t[k], b = t[(k + 1) % 3];
        for (size_t s = 0; s < Values.size(); ++s)
        {
          const double fa = Values[s][a], fb = Values[s][b];
          if (SignOf(fa) == SignOf(fb))
            continue;
          const double u = fa / (fa - fb);
          const ElementCode code = CodeAtCrossing(a, b, u, s);
          if (!wanted.count(code))
            continue;
          traces[code].Points.push_back(Mesh.Points[a] + u * (Mesh.Points[b] - Mesh.Points[a]));
          here.insert(code);
        }
      }
      const Vec3 normal = (Mesh.Points[t[1]] - Mesh.Points[t[0]]).cross(Mesh.Points[t[2]] - Mesh.Points[t[0]]).normalized();
      for (const ElementCode& code : here)
        traces[code].Normals.push_back(normal);
    }
    return traces;
  }

  // D6 on single edges (ours): the hex of a smooth boundary layout edge of one hex has its two
  // faces there about where the edge's boundary dual edge begins and ends (at the two boundary
  // dual vertices, section 6.4), so its angle along the edge is 180 degrees less the turn of the
  // surface's normal along that dual edge; its subdivisions there see less of that turn, so their
  // scaled Jacobian is below sin(turn) (fandisk's shipped design: sheet 10 meets the fan's flank
  // where it turns 9 degrees; the mesh's worst hex lies there, beside arc 28's D5). The turn is the
  // largest angle between the normals of the boundary triangles the dual edge runs through:
  // below `min_angle` a warning, below the scaled Jacobian floor (flat) a violation, as D5.
  void CheckSmoothEdgesOfOneHex(const HexLayout& layout, const std::vector<std::pair<LayoutEdge, int>>& smooth)
  {
    if (smooth.empty() || Thresholds.MinimumAngleDegrees <= 0)
      return;
    std::set<ElementCode> wanted;
    for (const auto& [e, hex] : smooth)
      wanted.insert(e.EdgeCode);
    const auto traces = TraceBoundaryDualEdges(wanted);
    for (const auto& [e, hex] : smooth)
    {
      const auto found = traces.find(e.EdgeCode);
      if (found == traces.end() || found->second.Points.empty())
        continue;
      const BoundaryDualEdgeTrace& trace = found->second;
      double leastCosine = 1;
      for (size_t i = 0; i < trace.Normals.size(); ++i)
        for (size_t j = i + 1; j < trace.Normals.size(); ++j)
          leastCosine = std::min(leastCosine, trace.Normals[i].dot(trace.Normals[j]));
      const double turn = std::acos(std::clamp(leastCosine, -1.0, 1.0)) * 180 / M_PI;
      if (turn >= Thresholds.MinimumAngleDegrees)
        continue;
      const Vec3 mean = std::accumulate(trace.Points.begin(), trace.Points.end(), Vec3(Vec3::Zero())) / double(trace.Points.size());
      const Vec3 middle = *std::min_element(trace.Points.begin(), trace.Points.end(),
        [&mean](const Vec3& a, const Vec3& b) { return (a - mean).squaredNorm() < (b - mean).squaredNorm(); });
      const double best = std::sin(turn * M_PI / 180);
      const bool warning = best >= DefaultScaledJacobianFloor;
      std::ostringstream what;
      what << std::fixed << std::setprecision(1) << "a boundary layout edge is an edge of one hex (code "
           << Spelled(layout.CellCodes[hex]) << ") with two faces on a smooth part of "
           << "the boundary, which turns at most " << turn << " degrees along the edge's boundary dual edge (code "
           << Spelled(e.EdgeCode) << ", below the " << Thresholds.MinimumAngleDegrees << "-degree minimum), so the hex's angle "
           << "there is " << 180 - turn << " degrees or more: " << std::setprecision(3)
           << (warning ? "hexes along it have a scaled Jacobian below " : "no hex there reaches the scaled Jacobian floor ")
           << (warning ? best : DefaultScaledJacobianFloor)
           << "; add a sheet that cuts this edge off from the hex's inside, along the boundary (the edge then has two "
              "hexes, as an offset sheet gives a sphere's), or move a sheet of that hex so that the edge meets the "
              "boundary where the surface turns more";
      Add(DiagnosticType::D6, middle, SheetsOfHex(layout.CellCodes[hex]), {}, {}, what.str(), warning);
    }
  }

  // How much the arc (tet-mesh point indices; a closed loop repeats its first point) turns
  // between its edges `from` and `to`, in degrees: the sum of the angles at the points between.
  double TurningDegrees(const std::vector<int>& arc, bool closed, size_t from, size_t to) const
  {
    const size_t edges = arc.size() - 1;
    double turn = 0;
    for (size_t e = from; e != to; e = (e + 1) % edges)
    {
      const size_t next = (e + 1) % edges;
      if (next == 0 && !closed)
        break;
      const Vec3 u = Mesh.Points[arc[e + 1]] - Mesh.Points[arc[e]];
      const Vec3 w = Mesh.Points[arc[next + 1]] - Mesh.Points[arc[next]];
      turn += std::atan2(u.cross(w).norm(), u.dot(w)) * 180 / M_PI;
    }
    return turn;
  }

  // D5: consecutive crossings of sheets s and t by one arc, around the boundary dual face F
  // between them, are sides of the boundary layout quad of F's code with s and t set to 0 (the
  // point where s and t meet the boundary) when the layout has that quad. Both sides meet at
  // F's layout vertex, which lies on the arc: the quad's corner there is flat.
  void CheckArcsAlongQuadCorners(const std::vector<std::vector<Crossing>>& crossingsOf)
  {
    std::set<ElementCode> quadCodes;
    const HexLayout& layout = Layout();
    for (const auto& quad : BoundaryQuads(layout.Hexes))
    {
      ElementCode code = layout.VertexCodes[quad[0]];
      for (int k = 1; k < 4; ++k)
        for (size_t s = 0; s < code.size(); ++s)
          if (layout.VertexCodes[quad[k]][s] != code[s])
            code[s] = '0';
      quadCodes.insert(code);
    }
    for (size_t a = 0; a < crossingsOf.size(); ++a)
    {
      const auto& c = crossingsOf[a];
      const size_t pairs = Features.IsClosedLoop(a) && c.size() > 2 ? c.size() : c.size() - std::min<size_t>(c.size(), 1);
      for (size_t k = 0; k < pairs; ++k)
      {
        const Crossing& first = c[k];
        const Crossing& second = c[(k + 1) % c.size()];
        if (first.Sheet == second.Sheet)
          continue;
        ElementCode corner = first.CodeAfter;
        corner[first.Sheet] = corner[second.Sheet] = '0';
        if (!quadCodes.count(corner))
          continue;
        // The quad's corner angle is 180 degrees minus the arc's turn between the crossings; a
        // hex corner with two edges along the arc has a scaled Jacobian of at most sin(turn).
        const double turn = TurningDegrees(Features.Arcs[a], Features.IsClosedLoop(a), first.Edge, second.Edge);
        if (turn >= Thresholds.MinimumAngleDegrees)
          continue;
        const double best = std::sin(turn * M_PI / 180);
        const bool warning = best >= DefaultScaledJacobianFloor;
        std::ostringstream what;
        what << std::fixed << std::setprecision(1) << "feature arc " << a
             << " crosses two sheets next to where they meet the boundary, so it runs along two consecutive sides "
             << "of one boundary layout quad (code " << Spelled(corner) << "), whose corner on the arc is " << 180 - turn
             << " degrees (the arc turns " << turn << ", below the " << Thresholds.MinimumAngleDegrees
             << "-degree minimum): " << std::setprecision(3)
             << (warning ? "hexes there have a scaled Jacobian of about " : "no hex there reaches the scaled Jacobian floor ")
             << (warning ? best : DefaultScaledJacobianFloor) << (warning ? " at best" : "")
             << "; move a sheet so that another sheet separates the point where these two meet from the arc";
        Add(DiagnosticType::D5, 0.5 * (first.Position + second.Position), { first.Sheet, second.Sheet }, { int(a) },
          {}, what.str(), warning);
      }
    }
  }
};
}

std::vector<Diagnostic> CheckConfiguration(const TetMesh& mesh, const SheetValues& values,
  const std::vector<int>& sheetIds, const FeatureGraph& features, const ConfigurationThresholds& thresholds)
{
  const DualStructure dual = ExtractDualStructure(mesh, values, { true, false });
  return CheckConfiguration(mesh, values, sheetIds, dual, features, thresholds);
}

std::vector<Diagnostic> CheckConfiguration(const TetMesh& mesh, const SheetValues& values,
  const std::vector<int>& sheetIds, const DualStructure& dual, const FeatureGraph& features,
  const ConfigurationThresholds& thresholds)
{
  if (sheetIds.size() != values.size())
    throw InputError("CheckConfiguration: one sheet ID per sheet is needed");
  return Checker(mesh, values, sheetIds, dual, features, thresholds).Run();
}

std::string SpellCode(const ElementCode& code, const std::vector<int>& sheetIds, const std::vector<std::string>& names)
{
  std::string text = code + " =";
  const char* sides[3] = { "front of", "back of", "on" };
  const char marks[3] = { '+', '-', '0' };
  bool first = true;
  for (int k = 0; k < 3; ++k)
  {
    std::string list;
    for (size_t i = 0; i < code.size() && i < sheetIds.size(); ++i)
      if (code[i] == marks[k])
      {
        list += (list.empty() ? "" : ", ") + std::to_string(sheetIds[i]);
        if (i < names.size() && !names[i].empty())
          list += " '" + names[i] + "'";
      }
    if (list.empty())
      continue;
    text += std::string(first ? " " : " / ") + sides[k] + " " + list;
    first = false;
  }
  return text;
}

std::string Describe(const std::vector<Diagnostic>& diagnostics)
{
  std::string text;
  for (const Diagnostic& d : diagnostics)
    text += (text.empty() ? "" : "\n") + d.Message;
  return text;
}

std::vector<Diagnostic> Violations(const std::vector<Diagnostic>& diagnostics)
{
  std::vector<Diagnostic> result;
  std::copy_if(diagnostics.begin(), diagnostics.end(), std::back_inserter(result), [](const Diagnostic& d) { return !d.Warning; });
  return result;
}

std::vector<Diagnostic> Warnings(const std::vector<Diagnostic>& diagnostics)
{
  std::vector<Diagnostic> result;
  std::copy_if(diagnostics.begin(), diagnostics.end(), std::back_inserter(result), [](const Diagnostic& d) { return d.Warning; });
  return result;
}
}

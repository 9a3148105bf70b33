// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/ConformingRefinement.h"

#include "dsm/Isolated.h"
#include "dsm/TetGen.h"
#include "dsm/Tetrahedralize.h"

#include <Eigen/LU>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace dsm
{
namespace
{
int Sign(double f)
{
  return f > 0 ? 1 : f < 0 ? -1 : 0;
}

// A PLC point is named by where it comes from (paper section 7.1): a tet vertex, a tet edge x one
// sheet, a tet face x two sheets, or a tet x three sheets. Equal keys are one point, so the
// facets of neighbouring tets share their corners exactly.
struct PointKey
{
  std::array<int, 4> Vertices{ -1, -1, -1, -1 }; // sorted mesh vertex IDs
  std::array<int, 3> Sheets{ -1, -1, -1 };       // sorted sheet indices
  bool operator==(const PointKey& o) const { return Vertices == o.Vertices && Sheets == o.Sheets; }
};

struct PointKeyHash
{
  size_t operator()(const PointKey& k) const
  {
    size_t h = 1469598103934665603ull;
    for (int v : k.Vertices)
      h = (h ^ size_t(v + 1)) * 1099511628211ull;
    for (int s : k.Sheets)
      h = (h ^ size_t(s + 2)) * 1099511628211ull;
    return h;
  }
};

// Where a polygon lies: the tet of a cross-section, or the triangle of a boundary or sheet face.
struct Context
{
  std::array<int, 4> Vertices; // sorted; Vertices[3] = -1 for a triangle
  bool IsTriangle() const { return Vertices[3] < 0; }
};

class PlcBuilder
{
public:
  PlcBuilder(const TetMesh& mesh, const SheetValues& snapped)
    : Mesh(mesh)
    , Values(snapped)
  {
    Plc.Values.resize(Values.size());
    for (size_t v = 0; v < mesh.Points.size(); ++v)
      PointOf(VertexKey(int(v)));
  }

  static PointKey VertexKey(int v) { return { { v, -1, -1, -1 }, { -1, -1, -1 } }; }
  static PointKey EdgeKey(int u, int v, int sheet) { return { { std::min(u, v), std::max(u, v), -1, -1 }, { sheet, -1, -1 } }; }

  // The PLC point of a key, created with its position and sheet values on first use.
  int PointOf(const PointKey& key)
  {
    auto [it, inserted] = Index.emplace(key, int(Plc.Points.size()));
    if (!inserted)
      return it->second;
    std::vector<int> vertices, sheets;
    for (int v : key.Vertices)
      if (v >= 0)
        vertices.push_back(v);
    for (int s : key.Sheets)
      if (s >= 0)
        sheets.push_back(s);
    // Barycentric weights on the simplex of `vertices` where the key's sheets vanish.
    const int n = int(vertices.size());
    Eigen::MatrixXd m = Eigen::MatrixXd::Ones(n, n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    rhs[n - 1] = 1;
    for (int r = 0; r < int(sheets.size()); ++r)
      for (int c = 0; c < n; ++c)
        m(r, c) = Values[sheets[r]][vertices[c]];
    Eigen::VectorXd w = n == 1 ? Eigen::VectorXd::Ones(1) : Eigen::VectorXd(m.fullPivLu().solve(rhs));
    // Rounding may leave a weight barely outside [0, 1]; the point stays in its simplex.
    w = w.cwiseMax(0.0);
    w /= w.sum();
    Vec3 p = Vec3::Zero();
    for (int c = 0; c < n; ++c)
      p += w[c] * Mesh.Points[vertices[c]];
    Plc.Points.push_back(p);
    Keys.push_back(key);
    for (size_t s = 0; s < Values.size(); ++s)
    {
      double f = 0;
      for (int c = 0; c < n; ++c)
        f += w[c] * Values[s][vertices[c]];
      Plc.Values[s].push_back(std::find(sheets.begin(), sheets.end(), int(s)) != sheets.end() ? 0.0 : f);
    }
    return it->second;
  }

  double Value(int sheet, int point) const { return Plc.Values[sheet][point]; }

  // SPLITPOLYGON + PROCESSPOLYGON of Algorithm 1: split by each sheet of `cutters` in turn and
  // add the pieces as facets of sheet `own` (-1: the boundary).
  void Process(const std::vector<int>& corners, int own, const std::vector<int>& cutters, size_t next, const Context& where)
  {
    for (; next < cutters.size(); ++next)
    {
      const int j = cutters[next];
      bool plus = false, minus = false;
      for (int c : corners)
      {
        plus |= Sign(Value(j, c)) > 0;
        minus |= Sign(Value(j, c)) < 0;
      }
      if (j != own && plus && minus)
        break;
    }
    if (next == cutters.size())
    {
      AddFacet(corners, own);
      return;
    }
    // Convex polygon: a corner on the cut goes to both halves, a side across it is split.
    const int j = cutters[next];
    std::vector<int> front, back;
    for (size_t k = 0; k < corners.size(); ++k)
    {
      const int a = corners[k], b = corners[(k + 1) % corners.size()];
      const int sa = Sign(Value(j, a)), sb = Sign(Value(j, b));
      if (sa >= 0)
        front.push_back(a);
      if (sa <= 0)
        back.push_back(a);
      if (sa * sb < 0)
      {
        const int c = SplitPoint(a, b, own, j, where);
        front.push_back(c);
        back.push_back(c);
      }
    }
    Process(front, own, cutters, next + 1, where);
    Process(back, own, cutters, next + 1, where);
  }

  ConformingPlc Plc;
  double Scale = 1;

private:
  // The point where the side a-b of a polygon on sheet `own` meets sheet `cut`, named by what
  // the side lies on: another sheet, a tet face or a tet edge.
  int SplitPoint(int a, int b, int own, int cut, const Context& where)
  {
    // The smallest mesh simplex holding both ends first: a side along a tet edge is that edge
    // even when a sheet also runs along it.
    std::set<int> carrier;
    for (int p : { a, b })
      for (int v : Keys[p].Vertices)
        if (v >= 0)
          carrier.insert(v);
    if (carrier.size() == 2)
      return PointOf(EdgeKey(*carrier.begin(), *carrier.rbegin(), cut));
    for (size_t s = 0; s < Values.size(); ++s)
    {
      if (int(s) == own || Value(int(s), a) != 0 || Value(int(s), b) != 0)
        continue;
      PointKey key;
      key.Vertices = where.Vertices;
      if (where.IsTriangle())
        key.Sheets = { std::min(int(s), cut), std::max(int(s), cut), -1 };
      else
      {
        key.Sheets = { own, int(s), cut };
        std::sort(key.Sheets.begin(), key.Sheets.end());
      }
      return PointOf(key);
    }
    if (carrier.size() != 3 || own < 0)
      throw InputError("conforming refinement: a polygon side lies on no tet edge, face or sheet");
    PointKey key;
    std::copy(carrier.begin(), carrier.end(), key.Vertices.begin());
    key.Sheets = { std::min(own, cut), std::max(own, cut), -1 };
    return PointOf(key);
  }

  void AddFacet(const std::vector<int>& corners, int own)
  {
    if (corners.size() < 3)
      return;
    // Zero-area pieces (all corners on one line) are dropped.
    const Vec3& a = Plc.Points[corners[0]];
    Vec3 normal = Vec3::Zero();
    for (size_t k = 1; k + 1 < corners.size(); ++k)
      normal += (Plc.Points[corners[k]] - a).cross(Plc.Points[corners[k + 1]] - a);
    if (normal.norm() <= 1e-12 * Scale * Scale)
      return;
    PlcFacet f{ corners, own, ElementCode(Values.size(), '+') };
    for (size_t s = 0; s < Values.size(); ++s)
    {
      double mean = 0;
      for (int c : corners)
        mean += Value(int(s), c);
      f.Code[s] = SignOf(mean);
    }
    if (own >= 0)
      f.Code[own] = '0';
    Plc.Facets.push_back(std::move(f));
  }

  const TetMesh& Mesh;
  const SheetValues& Values;
  std::unordered_map<PointKey, int, PointKeyHash> Index;
  std::vector<PointKey> Keys;
};

std::vector<int> StrictlyCutting(const SheetValues& values, const int* vertices, int n)
{
  std::vector<int> cutting;
  for (int s = 0; s < int(values.size()); ++s)
  {
    bool plus = false, minus = false;
    for (int k = 0; k < n; ++k)
    {
      plus |= Sign(values[s][vertices[k]]) > 0;
      minus |= Sign(values[s][vertices[k]]) < 0;
    }
    if (plus && minus)
      cutting.push_back(s);
  }
  return cutting;
}
}

namespace
{
// Degenerate configurations (three sheets meeting exactly on a mesh edge, say) can name one
// point by two keys; TetGen would drop the copy and shift every later index. Merge them.
void MergeCoincidentPoints(ConformingPlc& plc, double tolerance)
{
  const size_t n = plc.Points.size();
  std::vector<int> order(n), target(n);
  std::iota(order.begin(), order.end(), 0);
  std::iota(target.begin(), target.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return plc.Points[a][0] < plc.Points[b][0]; });
  // TetGen treats points closer than its tolerance as one: merge them here, to the earliest.
  bool merged = false;
  for (size_t k = 0; k < n; ++k)
    for (size_t j = k + 1; j < n && plc.Points[order[j]][0] - plc.Points[order[k]][0] <= tolerance; ++j)
      if ((plc.Points[order[j]] - plc.Points[order[k]]).norm() <= tolerance)
      {
        const int a = target[order[k]], b = target[order[j]];
        target[order[j]] = target[order[k]] = std::min(a, b);
        merged = true;
      }
  for (size_t i = 0; i < n; ++i) // resolve chains to their root
    while (target[i] != target[target[i]])
      target[i] = target[target[i]];
  if (!merged)
    return;
  std::vector<int> index(n, -1);
  ConformingPlc out;
  out.Values.resize(plc.Values.size());
  for (size_t i = 0; i < n; ++i)
  {
    if (target[i] != int(i))
      continue;
    index[i] = int(out.Points.size());
    out.Points.push_back(plc.Points[i]);
    for (size_t s = 0; s < plc.Values.size(); ++s)
      out.Values[s].push_back(plc.Values[s][i]);
  }
  for (PlcFacet& f : plc.Facets)
  {
    std::vector<int> corners;
    for (int c : f.Points)
    {
      const int m = index[target[c]];
      if (corners.empty() || (corners.back() != m && corners.front() != m))
        corners.push_back(m);
    }
    if (corners.size() >= 3)
      out.Facets.push_back({ corners, f.Sheet, f.Code });
  }
  plc = std::move(out);
}
}

ConformingPlc BuildConformingPlc(const TetMesh& mesh, const SheetValues& values, const RefinementOptions& options)
{
  const int nSheets = int(values.size());
  // Snap crossings that nearly hit a vertex onto it (the vertex then lies on the sheet).
  SheetValues snapped = values;
  for (const auto& t : mesh.Tets)
    for (const auto& e : TetEdges)
      for (int s = 0; s < nSheets; ++s)
      {
        double& fu = snapped[s][t[e[0]]];
        double& fv = snapped[s][t[e[1]]];
        if (Sign(fu) * Sign(fv) >= 0)
          continue;
        const double x = fu / (fu - fv);
        if (x < options.SnapFraction)
          fu = 0;
        else if (x > 1 - options.SnapFraction)
          fv = 0;
      }

  PlcBuilder builder(mesh, snapped);
  builder.Scale = MeanEdgeLength(mesh);
  std::map<std::array<int, 3>, int> sheetFaces; // tet faces lying on a sheet, processed once
  for (const auto& tet : mesh.Tets)
  {
    const std::vector<int> cutting = StrictlyCutting(snapped, tet.data(), 4);
    for (int s = 0; s < nSheets; ++s)
      for (const auto& f : TetFaces)
        if (Sign(snapped[s][tet[f[0]]]) == 0 && Sign(snapped[s][tet[f[1]]]) == 0 && Sign(snapped[s][tet[f[2]]]) == 0)
        {
          std::array<int, 3> key{ tet[f[0]], tet[f[1]], tet[f[2]] };
          std::sort(key.begin(), key.end());
          sheetFaces.emplace(key, s);
        }
    Context where{ tet };
    std::sort(where.Vertices.begin(), where.Vertices.end());
    for (int own : cutting)
    {
      // The cross-section: vertices on the sheet and crossings of strictly cut edges.
      std::vector<int> corners;
      for (int v : tet)
        if (Sign(snapped[own][v]) == 0)
          corners.push_back(builder.PointOf(PlcBuilder::VertexKey(v)));
      for (const auto& e : TetEdges)
      {
        const int u = tet[e[0]], v = tet[e[1]];
        if (Sign(snapped[own][u]) * Sign(snapped[own][v]) < 0)
          corners.push_back(builder.PointOf(PlcBuilder::EdgeKey(u, v, own)));
      }
      // Convex: order the corners around their centroid in the sheet's plane.
      Vec3 center = Vec3::Zero();
      for (int c : corners)
        center += builder.Plc.Points[c] / double(corners.size());
      Eigen::Matrix3d edges;
      for (int k = 0; k < 3; ++k)
        edges.row(k) = (mesh.Points[tet[k + 1]] - mesh.Points[tet[0]]).transpose();
      const Vec3 g = edges.inverse() * Vec3(snapped[own][tet[1]] - snapped[own][tet[0]],
                                            snapped[own][tet[2]] - snapped[own][tet[0]],
                                            snapped[own][tet[3]] - snapped[own][tet[0]]);
      const Vec3 u = (builder.Plc.Points[corners[0]] - center).normalized();
      const Vec3 w = g.normalized().cross(u);
      auto angle = [&](int c) {
        const Vec3 d = builder.Plc.Points[c] - center;
        return std::atan2(w.dot(d), u.dot(d));
      };
      std::sort(corners.begin(), corners.end(), [&](int a, int b) { return angle(a) < angle(b); });
      builder.Process(corners, own, cutting, 0, where);
    }
  }
  // Boundary triangles and tet faces on a sheet: split by every sheet crossing them.
  auto processTriangle = [&](const std::array<int, 3>& t, int own) {
    std::vector<int> corners;
    for (int v : t)
      corners.push_back(builder.PointOf(PlcBuilder::VertexKey(v)));
    Context where{ { t[0], t[1], t[2], -1 } };
    std::sort(where.Vertices.begin(), where.Vertices.begin() + 3);
    builder.Process(corners, own, StrictlyCutting(snapped, t.data(), 3), 0, where);
  };
  for (const auto& t : mesh.BoundaryTriangles)
    processTriangle(t, -1);
  for (const auto& [face, sheet] : sheetFaces)
    processTriangle(face, sheet);
  if (builder.Plc.Facets.empty())
    throw InputError("no PLC facets: the mesh has no boundary and no sheet cuts it");
  MergeCoincidentPoints(builder.Plc, 1e-9 * BoundingBoxDiagonal(mesh.Points));
  return std::move(builder.Plc);
}

namespace
{
// The dual cell code at x: the sheet values (at the tet mesh's vertices, as the PLC has them)
// interpolated in the tet that contains x.
ElementCode CodeAt(const TetMesh& mesh, const SheetValues& values, const Vec3& x)
{
  const size_t nSheets = values.size();
  for (const auto& t : mesh.Tets)
  {
    Eigen::Matrix3d m;
    for (int k = 0; k < 3; ++k)
      m.col(k) = mesh.Points[t[k + 1]] - mesh.Points[t[0]];
    const Vec3 b = m.partialPivLu().solve(x - mesh.Points[t[0]]);
    const double eps = -1e-9;
    if (!(b.minCoeff() >= eps && b.sum() <= 1 - eps))
      continue;
    ElementCode code(nSheets, '+');
    for (size_t s = 0; s < nSheets; ++s)
    {
      const double v = (1 - b.sum()) * values[s][t[0]] + b[0] * values[s][t[1]] + b[1] * values[s][t[2]] +
        b[2] * values[s][t[3]];
      code[s] = SignOf(v);
    }
    return code;
  }
  throw InputError("refining the tet mesh: a refined tet lies outside the tet mesh (at " +
    std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " + std::to_string(x[2]) + ")");
}

RefinedMesh RefineOnce(const TetMesh& mesh, const SheetValues& values, const RefinementOptions& options,
  const ProgressCallback& progress)
{
  RefinedMesh refined;
  refined.Plc = BuildConformingPlc(mesh, values, options);
  const ConformingPlc& plc = refined.Plc;
  if (progress) progress(0.3);
  const size_t nSheets = values.size();

  // One seed per dual cell for TetGen's region attributes: the centroid of a tet that no sheet
  // touches (attribute = dual cell index + 1).
  std::map<ElementCode, int> cellOfCode;
  std::vector<std::array<double, 4>> seeds;
  for (const auto& tet : mesh.Tets)
  {
    ElementCode code(nSheets, '+');
    bool clear = true;
    for (size_t s = 0; s < nSheets && clear; ++s)
    {
      const int sign = Sign(plc.Values[s][tet[0]]);
      for (int v : tet)
        clear &= Sign(plc.Values[s][v]) == sign && sign != 0;
      code[s] = sign > 0 ? '+' : '-';
    }
    if (!clear || cellOfCode.count(code))
      continue;
    cellOfCode.emplace(code, int(refined.DualCellCodes.size()));
    refined.DualCellCodes.push_back(code);
    const Vec3 c = (mesh.Points[tet[0]] + mesh.Points[tet[1]] + mesh.Points[tet[2]] + mesh.Points[tet[3]]) / 4;
    seeds.push_back({ c[0], c[1], c[2], double(refined.DualCellCodes.size()) });
  }

  TetGenInput in;
  in.Points = plc.Points;
  for (size_t f = 0; f < plc.Facets.size(); ++f)
  {
    in.Facets.push_back(plc.Facets[f].Points);
    in.FacetMarkers.push_back(int(f) + 1);
  }
  for (const auto& seed : seeds)
    in.Regions.push_back({ seed[0], seed[1], seed[2], seed[3], -1 });
  // The Steiner points TetGen adds on facets keep the mesh conforming (RefineConforming).
  std::string switches = options.KeepFacets ? "pAYzQ" : "pAzQ";
  if (options.RadiusEdgeRatio > 0)
    switches += "q" + std::to_string(options.RadiusEdgeRatio);
  // TetGen 1.5 can loop forever on a PLC: without a limit from the caller, one far past what
  // such a PLC takes (about 0.1 ms per point here; fandisk's 50k: 5 s).
  constexpr double AutomaticSecondsPerPoint = 2e-3, AutomaticMinimumSeconds = 30;
  const double limit = options.TimeLimitSeconds > 0
    ? options.TimeLimitSeconds
    : std::max(AutomaticMinimumSeconds, AutomaticSecondsPerPoint * double(plc.Points.size()));
  std::function<void()> whileWaiting;
  if (progress)
    whileWaiting = [&progress] { progress(0.3); };
  TetGenOutput out = RunTetGen(in, switches, "refining the tet mesh along the sheets", limit, whileWaiting);
  if (progress) progress(0.9);

  TetMesh& tets = refined.Tets;
  tets.NumberOfSurfacePoints = mesh.NumberOfSurfacePoints;
  tets.Points = std::move(out.Points);
  tets.Tets = std::move(out.Tets);
  OrientAndFindBoundary(tets);
  refined.TetDualCell.resize(tets.Tets.size());
  // Regions without a seed (dual cells thinner than one tet) come back with TetGen's own numbers
  // (0, or past the seeds' attributes). Each such region (its tets joined across faces that are on
  // no facet) gets the code of the sheet values at the centroid of its largest tet, interpolated
  // in the tet mesh the PLC was cut from.
  std::vector<int> unseeded;
  for (size_t t = 0; t < tets.Tets.size(); ++t)
  {
    const int cell = out.TetAttributes.empty() ? -1 : int(out.TetAttributes[t]) - 1;
    if (cell >= 0 && cell < int(seeds.size()))
      refined.TetDualCell[t] = cell;
    else
      unseeded.push_back(int(t));
  }
  std::set<std::array<int, 3>> onFacet;
  for (const auto& f : out.Faces)
    onFacet.insert(SortedFace(f));
  std::map<std::array<int, 3>, std::vector<int>> unseededFaces;
  for (int t : unseeded)
    for (const auto& f : TetFaces)
    {
      const auto key = SortedFace({ tets.Tets[t][f[0]], tets.Tets[t][f[1]], tets.Tets[t][f[2]] });
      if (!onFacet.count(key))
        unseededFaces[key].push_back(t);
    }
  std::map<int, std::vector<int>> regions; // first tet -> the region's tets
  std::map<int, int> regionOf;
  for (int start : unseeded)
  {
    if (regionOf.count(start))
      continue;
    std::vector<int>& members = regions[start];
    std::vector<int> stack{ start };
    regionOf[start] = start;
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      members.push_back(t);
      for (const auto& f : TetFaces)
        for (int n : unseededFaces[SortedFace({ tets.Tets[t][f[0]], tets.Tets[t][f[1]], tets.Tets[t][f[2]] })])
          if (regionOf.emplace(n, start).second)
            stack.push_back(n);
    }
  }
  const auto volume = [&](const std::array<int, 4>& t) {
    const auto& p = tets.Points;
    return std::abs((p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).dot(p[t[3]] - p[t[0]]));
  };
  for (const auto& [first, members] : regions)
  {
    const int largest = *std::max_element(members.begin(), members.end(),
      [&](int a, int b) { return volume(tets.Tets[a]) < volume(tets.Tets[b]); });
    const auto& lt = tets.Tets[largest];
    const Vec3 c = (tets.Points[lt[0]] + tets.Points[lt[1]] + tets.Points[lt[2]] + tets.Points[lt[3]]) / 4;
    const ElementCode code = CodeAt(mesh, plc.Values, c);
    auto [it, inserted] = cellOfCode.emplace(code, int(refined.DualCellCodes.size()));
    if (inserted)
      refined.DualCellCodes.push_back(code);
    for (int t : members)
      refined.TetDualCell[t] = it->second;
  }
  for (size_t f = 0; f < out.Faces.size(); ++f)
  {
    const int marker = out.FaceMarkers.empty() ? 0 : out.FaceMarkers[f];
    if (marker <= 0)
      continue;
    refined.FacetTriangles.push_back(out.Faces[f]);
    refined.FacetTriangleFacet.push_back(marker - 1);
  }
  if (progress) progress(1.0);
  return refined;
}
}

RefinedMesh RefineConforming(const TetMesh& mesh, const SheetValues& values, const RefinementOptions& options,
  const ProgressCallback& progress, const std::function<void(const RefinedMesh&)>& accept)
{
  std::vector<double> snaps;
  for (const double snap : { options.SnapFraction, 0.1, 0.2 })
    if (snap >= options.SnapFraction)
      snaps.push_back(snap);
  if (snaps.empty())
    throw InputError("refining the tet mesh: no snap fraction to try");
  // What went wrong, for the error when every attempt failed: the first refined mesh `accept`
  // refused, the last crash, the last PLC whose points TetGen moved and the last time-out, and the
  // attempts by name.
  std::string refusal, crash, moved, timeout, tried;
  std::vector<Vec3> unresolved; // where every ResolutionError refusal was
  bool refusedForResolution = false; // the first refusal was one
  const auto note = [&](const std::string& attempt) { tried += (tried.empty() ? "" : ", ") + attempt; };
  // Wider snapping first (it also removes pieces that pinch a dual face), then each without
  // facet splitting.
  for (const bool fallback : { false, true })
    for (const double snap : snaps)
    {
      RefinementOptions attempt = options;
      attempt.SnapFraction = snap;
      attempt.KeepFacets = fallback != options.KeepFacets;
      const std::string name = std::to_string(snap).substr(0, 4) + (attempt.KeepFacets ? " -Y" : "");
      RefinedMesh refined;
      try
      {
        refined = RefineOnce(mesh, values, attempt, progress);
      }
      catch (const ProcessCrashed& e)
      {
        crash = e.what();
        note(name);
        continue;
      }
      catch (const TetGenMovedPoints& e) // points of this PLC within TetGen's tolerance (random cube seed 6472)
      {
        moved = e.what();
        note(name + " (points moved)");
        continue;
      }
      catch (const ProcessTimedOut& e)
      {
        if (options.TimeLimitSeconds > 0)
          throw; // the caller's own limit
        timeout = e.what();
        note(name + " (stopped)");
        continue;
      }
      try
      {
        if (accept)
          accept(refined);
        return refined;
      }
      catch (const ResolutionError& e)
      {
        if (refusal.empty())
        {
          refusal = e.what();
          refusedForResolution = true;
        }
        unresolved.insert(unresolved.end(), e.Where.begin(), e.Where.end());
        note(name + " (refused)");
      }
      catch (const InputError& e)
      {
        if (refusal.empty())
          refusal = e.what();
        note(name + " (refused)");
      }
    }
  if (!refusal.empty())
  {
    const std::string what = refusal + " (the refinement tried with snap fractions " + tried +
      (crash.empty() && moved.empty() ? "" : "; the others: " + (crash.empty() ? moved : crash)) + ")";
    if (refusedForResolution)
      throw ResolutionError(what, unresolved);
    throw InputError(what);
  }
  if (!timeout.empty())
    throw InputError(timeout + "; tried snap fractions " + tried);
  if (crash.empty())
    throw InputError(moved + " with snap fractions " + tried);
  throw ProcessCrashed(crash + " with snap fractions " + tried);
}
}

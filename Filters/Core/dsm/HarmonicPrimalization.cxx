// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/HarmonicPrimalization.h"

#include "dsm/CellRefinement.h"
#include "dsm/DirichletSystem.h"
#include "dsm/HexMeshTopology.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/MapShares.h"
#include "dsm/MapUntangling.h"

#include <Eigen/LU>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <unordered_map>

namespace dsm
{
namespace
{
Vec2 PolygonCorner(int k, int n)
{
  const double a = 2 * M_PI * ((k % n + n) % n) / n;
  return { std::cos(a), std::sin(a) };
}

// Bilinear patch with Q(0,0) = o, Q(1,0) = m1, Q(0,1) = m0, Q(1,1) = p.
template <class V>
V Bilinear(const V& o, const V& m1, const V& m0, const V& p, double s, double t)
{
  return (1 - s) * (1 - t) * o + s * (1 - t) * m1 + (1 - s) * t * m0 + s * t * p;
}

// Inverse bilinear interpolation by Newton's method (paper section 6.3).
Vec2 InverseBilinear(const Vec2& o, const Vec2& m1, const Vec2& m0, const Vec2& p, const Vec2& x)
{
  Vec2 st(0.5, 0.5);
  for (int it = 0; it < 30; ++it)
  {
    const Vec2 r = Bilinear(o, m1, m0, p, st[0], st[1]) - x;
    Eigen::Matrix2d j;
    j.col(0) = (1 - st[1]) * (m1 - o) + st[1] * (p - m0);
    j.col(1) = (1 - st[0]) * (m0 - o) + st[0] * (p - m1);
    const Vec2 step = j.fullPivLu().solve(r);
    st -= step;
    if (step.norm() < 1e-14)
      break;
  }
  return st.cwiseMax(0.0).cwiseMin(1.0);
}

// The regular subregion (kite) of corner k of the regular N-gon holding uv, by polar angle.
int KiteOf(const Vec2& uv, int n)
{
  double a = std::atan2(uv[1], uv[0]);
  if (a < 0)
    a += 2 * M_PI;
  return int(std::lround(a / (2 * M_PI / n))) % n;
}

// 3D cotangent weight of edge (i, j) in a tet: |e_kl| cot(dihedral angle at e_kl) / 6.
double TetCotangent(const Vec3& pi, const Vec3& pj, const Vec3& pk, const Vec3& pl)
{
  const Vec3 e = pl - pk;
  const Vec3 ni = (pi - pk).cross(e), nj = (pj - pk).cross(e);
  const double s = ni.cross(nj).norm();
  return s > 0 ? e.norm() * ni.dot(nj) / s / 6.0 : 0;
}
}

namespace
{
// Faces of each dual cell: (face index, reversed for an outward cycle).
using CellFaces = std::vector<std::pair<int, bool>>;

std::vector<CellFaces> FacesOfCells(const RefinedMesh& refined, const std::vector<DualFaceMap>& faces)
{
  std::map<ElementCode, int> cellOfCode;
  for (size_t c = 0; c < refined.DualCellCodes.size(); ++c)
    cellOfCode[refined.DualCellCodes[c]] = int(c);
  std::vector<CellFaces> cellFaces(refined.DualCellCodes.size());
  for (size_t f = 0; f < faces.size(); ++f)
  {
    const DualFaceMap& face = faces[f];
    if (face.Sheet < 0)
    {
      auto it = cellOfCode.find(face.Code);
      if (it != cellOfCode.end())
        cellFaces[it->second].push_back({ int(f), false });
      continue;
    }
    for (char side : { '+', '-' })
    {
      ElementCode code = face.Code;
      code[face.Sheet] = side;
      auto it = cellOfCode.find(code);
      // The face's cycle runs counter-clockwise about the sheet's front normal: outward for the
      // back cell, inward for the front one.
      if (it != cellOfCode.end())
        cellFaces[it->second].push_back({ int(f), side == '+' });
    }
  }
  return cellFaces;
}

// The reference polyhedron's combinatorics that the boundary values need.
struct PolyhedronFrame
{
  std::unordered_map<int, int> CornerOf; // refined point -> polyhedron corner
  std::vector<std::vector<int>> Cycles;  // per face: its corners, outward
  std::vector<std::set<int>> Neighbors;  // per corner
  std::map<std::pair<int, int>, int> FaceOfEdge; // directed edge -> polyhedron face
};

// The cell's reference polyhedron (paper section 6.2) from its faces' corner cycles.
PolyhedronFrame BuildReferencePolyhedron(
  DualCellMap& cell, const CellFaces& cellFaces, const std::vector<DualFaceMap>& faces, const std::vector<Vec3>& points)
{
  PolyhedronFrame frame;
  for (const auto& [f, reversed] : cellFaces)
  {
    std::vector<int> cycle;
    for (int p : faces[f].CornerPoints)
    {
      auto [it, inserted] = frame.CornerOf.emplace(p, int(cell.CornerPoints.size()));
      if (inserted)
        cell.CornerPoints.push_back(p);
      cycle.push_back(it->second);
    }
    if (reversed)
      std::reverse(cycle.begin(), cycle.end());
    frame.Cycles.push_back(cycle);
    cell.FaceSheets.push_back(faces[f].Sheet);
  }
  std::vector<Vec3> initial;
  for (int p : cell.CornerPoints)
    initial.push_back(points[p]);
  try
  {
    cell.Polyhedron = ReferencePolyhedronOf(frame.Cycles, initial);
  }
  catch (const InputError& e)
  {
    throw InputError("dual cell " + cell.Code + ": " + e.what());
  }
  // Corners of the boundary dual face stand for boundary dual vertices.
  cell.CornerIsDualVertex.assign(cell.CornerPoints.size(), 1);
  for (size_t f = 0; f < frame.Cycles.size(); ++f)
    if (cell.FaceSheets[f] < 0)
      for (int k : frame.Cycles[f])
        cell.CornerIsDualVertex[k] = 0;
  frame.Neighbors.resize(cell.Polyhedron.Corners.size());
  for (size_t f = 0; f < frame.Cycles.size(); ++f)
    for (size_t k = 0; k < frame.Cycles[f].size(); ++k)
    {
      const int a = frame.Cycles[f][k], b = frame.Cycles[f][(k + 1) % frame.Cycles[f].size()];
      frame.Neighbors[a].insert(b);
      frame.Neighbors[b].insert(a);
      frame.FaceOfEdge[{ a, b }] = int(f);
    }
  return frame;
}

// Boundary values (paper section 6.3): from each face's UV through its kite to the polyhedron:
// a sheet face onto its own bilinear patches, the boundary dual face onto the cross-section left
// after cutting off the boundary corners' subregions (Fig. 16). By refined point ID.
std::unordered_map<int, Vec3> BoundaryValues(const DualCellMap& cell, const PolyhedronFrame& frame,
  const CellFaces& cellFaces, const std::vector<DualFaceMap>& faces)
{
  const ReferencePolyhedron& poly = cell.Polyhedron;
  std::unordered_map<int, Vec3> fixed;
  for (size_t fi = 0; fi < cellFaces.size(); ++fi)
  {
    const DualFaceMap& face = faces[cellFaces[fi].first];
    const int n = face.Sides;
    std::vector<int> corner(n);
    for (int k = 0; k < n; ++k)
      corner[k] = frame.CornerOf.at(face.CornerPoints[k]);
    const Vec3 centroid = poly.FaceCentroids[fi];
    for (size_t i = 0; i < face.Points.size(); ++i)
    {
      if (fixed.count(face.Points[i]))
        continue;
      const Vec2& uv = face.UV[i];
      const int k = KiteOf(uv, n);
      const Vec2 o = Vec2::Zero(), p2 = PolygonCorner(k, n);
      const Vec2 m1 = 0.5 * (p2 + PolygonCorner(k + 1, n)), m0 = 0.5 * (p2 + PolygonCorner(k - 1, n));
      const Vec2 st = InverseBilinear(o, m1, m0, p2, uv);
      const int ck = corner[k], cNext = corner[(k + 1) % n], cPrev = corner[(k + n - 1) % n];
      Vec3 uvw;
      if (face.Sheet >= 0)
        uvw = Bilinear(centroid, Vec3(0.5 * (poly.Corners[ck] + poly.Corners[cNext])),
          Vec3(0.5 * (poly.Corners[ck] + poly.Corners[cPrev])), poly.Corners[ck], st[0], st[1]);
      else
      {
        // Corner -> the middle of its inward edge; edge midpoints -> the centroids of the side
        // faces on those edges; the face's center -> the polyhedron's center.
        int inward = -1;
        for (int w : frame.Neighbors[ck])
          if (w != cNext && w != cPrev)
            inward = w;
        auto sideFace = [&](int a, int b) {
          auto it = frame.FaceOfEdge.find({ a, b });
          if (it == frame.FaceOfEdge.end() || cell.FaceSheets[it->second] < 0)
            it = frame.FaceOfEdge.find({ b, a });
          return poly.FaceCentroids[it->second];
        };
        uvw = Bilinear(Vec3(Vec3::Zero()), sideFace(ck, cNext), sideFace(cPrev, ck),
          Vec3(0.5 * (poly.Corners[ck] + poly.Corners[inward])), st[0], st[1]);
      }
      fixed[face.Points[i]] = uvw;
    }
  }
  return fixed;
}

// The cell's tets with local point indices, and their positions.
void CollectTets(DualCellMap& cell, const std::vector<int>& tets, const TetMesh& mesh)
{
  std::unordered_map<int, int> local;
  for (int t : tets)
  {
    std::array<int, 4> tet;
    for (int k = 0; k < 4; ++k)
    {
      const int p = mesh.Tets[t][k];
      auto [it, inserted] = local.emplace(p, int(cell.Points.size()));
      if (inserted)
      {
        cell.Points.push_back(p);
        cell.XYZ.push_back(mesh.Points[p]);
      }
      tet[k] = it->second;
    }
    cell.Tets.push_back(tet);
  }
}

bool IsInverted(const std::vector<Vec3>& uvw, const std::array<int, 4>& t)
{
  const Vec3& a = uvw[t[0]];
  return (uvw[t[1]] - a).cross(uvw[t[2]] - a).dot(uvw[t[3]] - a) <= 0;
}

int CountInverted(const std::vector<Vec3>& uvw, const std::vector<std::array<int, 4>>& tets)
{
  return int(std::count_if(tets.begin(), tets.end(), [&](const auto& t) { return IsInverted(uvw, t); }));
}

// The cell's harmonic map with cotangent weights and the values `fixed` gives.
std::vector<Vec3> HarmonicCellMap(const DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed)
{
  DirichletSystem<3> system(cell.Points, fixed);
  for (const auto& tet : cell.Tets)
    for (const auto& e : TetEdges)
    {
      int other[2], k = 0;
      for (int c = 0; c < 4; ++c)
        if (c != e[0] && c != e[1])
          other[k++] = c;
      const int i = tet[e[0]], j = tet[e[1]];
      const double w = TetCotangent(cell.XYZ[i], cell.XYZ[j], cell.XYZ[tet[other[0]]], cell.XYZ[tet[other[1]]]);
      system.Add(i, j, w);
      system.Add(j, i, w);
    }
  return system.Solve("dual cell " + cell.Code);
}

// Per point of the cell: whether it has a boundary value, i.e. lies on the cell's faces.
std::vector<char> OnFaces(const DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed)
{
  std::vector<char> on(cell.Points.size());
  for (size_t i = 0; i < cell.Points.size(); ++i)
    on[i] = fixed.count(cell.Points[i]) ? 1 : 0;
  return on;
}

// The 3D harmonic map with cotangent weights, then the untangling where it folds. InvertedTets
// are then the folds with a free vertex (what the untangling could move), which decide on the
// refinement; ParameterizeDualCells counts every fold at the end.
void SolveCellMap(DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed, const UntanglingOptions& untangling)
{
  cell.UVW = HarmonicCellMap(cell, fixed);
  cell.InvertedTets = CountInverted(cell.UVW, cell.Tets);
  if (cell.InvertedTets == 0)
    return;
  cell.InvertedTets = UntangleMap<3>(cell.UVW, cell.Tets, OnFaces(cell, fixed), TetShapes(cell.XYZ, cell.Tets), untangling).Folded;
}

// The tets that share a point with an inverted one.
std::vector<char> NearInverted(const std::vector<Vec3>& uvw, const std::vector<std::array<int, 4>>& tets)
{
  std::vector<char> atInverted(uvw.size(), 0), near(tets.size(), 0);
  for (const auto& t : tets)
    if (IsInverted(uvw, t))
      for (int p : t)
        atInverted[p] = 1;
  for (size_t i = 0; i < tets.size(); ++i)
    for (int p : tets[i])
      near[i] = near[i] || atInverted[p];
  return near;
}

// Where the map stays folded: the cell refined between its faces around the inverted tets
// (CellRefinement.h) and mapped again, round after round while that folds less.
void RefineWhereFolded(DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed, const UntanglingOptions& untangling)
{
  for (int round = 0; round < CellRefinementRounds && CountInverted(cell.UVW, cell.Tets) > 0; ++round)
  {
    DualCellMap refined = cell;
    std::vector<char> onBoundary = OnFaces(refined, fixed);
    const int added =
      SplitInteriorEdgesBetweenBoundaryPoints(refined.XYZ, onBoundary, refined.Tets, NearInverted(cell.UVW, cell.Tets));
    if (added == 0)
      break;
    for (int k = 0; k < added; ++k)
      refined.Points.push_back(-1 - (refined.AddedPoints + k));
    refined.AddedPoints += added;
    SolveCellMap(refined, fixed, untangling);
    // Compared over all tets: refinement gives free corners to tets that had none.
    if (CountInverted(refined.UVW, refined.Tets) >= CountInverted(cell.UVW, cell.Tets))
      break;
    cell = std::move(refined);
  }
}

// The UVW of `refined`'s points from `old` on (new points): harmonic on the tets at them, with every
// other point where `uvw` has it, then the repair; the other points keep `uvw`.
void MapNewPointsOnly(DualCellMap& refined, const std::vector<Vec3>& uvw, size_t old, const UntanglingOptions& untangling)
{
  DualCellMap patch; // the tets at the new points, on their own points
  patch.Code = refined.Code;
  std::vector<int> local(refined.Points.size(), -1), global;
  for (const auto& tet : refined.Tets)
  {
    if (std::none_of(tet.begin(), tet.end(), [old](int p) { return size_t(p) >= old; }))
      continue;
    std::array<int, 4> t;
    for (int k = 0; k < 4; ++k)
    {
      if (local[tet[k]] < 0)
      {
        local[tet[k]] = int(global.size());
        global.push_back(tet[k]);
      }
      t[k] = local[tet[k]];
    }
    patch.Tets.push_back(t);
  }
  std::unordered_map<int, Vec3> kept;
  std::vector<char> isFixed(global.size(), 0);
  for (size_t i = 0; i < global.size(); ++i)
  {
    patch.Points.push_back(refined.Points[global[i]]);
    patch.XYZ.push_back(refined.XYZ[global[i]]);
    if (size_t(global[i]) < old)
    {
      kept[patch.Points.back()] = uvw[global[i]];
      isFixed[i] = 1;
    }
  }
  patch.UVW = HarmonicCellMap(patch, kept);
  UntangleMap<3>(patch.UVW, patch.Tets, isFixed, TetShapes(patch.XYZ, patch.Tets), untangling);
  refined.UVW = uvw;
  refined.UVW.resize(refined.Points.size());
  for (size_t i = 0; i < global.size(); ++i)
    refined.UVW[global[i]] = patch.UVW[i];
}

// A tet whose four corners lie on the cell's faces has only boundary values, so no untangling
// can open its fold (UntangleMap moves free vertices). Its interior edges are split and only the
// new points are mapped: the rest of the map, and so the lattice away from these tets, stays as
// it was.
// Per tet: folded, with its four corners on the cell's faces (`onFaces`, per point).
std::vector<char> FoldsBetweenBoundaryPoints(const DualCellMap& cell, const std::vector<char>& onFaces)
{
  std::vector<char> held(cell.Tets.size(), 0);
  for (size_t t = 0; t < cell.Tets.size(); ++t)
    held[t] = IsInverted(cell.UVW, cell.Tets[t]) &&
      std::all_of(cell.Tets[t].begin(), cell.Tets[t].end(), [&](int p) { return onFaces[size_t(p)]; });
  return held;
}

int CountFoldsBetweenBoundaryPoints(const DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed)
{
  const std::vector<char> held = FoldsBetweenBoundaryPoints(cell, OnFaces(cell, fixed));
  return int(std::count(held.begin(), held.end(), char(1)));
}

void OpenFoldsBetweenBoundaryPoints(DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed,
  const UntanglingOptions& untangling)
{
  std::vector<char> onBoundary = OnFaces(cell, fixed);
  const std::vector<char> held = FoldsBetweenBoundaryPoints(cell, onBoundary);
  if (std::count(held.begin(), held.end(), char(1)) == 0)
    return;
  DualCellMap refined = cell;
  const size_t old = refined.Points.size();
  const int added = SplitInteriorEdgesBetweenBoundaryPoints(refined.XYZ, onBoundary, refined.Tets, held);
  if (added == 0)
    return;
  for (int k = 0; k < added; ++k)
    refined.Points.push_back(-1 - (refined.AddedPoints + k));
  refined.AddedPoints += added;
  MapNewPointsOnly(refined, cell.UVW, old, untangling);
  if (CountInverted(refined.UVW, refined.Tets) < CountInverted(cell.UVW, cell.Tets))
    cell = std::move(refined);
}

// The cell's map (SolveCellMap) and, where it folds, the refinement: RefineWhereFolded where a
// fold has a free vertex (with `anyFold`, where any tet folds: a remeshed cell), then
// OpenFoldsBetweenBoundaryPoints. Returns the folds before the refinement.
int MapAndRefine(DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed, const UntanglingOptions& untangling,
  bool anyFold = false)
{
  SolveCellMap(cell, fixed, untangling);
  const int before = CountInverted(cell.UVW, cell.Tets);
  if (cell.InvertedTets > 0 || (anyFold && before > 0))
    RefineWhereFolded(cell, fixed, untangling);
  OpenFoldsBetweenBoundaryPoints(cell, fixed, untangling);
  return before;
}

// The cell remeshed inside its faces with dihedral angles of at least `degrees`
// (RemeshCellInterior) and mapped again; the cell as it was where TetGen cannot.
DualCellMap RemeshedAndMapped(const DualCellMap& cell, double degrees, const std::unordered_map<int, Vec3>& fixed,
  const UntanglingOptions& untangling)
{
  RemeshedCell remeshed;
  try
  {
    remeshed = RemeshCellInterior(cell.XYZ, cell.Tets, degrees);
  }
  catch (const InputError&)
  {
    return cell;
  }
  DualCellMap again = cell;
  again.Points.clear();
  for (int p : remeshed.Kept)
    again.Points.push_back(cell.Points[p]);
  again.AddedPoints = int(remeshed.XYZ.size() - remeshed.Kept.size());
  for (int k = 0; k < again.AddedPoints; ++k)
    again.Points.push_back(-1 - k);
  again.XYZ = std::move(remeshed.XYZ);
  again.Tets = std::move(remeshed.Tets);
  MapAndRefine(again, fixed, untangling, true);
  return again;
}

// Where the map still folds after the refinement: the cell remeshed, at each angle of
// CellRemeshDihedralDegrees while it folds, and the map that folds least kept.
void RemeshWhereStillFolded(DualCellMap& cell, const std::unordered_map<int, Vec3>& fixed,
  const UntanglingOptions& untangling)
{
  if (!untangling.RemeshFoldedCells)
    return;
  for (double degrees : CellRemeshDihedralDegrees)
  {
    const int folded = CountInverted(cell.UVW, cell.Tets);
    if (folded == 0)
      return;
    DualCellMap again = RemeshedAndMapped(cell, degrees, fixed, untangling);
    // Folds of four boundary corners are the ones nothing after this could open.
    if (CountInverted(again.UVW, again.Tets) < folded &&
      CountFoldsBetweenBoundaryPoints(again, fixed) <= CountFoldsBetweenBoundaryPoints(cell, fixed))
    {
      cell = std::move(again);
      cell.Remeshed = 1;
    }
  }
}
}

std::vector<DualCellMap> ParameterizeDualCells(const RefinedMesh& refined, const std::vector<DualFaceMap>& faces,
  const ProgressCallback& progress, const UntanglingOptions& untangling, const std::vector<char>& mine)
{
  const std::vector<CellFaces> cellFaces = FacesOfCells(refined, faces);
  std::vector<std::vector<int>> tetsOfCell(refined.DualCellCodes.size());
  for (size_t t = 0; t < refined.TetDualCell.size(); ++t)
    tetsOfCell[refined.TetDualCell[t]].push_back(int(t));

  std::vector<DualCellMap> cells(refined.DualCellCodes.size());
  auto parameterize = [&](size_t c) {
    DualCellMap& cell = cells[c];
    cell.Code = refined.DualCellCodes[c];
    if (!mine.empty() && !mine[c])
      return;
    const PolyhedronFrame frame = BuildReferencePolyhedron(cell, cellFaces[c], faces, refined.Tets.Points);
    const std::unordered_map<int, Vec3> fixed = BoundaryValues(cell, frame, cellFaces[c], faces);
    CollectTets(cell, tetsOfCell[c], refined.Tets);
    // Folded face maps make the boundary values no embedding: no injective map to look for.
    UntanglingOptions options = untangling;
    for (const auto& [f, reversed] : cellFaces[c])
      options.Feasible = options.Feasible && faces[f].FlippedTriangles == 0;
    const int before = MapAndRefine(cell, fixed, options);
    RemeshWhereStillFolded(cell, fixed, options);
    cell.InvertedTets = CountInverted(cell.UVW, cell.Tets);
    if (cell.AddedPoints > 0)
      cell.InvertedBeforeRefinement = before;
    std::vector<int> local(cell.Points.size());
    std::iota(local.begin(), local.end(), 0);
    cell.Locator = std::make_shared<ParameterLocator>(cell.UVW, cell.Tets, local, "dual cell " + cell.Code);
  };
  // Dual cells are independent: both cores (vtkSMPTools through dsm::ParallelFor), with
  // progress as they are done.
  std::vector<std::string> errors(cells.size());
  ParallelForWithProgress(
    0, static_cast<long long>(cells.size()),
    [&](long long begin, long long end) {
      for (long long c = begin; c < end; ++c)
        try
        {
          parameterize(size_t(c));
        }
        catch (const InputError& e)
        {
          errors[c] = e.what();
        }
    },
    progress, 10);
  for (const std::string& e : errors)
    if (!e.empty())
      throw InputError(e);
  return cells;
}

namespace
{
// One list of what a share holds per cell, for writing (ByteWriter, const) and reading
// (ByteReader): the solved map and its built locator.
template <class Archive, class Cell, class Parts>
void ShareFields(Archive& a, Cell& cell, Parts& p)
{
  a.Field(cell.InvertedTets);
  a.Field(cell.AddedPoints);
  a.Field(cell.InvertedBeforeRefinement);
  a.Field(cell.Remeshed);
  a.Field(cell.Points);
  a.Field(cell.XYZ);
  a.Field(cell.UVW);
  a.Field(cell.Tets);
  a.Field(p.Name);
  a.Field(p.TetPoints);
  a.Field(p.Inverse);
  a.Field(p.Lo);
  a.Field(p.Hi);
  a.Field(p.Resolution);
  a.Field(p.Buckets);
  a.Field(p.SurfaceUVW);
  a.Field(p.SurfacePoints);
  a.Field(p.SurfaceBuckets);
}

// The locator's parts as read, checked to fit together.
std::shared_ptr<const ParameterLocator> CheckedLocator(ParameterLocator::Parts p)
{
  const size_t buckets = size_t(p.Resolution) * size_t(p.Resolution) * size_t(p.Resolution);
  if (p.Resolution < 1 || p.Buckets.size() != buckets || p.SurfaceBuckets.size() != buckets ||
    p.Inverse.size() != p.TetPoints.size() || p.SurfaceUVW.size() != p.SurfacePoints.size())
    throw InputError("a share of dual-cell maps has a locator that does not fit together");
  for (const auto& lists : { &p.Buckets, &p.SurfaceBuckets })
    for (const auto& list : *lists)
      for (int i : list)
        if (i < 0 || size_t(i) >= (lists == &p.Buckets ? p.TetPoints.size() : p.SurfaceUVW.size()))
          throw InputError("a share of dual-cell maps has a locator bucket outside its tets");
  return std::make_shared<const ParameterLocator>(std::move(p));
}
}

std::string WriteCellMaps(const std::vector<DualCellMap>& cells, const std::vector<char>& which, const RefinedMesh& refined)
{
  const uint64_t fingerprint = share::Fingerprint(refined);
  const auto write = [&](share::ByteWriter& out) {
    out.Put(fingerprint);
    out.Put(uint64_t(cells.size()));
    for (size_t c = 0; c < cells.size(); ++c)
    {
      if (c < which.size() && !which[c])
        continue;
      const DualCellMap& cell = cells[c];
      out.Put(uint64_t(c));
      ShareFields(out, cell, cell.Locator->GetParts());
    }
  };
  return share::WrittenBytes(write);
}

std::vector<int> ReadCellMaps(std::vector<DualCellMap>& cells, const std::string& bytes, const RefinedMesh& refined,
  const std::vector<DualFaceMap>& faces)
{
  share::ByteReader in{ bytes, "dual-cell maps" };
  if (in.Get<uint64_t>() != share::Fingerprint(refined))
    throw InputError("a share of dual-cell maps was solved on another refined mesh");
  if (in.Get<uint64_t>() != cells.size())
    throw InputError("a share of dual-cell maps has another number of dual cells");
  std::vector<DualCellMap> read;
  std::vector<int> filled;
  while (in.At < bytes.size())
  {
    const uint64_t c = in.Get<uint64_t>();
    if (c >= cells.size())
      throw InputError("a share of dual-cell maps names dual cell " + std::to_string(c) + " of " + std::to_string(cells.size()));
    DualCellMap cell;
    cell.Code = refined.DualCellCodes[c];
    ParameterLocator::Parts parts;
    ShareFields(in, cell, parts);
    cell.Locator = CheckedLocator(std::move(parts));
    for (const auto& tet : cell.Tets)
      for (int k : tet)
        if (k < 0 || size_t(k) >= cell.Points.size())
          throw InputError("a share of dual-cell maps has a tet outside its cell's points");
    if (cell.XYZ.size() != cell.Points.size() || cell.UVW.size() != cell.Points.size())
      throw InputError("a share of dual-cell maps has points without their positions");
    read.push_back(std::move(cell));
    filled.push_back(int(c));
  }
  const std::vector<CellFaces> cellFaces = FacesOfCells(refined, faces);
  for (size_t i = 0; i < read.size(); ++i)
  {
    DualCellMap& cell = read[i];
    BuildReferencePolyhedron(cell, cellFaces[size_t(filled[i])], faces, refined.Tets.Points);
  }
  for (size_t i = 0; i < read.size(); ++i)
    cells[size_t(filled[i])] = std::move(read[i]);
  return filled;
}

namespace
{
long long Gcd(long long a, long long b)
{
  while (b)
  {
    a %= b;
    std::swap(a, b);
  }
  return a;
}
}

std::vector<std::array<int, 2>> SubdivisionsForEdgeLength(const RefinedMesh& refined,
  const std::vector<DualCellMap>& cells, int numberOfSheets, double edgeLength)
{
  if (!(edgeLength > 0 && std::isfinite(edgeLength)))
    throw InputError("the target hex edge length must be a positive number, not " + std::to_string(edgeLength));
  std::vector<std::array<double, 2>> sum(numberOfSheets, { 0, 0 });
  std::vector<std::array<int, 2>> count(numberOfSheets, { 0, 0 });
  for (const DualCellMap& cell : cells)
  {
    const auto& poly = cell.Polyhedron;
    const PolyhedronAdjacency adjacency = Adjacency(poly);
    const auto& neighbors = adjacency.Neighbors;
    auto sheetsOf = [&](int a, int b) {
      std::set<int> on;
      for (int f : adjacency.Faces(a, b))
        on.insert(cell.FaceSheets[f]);
      return on;
    };
    for (size_t c = 0; c < poly.Corners.size(); ++c)
    {
      if (!cell.CornerIsDualVertex[c])
        continue;
      std::set<int> sheets;
      for (int n : neighbors[c])
        for (int s : sheetsOf(int(c), n))
          sheets.insert(s);
      for (int n : neighbors[c])
      {
        const auto on = sheetsOf(int(c), n);
        for (int s : sheets)
        {
          if (on.count(s) || s < 0)
            continue;
          // The block spans half the dual edge to another dual vertex, all of it to the boundary.
          const double full = (refined.Tets.Points[cell.CornerPoints[c]] - refined.Tets.Points[cell.CornerPoints[n]]).norm();
          const int side = cell.Code[s] == '+' ? 0 : 1;
          sum[s][side] += cell.CornerIsDualVertex[n] ? 0.5 * full : full;
          ++count[s][side];
        }
      }
    }
  }
  std::vector<std::array<int, 2>> subdivisions(numberOfSheets, { 1, 1 });
  for (int s = 0; s < numberOfSheets; ++s)
    for (int side = 0; side < 2; ++side)
      if (count[s][side] > 0)
      {
        const double needed = sum[s][side] / count[s][side] / edgeLength;
        if (!(needed <= MaximumSubdivisions + 0.5))
        {
          std::ostringstream text;
          text << "a hex edge length of " << edgeLength << " needs " << needed << " subdivisions on the "
               << (side == 0 ? "front" : "back") << " of sheet " << s << "; at most " << MaximumSubdivisions;
          throw InputError(text.str());
        }
        subdivisions[s][side] = std::max(1, int(std::lround(needed)));
      }
  return subdivisions;
}

namespace
{
// The regular subregion at a dual-vertex corner of a cell's polyhedron: its three edges from the
// corner (right-handed), each along two sheets and away from the third, its axis sheet.
struct LatticeBlock
{
  std::array<int, 3> AxisSheet;
  std::array<int, 3> End; // polyhedron corners
};

LatticeBlock BlockAt(const DualCellMap& cell, const PolyhedronAdjacency& adjacency, int corner)
{
  const ReferencePolyhedron& poly = cell.Polyhedron;
  std::vector<int> ends(adjacency.Neighbors[corner].begin(), adjacency.Neighbors[corner].end());
  std::set<int> sheets;
  for (int e : ends)
    for (int f : adjacency.Faces(corner, e))
      sheets.insert(cell.FaceSheets[f]);
  if (sheets.size() != 3 || sheets.count(-1))
    throw InputError("dual cell " + cell.Code + ": a dual vertex is not on three sheets");
  LatticeBlock block;
  for (int a = 0; a < 3; ++a)
  {
    std::set<int> on;
    for (int f : adjacency.Faces(corner, ends[a]))
      on.insert(cell.FaceSheets[f]);
    for (int s : sheets)
      if (!on.count(s))
        block.AxisSheet[a] = s;
    block.End[a] = ends[a];
  }
  // From the face cycles, not the corners' positions: where a relaxed polyhedron is not convex
  // at a corner, the positions say the opposite, and the block would be the mirror image of its
  // neighbours (a lattice folded over itself: fandisk seeds 4 and 7 of the perturbation sweep).
  if (!CornerIsRightHanded(poly, corner, block.End))
  {
    std::swap(block.AxisSheet[1], block.AxisSheet[2]);
    std::swap(block.End[1], block.End[2]);
  }
  return block;
}

// Hexes along each axis of the block: the subdivisions of that sheet's side the cell is on.
std::array<int, 3> BlockSize(const DualCellMap& cell, const LatticeBlock& block,
  const std::vector<std::array<int, 2>>& subdivisions)
{
  std::array<int, 3> n;
  for (int a = 0; a < 3; ++a)
  {
    const auto& sub = subdivisions[block.AxisSheet[a]];
    n[a] = cell.Code[block.AxisSheet[a]] == '+' ? sub[0] : sub[1];
  }
  return n;
}
}

double CountLatticeHexes(const std::vector<DualCellMap>& cells, const std::vector<std::array<int, 2>>& subdivisions)
{
  double hexes = 0;
  for (const DualCellMap& cell : cells)
  {
    const PolyhedronAdjacency adjacency = Adjacency(cell.Polyhedron);
    for (size_t corner = 0; corner < cell.Polyhedron.Corners.size(); ++corner)
      if (cell.CornerIsDualVertex[corner])
      {
        const auto n = BlockSize(cell, BlockAt(cell, adjacency, int(corner)), subdivisions);
        hexes += double(n[0]) * n[1] * n[2];
      }
  }
  return hexes;
}

HexMesh GenerateHexLattice(const RefinedMesh& refined, const std::vector<DualCellMap>& cells,
  const std::vector<std::array<int, 2>>& subdivisions, const ProgressCallback& progress,
  std::vector<LatticeBlockPoints>* blocks)
{
  if (blocks)
    blocks->clear();
  HexMesh mesh;
  // A lattice point is named by the layout elements at its trilinear corners with their
  // rational weights (paper section 7.2): equal names are one point.
  std::unordered_map<std::string, int> handles;
  for (size_t c = 0; c < cells.size(); ++c)
  {
    if (progress && c % std::max<size_t>(1, cells.size() / 10) == 0)
      progress(double(c) / cells.size());
    const DualCellMap& cell = cells[c];
    const ReferencePolyhedron& poly = cell.Polyhedron;
    const ParameterLocator& locator = *cell.Locator;
    const PolyhedronAdjacency adjacency = Adjacency(poly);
    for (size_t corner = 0; corner < poly.Corners.size(); ++corner)
    {
      if (!cell.CornerIsDualVertex[corner])
        continue;
      const LatticeBlock block = BlockAt(cell, adjacency, int(corner));
      const std::array<int, 3>& axisSheet = block.AxisSheet;
      const std::array<int, 3>& end = block.End;
      const Vec3 c0 = poly.Corners[corner];
      auto mid = [&](int a) { return Vec3(0.5 * (c0 + poly.Corners[end[a]])); };
      // Face centroid between axes a and b: the face holding both edges.
      auto centroid = [&](int a, int b) {
        const auto& fa = adjacency.Faces(int(corner), end[a]);
        const auto& fb = adjacency.Faces(int(corner), end[b]);
        for (int f : fa)
          if (std::find(fb.begin(), fb.end(), f) != fb.end())
            return poly.FaceCentroids[f];
        throw InputError("dual cell " + cell.Code + ": two edges at a corner share no face");
      };
      const Vec3 corners[8] = { c0, mid(0), centroid(0, 1), mid(1), mid(2), centroid(0, 2), Vec3::Zero(), centroid(1, 2) };
      // Layout elements at the block's corners, by code: cell (hex), faces, edges, vertex.
      ElementCode hexCode = cell.Code;
      for (int s : axisSheet)
        hexCode[s] = '0';
      auto withSide = [&](std::initializer_list<int> axes) {
        ElementCode code = hexCode;
        for (int a : axes)
          code[axisSheet[a]] = cell.Code[axisSheet[a]];
        return code;
      };
      const ElementCode elements[8] = { hexCode, withSide({ 0 }), withSide({ 0, 1 }), withSide({ 1 }), withSide({ 2 }),
        withSide({ 0, 2 }), cell.Code, withSide({ 1, 2 }) };
      const std::array<int, 3> n = BlockSize(cell, block, subdivisions);
      // Trilinear corner order: bit pattern (s, t, u) of each of the 8 corners above.
      const auto& bits = HexCornerBits;
      LatticeBlockPoints lattice{ n, std::vector<int>(size_t((n[0] + 1) * (n[1] + 1) * (n[2] + 1))) };
      for (int i = 0; i <= n[0]; ++i)
        for (int j = 0; j <= n[1]; ++j)
          for (int k = 0; k <= n[2]; ++k)
          {
            const int idx[3] = { i, j, k };
            std::vector<std::pair<ElementCode, std::pair<long long, long long>>> weights;
            Vec3 uvw = Vec3::Zero();
            double largest = -1;
            ElementCode origin;
            for (int q = 0; q < 8; ++q)
            {
              long long num = 1, den = 1;
              for (int a = 0; a < 3; ++a)
              {
                num *= bits[q][a] ? idx[a] : n[a] - idx[a];
                den *= n[a];
              }
              if (num == 0)
                continue;
              const long long g = Gcd(num, den);
              weights.push_back({ elements[q], { num / g, den / g } });
              uvw += double(num) / double(den) * corners[q];
              if (double(num) / den > largest)
              {
                largest = double(num) / den;
                origin = elements[q];
              }
            }
            int& point = lattice.Points[lattice.Index(i, j, k)];
            point = int(mesh.Points.size());
            // A point inside the block has weights on all eight of its elements, among them
            // its layout hex and dual cell, which no other block has: it needs no name (with a
            // name for every point the O-grid's lattice at 25 per side grew the run by 0.44 GB,
            // by 0.19 GB so).
            const bool inside = weights.size() == 8;
            if (!inside)
            {
              std::sort(weights.begin(), weights.end());
              std::string key;
              for (const auto& [code, w] : weights)
                key += code + ":" + std::to_string(w.first) + "/" + std::to_string(w.second) + ";";
              const auto [it, inserted] = handles.emplace(key, point);
              point = it->second;
              if (!inserted)
                continue;
            }
            // On the polyhedron's surface: the block's faces through its corner, and its
            // far faces towards a cut-off corner (the boundary dual face's cross-section).
            bool onSurface = false;
            for (int a = 0; a < 3; ++a)
              onSurface |= idx[a] == 0 || (idx[a] == n[a] && !cell.CornerIsDualVertex[end[a]]);
            mesh.Points.push_back(onSurface ? locator.LocateOnSurface(uvw, cell.XYZ) : locator.Locate(uvw, cell.XYZ));
            mesh.PointLayoutElement.push_back(origin);
          }
      auto at = [&lattice](int i, int j, int k) { return lattice.At(i, j, k); };
      if (blocks)
        blocks->push_back(lattice);
      for (int i = 0; i < n[0]; ++i)
        for (int j = 0; j < n[1]; ++j)
          for (int k = 0; k < n[2]; ++k)
          {
            mesh.Hexes.push_back({ at(i, j, k), at(i + 1, j, k), at(i + 1, j + 1, k), at(i, j + 1, k), at(i, j, k + 1),
              at(i + 1, j, k + 1), at(i + 1, j + 1, k + 1), at(i, j + 1, k + 1) });
            mesh.HexLayoutCell.push_back(hexCode);
            mesh.HexDualCell.push_back(cell.Code);
          }
    }
  }
  if (progress)
    progress(1.0);
  return mesh;
}

std::vector<Vec3> InterpolateLatticeMoves(const std::vector<LatticeBlockPoints>& fromBlocks,
  const std::vector<Vec3>& fromMoves, const std::vector<LatticeBlockPoints>& blocks, size_t points)
{
  if (fromBlocks.size() != blocks.size())
    throw std::logic_error("InterpolateLatticeMoves: lattices of different layouts");
  std::vector<Vec3> moves(points, Vec3::Zero());
  for (size_t b = 0; b < blocks.size(); ++b)
  {
    const std::array<int, 3>& n = blocks[b].Size;
    const std::array<int, 3>& m = fromBlocks[b].Size;
    const auto from = [&](int i, int j, int k) { return fromMoves[size_t(fromBlocks[b].At(i, j, k))]; };
    for (int i = 0; i <= n[0]; ++i)
      for (int j = 0; j <= n[1]; ++j)
        for (int k = 0; k <= n[2]; ++k)
        {
          // The cell of the other lattice holding block parameter (i, j, k) / n, and the place in it.
          const int idx[3] = { i, j, k };
          int low[3];
          double t[3];
          for (int a = 0; a < 3; ++a)
          {
            const double x = double(idx[a]) * m[a] / n[a];
            low[a] = std::min(int(std::floor(x)), m[a] - 1);
            t[a] = x - low[a];
          }
          Vec3 move = Vec3::Zero();
          for (const auto& bit : HexCornerBits)
          {
            double w = 1;
            for (int a = 0; a < 3; ++a)
              w *= bit[a] ? t[a] : 1 - t[a];
            if (w != 0)
              move += w * from(low[0] + bit[0], low[1] + bit[1], low[2] + bit[2]);
          }
          moves[size_t(blocks[b].At(i, j, k))] = move;
        }
  }
  return moves;
}

std::string DescribeDegenerateHexes(const HexMesh& mesh, const std::vector<DualCellMap>& cells, double floor,
  const std::function<std::string(const ElementCode&)>& spell, int count)
{
  const auto named = [&spell](const ElementCode& code) { return spell ? spell(code) : code; };
  std::vector<std::pair<double, int>> inverted;
  for (size_t h = 0; h < mesh.Hexes.size(); ++h)
  {
    const double q = HexScaledJacobian(mesh.Points, mesh.Hexes[h]);
    if (q <= 0 || q < floor)
      inverted.emplace_back(q, int(h));
  }
  std::sort(inverted.begin(), inverted.end());
  std::map<ElementCode, int> invertedTets;
  for (const auto& cell : cells)
    invertedTets[cell.Code] = cell.InvertedTets;
  // Faces on the boundary: two on a smooth part of it make a flat hex (the checks' D6 warns).
  std::vector<int> boundaryFaces(mesh.Hexes.size(), 0);
  if (!inverted.empty())
    for (const HexFaceUse& use : BoundaryFaceUses(mesh.Hexes))
      ++boundaryFaces[size_t(use.Hex)];
  std::ostringstream text;
  for (int i = 0; i < std::min(count, int(inverted.size())); ++i)
  {
    const int h = inverted[i].second;
    Vec3 center = Vec3::Zero();
    for (int v : mesh.Hexes[h])
      center += mesh.Points[v] / 8;
    text << "  hex " << h << " (scaled Jacobian " << inverted[i].first << ") at (" << center.x() << ", " << center.y()
         << ", " << center.z() << ") in layout cell " << named(mesh.HexLayoutCell[h]) << ", dual cell " << named(mesh.HexDualCell[h])
         << " (its map has " << invertedTets[mesh.HexDualCell[h]] << " inverted tets)"
         << (boundaryFaces[size_t(h)] > 1 ? ", " + std::to_string(boundaryFaces[size_t(h)]) + " of its faces on the boundary" : "")
         << "\n";
  }
  if (int(inverted.size()) > count)
    text << "  and " << inverted.size() - count << " more\n";
  return text.str();
}
}

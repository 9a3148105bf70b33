// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/TopologyExtraction.h"

#include "dsm/Tetrahedralize.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace dsm
{
namespace
{
constexpr double BarycentricTolerance = 1e-9;

// A polygon corner carries the values of every sheet that cuts the tet, so that it can be split
// further by them (Algorithm 1's SPLITPOLYGON).
struct Corner
{
  Vec3 Position;
  std::vector<double> Values; // indexed like the tet's cutting sheets
};
using Polygon = std::vector<Corner>;

Corner Interpolate(const Corner& a, const Corner& b, double t)
{
  Corner c{ a.Position + t * (b.Position - a.Position), a.Values };
  for (size_t k = 0; k < c.Values.size(); ++k)
    c.Values[k] += t * (b.Values[k] - a.Values[k]);
  return c;
}

// Splits a convex polygon by the sign of cutting sheet k; empty parts are dropped.
void SplitPolygon(const Polygon& p, size_t k, Polygon& front, Polygon& back)
{
  for (size_t i = 0; i < p.size(); ++i)
  {
    const Corner& a = p[i];
    const Corner& b = p[(i + 1) % p.size()];
    const bool aFront = SignOf(a.Values[k]) == '+', bFront = SignOf(b.Values[k]) == '+';
    (aFront ? front : back).push_back(a);
    if (aFront != bFront)
    {
      const Corner c = Interpolate(a, b, a.Values[k] / (a.Values[k] - b.Values[k]));
      front.push_back(c);
      back.push_back(c);
    }
  }
  if (front.size() < 3) front.clear();
  if (back.size() < 3) back.clear();
}

// PROCESSPOLYGON of Algorithm 1 (paper section 7.1), here for the sheet patches shown to the
// user: split by every other cutting sheet in turn.
void ProcessPolygon(const Polygon& p, size_t own, size_t next, std::vector<Polygon>& out)
{
  if (p.empty())
    return;
  if (next == p[0].Values.size())
  {
    out.push_back(p);
    return;
  }
  const bool crosses = next != own && std::any_of(p.begin(), p.end(), [&](const Corner& c) {
    return SignOf(c.Values[next]) != SignOf(p[0].Values[next]);
  });
  if (!crosses)
  {
    ProcessPolygon(p, own, next + 1, out);
    return;
  }
  Polygon front, back;
  SplitPolygon(p, next, front, back);
  ProcessPolygon(front, own, next + 1, out);
  ProcessPolygon(back, own, next + 1, out);
}

int FindRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

struct ChunkResult
{
  std::vector<TriplePoint> TriplePoints;
  std::vector<CurveSegment> Curves;
  std::vector<SheetPatch> Patches;
  std::vector<char> SheetCuts;
};

void ProcessTet(const TetMesh& mesh, const SheetValues& values, int tetIndex, const ExtractionOptions& options,
  ChunkResult& result)
{
  const int nSheets = static_cast<int>(values.size());
  const auto& tet = mesh.Tets[tetIndex];
  std::vector<int> cutting;
  for (int s = 0; s < nSheets; ++s)
  {
    const char first = SignOf(values[s][tet[0]]);
    for (int k = 1; k < 4; ++k)
    {
      if (SignOf(values[s][tet[k]]) != first)
      {
        cutting.push_back(s);
        break;
      }
    }
  }
  if (cutting.empty())
    return;
  for (int s : cutting)
    result.SheetCuts[s] = 1;

  const std::array<Vec3, 4> p{ mesh.Points[tet[0]], mesh.Points[tet[1]], mesh.Points[tet[2]], mesh.Points[tet[3]] };
  Eigen::Matrix3d edges;
  edges << (p[1] - p[0]).transpose(), (p[2] - p[0]).transpose(), (p[3] - p[0]).transpose();
  const Eigen::Matrix3d edgesInverse = edges.inverse();
  const size_t nc = cutting.size();
  std::vector<Eigen::Vector4d> f(nc);
  std::vector<Vec3> gradient(nc);
  for (size_t k = 0; k < nc; ++k)
  {
    const auto& v = values[cutting[k]];
    f[k] = Eigen::Vector4d(v[tet[0]], v[tet[1]], v[tet[2]], v[tet[3]]);
    gradient[k] = edgesInverse * Vec3(f[k][1] - f[k][0], f[k][2] - f[k][0], f[k][3] - f[k][0]);
  }
  // Code of a point given by barycentric coordinates; `zeros` are the cutting sheets it lies on.
  auto codeAt = [&](const Eigen::Vector4d& lambda, std::initializer_list<size_t> zeros) {
    ElementCode code(nSheets, '?');
    for (int s = 0; s < nSheets; ++s)
      code[s] = SignOf(values[s][tet[0]]); // uniform over the tet when s does not cut it
    for (size_t k = 0; k < nc; ++k)
      code[cutting[k]] = SignOf(lambda.dot(f[k]));
    for (size_t z : zeros)
      code[cutting[z]] = '0';
    return code;
  };

  // Triple points: the 4x4 barycentric solve for every triplet (paper section 5.2).
  for (size_t a = 0; a < nc; ++a)
    for (size_t b = a + 1; b < nc; ++b)
      for (size_t c = b + 1; c < nc; ++c)
      {
        Eigen::Matrix4d m;
        m << f[a].transpose(), f[b].transpose(), f[c].transpose(), 1, 1, 1, 1;
        const Eigen::FullPivLU<Eigen::Matrix4d> lu(m);
        if (!lu.isInvertible())
          continue;
        const Eigen::Vector4d lambda = lu.solve(Eigen::Vector4d(0, 0, 0, 1));
        if (!lambda.allFinite() || lambda.minCoeff() < -BarycentricTolerance)
          continue;
        TriplePoint t;
        t.Sheets = { cutting[a], cutting[b], cutting[c] };
        t.Position = lambda[0] * p[0] + lambda[1] * p[1] + lambda[2] * p[2] + lambda[3] * p[3];
        t.CellCode = codeAt(lambda, { a, b, c });
        t.Tet = tetIndex;
        t.Orientation = gradient[a].dot(gradient[b].cross(gradient[c])) >= 0 ? 1 : -1;
        result.TriplePoints.push_back(std::move(t));
      }

  // Intersection curves of sheet pairs: where both vanish on the tet's faces.
  if (options.Curves)
  {
    for (size_t a = 0; a < nc; ++a)
      for (size_t b = a + 1; b < nc; ++b)
      {
        std::vector<Eigen::Vector4d> ends;
        for (const auto& face : TetFaces)
        {
          Eigen::Matrix3d m;
          for (int k = 0; k < 3; ++k)
            m.col(k) = Vec3(f[a][face[k]], f[b][face[k]], 1);
          const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
          if (!lu.isInvertible())
            continue;
          const Vec3 mu = lu.solve(Vec3(0, 0, 1));
          if (!mu.allFinite() || mu.minCoeff() < -BarycentricTolerance)
            continue;
          Eigen::Vector4d lambda = Eigen::Vector4d::Zero();
          for (int k = 0; k < 3; ++k)
            lambda[face[k]] = mu[k];
          ends.push_back(lambda);
        }
        if (ends.size() < 2)
          continue;
        // Points found twice (on an edge or a vertex of the tet) collapse; keep the farthest pair.
        double best = -1;
        std::array<Eigen::Vector4d, 2> pair;
        for (size_t i = 0; i < ends.size(); ++i)
          for (size_t j = i + 1; j < ends.size(); ++j)
          {
            const double d = (ends[i] - ends[j]).squaredNorm();
            if (d > best)
            {
              best = d;
              pair = { ends[i], ends[j] };
            }
          }
        if (best <= 0)
          continue;
        auto toPoint = [&](const Eigen::Vector4d& l) { return Vec3(l[0] * p[0] + l[1] * p[1] + l[2] * p[2] + l[3] * p[3]); };
        CurveSegment segment;
        segment.Sheets = { cutting[a], cutting[b] };
        segment.Ends = { toPoint(pair[0]), toPoint(pair[1]) };
        segment.FaceCode = codeAt(0.5 * (pair[0] + pair[1]), { a, b });
        const double cosine = std::abs(gradient[a].normalized().dot(gradient[b].normalized()));
        segment.AngleDegrees = std::acos(std::min(1.0, cosine)) * 180.0 / M_PI;
        segment.Tet = tetIndex;
        result.Curves.push_back(std::move(segment));
      }
  }

  // Sheet patches: each cutting sheet's cross-section, split by the other cutting sheets.
  if (options.Patches)
  {
    for (size_t k = 0; k < nc; ++k)
    {
      Polygon section;
      for (const auto& e : TetEdges)
      {
        const double fa = f[k][e[0]], fb = f[k][e[1]];
        if (SignOf(fa) == SignOf(fb))
          continue;
        Corner a{ p[e[0]], {} }, b{ p[e[1]], {} };
        for (size_t j = 0; j < nc; ++j)
        {
          a.Values.push_back(f[j][e[0]]);
          b.Values.push_back(f[j][e[1]]);
        }
        section.push_back(Interpolate(a, b, fa / (fa - fb)));
      }
      // Order the 3 or 4 corners around their centroid in the sheet's plane.
      Vec3 center = Vec3::Zero();
      for (const Corner& c : section)
        center += c.Position / static_cast<double>(section.size());
      const Vec3 n = gradient[k].normalized();
      const Vec3 u = (section[0].Position - center).normalized();
      const Vec3 v = n.cross(u);
      std::sort(section.begin(), section.end(), [&](const Corner& x, const Corner& y) {
        return std::atan2(v.dot(x.Position - center), u.dot(x.Position - center)) <
          std::atan2(v.dot(y.Position - center), u.dot(y.Position - center));
      });
      std::vector<Polygon> pieces;
      ProcessPolygon(section, k, 0, pieces);
      for (const Polygon& piece : pieces)
      {
        SheetPatch patch;
        patch.Sheet = cutting[k];
        ElementCode code(nSheets, '?');
        for (int s = 0; s < nSheets; ++s)
          code[s] = SignOf(values[s][tet[0]]);
        std::vector<double> mean(nc, 0.0);
        for (const Corner& c : piece)
        {
          patch.Corners.push_back(c.Position);
          for (size_t j = 0; j < nc; ++j)
            mean[j] += c.Values[j];
        }
        for (size_t j = 0; j < nc; ++j)
          code[cutting[j]] = SignOf(mean[j]);
        code[cutting[k]] = '0';
        patch.EdgeCode = std::move(code);
        result.Patches.push_back(std::move(patch));
      }
    }
  }
}

// The connected pieces of each region's part of the boundary, as FindCodeRegions finds the
// regions one dimension up: the nodes are the boundary triangles' vertices, the pieces of their
// edges between the sheets that cross them (shared by the two triangles of an edge, so that a
// strip narrower than a triangle stays one piece) and their own pieces (FindCodeRegions' face
// pieces), those of no length or area left out (a vertex on a sheet up to rounding would add a
// piece of a code no part of the surface has); within a triangle a code's part is convex, so
// equal codes there are one piece. A
// region whose boundary part is in two pieces has no one boundary dual face (random cylinder
// seeds 1189, 20010: "not a disk" after the refinement).
template <class FaceIndex>
void FindBoundaryPieces(const TetMesh& mesh, const SheetValues& values, const FaceIndex& faceIndex,
  const std::vector<int>& firstPiece, const std::vector<const ElementCode*>& nodeCode,
  const std::vector<const Vec3*>& nodePosition, const std::vector<char>& nodeFlat, const std::vector<int>& nodeRegion,
  DualStructure& dual)
{
  // Edge pieces: nodes numbered after FindCodeRegions' nodes, with their codes and positions here.
  const int base = int(nodeCode.size());
  std::vector<ElementCode> edgeCode;
  std::vector<Vec3> edgePosition;
  auto edgeKey = [](int a, int b) { return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b)); };
  std::unordered_map<std::uint64_t, std::array<int, 2>> piecesOfEdge; // node range [first, end)
  piecesOfEdge.reserve(2 * mesh.BoundaryTriangles.size());
  for (const auto& tri : mesh.BoundaryTriangles)
    for (int k = 0; k < 3; ++k)
    {
      const std::array<int, 2> key{ std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3]) };
      auto [slot, added] = piecesOfEdge.try_emplace(edgeKey(key[0], key[1]));
      if (!added)
        continue;
      std::vector<std::pair<double, int>> crossings; // (parameter from key[0], sheet)
      for (size_t s = 0; s < values.size(); ++s)
        if (dual.PointCodes[key[0]][s] != dual.PointCodes[key[1]][s])
        {
          const double va = values[s][key[0]], vb = values[s][key[1]];
          crossings.emplace_back(va / (va - vb), int(s));
        }
      std::sort(crossings.begin(), crossings.end());
      const int first = base + int(edgeCode.size());
      ElementCode code = dual.PointCodes[key[0]];
      // The inner intervals (the outer two are the ends'); one of no length (sheets crossing at
      // one point, a vertex on two sheets) is no piece: its code is that of no part of the edge.
      for (size_t i = 0; i + 1 < crossings.size(); ++i)
      {
        char& sign = code[size_t(crossings[i].second)];
        sign = sign == '+' ? '-' : '+';
        if (!(crossings[i + 1].first - crossings[i].first > 1e-9))
          continue;
        const double t = 0.5 * (crossings[i].first + crossings[i + 1].first);
        edgeCode.push_back(code);
        edgePosition.push_back((1 - t) * mesh.Points[key[0]] + t * mesh.Points[key[1]]);
      }
      slot->second = { first, base + int(edgeCode.size()) };
    }
  auto codeOf = [&](int node) -> const ElementCode& { return node < base ? *nodeCode[node] : edgeCode[node - base]; };

  std::vector<int> parent(base + edgeCode.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> onBoundary(parent.size(), 0);
  std::vector<int> nodes;
  for (const auto& tri : mesh.BoundaryTriangles)
  {
    nodes.assign(tri.begin(), tri.end());
    for (int k = 0; k < 3; ++k)
    {
      const auto range = piecesOfEdge.at(edgeKey(tri[k], tri[(k + 1) % 3]));
      for (int e = range[0]; e < range[1]; ++e)
        nodes.push_back(e);
    }
    std::array<int, 3> key = tri;
    std::sort(key.begin(), key.end());
    if (const auto it = faceIndex.find(key); it != faceIndex.end())
      for (int k = firstPiece[it->second]; k < firstPiece[it->second + 1]; ++k)
        if (!nodeFlat[k])
          nodes.push_back(k);
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      onBoundary[nodes[i]] = 1;
      for (size_t j = 0; j < i; ++j)
        if (codeOf(nodes[i]) == codeOf(nodes[j]))
        {
          parent[FindRoot(parent, nodes[i])] = FindRoot(parent, nodes[j]);
          break;
        }
    }
  }
  // Each piece's region: that of a vertex or face piece in it (an edge piece lies in a tet
  // beside it, whose same-code nodes are one region).
  struct Piece
  {
    Vec3 Sum = Vec3::Zero();
    int Count = 0, Region = -1;
  };
  std::map<int, Piece> pieces;
  for (size_t i = 0; i < parent.size(); ++i)
    if (onBoundary[i])
    {
      Piece& piece = pieces[FindRoot(parent, int(i))];
      piece.Sum += int(i) < base ? *nodePosition[i] : edgePosition[i - base];
      ++piece.Count;
      if (int(i) < base)
        piece.Region = nodeRegion[i];
    }
  for (const auto& [root, piece] : pieces)
    if (piece.Region >= 0)
      dual.Regions[size_t(piece.Region)].BoundaryPieces.push_back(piece.Sum / piece.Count);
}

// The same dual vertex is found in every tet that holds it within the tolerance (on a shared
// face, edge or vertex); merge those.
// Connected regions of equal vertex code. Tet vertices alone miss the part of a region that is
// thinner than a tet (and would report one region as two, a false C3), so the pieces of every
// tet face between the sheets that cross it are nodes too. Sheets are linear inside a tet, so
// there a code's region is convex: every vertex and face piece of one code in one tet is one
// region.
void FindCodeRegions(const TetMesh& mesh, const SheetValues& values, DualStructure& dual)
{
  const int nPoints = static_cast<int>(mesh.Points.size());
  const int nSheets = dual.NumberOfSheets;
  const auto uniform = [&](const std::array<int, 4>& t) {
    const auto& c = dual.PointCodes[t[0]];
    return c == dual.PointCodes[t[1]] && c == dual.PointCodes[t[2]] && c == dual.PointCodes[t[3]];
  };
  // The faces of the tets that sheets cross, each once.
  struct FaceHash
  {
    size_t operator()(const std::array<int, 3>& f) const
    {
      return std::hash<std::uint64_t>()((std::uint64_t(f[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(f[1]) << 21) ^ std::uint64_t(f[2]));
    }
  };
  std::unordered_map<std::array<int, 3>, int, FaceHash> faceIndex;
  std::vector<std::array<int, 3>> faces;
  std::vector<std::array<int, 4>> facesOfTet(mesh.Tets.size(), { -1, -1, -1, -1 });
  for (size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    const auto& tet = mesh.Tets[t];
    if (uniform(tet))
      continue;
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> f{ tet[TetFaces[k][0]], tet[TetFaces[k][1]], tet[TetFaces[k][2]] };
      std::sort(f.begin(), f.end());
      const auto [it, added] = faceIndex.emplace(f, static_cast<int>(faces.size()));
      if (added)
        faces.push_back(f);
      facesOfTet[t][k] = it->second;
    }
  }

  struct Piece
  {
    ElementCode Code;
    Vec3 Position;
    // Of no area (a sheet through a vertex or along an edge of the face): a part of the face
    // of no code, which the boundary pieces leave out.
    bool Flat = false;
  };
  std::vector<std::vector<Piece>> piecesOfFace(faces.size());
  std::vector<std::vector<int>> sheetsOfFace(faces.size()); // the sheets that cross it
  ParallelFor(0, static_cast<long long>(faces.size()), [&](long long begin, long long end) {
    for (long long i = begin; i < end; ++i)
    {
      const auto& f = faces[i];
      std::vector<int>& crossing = sheetsOfFace[i];
      for (int s = 0; s < nSheets; ++s)
        if (dual.PointCodes[f[0]][s] != dual.PointCodes[f[1]][s] || dual.PointCodes[f[0]][s] != dual.PointCodes[f[2]][s])
          crossing.push_back(s);
      if (crossing.empty())
        continue;
      Polygon triangle;
      for (int v : f)
      {
        triangle.push_back({ mesh.Points[v], {} });
        for (int s : crossing)
          triangle.back().Values.push_back(values[s][v]);
      }
      std::vector<Polygon> split;
      ProcessPolygon(triangle, crossing.size(), 0, split);
      for (const Polygon& polygon : split)
      {
        Piece piece{ dual.PointCodes[f[0]], Vec3::Zero() };
        for (size_t k = 0; k < crossing.size(); ++k)
        {
          double mean = 0;
          for (const Corner& c : polygon)
            mean += c.Values[k];
          piece.Code[crossing[k]] = SignOf(mean);
        }
        Vec3 area = Vec3::Zero();
        for (size_t c = 0; c < polygon.size(); ++c)
        {
          piece.Position += polygon[c].Position / double(polygon.size());
          area += polygon[c].Position.cross(polygon[(c + 1) % polygon.size()].Position);
        }
        const Vec3 whole = (mesh.Points[f[1]] - mesh.Points[f[0]]).cross(mesh.Points[f[2]] - mesh.Points[f[0]]);
        piece.Flat = area.norm() <= 1e-9 * whole.norm();
        piecesOfFace[i].push_back(std::move(piece));
      }
    }
  });

  // Nodes: the points, then every face's pieces.
  std::vector<int> firstPiece(faces.size() + 1, nPoints);
  for (size_t i = 0; i < faces.size(); ++i)
    firstPiece[i + 1] = firstPiece[i] + static_cast<int>(piecesOfFace[i].size());
  std::vector<const ElementCode*> nodeCode(firstPiece.back());
  std::vector<const Vec3*> nodePosition(firstPiece.back());
  std::vector<char> nodeFlat(firstPiece.back(), 0);
  for (int i = 0; i < nPoints; ++i)
  {
    nodeCode[i] = &dual.PointCodes[i];
    nodePosition[i] = &mesh.Points[i];
  }
  for (size_t f = 0; f < faces.size(); ++f)
    for (size_t k = 0; k < piecesOfFace[f].size(); ++k)
    {
      nodeCode[firstPiece[f] + k] = &piecesOfFace[f][k].Code;
      nodePosition[firstPiece[f] + k] = &piecesOfFace[f][k].Position;
      nodeFlat[firstPiece[f] + k] = piecesOfFace[f][k].Flat;
    }
  std::vector<int> parent(firstPiece.back());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> nodes;
  for (size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    const auto& tet = mesh.Tets[t];
    nodes.assign(tet.begin(), tet.end());
    for (int f : facesOfTet[t])
      if (f >= 0)
        for (int k = firstPiece[f]; k < firstPiece[f + 1]; ++k)
          nodes.push_back(k);
    for (size_t i = 1; i < nodes.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (*nodeCode[nodes[i]] == *nodeCode[nodes[j]])
        {
          parent[FindRoot(parent, nodes[i])] = FindRoot(parent, nodes[j]);
          break;
        }
  }

  const int nNodes = static_cast<int>(parent.size());
  std::vector<int> nodeRegion(nNodes), rootToRegion(nNodes, -1), nodesInRegion;
  for (int i = 0; i < nNodes; ++i)
  {
    const int root = FindRoot(parent, i);
    if (rootToRegion[root] < 0)
    {
      rootToRegion[root] = static_cast<int>(dual.Regions.size());
      dual.Regions.push_back({ *nodeCode[i] });
      nodesInRegion.push_back(0);
    }
    const int r = nodeRegion[i] = rootToRegion[root];
    dual.Regions[r].Points += i < nPoints;
    dual.Regions[r].Centroid += *nodePosition[i];
    nodesInRegion[r] += 1;
  }
  dual.PointRegion.assign(nodeRegion.begin(), nodeRegion.begin() + nPoints);
  std::vector<char> onBoundary(nPoints, 0);
  for (const auto& tri : mesh.BoundaryTriangles)
    for (int v : tri)
      onBoundary[v] = 1;
  for (int i = 0; i < nPoints; ++i)
    if (onBoundary[i])
    {
      CodeRegion& region = dual.Regions[nodeRegion[i]];
      region.BoundaryPoints += 1;
      region.BoundaryCentroid += mesh.Points[i];
    }
  FindBoundaryPieces(mesh, values, faceIndex, firstPiece, nodeCode, nodePosition, nodeFlat, nodeRegion, dual);
  std::vector<std::set<int>> bounding(dual.Regions.size());
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = firstPiece[f]; k < firstPiece[f + 1]; ++k)
      bounding[nodeRegion[k]].insert(sheetsOfFace[f].begin(), sheetsOfFace[f].end());
  for (size_t r = 0; r < dual.Regions.size(); ++r)
  {
    CodeRegion& region = dual.Regions[r];
    region.Centroid /= nodesInRegion[r];
    if (region.BoundaryPoints > 0)
      region.BoundaryCentroid /= region.BoundaryPoints;
    region.BoundingSheets.assign(bounding[r].begin(), bounding[r].end());
  }
}

std::vector<TriplePoint> MergeTriplePoints(std::vector<TriplePoint> candidates, double tolerance)
{
  std::sort(candidates.begin(), candidates.end(), [](const TriplePoint& a, const TriplePoint& b) {
    return std::tie(a.Sheets, a.Tet) < std::tie(b.Sheets, b.Tet);
  });
  std::vector<TriplePoint> merged;
  size_t groupStart = 0;
  for (size_t i = 0; i < candidates.size(); ++i)
  {
    if (i > 0 && candidates[i].Sheets != candidates[i - 1].Sheets)
      groupStart = merged.size();
    bool duplicate = false;
    for (size_t j = groupStart; j < merged.size() && !duplicate; ++j)
      duplicate = (merged[j].Position - candidates[i].Position).norm() <= tolerance;
    if (!duplicate)
      merged.push_back(std::move(candidates[i]));
  }
  return merged;
}
}

DualStructure ExtractDualStructure(const TetMesh& mesh, const SheetValues& values, const ExtractionOptions& options,
  const ProgressCallback& progress)
{
  const int nSheets = static_cast<int>(values.size());
  const int nPoints = static_cast<int>(mesh.Points.size());
  for (int s = 0; s < nSheets; ++s)
  {
    if (static_cast<int>(values[s].size()) != nPoints)
      throw InputError("sheet " + std::to_string(s) + " has " + std::to_string(values[s].size()) +
        " values for a mesh of " + std::to_string(nPoints) + " points");
  }
  DualStructure dual;
  dual.NumberOfSheets = nSheets;
  dual.MeanEdgeLength = MeanEdgeLength(mesh);

  dual.PointCodes.assign(nPoints, ElementCode(nSheets, '+'));
  ParallelFor(0, nPoints, [&](long long begin, long long end) {
    for (long long i = begin; i < end; ++i)
      for (int s = 0; s < nSheets; ++s)
        dual.PointCodes[i][s] = SignOf(values[s][i]);
  });
  if (progress) progress(0.1);

  const long long nTets = static_cast<long long>(mesh.Tets.size());
  const long long chunkCount = std::max<long long>(1, std::min<long long>(256, nTets / 256));
  std::vector<ChunkResult> chunks(chunkCount);
  ParallelFor(0, chunkCount, [&](long long begin, long long end) {
    for (long long c = begin; c < end; ++c)
    {
      chunks[c].SheetCuts.assign(nSheets, 0);
      for (long long t = c * nTets / chunkCount; t < (c + 1) * nTets / chunkCount; ++t)
        ProcessTet(mesh, values, static_cast<int>(t), options, chunks[c]);
    }
  });
  if (progress) progress(0.7);

  std::vector<TriplePoint> candidates;
  dual.SheetCutsVolume.assign(nSheets, 0);
  for (ChunkResult& c : chunks)
  {
    std::move(c.TriplePoints.begin(), c.TriplePoints.end(), std::back_inserter(candidates));
    std::move(c.Curves.begin(), c.Curves.end(), std::back_inserter(dual.Curves));
    std::move(c.Patches.begin(), c.Patches.end(), std::back_inserter(dual.Patches));
    for (int s = 0; s < nSheets; ++s)
      dual.SheetCutsVolume[s] |= c.SheetCuts[s];
  }
  dual.TriplePoints = MergeTriplePoints(std::move(candidates), 1e-6 * dual.MeanEdgeLength);

  FindCodeRegions(mesh, values, dual);
  if (progress) progress(1.0);
  return dual;
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/ReferencePolyhedron.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace dsm
{
bool CornerIsRightHanded(const ReferencePolyhedron& polyhedron, int corner, const std::array<int, 3>& ends)
{
  for (const auto& cycle : polyhedron.Faces)
    for (size_t k = 0; k < cycle.size(); ++k)
      if (cycle[k] == corner)
      {
        const int before = cycle[(k + cycle.size() - 1) % cycle.size()], after = cycle[(k + 1) % cycle.size()];
        const int from = int(std::find(ends.begin(), ends.end(), before) - ends.begin());
        const int to = int(std::find(ends.begin(), ends.end(), after) - ends.begin());
        if (from < 3 && to < 3)
          return (to - from + 3) % 3 == 1;
      }
  throw InputError("reference polyhedron corner " + std::to_string(corner) + ": the given ends are not its neighbours");
}

PolyhedronAdjacency Adjacency(const ReferencePolyhedron& polyhedron)
{
  PolyhedronAdjacency adjacency;
  adjacency.Neighbors.resize(polyhedron.Corners.size());
  for (size_t f = 0; f < polyhedron.Faces.size(); ++f)
  {
    const auto& face = polyhedron.Faces[f];
    for (size_t k = 0; k < face.size(); ++k)
    {
      const int a = face[k], b = face[(k + 1) % face.size()];
      adjacency.Neighbors[a].insert(b);
      adjacency.Neighbors[b].insert(a);
      adjacency.FacesOfEdge[{ std::min(a, b), std::max(a, b) }].push_back(int(f));
    }
  }
  return adjacency;
}

namespace
{
// Throws unless the faces form a closed, consistently oriented polyhedron with degree-3 corners.
std::vector<std::set<int>> CheckedNeighbors(const std::vector<std::vector<int>>& faces, size_t n)
{
  std::map<std::pair<int, int>, int> directed;
  std::vector<std::set<int>> neighbors(n);
  for (const auto& f : faces)
    for (size_t k = 0; k < f.size(); ++k)
    {
      const int a = f[k], b = f[(k + 1) % f.size()];
      if (++directed[{ a, b }] > 1)
        throw InputError("reference polyhedron: edge (" + std::to_string(a) + ", " + std::to_string(b) +
          ") is used twice in one direction (faces not consistently oriented)");
      neighbors[a].insert(b);
      neighbors[b].insert(a);
    }
  for (const auto& [e, count] : directed)
    if (!directed.count({ e.second, e.first }))
      throw InputError("reference polyhedron: edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) +
        ") has one face only (the dual cell is not closed)");
  for (size_t v = 0; v < n; ++v)
    if (neighbors[v].size() != 3)
      throw InputError("reference polyhedron: corner " + std::to_string(v) + " has degree " +
        std::to_string(neighbors[v].size()) + ", not 3 (four or more sheets meet there)");
  return neighbors;
}

std::array<int, 3> SignatureOf(const std::vector<std::vector<int>>& faces, int* others = nullptr)
{
  std::array<int, 3> signature{ 0, 0, 0 };
  for (const auto& f : faces)
    if (f.size() >= 3 && f.size() <= 5)
      ++signature[f.size() - 3];
    else if (others)
      ++*others;
  return signature;
}

void SetFaceCentroidsAndSignature(ReferencePolyhedron& p)
{
  p.FaceCentroids.clear();
  for (const auto& f : p.Faces)
  {
    Vec3 c = Vec3::Zero();
    for (int v : f)
      c += p.Corners[v] / double(f.size());
    p.FaceCentroids.push_back(c);
  }
  p.OtherFaces = 0;
  p.Signature = SignatureOf(p.Faces, &p.OtherFaces);
}

// The face to the left of each directed edge (a, b) and the position of a in it.
std::map<std::pair<int, int>, std::pair<int, int>> FacesOfDirectedEdges(const std::vector<std::vector<int>>& faces)
{
  std::map<std::pair<int, int>, std::pair<int, int>> result;
  for (size_t f = 0; f < faces.size(); ++f)
    for (size_t k = 0; k < faces[f].size(); ++k)
      result[{ faces[f][k], faces[f][(k + 1) % faces[f].size()] }] = { int(f), int(k) };
  return result;
}

// The corners of the face left of (a, b), starting a, b, ...; `mirrored` walks the face right of
// it backwards instead (what the left face becomes in the mirror image).
std::vector<int> FaceWalk(const std::vector<std::vector<int>>& faces,
  const std::map<std::pair<int, int>, std::pair<int, int>>& darts, int a, int b, bool mirrored)
{
  const auto [f, k] = darts.at(mirrored ? std::make_pair(b, a) : std::make_pair(a, b));
  const auto& face = faces[f];
  const int n = int(face.size());
  std::vector<int> walk(n);
  for (int i = 0; i < n; ++i)
    walk[i] = mirrored ? face[((k + 1 - i) % n + n) % n] : face[(k + i) % n];
  return walk;
}

// Propagates corner a -> A, b -> B over the faces; false on any contradiction.
bool Propagate(const std::vector<std::vector<int>>& cell, const std::map<std::pair<int, int>, std::pair<int, int>>& cellDarts,
  const ReferencePolyhedron& reference, const std::map<std::pair<int, int>, std::pair<int, int>>& referenceDarts,
  int a, int b, int A, int B, bool mirrored, std::vector<int>& map)
{
  const size_t nCorners = map.size();
  map.assign(nCorners, -1);
  std::vector<int> image(reference.Corners.size(), -1);
  std::vector<char> faceDone(cell.size(), 0);
  std::vector<std::array<int, 4>> queue{ { a, b, A, B } };
  while (!queue.empty())
  {
    const auto [x, y, X, Y] = queue.back();
    queue.pop_back();
    const int f = cellDarts.at({ x, y }).first;
    if (faceDone[f])
      continue;
    faceDone[f] = 1;
    if (!referenceDarts.count(mirrored ? std::make_pair(Y, X) : std::make_pair(X, Y)))
      return false;
    const std::vector<int> s = FaceWalk(cell, cellDarts, x, y, false);
    const std::vector<int> t = FaceWalk(reference.Faces, referenceDarts, X, Y, mirrored);
    if (s.size() != t.size())
      return false;
    for (size_t i = 0; i < s.size(); ++i)
    {
      if ((map[s[i]] >= 0 && map[s[i]] != t[i]) || (image[t[i]] >= 0 && image[t[i]] != s[i]))
        return false;
      map[s[i]] = t[i];
      image[t[i]] = s[i];
    }
    for (size_t i = 0; i < s.size(); ++i)
    {
      const size_t j = (i + 1) % s.size();
      queue.push_back({ s[j], s[i], t[j], t[i] }); // the neighbouring face across this edge
    }
  }
  return std::find(map.begin(), map.end(), -1) == map.end();
}

// The convex polyhedron {x : n_i . x <= 1}: its corners are the triangles of the normals'
// convex hull (polar duality), its faces the normals.
ReferencePolyhedron RelaxedFromNormals(const std::vector<Vec3>& normals)
{
  const int n = int(normals.size());
  std::vector<std::array<int, 3>> hull;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
      {
        const Vec3 normal = (normals[j] - normals[i]).cross(normals[k] - normals[i]);
        int below = 0, above = 0;
        for (int m = 0; m < n; ++m)
          if (m != i && m != j && m != k)
            (normal.dot(normals[m] - normals[i]) < 0 ? below : above) += 1;
        if (above == 0)
          hull.push_back({ i, j, k });
        else if (below == 0)
          hull.push_back({ i, k, j });
      }
  std::vector<Vec3> corners;
  for (const auto& t : hull)
  {
    Eigen::Matrix3d m;
    m << normals[t[0]].transpose(), normals[t[1]].transpose(), normals[t[2]].transpose();
    corners.push_back(m.lu().solve(Vec3::Ones()));
  }
  std::vector<std::vector<int>> faces(n);
  for (int i = 0; i < n; ++i)
  {
    for (size_t h = 0; h < hull.size(); ++h)
      if (std::find(hull[h].begin(), hull[h].end(), i) != hull[h].end())
        faces[i].push_back(int(h));
    const Vec3 u = (corners[faces[i][0]] - normals[i]).normalized(), w = normals[i].cross(u);
    std::sort(faces[i].begin(), faces[i].end(), [&](int p, int q) {
      return std::atan2(corners[p].dot(w), corners[p].dot(u)) < std::atan2(corners[q].dot(w), corners[q].dot(u));
    });
  }
  return RelaxReferencePolyhedron(faces, corners);
}
}

ReferencePolyhedron RelaxReferencePolyhedron(const std::vector<std::vector<int>>& faces,
  const std::vector<Vec3>& initial, int iterations)
{
  const size_t n = initial.size();
  const std::vector<std::set<int>> neighbors = CheckedNeighbors(faces, n);
  ReferencePolyhedron p;
  p.Faces = faces;
  p.Corners = initial;
  auto normalize = [&] {
    Vec3 c = Vec3::Zero();
    for (const Vec3& x : p.Corners)
      c += x / double(n);
    double length = 0;
    int edges = 0;
    for (size_t v = 0; v < n; ++v)
      for (int w : neighbors[v])
      {
        length += (p.Corners[v] - p.Corners[w]).norm();
        ++edges;
      }
    length /= edges;
    for (Vec3& x : p.Corners)
      x = (x - c) / length;
  };
  normalize();
  // Each corner moves to the mean of its neighbours plus unit vectors toward it: the fixed
  // point has unit edges; recentring and rescaling keep the iteration from drifting.
  for (int it = 0; it < iterations; ++it)
  {
    std::vector<Vec3> next(n);
    for (size_t v = 0; v < n; ++v)
    {
      Vec3 sum = Vec3::Zero();
      for (int w : neighbors[v])
      {
        Vec3 d = p.Corners[v] - p.Corners[w];
        if (d.norm() == 0)
          d = Vec3(1e-3 * (v + 1), 0, 0);
        sum += p.Corners[w] + d.normalized();
      }
      next[v] = 0.5 * (p.Corners[v] + sum / double(neighbors[v].size()));
    }
    p.Corners = next;
    normalize();
  }
  SetFaceCentroidsAndSignature(p);
  return p;
}

const std::vector<ReferencePolyhedron>& ReferencePolyhedronTable()
{
  // Face normals of one convex realization per type (found by sampling the sphere and keeping
  // the hulls with the type's combinatorics); the relaxation decides the final shape.
  static const std::vector<std::vector<Vec3>> normals = {
    { { 0.2657, 0.8212, -0.5051 }, { 0.8941, -0.139, 0.4258 }, { -0.7912, 0.0838, 0.6058 }, { -0.3661, -0.766, -0.5284 } },
    { { -0.3297, -0.8031, 0.4963 }, { 0.7735, 0.5277, 0.3509 }, { -0.679, 0.5394, 0.498 }, { 0.6763, -0.5368, -0.5044 },
      { -0.4819, 0.2725, -0.8328 } },
    { { -0.9955, 0.0873, 0.0355 }, { 0.9961, -0.0811, -0.0338 }, { 0.0656, 0.8208, 0.5674 }, { -0.0548, -0.8205, -0.569 },
      { 0.0428, 0.5429, -0.8387 }, { -0.0501, -0.5485, 0.8347 } },
    { { 0.9982, -0.0587, -0.0099 }, { 0.2259, -0.4092, 0.884 }, { -0.0802, 0.1441, -0.9863 }, { -0.1966, 0.3673, 0.9091 },
      { -0.4724, -0.881, 0.0266 }, { -0.477, 0.8561, -0.1988 } },
    { { -0.5764, 0.5926, 0.5626 }, { 0.4836, -0.3276, 0.8117 }, { 0.7721, 0.617, 0.1525 }, { -0.7854, -0.1816, -0.5918 },
      { -0.4723, -0.811, 0.3453 }, { 0.0064, 0.7049, -0.7092 }, { 0.5727, -0.5677, -0.5914 } },
    { { -0.9442, 0.1448, 0.2958 }, { -0.036, -0.4243, -0.9048 }, { 0.2849, 0.3536, -0.891 }, { 0.162, -0.7615, 0.6276 },
      { 0.0741, 0.7427, 0.6655 }, { -0.4773, 0.2151, 0.852 }, { 0.7846, -0.4133, -0.4621 } },
    { { 0.3696, -0.6254, 0.6872 }, { -0.0931, -0.2291, -0.9689 }, { 0.3678, -0.9277, -0.0633 }, { 0.0101, 0.9202, -0.3913 },
      { -0.8177, -0.5204, 0.2461 }, { -0.045, 0.5178, 0.8543 }, { -0.7491, 0.6174, -0.2402 }, { 0.9721, 0.2095, -0.1054 } },
    { { -0.2253, -0.0064, -0.9743 }, { 0.6895, -0.7238, -0.0257 }, { 0.3472, -0.646, 0.6798 }, { -0.9366, 0.2938, -0.1908 },
      { -0.6183, -0.6158, 0.4883 }, { 0.2435, 0.9013, -0.3583 }, { 0.4788, 0.4067, 0.7781 }, { -0.3627, 0.5189, -0.7741 } },
    { { 0.0139, -0.9621, -0.2723 }, { 0.8162, -0.2745, 0.5084 }, { 0.5347, 0.7755, -0.3357 }, { -0.4527, 0.1197, -0.8836 },
      { 0.2729, -0.4655, 0.8419 }, { 0.3603, -0.2574, -0.8966 }, { -0.0532, 0.2889, 0.9559 }, { -0.9016, -0.1836, 0.3916 },
      { -0.7579, 0.6482, 0.074 } },
    { { -0.1397, -0.5577, 0.8182 }, { -0.7127, 0.4505, 0.5377 }, { 0.4192, 0.0314, 0.9074 }, { 0.923, 0.3721, -0.0983 },
      { -0.1141, 0.9898, 0.0855 }, { -0.7539, -0.6447, -0.1267 }, { 0.4122, -0.8914, 0.1883 }, { 0.3443, -0.5236, -0.7793 },
      { 0.3084, 0.5109, -0.8024 }, { -0.5766, 0.2784, -0.7681 } },
    { { 0.5403, 0.4865, 0.6866 }, { 0.1646, 0.9733, -0.1601 }, { -0.1757, -0.2694, 0.9469 }, { 0.9255, 0.2916, -0.2416 },
      { 0.1334, 0.3286, -0.935 }, { 0.7263, -0.5349, 0.4317 }, { 0.5053, -0.6158, -0.6045 }, { -0.9416, -0.2596, 0.2145 },
      { -0.7241, 0.5274, -0.4444 }, { -0.4925, 0.6258, 0.6048 }, { -0.5111, -0.4497, -0.7325 }, { -0.1675, -0.9713, 0.1691 } },
  };
  static const std::vector<ReferencePolyhedron> table = [] {
    std::vector<ReferencePolyhedron> t;
    for (const auto& n : normals)
      t.push_back(RelaxedFromNormals(n));
    return t;
  }();
  return table;
}

std::optional<PolyhedronMatch> MatchReferencePolyhedron(const std::vector<std::vector<int>>& faces)
{
  const std::array<int, 3> signature = SignatureOf(faces);
  if (signature[0] + signature[1] + signature[2] != int(faces.size()))
    return std::nullopt;
  for (const ReferencePolyhedron& reference : ReferencePolyhedronTable())
  {
    if (reference.Signature != signature)
      continue;
    int corners = 0;
    for (const auto& f : faces)
      for (int v : f)
        corners = std::max(corners, v + 1);
    if (corners != int(reference.Corners.size()))
      return std::nullopt;
    const auto cellDarts = FacesOfDirectedEdges(faces);
    const auto referenceDarts = FacesOfDirectedEdges(reference.Faces);
    PolyhedronMatch match;
    match.Reference = &reference;
    match.CornerMap.resize(corners);
    const int a = faces[0][0], b = faces[0][1];
    for (bool mirrored : { false, true })
      for (const auto& [dart, face] : referenceDarts)
        if (Propagate(faces, cellDarts, reference, referenceDarts, a, b, dart.first, dart.second, mirrored, match.CornerMap))
        {
          match.Mirrored = mirrored;
          return match;
        }
    return std::nullopt;
  }
  return std::nullopt;
}

ReferencePolyhedron ReferencePolyhedronOf(const std::vector<std::vector<int>>& faces, const std::vector<Vec3>& initial)
{
  CheckedNeighbors(faces, initial.size());
  const std::optional<PolyhedronMatch> match = MatchReferencePolyhedron(faces);
  if (!match)
    return RelaxReferencePolyhedron(faces, initial);
  ReferencePolyhedron p;
  p.Faces = faces;
  for (int corner : match->CornerMap)
  {
    Vec3 x = match->Reference->Corners[corner];
    if (match->Mirrored)
      x[0] = -x[0];
    p.Corners.push_back(x);
  }
  SetFaceCentroidsAndSignature(p);
  return p;
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Tetrahedralize.h"

#include "dsm/SurfaceDistance.h"
#include "dsm/TetGen.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dsm
{
double BoundingBoxDiagonal(const std::vector<Vec3>& points)
{
  if (points.empty())
  {
    return 0;
  }
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

double MeanEdgeLength(const TetMesh& mesh)
{
  double sum = 0;
  for (const auto& t : mesh.Tets)
  {
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        sum += (mesh.Points[t[a]] - mesh.Points[t[b]]).norm();
  }
  return mesh.Tets.empty() ? 0 : sum / (6.0 * mesh.Tets.size());
}

void OrientAndFindBoundary(TetMesh& mesh)
{
  for (auto& tet : mesh.Tets)
  {
    const Vec3& p0 = mesh.Points[tet[0]];
    if ((mesh.Points[tet[1]] - p0).cross(mesh.Points[tet[2]] - p0).dot(mesh.Points[tet[3]] - p0) < 0)
      std::swap(tet[2], tet[3]);
  }
  // Faces used by one tet, oriented outward (opposite the tet's fourth vertex): bucketed by their
  // smallest vertex (a counting sort), a boundary face is one whose vertex set is alone in its
  // bucket.
  struct Face
  {
    std::array<int, 2> Rest; // the two larger vertices, ascending
    std::array<int, 3> Oriented;
  };
  std::vector<int> start(mesh.Points.size() + 1, 0);
  for (const auto& tet : mesh.Tets)
    for (const auto& fc : TetFaces)
      ++start[std::min({ tet[fc[0]], tet[fc[1]], tet[fc[2]] }) + 1];
  for (size_t i = 1; i < start.size(); ++i)
    start[i] += start[i - 1];
  std::vector<Face> faces(4 * mesh.Tets.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& tet : mesh.Tets)
    for (const auto& fc : TetFaces)
    {
      std::array<int, 3> key{ tet[fc[0]], tet[fc[1]], tet[fc[2]] };
      std::sort(key.begin(), key.end());
      faces[fill[key[0]]++] = { { key[1], key[2] }, { tet[fc[0]], tet[fc[1]], tet[fc[2]] } };
    }
  mesh.BoundaryTriangles.clear();
  for (size_t b = 0; b + 1 < start.size(); ++b)
  {
    const auto first = faces.begin() + start[b], last = faces.begin() + start[b + 1];
    std::sort(first, last, [](const Face& x, const Face& y) { return x.Rest < y.Rest; });
    for (auto i = first; i != last;)
    {
      auto j = i + 1;
      while (j != last && j->Rest == i->Rest)
        ++j;
      if (j - i == 1)
        mesh.BoundaryTriangles.push_back(i->Oriented);
      i = j;
    }
  }
}

namespace
{
double RegularTetVolume(double edge)
{
  return edge * edge * edge / (6.0 * std::sqrt(2.0));
}

struct WallSizing
{
  std::vector<double> Sizes; // per surface point
  bool Thin = false;         // some point asks for less than the edge
  double TetsAtLeast = 0;    // in the thin walls, beyond the uniform estimate
};

// The volume the triangles enclose, positive where they are oriented outward.
double SignedVolume(const SurfaceMesh& surface)
{
  double volume = 0;
  for (const auto& t : surface.Triangles)
    volume += surface.Points[t[0]].dot(surface.Points[t[1]].cross(surface.Points[t[2]])) / 6.0;
  return volume;
}

WallSizing SizeWalls(const SurfaceMesh& surface, double signedVolume, double edge, double tetsAcross, double smallestFraction)
{
  WallSizing sizing;
  sizing.Sizes.assign(surface.Points.size(), edge);
  const SurfaceDistance distance(surface);
  // Inward is against the normals of an outward surface (a positive enclosed volume).
  const double inward = signedVolume > 0 ? -1 : 1;
  for (size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    const auto& tri = surface.Triangles[t];
    const Vec3 &a = surface.Points[tri[0]], &b = surface.Points[tri[1]], &c = surface.Points[tri[2]];
    const Vec3 normal = (b - a).cross(c - a);
    if (normal.norm() == 0)
      continue;
    const double across = distance.RayDistance((a + b + c) / 3.0, inward * normal.normalized(), int(t));
    const double size = std::clamp(across / tetsAcross, smallestFraction * edge, edge);
    if (size < edge)
    {
      sizing.Thin = true;
      // Half the wall under this triangle (the other face sees the other half) in regular tets of
      // `size`: an estimate (TetGen meets a sizing function loosely), not a bound.
      sizing.TetsAtLeast += 0.25 * normal.norm() * across / RegularTetVolume(size);
    }
    for (int v : tri)
      sizing.Sizes[size_t(v)] = std::min(sizing.Sizes[size_t(v)], size);
  }
  return sizing;
}
}

std::vector<double> WallTetSizes(const SurfaceMesh& surface, double edge, double tetsAcross, double smallestFraction)
{
  return SizeWalls(surface, SignedVolume(surface), edge, tetsAcross, smallestFraction).Sizes;
}

TetMesh Tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeOptions& options)
{
  const double edge =
    options.TargetEdgeLength > 0 ? options.TargetEdgeLength : BoundingBoxDiagonal(surface.Points) / 25.0;
  // Volume of the regular tetrahedron of that edge length.
  const double maxVolume = RegularTetVolume(edge);
  const double volume = SignedVolume(surface);
  WallSizing walls;
  if (options.TetsAcrossWalls > 0)
    walls = SizeWalls(surface, volume, edge, options.TetsAcrossWalls, options.SmallestWallTetFraction);
  const double atLeast = std::abs(volume) / maxVolume + walls.TetsAtLeast;
  if (!(atLeast <= options.MaximumTets))
  {
    std::ostringstream what;
    what.precision(3);
    what << "a tet edge length of " << edge;
    if (walls.Thin)
      what << " with " << options.TetsAcrossWalls << " tets across the thin walls";
    what << " needs " << (walls.Thin ? "about " : "at least ") << atLeast << " tets for this volume (" << std::abs(volume) << "), more than the limit of "
         << options.MaximumTets << ": use a larger target_edge_length (--tet-edge-length)"
         << (walls.Thin ? ", fewer tets across walls (tets_across_walls, --tets-across-walls)" : "")
         << ", or raise the limit (--max-tets, Maximum Tets)";
    throw InputError(what.str());
  }

  TetGenInput in;
  in.Points = surface.Points;
  for (const auto& t : surface.Triangles)
    in.Facets.push_back({ t[0], t[1], t[2] });
  if (walls.Thin) // nothing thin: the same tets as without the option
    in.PointSizes = std::move(walls.Sizes);
  std::ostringstream switches;
  switches << "pq" << options.RadiusEdgeRatio << "a" << maxVolume << (in.PointSizes.empty() ? "" : "m") << "zQ";
  TetGenOutput out = RunTetGen(in, switches.str(), "tetrahedralizing the surface", options.TimeLimitSeconds, options.WhileWaiting);

  TetMesh mesh;
  mesh.NumberOfSurfacePoints = static_cast<int>(surface.Points.size());
  mesh.Points = std::move(out.Points);
  mesh.Tets = std::move(out.Tets);
  OrientAndFindBoundary(mesh);
  return mesh;
}
}

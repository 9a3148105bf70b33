// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Tetrahedralize.h"

#define TETLIBRARY
#include <tetgen.h>

#include <cmath>
#include <map>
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

TetMesh Tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeOptions& options)
{
  const double edge =
    options.TargetEdgeLength > 0 ? options.TargetEdgeLength : BoundingBoxDiagonal(surface.Points) / 25.0;
  // Volume of the regular tetrahedron of that edge length.
  const double maxVolume = edge * edge * edge / (6.0 * std::sqrt(2.0));

  tetgenio in, out;
  in.numberofpoints = static_cast<int>(surface.Points.size());
  in.pointlist = new REAL[3 * surface.Points.size()];
  for (size_t i = 0; i < surface.Points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
      in.pointlist[3 * i + k] = surface.Points[i][k];
  }
  in.numberoffacets = static_cast<int>(surface.Triangles.size());
  in.facetlist = new tetgenio::facet[surface.Triangles.size()];
  for (size_t f = 0; f < surface.Triangles.size(); ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
      facet.polygonlist[0].vertexlist[k] = surface.Triangles[f][k];
  }

  std::ostringstream switches;
  switches << "pq" << options.RadiusEdgeRatio << "a" << maxVolume << "zQ";
  std::string s = switches.str();
  try
  {
    tetrahedralize(s.data(), &in, &out);
  }
  catch (int code)
  {
    throw InputError("TetGen could not tetrahedralize the surface (error " + std::to_string(code) +
      (code == 3 ? ": self-intersecting input" : "") + ")");
  }

  TetMesh mesh;
  mesh.NumberOfSurfacePoints = static_cast<int>(surface.Points.size());
  mesh.Points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
  {
    mesh.Points[i] = Vec3(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  }
  for (int i = 0; i < mesh.NumberOfSurfacePoints; ++i)
  {
    if (i >= out.numberofpoints || (mesh.Points[i] - surface.Points[i]).norm() > 0)
    {
      throw InputError("TetGen did not keep surface vertex " + std::to_string(i) +
        " (duplicate vertices in the input?)");
    }
  }
  mesh.Tets.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    auto& tet = mesh.Tets[t];
    for (int k = 0; k < 4; ++k)
      tet[k] = out.tetrahedronlist[4 * t + k];
    const Vec3& p0 = mesh.Points[tet[0]];
    if ((mesh.Points[tet[1]] - p0).cross(mesh.Points[tet[2]] - p0).dot(mesh.Points[tet[3]] - p0) < 0)
    {
      std::swap(tet[2], tet[3]);
    }
  }
  // Boundary: faces used by one tet, oriented outward (opposite the tet's fourth vertex).
  std::map<std::array<int, 3>, std::array<int, 3>> faces;
  static const int faceCorners[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  for (const auto& tet : mesh.Tets)
  {
    for (const auto& fc : faceCorners)
    {
      std::array<int, 3> f{ tet[fc[0]], tet[fc[1]], tet[fc[2]] };
      std::array<int, 3> key = f;
      std::sort(key.begin(), key.end());
      auto [it, inserted] = faces.emplace(key, f);
      if (!inserted)
      {
        faces.erase(it);
      }
    }
  }
  mesh.BoundaryTriangles.reserve(faces.size());
  for (const auto& kv : faces)
  {
    mesh.BoundaryTriangles.push_back(kv.second);
  }
  return mesh;
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/TetGen.h"

#include "dsm/Isolated.h"

#include <cstdlib>

#define TETLIBRARY
#include <tetgen.h>

#include <sstream>

namespace dsm
{
namespace
{
std::vector<char> Tetrahedralize(const TetGenInput& input, std::string switches, const std::string& what)
{
  tetgenio in, out;
  in.numberofpoints = int(input.Points.size());
  in.pointlist = new REAL[3 * input.Points.size()];
  for (size_t i = 0; i < input.Points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      in.pointlist[3 * i + k] = input.Points[i][k];
  in.numberoffacets = int(input.Facets.size());
  in.facetlist = new tetgenio::facet[input.Facets.size()];
  if (!input.FacetMarkers.empty())
  {
    in.facetmarkerlist = new int[input.Facets.size()];
    std::copy(input.FacetMarkers.begin(), input.FacetMarkers.end(), in.facetmarkerlist);
  }
  for (size_t f = 0; f < input.Facets.size(); ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = int(input.Facets[f].size());
    facet.polygonlist[0].vertexlist = new int[input.Facets[f].size()];
    std::copy(input.Facets[f].begin(), input.Facets[f].end(), facet.polygonlist[0].vertexlist);
  }
  if (!input.PointSizes.empty())
  {
    in.numberofpointmtrs = 1;
    in.pointmtrlist = new REAL[input.PointSizes.size()];
    std::copy(input.PointSizes.begin(), input.PointSizes.end(), in.pointmtrlist);
  }
  in.numberofregions = int(input.Regions.size());
  if (!input.Regions.empty())
  {
    in.regionlist = new REAL[5 * input.Regions.size()];
    for (size_t r = 0; r < input.Regions.size(); ++r)
      std::copy(input.Regions[r].begin(), input.Regions[r].end(), in.regionlist + 5 * r);
  }
  try
  {
    tetrahedralize(switches.data(), &in, &out);
  }
  catch (int code)
  {
    throw InputError(what + ": TetGen failed (error " + std::to_string(code) +
      (code == 3 ? ", self-intersecting input" : "") + ")");
  }
  // Dropped input points (coincident or nearly so) are the caller's to see (RunTetGen).
  ByteWriter w;
  w.Put(std::vector<double>(out.pointlist, out.pointlist + 3 * out.numberofpoints));
  w.Put(std::vector<int>(out.tetrahedronlist, out.tetrahedronlist + 4 * out.numberoftetrahedra));
  w.Put(out.numberoftetrahedronattributes > 0
      ? std::vector<double>(out.tetrahedronattributelist, out.tetrahedronattributelist + out.numberoftetrahedra)
      : std::vector<double>());
  w.Put(std::vector<int>(out.trifacelist, out.trifacelist + 3 * out.numberoftrifaces));
  w.Put(out.trifacemarkerlist ? std::vector<int>(out.trifacemarkerlist, out.trifacemarkerlist + out.numberoftrifaces)
                              : std::vector<int>());
  return w.Take();
}

// The request: switches, what, points, facet sizes, facet vertices, markers, regions, point sizes.
std::vector<char> Request(const TetGenInput& input, const std::string& switches, const std::string& what)
{
  ByteWriter w;
  w.Put(std::vector<char>(switches.begin(), switches.end()));
  w.Put(std::vector<char>(what.begin(), what.end()));
  std::vector<double> points;
  for (const Vec3& p : input.Points)
    points.insert(points.end(), { p[0], p[1], p[2] });
  w.Put(points);
  std::vector<int> sizes, vertices;
  for (const auto& f : input.Facets)
  {
    sizes.push_back(int(f.size()));
    vertices.insert(vertices.end(), f.begin(), f.end());
  }
  w.Put(sizes);
  w.Put(vertices);
  w.Put(input.FacetMarkers);
  std::vector<double> regions;
  for (const auto& r : input.Regions)
    regions.insert(regions.end(), r.begin(), r.end());
  w.Put(regions);
  w.Put(input.PointSizes);
  return w.Take();
}
}

std::vector<char> RunTetGenHere(const std::vector<char>& request)
{
  ByteReader r(request);
  const auto switches = r.Get<char>(), what = r.Get<char>();
  const auto points = r.Get<double>();
  const auto sizes = r.Get<int>(), vertices = r.Get<int>();
  TetGenInput input;
  input.FacetMarkers = r.Get<int>();
  const auto regions = r.Get<double>();
  input.PointSizes = r.Get<double>();
  if (!input.PointSizes.empty() && input.PointSizes.size() * 3 != points.size())
    throw InputError("TetGen request: point sizes do not match the points");
  for (size_t i = 0; i + 2 < points.size(); i += 3)
    input.Points.push_back(Vec3(points[i], points[i + 1], points[i + 2]));
  size_t at = 0;
  for (int n : sizes)
  {
    if (n < 0 || at + size_t(n) > vertices.size())
      throw InputError("TetGen request: truncated facets");
    input.Facets.emplace_back(vertices.begin() + at, vertices.begin() + at + n);
    at += size_t(n);
  }
  for (size_t i = 0; i + 4 < regions.size(); i += 5)
    input.Regions.push_back({ regions[i], regions[i + 1], regions[i + 2], regions[i + 3], regions[i + 4] });
  return Tetrahedralize(input, std::string(switches.begin(), switches.end()), std::string(what.begin(), what.end()));
}

std::string TetGenProgram()
{
  const char* override = std::getenv("DSM_TETGEN_PROGRAM");
  return override && *override ? override : DSM_TETGEN_PROGRAM;
}

TetGenOutput RunTetGen(const TetGenInput& input, const std::string& switches, const std::string& what,
  double timeLimitSeconds, const std::function<void()>& whileWaiting)
{
  const std::vector<char> bytes =
    RunProgram(TetGenProgram(), Request(input, switches, what), what + " (TetGen)", timeLimitSeconds, whileWaiting);
  ByteReader r(bytes);
  TetGenOutput out;
  const auto points = r.Get<double>();
  const auto tets = r.Get<int>();
  out.TetAttributes = r.Get<double>();
  const auto faces = r.Get<int>();
  out.FaceMarkers = r.Get<int>();
  if (points.size() / 3 < input.Points.size())
    throw TetGenMovedPoints(what + ": TetGen dropped " + std::to_string(input.Points.size() - points.size() / 3) +
      " input points (coincident or nearly so)");
  out.Points.resize(points.size() / 3);
  for (size_t i = 0; i < out.Points.size(); ++i)
    out.Points[i] = Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
  for (size_t i = 0; i < input.Points.size(); ++i)
    if (out.Points[i] != input.Points[i])
      throw TetGenMovedPoints(what + ": TetGen moved input point " + std::to_string(i) + " (duplicate points in the input?)");
  out.Tets.resize(tets.size() / 4);
  for (size_t t = 0; t < out.Tets.size(); ++t)
  {
    auto& tet = out.Tets[t];
    for (int k = 0; k < 4; ++k)
      tet[k] = tets[4 * t + k];
    const Vec3& p0 = out.Points[tet[0]];
    if ((out.Points[tet[1]] - p0).cross(out.Points[tet[2]] - p0).dot(out.Points[tet[3]] - p0) < 0)
      std::swap(tet[2], tet[3]);
  }
  out.Faces.resize(faces.size() / 3);
  for (size_t f = 0; f < out.Faces.size(); ++f)
    out.Faces[f] = { faces[3 * f], faces[3 * f + 1], faces[3 * f + 2] };
  return out;
}
}

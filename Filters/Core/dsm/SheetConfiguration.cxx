// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/SheetConfiguration.h"

#include "dsm/Domain.h"

#include "dsm/AtomicWrite.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <fstream>
#include <set>
#include <sstream>

namespace dsm
{
namespace
{
using Json = nlohmann::json;

// A JSON integer that an int holds (nlohmann's get<int> wraps larger ones silently).
bool FitsInt(const Json& x)
{
  if (!x.is_number_integer())
    return false;
  if (x.is_number_unsigned())
    return x.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<int>::max());
  return x.get<long long>() >= std::numeric_limits<int>::min() && x.get<long long>() <= std::numeric_limits<int>::max();
}

// Edits (insertions, deletions, substitutions) from a to b.
size_t EditDistance(const std::string& a, const std::string& b)
{
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
  {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
    {
      const size_t above = row[j];
      row[j] = std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Reads values out of one JSON object, naming the object in every error.
class Reader
{
public:
  Reader(const Json& object, std::string where)
    : Object(object)
    , Where(std::move(where))
  {
    if (!object.is_object())
      Fail("must be a JSON object");
  }

  [[noreturn]] void Fail(const std::string& what) const { throw InputError(Where + ": " + what); }

  bool Has(const char* key) const { return Object.contains(key); }

  // A key that is not one of `known` is an error (a misspelled key would otherwise be ignored
  // silently), naming the known key it is closest to when that one is a few edits away.
  void OnlyKeys(const std::vector<const char*>& known) const
  {
    for (const auto& item : Object.items())
    {
      const std::string& key = item.key();
      std::string nearest, all;
      size_t best = std::numeric_limits<size_t>::max();
      bool found = false;
      for (const char* k : known)
      {
        found |= key == k;
        const size_t d = EditDistance(key, k);
        if (d < best)
        {
          best = d;
          nearest = k;
        }
        all += std::string(all.empty() ? "" : ", ") + k;
      }
      if (found)
        continue;
      if (best <= std::max<size_t>(2, nearest.size() / 3))
        Fail("unknown key '" + key + "' (did you mean '" + nearest + "'?)");
      Fail("unknown key '" + key + "' (the keys here are " + all + ")");
    }
  }

  // A number that must be positive when given; absent: the fallback.
  double Positive(const char* key, double fallback) const
  {
    if (!Has(key))
      return fallback;
    const double v = Number(key);
    if (!(v > 0))
      Fail(std::string("key '") + key + "' must be positive (leave it out for the default), not " + Object.at(key).dump());
    return v;
  }

  const Json& Required(const char* key) const
  {
    if (!Object.contains(key))
      Fail(std::string("missing key '") + key + "'");
    return Object.at(key);
  }

  double Number(const char* key) const
  {
    const Json& v = Required(key);
    if (!v.is_number())
      Fail(std::string("key '") + key + "' must be a number");
    return v.get<double>();
  }

  double Number(const char* key, double fallback) const { return Has(key) ? Number(key) : fallback; }

  std::string String(const char* key) const
  {
    const Json& v = Required(key);
    if (!v.is_string())
      Fail(std::string("key '") + key + "' must be a string");
    return v.get<std::string>();
  }

  template <int D>
  Eigen::Matrix<double, D, 1> Vector(const Json& v, const std::string& key) const
  {
    if (!v.is_array() || v.size() != D)
      Fail("key '" + key + "' must be an array of " + std::to_string(D) + " numbers");
    Eigen::Matrix<double, D, 1> out;
    for (int k = 0; k < D; ++k)
    {
      if (!v[k].is_number())
        Fail("key '" + key + "' must be an array of " + std::to_string(D) + " numbers");
      out[k] = v[k].get<double>();
    }
    return out;
  }

  template <int D>
  Eigen::Matrix<double, D, 1> Vector(const char* key) const
  {
    return Vector<D>(Required(key), key);
  }

  std::vector<int> Integers(const Json& v, const std::string& key) const
  {
    if (!v.is_array())
      Fail("key '" + key + "' must be an array of integers");
    std::vector<int> out;
    for (const Json& x : v)
    {
      if (!FitsInt(x))
        Fail("key '" + key + "' must be an array of integers (of magnitude below 2^31)");
      out.push_back(x.get<int>());
    }
    return out;
  }

  template <int D>
  std::vector<typename HermiteRBF<D>::Constraint> Constraints() const
  {
    const Json& list = Required("constraints");
    if (!list.is_array() || list.empty())
      Fail("key 'constraints' must be a non-empty array");
    std::vector<typename HermiteRBF<D>::Constraint> out;
    for (size_t i = 0; i < list.size(); ++i)
    {
      const Reader c(list[i], Where + ", constraint " + std::to_string(i));
      c.OnlyKeys({ "position", "gradient" });
      out.push_back({ c.Vector<D>("position"), c.Vector<D>("gradient") });
    }
    return out;
  }

  const Json& Object;
  std::string Where;
};

SheetSpec ReadSheet(const Json& json, size_t index)
{
  Reader r(json, "sheet " + std::to_string(index));
  SheetSpec s;
  if (r.Has("id") && (!FitsInt(json.at("id")) || json.at("id").get<long long>() < 0))
    r.Fail("key 'id' must be an integer in [0, 2^31), not " + json.at("id").dump());
  s.Id = r.Has("id") ? json.at("id").get<int>() : int(index);
  if (r.Has("name"))
    s.Name = r.String("name");
  r.Where = "sheet " + std::to_string(index) + " (id " + std::to_string(s.Id) + (s.Name.empty() ? "" : ", '" + s.Name + "'") + ")";
  s.Type = r.String("type");
  if (r.Has("subdivisions"))
  {
    const Json& sub = r.Object.at("subdivisions");
    if (sub.is_number_integer())
    {
      if (!FitsInt(sub) || sub.get<long long>() < 1 || sub.get<long long>() > MaximumSubdivisions)
        r.Fail("key 'subdivisions' must be in [1, " + std::to_string(MaximumSubdivisions) + "], not " + sub.dump());
      s.FrontSubdivisions = s.BackSubdivisions = sub.get<int>();
    }
    else
    {
      const auto v = r.Integers(sub, "subdivisions");
      if (v.size() != 2)
        r.Fail("key 'subdivisions' must be an integer or [front, back]");
      s.FrontSubdivisions = v[0];
      s.BackSubdivisions = v[1];
    }
    if (s.FrontSubdivisions < 1 || s.BackSubdivisions < 1 || s.FrontSubdivisions > MaximumSubdivisions ||
      s.BackSubdivisions > MaximumSubdivisions)
      r.Fail("key 'subdivisions' must be in [1, " + std::to_string(MaximumSubdivisions) + "], not " + sub.dump());
  }
  // Keys the type does not use are errors too: a plane's "radius" is a mistake, not a comment.
  auto only = [&](std::initializer_list<const char*> own) {
    std::vector<const char*> keys{ "type", "id", "name", "subdivisions" };
    keys.insert(keys.end(), own.begin(), own.end());
    r.OnlyKeys(keys);
  };
  if (s.Type == "plane")
  {
    only({ "origin", "normal" });
    s.Origin = r.Vector<3>("origin");
    s.Normal = r.Vector<3>("normal");
  }
  else if (s.Type == "sphere")
  {
    only({ "center", "radius" });
    s.Origin = r.Vector<3>("center");
    s.Radius = r.Number("radius");
  }
  else if (s.Type == "cylinder")
  {
    only({ "center", "axis", "radius" });
    s.Origin = r.Vector<3>("center");
    s.Axis = r.Vector<3>("axis");
    s.Radius = r.Number("radius");
  }
  else if (s.Type == "hrbf")
  {
    only({ "constraints" });
    s.Constraints3 = r.Constraints<3>();
  }
  else if (s.Type == "sketch")
  {
    only({ "origin", "normal", "up", "constraints" });
    s.Origin = r.Vector<3>("origin");
    s.Normal = r.Vector<3>("normal");
    s.Up = r.Vector<3>("up");
    s.Constraints2 = r.Constraints<2>();
  }
  else if (s.Type == "offset")
  {
    only({ "distance" });
    s.Distance = r.Number("distance");
  }
  else
    r.Fail("unknown type '" + s.Type + "' (expected plane, sphere, cylinder, hrbf, sketch or offset)");
  // Build it once so that a bad parameter is reported here, with the sheet's name.
  if (s.Type != "offset")
  {
    try
    {
      MakeDualSheet(s, {});
    }
    catch (const InputError& e)
    {
      r.Fail(e.what());
    }
  }
  else if (!(s.Distance > 0))
    r.Fail("key 'distance' must be positive");
  return s;
}
}

SheetConfiguration ParseSheetConfiguration(const std::string& text, const std::string& baseDirectory,
  const std::string& name)
{
  Json json;
  try
  {
    json = Json::parse(text);
  }
  catch (const Json::exception& e) // a syntax error, or a number past double's range
  {
    throw InputError(name + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  Reader r(json, name);
  r.OnlyKeys({ "format", "version", "surface", "feature_angle", "target_edge_length", "tets_across_walls",
    "feature_edits", "thresholds", "sheets", "boundary_groups" });
  if (r.String("format") != "dual-sheets")
    r.Fail("key 'format' must be \"dual-sheets\"");
  const double version = r.Number("version");
  if (version != SheetConfiguration::Version)
    r.Fail("version " + std::to_string(int(version)) + " is not supported (this build reads version " +
      std::to_string(SheetConfiguration::Version) + ")");
  SheetConfiguration c;
  const std::filesystem::path surface = r.String("surface");
  c.SurfacePath = surface.is_absolute() ? surface.string() : (std::filesystem::path(baseDirectory) / surface).string();
  c.FeatureAngle = r.Number("feature_angle", c.FeatureAngle);
  c.TargetEdgeLength = r.Positive("target_edge_length", c.TargetEdgeLength);
  c.TetsAcrossWalls = r.Positive("tets_across_walls", c.TetsAcrossWalls);
  if (!(c.FeatureAngle >= 0 && c.FeatureAngle <= 180))
    r.Fail("key 'feature_angle' must be in [0, 180] degrees");
  if (r.Has("feature_edits"))
  {
    const Reader e(json.at("feature_edits"), name + ", feature_edits");
    e.OnlyKeys({ "arc_edges", "nodes", "removed_nodes", "isolated_nodes", "removed_arcs", "removed_arc_edges" });
    for (const char* key : { "arc_edges", "removed_arc_edges" })
    {
      if (!e.Has(key))
        continue;
      const Json& edges = json.at("feature_edits").at(key);
      if (!edges.is_array())
        e.Fail(std::string("key '") + key + "' must be an array of [u, v] pairs");
      for (const Json& pair : edges)
      {
        const auto v = e.Integers(pair, key);
        if (v.size() != 2)
          e.Fail(std::string("key '") + key + "' must be an array of [u, v] pairs");
        (std::string(key) == "arc_edges" ? c.FeatureEdits.AddedArcEdges : c.FeatureEdits.RemovedArcEdges)
          .push_back({ v[0], v[1] });
      }
    }
    if (e.Has("nodes")) c.FeatureEdits.AddedNodes = e.Integers(e.Required("nodes"), "nodes");
    if (e.Has("removed_nodes")) c.FeatureEdits.RemovedNodes = e.Integers(e.Required("removed_nodes"), "removed_nodes");
    if (e.Has("isolated_nodes")) c.FeatureEdits.IsolatedNodes = e.Integers(e.Required("isolated_nodes"), "isolated_nodes");
    if (e.Has("removed_arcs")) c.FeatureEdits.RemovedArcs = e.Integers(e.Required("removed_arcs"), "removed_arcs");
  }
  if (r.Has("boundary_groups"))
  {
    const Json& groups = json.at("boundary_groups");
    if (!groups.is_object())
      r.Fail("key 'boundary_groups' must be an object of name: [patch IDs]");
    const Reader g(groups, name + ", boundary_groups");
    for (const auto& [group, patches] : groups.items())
      c.BoundaryGroups[group] = g.Integers(patches, group.c_str());
  }
  if (r.Has("thresholds"))
  {
    const Reader t(json.at("thresholds"), name + ", thresholds");
    t.OnlyKeys({ "min_angle", "c2_distance", "thin_region_tets", "node_near_sheet_tets" });
    c.Thresholds.MinimumAngleDegrees = t.Number("min_angle", c.Thresholds.MinimumAngleDegrees);
    c.Thresholds.C2Distance = t.Number("c2_distance", c.Thresholds.C2Distance);
    c.Thresholds.ThinRegionTets = t.Number("thin_region_tets", c.Thresholds.ThinRegionTets);
    c.Thresholds.NodeNearSheetTets = t.Number("node_near_sheet_tets", c.Thresholds.NodeNearSheetTets);
    for (const char* key : { "thin_region_tets", "node_near_sheet_tets" })
      if (const double v = t.Number(key, 0); !(v >= 0 && v <= 100))
        t.Fail(std::string("key '") + key + "' must be in [0, 100] tet edges, not " + json.at("thresholds").at(key).dump());
    if (!(c.Thresholds.MinimumAngleDegrees >= 0 && c.Thresholds.MinimumAngleDegrees <= 90))
      t.Fail("key 'min_angle' must be in [0, 90] degrees, not " + json.at("thresholds").at("min_angle").dump());
    if (!(c.Thresholds.C2Distance >= 0))
      t.Fail("key 'c2_distance' must be 0 or more, not " + json.at("thresholds").at("c2_distance").dump());
  }
  const Json& sheets = r.Required("sheets");
  if (!sheets.is_array())
    r.Fail("key 'sheets' must be an array");
  std::set<int> ids;
  for (size_t i = 0; i < sheets.size(); ++i)
  {
    try
    {
      c.Sheets.push_back(ReadSheet(sheets[i], i));
    }
    catch (const InputError& e)
    {
      throw InputError(name + ": " + e.what());
    }
    if (!ids.insert(c.Sheets.back().Id).second)
      r.Fail("sheet " + std::to_string(i) + ": id " + std::to_string(c.Sheets.back().Id) + " is used twice");
  }
  return c;
}

SheetConfiguration ReadSheetConfiguration(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open the sheet configuration");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSheetConfiguration(text.str(), std::filesystem::path(path).parent_path().string(), path);
}

namespace
{
Json SheetJson(const SheetSpec& s)
{
  auto vec = [](const auto& v) {
    Json a = Json::array();
    for (int k = 0; k < v.size(); ++k)
      a.push_back(v[k]);
    return a;
  };
  Json j;
  j["type"] = s.Type;
  j["id"] = s.Id;
  if (!s.Name.empty())
    j["name"] = s.Name;
  j["subdivisions"] = { s.FrontSubdivisions, s.BackSubdivisions };
  if (s.Type == "plane") { j["origin"] = vec(s.Origin); j["normal"] = vec(s.Normal); }
  if (s.Type == "sphere") { j["center"] = vec(s.Origin); j["radius"] = s.Radius; }
  if (s.Type == "cylinder") { j["center"] = vec(s.Origin); j["axis"] = vec(s.Axis); j["radius"] = s.Radius; }
  if (s.Type == "offset") j["distance"] = s.Distance;
  if (s.Type == "sketch") { j["origin"] = vec(s.Origin); j["normal"] = vec(s.Normal); j["up"] = vec(s.Up); }
  for (const auto& k : s.Constraints3)
    j["constraints"].push_back({ { "position", vec(k.Position) }, { "gradient", vec(k.Gradient) } });
  for (const auto& k : s.Constraints2)
    j["constraints"].push_back({ { "position", vec(k.Position) }, { "gradient", vec(k.Gradient) } });
  return j;
}
}

std::string WriteSheetConfiguration(const SheetConfiguration& c, const std::string& baseDirectory)
{
  Json json;
  json["format"] = "dual-sheets";
  json["version"] = SheetConfiguration::Version;
  json["surface"] = baseDirectory.empty() ? c.SurfacePath
                                          : std::filesystem::relative(c.SurfacePath, baseDirectory).string();
  json["feature_angle"] = c.FeatureAngle;
  if (c.TargetEdgeLength > 0)
    json["target_edge_length"] = c.TargetEdgeLength;
  if (c.TetsAcrossWalls > 0)
    json["tets_across_walls"] = c.TetsAcrossWalls;
  const auto& e = c.FeatureEdits;
  if (!e.AddedArcEdges.empty() || !e.AddedNodes.empty() || !e.RemovedNodes.empty() || !e.IsolatedNodes.empty() ||
    !e.RemovedArcs.empty() || !e.RemovedArcEdges.empty())
  {
    Json edits;
    edits["arc_edges"] = Json::array();
    for (const auto& edge : e.AddedArcEdges)
      edits["arc_edges"].push_back({ edge[0], edge[1] });
    edits["nodes"] = e.AddedNodes;
    edits["removed_nodes"] = e.RemovedNodes;
    edits["isolated_nodes"] = e.IsolatedNodes;
    if (!e.RemovedArcs.empty())
      edits["removed_arcs"] = e.RemovedArcs;
    if (!e.RemovedArcEdges.empty())
    {
      edits["removed_arc_edges"] = Json::array();
      for (const auto& edge : e.RemovedArcEdges)
        edits["removed_arc_edges"].push_back({ edge[0], edge[1] });
    }
    json["feature_edits"] = edits;
  }
  json["thresholds"] = { { "min_angle", c.Thresholds.MinimumAngleDegrees }, { "c2_distance", c.Thresholds.C2Distance },
    { "thin_region_tets", c.Thresholds.ThinRegionTets }, { "node_near_sheet_tets", c.Thresholds.NodeNearSheetTets } };
  if (!c.BoundaryGroups.empty())
    json["boundary_groups"] = c.BoundaryGroups;
  json["sheets"] = Json::array();
  for (const SheetSpec& s : c.Sheets)
    json["sheets"].push_back(SheetJson(s));
  return json.dump(2);
}

std::string WriteSheetSpec(const SheetSpec& spec)
{
  return SheetJson(spec).dump();
}

SheetSpec ParseSheetSpec(const std::string& text, size_t index)
{
  Json json;
  try
  {
    json = Json::parse(text);
  }
  catch (const Json::parse_error& e)
  {
    throw InputError("sheet " + std::to_string(index) + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  return ReadSheet(json, index);
}

DualSheet MakeDualSheet(const SheetSpec& s, const SurfaceMesh& boundary)
{
  DualSheet sheet{ s.Id, s.Name, s.FrontSubdivisions, s.BackSubdivisions, nullptr };
  if (s.Type == "plane")
    sheet.Function = std::make_shared<PlaneSheet>(s.Origin, s.Normal);
  else if (s.Type == "sphere")
    sheet.Function = std::make_shared<SphereSheet>(s.Origin, s.Radius);
  else if (s.Type == "cylinder")
    sheet.Function = std::make_shared<CylinderSheet>(s.Origin, s.Axis, s.Radius);
  else if (s.Type == "hrbf")
    sheet.Function = std::make_shared<HermiteRBFSheet>(s.Constraints3);
  else if (s.Type == "sketch")
    sheet.Function = std::make_shared<SketchSheet>(s.Origin, s.Normal, s.Up, s.Constraints2);
  else if (s.Type == "offset")
    sheet.Function = std::make_shared<BoundaryOffsetSheet>(boundary, s.Distance);
  else
    throw InputError("unknown sheet type '" + s.Type + "'");
  return sheet;
}

SheetEvaluator EvaluatorOfSpecs(std::vector<SheetSpec> specs, SurfaceMesh boundary)
{
  auto sheets = std::make_shared<std::vector<DualSheet>>();
  return [specs = std::move(specs), boundary = std::move(boundary), sheets](const std::vector<Vec3>& points) {
    if (sheets->empty())
      for (const SheetSpec& spec : specs)
        sheets->push_back(MakeDualSheet(spec, boundary));
    return EvaluateSheets(*sheets, points);
  };
}

void SaveSheetConfiguration(const SheetConfiguration& configuration, const std::string& path)
{
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  const std::string text = WriteSheetConfiguration(configuration, folder) + "\n";
  WriteAtomically(path, [&](const std::string& name) {
    std::ofstream out(name);
    out << text;
    out.close();
    return bool(out);
  });
}
}

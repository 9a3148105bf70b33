// SPDX-License-Identifier: AGPL-3.0-or-later
// Seeded random sheet configurations (issue 10's robustness criterion: every configuration that
// passes the checks becomes a valid mesh). 3 to 8 sheets of every type (plane, sphere, cylinder,
// offset, hrbf, sketch) on the cube, the sphere, the cylinder and fandisk. The sheets are not
// arranged to pass: the configuration check (paper section 4.1.1) decides, and only what it
// accepts is meshed. Used by dsm-random-tests and dsm-benchmark-random.
#pragma once

#include "dsm/ConfigurationCheck.h"
#include "dsm/Domain.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/Primalization.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/SurfaceIO.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>

namespace dsmtest
{
struct RandomModel
{
  const char* Surface; // in Data/
  double TetEdgeLength;
  dsm::Vec3 Low, High; // its bounding box
};

// The models, as shipped in Data/ (fandisk with its shipped tet size).
inline const std::array<RandomModel, 4>& RandomModels()
{
  static const std::array<RandomModel, 4> models{ {
    { "cube.off", 0.05, { -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 } },
    { "sphere.off", 0.05, { -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 } },
    { "cylinder.off", 0.05, { -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 } },
    { "external/fandisk.off", 0.04, { -0.46, -0.256, -0.5 }, { 0.46, 0.256, 0.5 } },
  } };
  return models;
}

// A portable generator: std's distributions differ between standard libraries, so the seed would
// not name the same case everywhere; these draws use mt19937's raw output only.
class CaseRandom
{
public:
  explicit CaseRandom(uint32_t seed)
    : Engine_(seed)
  {
  }
  double Uniform(double low, double high) { return low + (high - low) * (Engine_() / 4294967296.0); }
  int Integer(int low, int high) { return low + int(Engine_() % uint32_t(high - low + 1)); }
  // A unit vector within `degrees` of `axis`.
  dsm::Vec3 Tilted(const dsm::Vec3& axis, double degrees)
  {
    dsm::Vec3 d;
    do
      d = dsm::Vec3(Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1));
    while (d.norm() > 1 || d.norm() < 1e-3);
    const dsm::Vec3 side = (d - d.dot(axis) * axis).normalized();
    const double angle = Uniform(0, degrees) * M_PI / 180;
    return std::cos(angle) * axis + std::sin(angle) * side;
  }
  dsm::Vec3 Axis() { return dsm::Vec3::Unit(Integer(0, 2)); }

private:
  std::mt19937 Engine_;
};

struct RandomCase
{
  uint32_t Seed = 0;
  const RandomModel* Model = nullptr;
  dsm::SheetConfiguration Configuration;
  std::string Summary; // "cube.off: plane, sphere, ..."
};

namespace detail
{
// One sheet of `type` whose across direction (a plane's or a bent sheet's normal, a sketch's up,
// a cylinder's axis) is near the coordinate axis `axis`.
inline dsm::SheetSpec RandomSheet(CaseRandom& random, const RandomModel& model, const std::string& type, int axis)
{
  const dsm::Vec3 center = 0.5 * (model.Low + model.High), half = 0.5 * (model.High - model.Low);
  const double size = half.minCoeff();
  auto inside = [&](double fraction) {
    return dsm::Vec3(center + fraction *
        dsm::Vec3(random.Uniform(-1, 1) * half[0], random.Uniform(-1, 1) * half[1], random.Uniform(-1, 1) * half[2]));
  };
  const dsm::Vec3 across = dsm::Vec3::Unit(axis);
  const int other = (axis + random.Integer(1, 2)) % 3; // a direction in the sheet
  dsm::SheetSpec s;
  s.Type = type;
  if (type == "plane")
  {
    s.Origin = inside(0.6);
    s.Normal = random.Tilted(across, 25);
  }
  else if (type == "sphere")
  {
    s.Origin = inside(0.3);
    s.Radius = random.Uniform(0.25, 0.8) * size;
  }
  else if (type == "cylinder")
  {
    s.Origin = inside(0.3);
    s.Axis = random.Tilted(across, 20);
    s.Radius = random.Uniform(0.25, 0.8) * size;
  }
  else if (type == "offset")
    s.Distance = random.Uniform(0.1, 0.3) * size;
  else if (type == "hrbf")
  {
    // A bent sheet: two or three points along a line in it, gradients near its normal.
    const int n = random.Integer(2, 3);
    const dsm::Vec3 base = inside(0.4);
    for (int k = 0; k < n; ++k)
    {
      const double t = -0.6 + 1.2 * k / (n - 1);
      s.Constraints3.push_back({ base + t * size * dsm::Vec3::Unit(other), random.Tilted(across, 25) });
    }
  }
  else // sketch: a 2D curve on a canvas, extruded along the canvas normal
  {
    s.Normal = dsm::Vec3::Unit(3 - axis - other);
    s.Up = across;
    s.Origin = center;
    const int n = random.Integer(2, 4);
    const double v = random.Uniform(-0.5, 0.5) * size;
    for (int k = 0; k < n; ++k)
    {
      // Canvas coordinates: u along Up x Normal, v along Up; the gradient near +v.
      const double u = (-0.6 + 1.2 * k / (n - 1)) * size;
      const double tilt = random.Uniform(-30, 30) * M_PI / 180;
      s.Constraints2.push_back(
        { dsm::Vec2(u, v + random.Uniform(-0.15, 0.15) * size), dsm::Vec2(std::sin(tilt), std::cos(tilt)) });
    }
  }
  return s;
}
}

// Case `seed`: its model, then one sheet across each coordinate axis (a plane, a bent sheet or a
// sketch, as a user starts a design) and 0 to 5 more of any type: 3 to 8 sheets (fewer than
// three have no layout vertex, C3), 1 or 2 subdivisions on each side.
inline RandomCase MakeRandomCase(uint32_t seed)
{
  static const char* types[] = { "plane", "hrbf", "sketch", "sphere", "cylinder", "offset" };
  CaseRandom random(seed * 2654435761u + 12345u);
  RandomCase c;
  c.Seed = seed;
  c.Model = &RandomModels()[random.Integer(0, 3)];
  c.Configuration.SurfacePath = std::string(DSM_DATA_DIR) + "/" + c.Model->Surface;
  c.Configuration.TargetEdgeLength = c.Model->TetEdgeLength;
  c.Summary = c.Model->Surface + std::string(":");
  const int n = 3 + random.Integer(0, 5);
  for (int k = 0; k < n; ++k)
  {
    const std::string type = types[k < 3 ? random.Integer(0, 2) : random.Integer(0, 5)];
    dsm::SheetSpec s = detail::RandomSheet(random, *c.Model, type, k < 3 ? k : random.Integer(0, 2));
    s.Id = k;
    s.Name = type + " " + std::to_string(k);
    s.FrontSubdivisions = random.Integer(1, 2);
    s.BackSubdivisions = random.Integer(1, 2);
    c.Configuration.Sheets.push_back(s);
    c.Summary += " " + type;
  }
  return c;
}

// One domain per model, made once.
inline const dsm::Domain& RandomModelDomain(const RandomModel& model)
{
  static std::map<std::string, std::unique_ptr<dsm::Domain>> domains;
  auto& d = domains[model.Surface];
  if (!d)
  {
    const std::string path = std::string(DSM_DATA_DIR) + "/" + model.Surface;
    dsm::DomainOptions options;
    options.TargetEdgeLength = model.TetEdgeLength;
    d = std::make_unique<dsm::Domain>(dsm::PrepareDomain(dsm::ReadOFF(path), path, options));
  }
  return *d;
}

struct RandomOutcome
{
  bool PassesChecks = false;
  std::string Violations; // why it does not pass: the violated conditions, "C1 D4 ..."
  // For one that passes: meshed valid with every feature at its own subdivisions and again at
  // one more on each side (re-subdivision with the cached maps); else why not.
  bool Valid = false;
  std::string Failure;
  // A mesh primalization accepted that an independent validation finds invalid or missing
  // features: the one outcome that must never happen.
  std::string AcceptedButBroken;
  size_t Hexes = 0;
  double MinScaledJacobian = 0;
  double Seconds = 0;
};

// The case's sheets on its model's domain.
inline std::vector<dsm::DualSheet> RandomCaseSheets(const RandomCase& c, const dsm::Domain& domain)
{
  std::vector<dsm::DualSheet> sheets;
  for (const auto& spec : c.Configuration.Sheets)
    sheets.push_back(dsm::MakeDualSheet(spec, domain.Surface));
  return sheets;
}

// The case's sheets on its model's domain and their values at the domain's points.
struct EvaluatedCase
{
  const dsm::Domain& Domain;
  std::vector<dsm::DualSheet> Sheets;
  dsm::SheetValues Values;
};
inline EvaluatedCase EvaluateRandomCase(const RandomCase& c)
{
  const dsm::Domain& domain = RandomModelDomain(*c.Model);
  std::vector<dsm::DualSheet> sheets = RandomCaseSheets(c, domain);
  dsm::SheetValues values = dsm::EvaluateSheets(sheets, domain.Tets.Points);
  return { domain, std::move(sheets), std::move(values) };
}

// Meshed at its subdivisions and at each count up to `more` more on every side.
inline RandomOutcome RunRandomCase(const RandomCase& c, int more = 1)
{
  RandomOutcome out;
  const auto start = std::chrono::steady_clock::now();
  const auto [domain, sheets, values] = EvaluateRandomCase(c);
  std::vector<std::array<int, 2>> subdivisions;
  for (const auto& spec : c.Configuration.Sheets)
    subdivisions.push_back({ spec.FrontSubdivisions, spec.BackSubdivisions });
  const auto violations = dsm::Violations(
    dsm::CheckConfiguration(domain.Tets, values, dsm::SheetIds(sheets), domain.Features, c.Configuration.Thresholds));
  for (const auto& d : violations)
    if (out.Violations.find(dsm::ToString(d.Type)) == std::string::npos)
      out.Violations += std::string(out.Violations.empty() ? "" : " ") + dsm::ToString(d.Type);
  out.PassesChecks = violations.empty();
  if (!out.PassesChecks)
    return out;
  try
  {
    const dsm::PrimalizationMaps maps = dsm::ComputePrimalizationMaps(
      domain.Tets, values, dsm::SheetIds(sheets), domain.Features, c.Configuration.Thresholds, {},
      dsm::LocalRefinementOptions{ dsm::EvaluatorOf(sheets) });
    for (int added = 0; added <= more; ++added)
    {
      auto these = subdivisions;
      for (auto& s : these)
        s = { s[0] + added, s[1] + added };
      const dsm::PrimalizationResult r = dsm::PrimalizeWithMaps(maps, these, {});
      if (!r.Accepted())
      {
        out.Failure = "at " +
          (added == 0 ? std::string("its subdivisions")
                      : added == 1 ? std::string("one more subdivision") : std::to_string(added) + " more subdivisions") +
          ": " + r.Refusal;
        break;
      }
      dsm::HexMeshReport check = dsm::ValidateHexMesh(r.Mesh.Points, r.Mesh.Hexes);
      dsm::CheckAgainstSurface(check, r.Mesh.Points, r.Mesh.Hexes, domain.Surface, domain.Features);
      if (!check.Valid() || !check.FeaturesKept())
        out.AcceptedButBroken = check.Describe();
      out.Hexes = r.Mesh.Hexes.size();
      out.MinScaledJacobian = r.Report.MinScaledJacobian;
    }
  }
  catch (const std::exception& e)
  {
    out.Failure = e.what();
  }
  out.Valid = out.Failure.empty() && out.AcceptedButBroken.empty();
  out.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}
}

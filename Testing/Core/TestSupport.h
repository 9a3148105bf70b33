// SPDX-License-Identifier: AGPL-3.0-or-later
// Runs the plain-C++ chain (configuration -> domain -> dual structure -> diagnostics -> layout)
// for the unit tests.
#pragma once

#include "dsm/ConfigurationCheck.h"
#include "dsm/Domain.h"
#include "dsm/HexLayout.h"
#include "dsm/HexMeshValidator.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/SurfaceIO.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>

namespace dsmtest
{
inline std::string DataPath(const std::string& name)
{
  return std::string(DSM_DATA_DIR) + "/" + name;
}

struct ChainRun
{
  dsm::SheetConfiguration Configuration;
  dsm::Domain Domain;
  std::vector<dsm::DualSheet> Sheets;
  dsm::SheetValues Values;
  dsm::DualStructure Dual;
  std::vector<dsm::Diagnostic> Diagnostics; // the violations
  std::vector<dsm::Diagnostic> Warnings;
  dsm::HexLayout Layout;
  dsm::HexMeshReport Report;

  bool Has(dsm::DiagnosticType type) const
  {
    return std::any_of(Diagnostics.begin(), Diagnostics.end(), [&](const dsm::Diagnostic& d) { return d.Type == type; });
  }
  const dsm::Diagnostic* First(dsm::DiagnosticType type) const
  {
    for (const auto& d : Diagnostics)
      if (d.Type == type)
        return &d;
    return nullptr;
  }
};

// `json` is a configuration whose surface path is relative to Data/.
inline ChainRun RunConfiguration(const std::string& json)
{
  ChainRun r;
  r.Configuration = dsm::ParseSheetConfiguration(json, DSM_DATA_DIR, "test configuration");
  dsm::DomainOptions options{ r.Configuration.FeatureAngle, r.Configuration.TargetEdgeLength, r.Configuration.FeatureEdits };
  r.Domain = dsm::PrepareDomain(dsm::ReadOFF(r.Configuration.SurfacePath), r.Configuration.SurfacePath, options);
  for (const auto& spec : r.Configuration.Sheets)
    r.Sheets.push_back(dsm::MakeDualSheet(spec, r.Domain.Surface));
  r.Values = dsm::EvaluateSheets(r.Sheets, r.Domain.Tets.Points);
  r.Dual = dsm::ExtractDualStructure(r.Domain.Tets, r.Values);
  const auto diagnostics = dsm::CheckConfiguration(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets), r.Dual,
    r.Domain.Features, r.Configuration.Thresholds);
  r.Diagnostics = dsm::Violations(diagnostics);
  r.Warnings = dsm::Warnings(diagnostics);
  r.Layout = dsm::BuildHexLayout(r.Dual);
  r.Report = dsm::ValidateHexMesh(r.Layout.Points, r.Layout.Hexes);
  std::cout << "tets " << r.Domain.Tets.Tets.size() << ", points " << r.Domain.Tets.Points.size() << ", dual vertices "
            << r.Dual.TriplePoints.size() << "\n"
            << dsm::Describe(r.Diagnostics) << "\n" << dsm::Describe(r.Warnings) << "\nlayout " << r.Report.Describe() << std::endl;
  return r;
}

// A test name from a Data/ file name: "pentagonal-prism.off" -> "pentagonalprism".
inline std::string TestNameOf(std::string file)
{
  file = file.substr(0, file.find('.'));
  file.erase(std::remove(file.begin(), file.end(), '-'), file.end());
  return file;
}

// A configuration file shipped in Data/.
inline ChainRun RunDataConfiguration(const std::string& name)
{
  std::ifstream file(DataPath(name));
  if (!file)
    throw std::runtime_error("cannot open " + DataPath(name));
  return RunConfiguration(std::string(std::istreambuf_iterator<char>(file), {}));
}

// Index of the surface vertex at p in a Data/ surface (for feature-graph edits).
inline int VertexAt(const std::string& surface, const dsm::Vec3& p)
{
  const dsm::SurfaceMesh mesh = dsm::ReadOFF(DataPath(surface));
  for (size_t i = 0; i < mesh.Points.size(); ++i)
    if ((mesh.Points[i] - p).norm() < 1e-9)
      return static_cast<int>(i);
  ADD_FAILURE() << "no vertex at " << p.transpose();
  return -1;
}

inline std::string Plane(double x, double y, double z, double nx, double ny, double nz)
{
  return "{\"type\": \"plane\", \"origin\": [" + std::to_string(x) + "," + std::to_string(y) + "," +
    std::to_string(z) + "], \"normal\": [" + std::to_string(nx) + "," + std::to_string(ny) + "," +
    std::to_string(nz) + "]}";
}

// The three planes through the center of the unit cube: one layout hex.
inline std::string CenterPlanes()
{
  return Plane(0, 0, 0, 1, 0, 0) + "," + Plane(0, 0, 0, 0, 1, 0) + "," + Plane(0, 0, 0, 0, 0, 1);
}

// Two planes per axis at +-0.2 in the unit cube: 8 layout hexes.
inline std::string TwoPlanesPerAxis()
{
  std::string sheets;
  for (int axis = 0; axis < 3; ++axis)
    for (double at : { -0.2, 0.2 })
    {
      double o[3] = { 0, 0, 0 }, n[3] = { 0, 0, 0 };
      o[axis] = at;
      n[axis] = 1;
      sheets += (sheets.empty() ? "" : ",") + Plane(o[0], o[1], o[2], n[0], n[1], n[2]);
    }
  return sheets;
}

// The cylinder O-grid's sheets: a coaxial cylinder of half the radius, x = 0, y = 0 and two
// cross planes: 10 layout hexes.
inline std::string CylinderOGridSheets()
{
  return R"({"type": "cylinder", "center": [0,0,0], "axis": [0,0,1], "radius": 0.25},)" + Plane(0, 0, 0, 1, 0, 0) + "," +
    Plane(0, 0, 0, 0, 1, 0) + "," + Plane(0, 0, -0.2, 0, 0, 1) + "," + Plane(0, 0, 0.2, 0, 0, 1);
}

inline std::string Configuration(const std::string& surface, const std::string& sheets, const std::string& extra = "")
{
  return R"({"format": "dual-sheets", "version": 1, "surface": ")" + surface + "\", " + extra +
    R"( "sheets": [)" + sheets + "]}";
}
}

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
#include <iostream>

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
  std::vector<dsm::Diagnostic> Diagnostics;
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
  r.Diagnostics = dsm::CheckConfiguration(r.Domain.Tets, r.Values, dsm::SheetIds(r.Sheets), r.Dual,
    r.Domain.Features, r.Configuration.Thresholds);
  r.Layout = dsm::BuildHexLayout(r.Dual);
  r.Report = dsm::ValidateHexMesh(r.Layout.Points, r.Layout.Hexes);
  std::cout << "tets " << r.Domain.Tets.Tets.size() << ", points " << r.Domain.Tets.Points.size() << ", dual vertices "
            << r.Dual.TriplePoints.size() << "\n"
            << dsm::Describe(r.Diagnostics) << "\nlayout " << r.Report.Describe() << std::endl;
  return r;
}

inline std::string Configuration(const std::string& surface, const std::string& sheets, const std::string& extra = "")
{
  return R"({"format": "dual-sheets", "version": 1, "surface": ")" + surface + "\", " + extra +
    R"( "sheets": [)" + sheets + "]}";
}
}

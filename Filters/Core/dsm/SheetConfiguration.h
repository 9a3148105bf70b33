// SPDX-License-Identifier: AGPL-3.0-or-later
// The sheet-configuration file: a versioned JSON description of a surface, its domain
// parameters, feature-graph edits, diagnostic thresholds and dual sheets. Documented in
// Data/README.md.
#pragma once

#include <map>

#include "dsm/ConfigurationCheck.h"
#include "dsm/FeatureGraph.h"
#include "dsm/SheetFunctions.h"

#include <optional>

namespace dsm
{
struct SheetSpec
{
  std::string Type; // plane | sphere | cylinder | hrbf | sketch | offset
  int Id = 0;
  std::string Name;
  int FrontSubdivisions = 1;
  int BackSubdivisions = 1;
  Vec3 Origin = Vec3::Zero(), Normal = Vec3::UnitX(), Up = Vec3::UnitY(), Axis = Vec3::UnitZ();
  double Radius = 0, Distance = 0;
  std::vector<HermiteRBF<3>::Constraint> Constraints3;
  std::vector<HermiteRBF<2>::Constraint> Constraints2;
};

struct SheetConfiguration
{
  static constexpr int Version = 1;
  std::string SurfacePath; // absolute, or relative to the working directory
  double FeatureAngle = 30;
  double TargetEdgeLength = 0; // <= 0: automatic
  double TetsAcrossWalls = 0;  // > 0: smaller tets where the material is thin (TetrahedralizeOptions)
  FeatureGraphEdits FeatureEdits;
  ConfigurationThresholds Thresholds;
  std::vector<SheetSpec> Sheets;
  // Named groups of surface patches for the solver formats' boundary sets (MeshExport.h).
  std::map<std::string, std::vector<int>> BoundaryGroups;
};

// Throws InputError naming the key and the sheet (index, ID and name) at fault. The surface
// path is resolved relative to the file.
SheetConfiguration ReadSheetConfiguration(const std::string& path);
SheetConfiguration ParseSheetConfiguration(const std::string& json, const std::string& baseDirectory,
  const std::string& name);
std::string WriteSheetConfiguration(const SheetConfiguration& configuration, const std::string& baseDirectory);
// The configuration as a file at `path` (its surface path relative to the file's folder),
// through a temporary file (dsm::WriteAtomically): a failed save leaves an earlier file as it was.
void SaveSheetConfiguration(const SheetConfiguration& configuration, const std::string& path);
// One sheet as the JSON object of a configuration's "sheets" array, and back (checked as when
// reading a file; `index` names it in errors).
std::string WriteSheetSpec(const SheetSpec& spec);
SheetSpec ParseSheetSpec(const std::string& json, size_t index);

// The offset sheet needs the boundary; the others do not use it.
DualSheet MakeDualSheet(const SheetSpec& spec, const SurfaceMesh& boundary);
// The sheets `specs` describe, evaluated at given points; each is made (MakeDualSheet) on the
// first call, so that a caller that never evaluates (no local refinement) pays nothing.
SheetEvaluator EvaluatorOfSpecs(std::vector<SheetSpec> specs, SurfaceMesh boundary);
}

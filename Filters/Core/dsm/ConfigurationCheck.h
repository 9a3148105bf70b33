// SPDX-License-Identifier: AGPL-3.0-or-later
// The required conditions on a sheet configuration: C1-C4 (paper section 4.1.1) and, with
// sharp features, D1-D4 (section 4.1.2) and our D5 and D6, which the paper's D1-D4 do not rule out. Each violation is reported with its type, a 3D
// location and the IDs of the sheets, feature arcs and nodes involved.
#pragma once

#include "dsm/FeatureGraph.h"
#include "dsm/SheetFunctions.h"
#include "dsm/TopologyExtraction.h"

namespace dsm
{
enum class DiagnosticType
{
  C1, // two sheets intersect at an acute angle
  C2, // four or more sheets intersect at almost the same location
  C3, // a region bounded by sheets has no layout vertex
  C4, // the same three sheets (or two and the boundary) intersect more than once with no sheet between
  D1, // a boundary dual face encloses more than one feature node
  D2, // a boundary dual edge is crossed more than once by feature arcs (two arcs, or one arc twice)
  D3, // an arc runs through a boundary dual face that holds other features
  D4, // a feature arc is crossed by no sheet
  // Ours, not the paper's: an arc crosses two sheets one after the other next to where those
  // two sheets meet the boundary, so it runs along two consecutive sides of one boundary
  // layout quad and that quad's corner on the arc is flat (scaled Jacobian 0 in any mesh).
  D5,
  // Ours: a hex's corner with three faces on a smooth part of the boundary (flat when subdivided).
  D6,
  SheetOutsideVolume, // a sheet that does not cut the volume: no dual face at all
  SheetOnBoundary,    // a warning: a sheet lies on part of the boundary, where it cuts nothing
  // Warnings before the long run (ours): a region between sheets narrower than ThinRegionTets
  // tet edges (its maps and hexes are resolved by too few tets); a feature node nearer a sheet
  // than NodeNearSheetTets tet edges (its boundary dual face is squeezed against the sheet).
  ThinRegion,
  NodeNearSheet
};
const char* ToString(DiagnosticType type);

struct Diagnostic
{
  DiagnosticType Type;
  Vec3 Location = Vec3::Zero();
  std::vector<int> Sheets; // sheet IDs
  std::vector<int> Arcs;   // feature arc IDs
  std::vector<int> Nodes;  // feature node IDs
  std::string Message;     // one line, with the type, the IDs and the location
  // A limit on the mesh's quality, not a violation: the configuration stays valid.
  bool Warning = false;
  // The sheet ID of the probable cause when this violation names it (one sheet in most of them),
  // else -1; such violations come first.
  int Cause = -1;
  // A sheet that would remove this violation, as a "sheets" entry of the configuration (JSON):
  // a plane between the two things the violation says are together (two nodes, two crossings,
  // two meetings of the same sheets, an arc and another feature) or across an arc no sheet
  // crosses; for C1 one of the two sheets that is a plane (the later if both are), turned about
  // their intersection line to meet the other at 90 degrees, in its place (ReplacesSheet); empty
  // where there is none (C2, C1 of two curved sheets, and the warnings).
  std::string SuggestedSheet;
  int ReplacesSheet = -1; // the sheet ID SuggestedSheet takes the place of; -1: it is added
};

struct ConfigurationThresholds
{
  // C1; D5 and D6 on single edges (a corner of 180 degrees minus this is a warning; one no hex
  // can make valid, below the default scaled Jacobian floor, a violation). 0 turns them off.
  double MinimumAngleDegrees = 20;
  double C2Distance = 0;           // <= 0: the mean tet edge length
  // SheetOnBoundary: a boundary triangle whose three corners have a sheet value within this
  // fraction of the sheet's largest |value| in the domain lies on the sheet.
  double OnBoundaryTolerance = 1e-6;
  // ThinRegion and NodeNearSheet, in mean tet edges of the domain; 0 turns each off.
  double ThinRegionTets = 2;
  double NodeNearSheetTets = 1;
  // False where no feature graph is given (a filter's optional input left empty): D1-D6 need
  // one, since without it a cube's corners would look like D6's smooth ones.
  bool FeaturesKnown = true;
  // Not a threshold: how the messages name the sheets, per sheet (in the order of the values);
  // a message then says "sheet 3 'slab'". Empty: by ID only.
  std::vector<std::string> SheetNames;
};

// Violations and warnings. `features` may be empty (a smooth surface: D6 only). Sheet indices in the dual structure map to
// `sheetIds`.
std::vector<Diagnostic> CheckConfiguration(const TetMesh& mesh, const SheetValues& values,
  const std::vector<int>& sheetIds, const DualStructure& dual, const FeatureGraph& features,
  const ConfigurationThresholds& thresholds = {});

// The same, on a dual structure extracted here with what the checks need (the curves, for C1).
std::vector<Diagnostic> CheckConfiguration(const TetMesh& mesh, const SheetValues& values,
  const std::vector<int>& sheetIds, const FeatureGraph& features, const ConfigurationThresholds& thresholds = {});

std::string Describe(const std::vector<Diagnostic>& diagnostics);

// A code in the user's terms: "+-0 = front of 0 'a' / back of 1 / on 2 'c'" (per code position,
// the sheet's ID and, where given, its name).
std::string SpellCode(const ElementCode& code, const std::vector<int>& sheetIds, const std::vector<std::string>& names);

// The violations (the configuration is invalid if there is one) and the warnings.
std::vector<Diagnostic> Violations(const std::vector<Diagnostic>& diagnostics);
std::vector<Diagnostic> Warnings(const std::vector<Diagnostic>& diagnostics);
}

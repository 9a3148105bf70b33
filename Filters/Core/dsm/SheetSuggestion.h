// SPDX-License-Identifier: AGPL-3.0-or-later
// A starting design (ours: the paper leaves suggesting sheets to future work, section 9). From
// the surface alone: a frame from the feature graph (the directions its sharp edges run along),
// one plane across each axis between feature levels, then round after round the suggested
// sheet of a violation (ConfigurationCheck.h), turned onto the frame where it is near it, until
// C1-C4 and D1-D6 hold or no suggestion is left. The user edits the result from there.
#pragma once

#include "dsm/ConfigurationCheck.h"
#include "dsm/Domain.h"
#include "dsm/SheetConfiguration.h"

namespace dsm
{
struct SuggestionOptions
{
  // Checks run at most (each of one candidate design).
  int MaximumRounds = 150;
  // Suggestions checked per round; the best of them is taken (one: the first, greedily).
  int CandidatesPerRound = 3;
  // Where every suggestion of a round leaves more violations, the least bad of them with each
  // of the suggestions it leaves (see Improve).
  bool TwoSteps = true;
  int MaximumSheets = 40;
  // A suggested plane whose normal is within this angle of a frame axis is turned onto the axis
  // (through the same point): sheets along the part's own directions meet at right angles (C1)
  // and cross its straight edges squarely.
  double SnapDegrees = 30;
  // Two feature levels (or rim radii) at least this many mean tet edges apart get a sheet
  // between them; closer ones are left to the checks' suggestions (a layer thinner than about
  // two tets is a ThinRegion warning, and its maps have few tets to fold in).
  double SmallestGapTets = 2;
  // A plane through a rim's axis is moved off the axis to the middle of the nearest gap between
  // feature-node levels (a plane through nodes or on a boundary face cannot be checked clean)
  // as long as it still crosses the rim at this angle or more.
  double AxisPlaneCrossingDegrees = 45;
  ConfigurationThresholds Thresholds;
};

// Three orthonormal directions: the direction most feature-edge length runs along, the one most
// of the rest runs along square to it, and their cross product. Without features (a smooth
// surface) the principal axes of the surface's points.
std::array<Vec3, 3> FeatureFrame(const SurfaceMesh& surface, const FeatureGraph& features);

struct SuggestionResult
{
  std::array<Vec3, 3> Frame;
  std::vector<SheetSpec> Sheets;
  std::vector<Diagnostic> Diagnostics; // of the last check: violations and warnings
  std::vector<std::string> Steps;      // per round, what was added or taken back, and why
  int Rounds = 0;
  bool Valid() const { return !Sheets.empty() && Violations(Diagnostics).empty(); }
};

// The design for `domain` (PrepareDomain); progress per round. The sheets have IDs 0, 1, ...
// and names saying where they are and why they were added.
SuggestionResult SuggestSheets(const Domain& domain, const SuggestionOptions& options = {},
  const ProgressCallback& progress = {});
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-suggest: closed surface -> a starting sheet configuration, with no user input
// (dsm::SuggestSheets). Exit codes: 0 a configuration that passes the checks written, 1 bad
// input, 2 no configuration found that passes them (nothing written, unless --keep-invalid).
#include "CommandLine.h"
#include "DualSheetConversion.h"
#include "dsm/SheetConfiguration.h"
#include "dsm/SheetSuggestion.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

namespace
{
void Usage()
{
  std::cerr << "usage: dsm-suggest SURFACE.off|.stl|.vtp -o CONFIG.json [options]\n"
               "  Proposes dual sheets for the surface: a frame from its sharp edges, a plane across each\n"
               "  axis, then the checks' suggested sheets one by one until C1-C4 and D1-D6 hold.\n"
               "  --feature-angle A    dihedral angle (degrees) that makes an edge sharp (default 30)\n"
               "  --max-rounds N       checks to run, each of one candidate design (default 150)\n"
               "  --candidates K       suggestions checked per round, the best taken (default 3; 1: the first)\n"
               "  --one-step           where every suggestion of a round leaves more violations, no pair of two\n"
               "                       suggestions is tried (default: the least bad with each it leaves)\n"
               "  --max-sheets N       sheets at most (default 40)\n"
               "  --smallest-gap G     feature levels G mean tet edges apart or more get a sheet between them (default 2)\n"
               "  --keep-invalid       write the best configuration found even if it fails the checks\n"
            << dsmcli::DomainLimitUsage
            << "  --quiet              errors and warnings only\n"
               "  --json               one JSON report on stdout at the end (the other lines go to stderr)\n";
}

int Run(int argc, char* argv[])
{
  std::string surfacePath, output, angleText, roundsText, candidatesText, sheetsText, gapText;
  bool keepInvalid = false, oneStep = false;
  dsmcli::DomainLimitTexts limitTexts;
  auto options = limitTexts.Options();
  options["--feature-angle"] = &angleText;
  options["--max-rounds"] = &roundsText;
  options["--candidates"] = &candidatesText;
  options["--max-sheets"] = &sheetsText;
  options["--smallest-gap"] = &gapText;
  if (const int code =
        dsmcli::ParseArguments(argc, argv, surfacePath, output, options, Usage, { { "--keep-invalid", &keepInvalid }, { "--one-step", &oneStep } });
      code >= 0)
    return code;
  dsmcli::DomainLimits limits;
  double angle = 30;
  dsm::SuggestionOptions suggestion;
  suggestion.TwoSteps = !oneStep;
  if (!dsmcli::ParseDomainLimits(limitTexts, limits) || !dsmcli::HasExtension(output, { ".json" }) ||
    (!angleText.empty() && !dsmcli::ParseNumber(angleText, "--feature-angle", angle)) ||
    !dsmcli::ParseInteger(roundsText, "--max-rounds", suggestion.MaximumRounds, 1, 10000) ||
    !dsmcli::ParseInteger(candidatesText, "--candidates", suggestion.CandidatesPerRound, 1, 100) ||
    !dsmcli::ParseInteger(sheetsText, "--max-sheets", suggestion.MaximumSheets, 3, 1000) ||
    !dsmcli::ParseLength(gapText, "--smallest-gap", suggestion.SmallestGapTets))
    return 1;
  if (!(angle > 0 && angle < 180))
  {
    dsmcli::Complain("error: --feature-angle must be between 0 and 180 degrees, not %g\n", angle);
    return 1;
  }
  dsmcli::InstallMessages();
  dsmcli::UseTheCores();
  auto& report = dsmcli::Output().Report;
  report["tool"] = "dsm-suggest";
  report["surface"] = surfacePath;
  try
  {
    dsmcli::Say("domain...\n");
    dsm::DomainOptions domainOptions;
    domainOptions.FeatureAngle = angle;
    domainOptions.TargetEdgeLength = limits.TetEdgeLength;
    domainOptions.TetsAcrossWalls = limits.TetsAcrossWalls;
    domainOptions.MaximumTets = limits.MaximumTets;
    domainOptions.TetGenTimeLimit = limits.TetGenTimeLimit;
    const dsm::Domain domain =
      dsm::PrepareDomain(dsm::vtk::ReadSurfaceFile(surfacePath), surfacePath, domainOptions);
    dsmcli::Say("  %zu points, %zu tets, %zu feature nodes, %zu feature arcs\n", domain.Tets.Points.size(),
      domain.Tets.Tets.size(), domain.Features.Nodes.size(), domain.Features.Arcs.size());
    const dsm::SuggestionResult result = dsm::SuggestSheets(domain, suggestion, [](double f) {
      static int last = -1;
      const int percent = int(100 * f);
      if (percent >= last + 20)
      {
        dsmcli::Say("  suggesting %d%%\n", percent);
        last = percent;
      }
    });
    for (const std::string& step : result.Steps)
      dsmcli::Say("  %s\n", step.c_str());
    const auto violations = dsm::Violations(result.Diagnostics), warnings = dsm::Warnings(result.Diagnostics);
    for (const auto& d : violations)
      dsmcli::Complain("left: %s\n", d.Message.c_str());
    report["rounds"] = result.Rounds;
    report["sheets"] = result.Sheets.size();
    report["violations"] = violations.size();
    report["warnings_left"] = warnings.size();
    report["steps"] = result.Steps;
    dsmcli::Say("%s: %zu sheets after %d checks, %zu violation(s), %zu warning(s)\n",
      result.Valid() ? "VALID sheet configuration" : "INVALID sheet configuration", result.Sheets.size(), result.Rounds,
      violations.size(), warnings.size());
    if (!result.Valid() && !keepInvalid)
      return 2;
    dsm::SheetConfiguration configuration;
    configuration.SurfacePath = std::filesystem::absolute(surfacePath).string();
    configuration.FeatureAngle = angle;
    configuration.TargetEdgeLength = limits.TetEdgeLength;
    configuration.TetsAcrossWalls = limits.TetsAcrossWalls;
    configuration.Sheets = result.Sheets;
    dsm::SaveSheetConfiguration(configuration, output);
    report["written"].push_back(output);
    dsmcli::Say("wrote %s\n", output.c_str());
    return result.Valid() ? 0 : 2;
  }
  catch (const std::exception& e)
  {
    dsmcli::Complain("error: %s\n", dsm::vtk::ErrorMessage(e).c_str());
    return 1;
  }
}
}

int main(int argc, char* argv[])
{
  return dsmcli::Finish(Run(argc, argv));
}

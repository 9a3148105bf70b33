// SPDX-License-Identifier: AGPL-3.0-or-later
// Random configurations (Testing/Core/RandomConfigurations.h) until N of them pass the checks;
// each that passes is meshed at its subdivisions and at one more (with --more K, at each of up to
// K more). Prints one line per case that passes and a table per model: valid / passing the
// checks. A failing case is saved as a configuration file (with --save DIR) for dsm-mesh.
// Asserts nothing; exits 1 if one failed.
// Usage: dsm-benchmark-random N [first-seed] [--save DIR] [--more K]
#include "RandomConfigurations.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s N [first-seed] [--save DIR] [--more K]\n", argv[0]);
    return 2;
  }
  const int wanted = std::atoi(argv[1]);
  uint32_t seed = argc > 2 && argv[2][0] != '-' ? uint32_t(std::strtoul(argv[2], nullptr, 10)) : 0;
  std::string save;
  int more = 1;
  for (int i = 2; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--save")
      save = argv[i + 1];
    else if (std::string(argv[i]) == "--more")
      more = std::max(1, std::atoi(argv[i + 1]));
  struct Row
  {
    int Candidates = 0, Passing = 0, Valid = 0;
    double Seconds = 0;
  };
  std::map<std::string, Row> rows;
  std::map<std::string, int> violated; // condition -> candidates that violate it
  int passing = 0, failed = 0;
  std::printf("seed  model / sheets                                   hexes  min SJ   time [s]  result\n");
  for (; passing < wanted; ++seed)
  {
    const dsmtest::RandomCase c = dsmtest::MakeRandomCase(seed);
    const dsmtest::RandomOutcome o = dsmtest::RunRandomCase(c, more);
    Row& row = rows[c.Model->Surface];
    ++row.Candidates;
    if (!o.PassesChecks)
    {
      for (size_t at = 0; at < o.Violations.size();)
      {
        const size_t end = std::min(o.Violations.find(' ', at), o.Violations.size());
        ++violated[o.Violations.substr(at, end - at)];
        at = end + 1;
      }
      continue;
    }
    ++passing;
    ++row.Passing;
    row.Valid += o.Valid;
    row.Seconds += o.Seconds;
    std::printf("%-5u %-48s %6zu  %6.3f  %7.1f  %s\n", seed, c.Summary.c_str(), o.Hexes, o.MinScaledJacobian, o.Seconds,
      !o.AcceptedButBroken.empty() ? "ACCEPTED BUT NOT VALID"
        : o.Valid                  ? "valid"
                                   : o.Failure.substr(0, o.Failure.find('\n')).c_str());
    std::fflush(stdout);
    if (!o.Valid || !o.AcceptedButBroken.empty())
    {
      ++failed;
      if (!save.empty())
        try
        {
          dsm::SaveSheetConfiguration(c.Configuration, save + "/random-" + std::to_string(seed) + ".json");
        }
        catch (const dsm::InputError& e) // a folder that does not exist: say so, and go on
        {
          std::fprintf(stderr, "not saved: %s\n", e.what());
        }
    }
  }
  std::printf("\n| model | candidates | pass the checks | valid | mean time [s] |\n|---|---:|---:|---:|---:|\n");
  for (const auto& [model, row] : rows)
    std::printf("| %s | %d | %d | %d / %d | %.1f |\n", model.c_str(), row.Candidates, row.Passing, row.Valid,
      row.Passing, row.Passing ? row.Seconds / row.Passing : 0.0);
  std::printf("\nCandidates violating each condition:");
  for (const auto& [condition, count] : violated)
    std::printf(" %s %d", condition.c_str(), count);
  std::printf("\n");
  return failed ? 1 : 0;
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Derivative-free local maximization for the local mesh optimizations (worst hexes, folded
// maps), after Freitag and Plassmann's optimization-based untangling: steps of `step` along
// each axis are taken, through `project` (onto the place the point must stay on), while they
// raise `score`; the step halves when none does. Once the score is positive (nothing
// inverted around the point), a step must gain `positiveGain` (polishing stops early).
#pragma once

namespace dsm
{
template <class Vec, class Score, class Project>
bool CompassSearch(Vec& x, double step, const Score& score, const Project& project, double positiveGain = 0)
{
  double best = score(x);
  bool moved = false;
  for (int halvings = 0, steps = 0; halvings < 12 && steps < 100; ++steps)
  {
    bool improved = false;
    for (int d = 0; d < 2 * int(x.size()); ++d)
    {
      Vec y = x;
      y[d / 2] += d % 2 ? -step : step;
      y = project(y);
      const double s = score(y);
      if (s > best + (best > 0 ? positiveGain : 1e-12))
      {
        best = s;
        x = y;
        improved = moved = true;
      }
    }
    if (!improved)
    {
      step *= 0.5;
      ++halvings;
    }
  }
  return moved;
}
}

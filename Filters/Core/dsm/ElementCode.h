// SPDX-License-Identifier: AGPL-3.0-or-later
// Element codes (paper section 5.1): one character per dual sheet, '+' or '-' for the side of
// the sheet and '0' on the sheet. A vertex code (no zero) names a dual cell, i.e. a primal
// layout vertex; an edge code (one zero) a dual face; a face code (two zeros) a dual edge; a
// cell code (three zeros) a dual vertex, i.e. a primal layout hex.
#pragma once

#include <string>

namespace dsm
{
using ElementCode = std::string;

// A value exactly on a sheet counts as its front: a consistent symbolic perturbation.
inline char SignOf(double value)
{
  return value >= 0 ? '+' : '-';
}

inline int NumberOfZeros(const ElementCode& code)
{
  int n = 0;
  for (char c : code)
    n += c == '0' ? 1 : 0;
  return n;
}
}

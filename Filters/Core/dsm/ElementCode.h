// SPDX-License-Identifier: AGPL-3.0-or-later
// Element codes (paper section 5.1): one character per dual sheet, '+' or '-' for the side of
// the sheet and '0' on the sheet. A vertex code (no zero) names a dual cell, i.e. a primal
// layout vertex; an edge code (one zero) a dual face; a face code (two zeros) a dual edge; a
// cell code (three zeros) a dual vertex, i.e. a primal layout hex.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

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

// An element code per item (each hex's layout cell, each point's layout element), each distinct
// code held once: a lattice of a million hexes has a few hundred (a string is 32 bytes, 0.12 GB
// for the O-grid's hexes and points at 25 per side).
class ElementCodeColumn
{
public:
  void push_back(const ElementCode& code)
  {
    const auto [it, inserted] = Lookup.emplace(code, int(Distinct.size()));
    if (inserted)
      Distinct.push_back(code);
    Index.push_back(it->second);
  }
  const ElementCode& operator[](size_t i) const { return Distinct[size_t(Index[i])]; }
  size_t size() const { return Index.size(); }
  std::vector<ElementCode> Expanded() const
  {
    std::vector<ElementCode> codes;
    codes.reserve(Index.size());
    for (int i : Index)
      codes.push_back(Distinct[size_t(i)]);
    return codes;
  }

private:
  std::vector<ElementCode> Distinct;
  std::vector<int> Index;
  std::unordered_map<ElementCode, int> Lookup;
};
}

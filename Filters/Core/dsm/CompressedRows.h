// SPDX-License-Identifier: AGPL-3.0-or-later
// Lists of integers per item (a hex-mesh vertex's hexes, its neighbours) in one array, as
// compressed rows. On a mesh of a million vertices a vector per vertex costs its header, its
// allocation and what its growth leaves behind, several times its entries: the hex stage's
// vertex places grew the run by 52 MB so on the O-grid at 12 per side (143,521 vertices), by
// 27 MB in rows, and its peak fell from 508 to 490 MB, the mesh the same byte for byte.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace dsm
{
class CompressedRows
{
public:
  // One item's entries, as a range.
  struct Row
  {
    const int* First = nullptr;
    const int* Last = nullptr;
    const int* begin() const { return First; }
    const int* end() const { return Last; }
    size_t size() const { return size_t(Last - First); }
    bool empty() const { return First == Last; }
    int operator[](size_t i) const { return First[i]; }
  };

  CompressedRows() = default;

  // `forEachPair(emit)` calls emit(item, entry) for every pair, the same pairs each time: it is
  // called twice, to count and to fill, so that no list of pairs is held. A row keeps its
  // entries in the order they were emitted, or, with `sortedUnique`, sorted without repeats.
  template <class ForEachPair>
  CompressedRows(size_t items, const ForEachPair& forEachPair, bool sortedUnique)
    : Offsets(items + 1, 0)
  {
    forEachPair([this](int item, int) { ++Offsets[size_t(item) + 1]; });
    for (size_t i = 0; i < items; ++i)
      Offsets[i + 1] += Offsets[i];
    Entries.resize(Offsets[items]);
    std::vector<size_t> next(Offsets.begin(), Offsets.end() - 1);
    forEachPair([this, &next](int item, int entry) { Entries[next[size_t(item)]++] = entry; });
    if (!sortedUnique)
      return;
    size_t kept = 0;
    for (size_t i = 0; i < items; ++i)
    {
      const auto first = Entries.begin() + std::ptrdiff_t(Offsets[i]), last = Entries.begin() + std::ptrdiff_t(Offsets[i + 1]);
      std::sort(first, last);
      const auto end = std::unique(first, last);
      Offsets[i] = kept;
      kept = size_t(std::copy(first, end, Entries.begin() + std::ptrdiff_t(kept)) - Entries.begin());
    }
    Offsets[items] = kept;
    Entries.resize(kept);
    Entries.shrink_to_fit();
  }

  Row operator[](size_t item) const { return { Entries.data() + Offsets[item], Entries.data() + Offsets[item + 1] }; }
  size_t size() const { return Offsets.empty() ? 0 : Offsets.size() - 1; }

private:
  std::vector<size_t> Offsets;
  std::vector<int> Entries;
};
}

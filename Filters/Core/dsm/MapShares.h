// SPDX-License-Identifier: AGPL-3.0-or-later
// The bytes in which processes share their maps (Primalization.h, MapSharing): the 2D maps of
// dual faces (DualFaceParameterization.h) and the 3D maps of dual cells (HarmonicPrimalization.h).
// Each share starts with the fingerprint of the refined mesh it was solved on.
#pragma once

#include "dsm/ConformingRefinement.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace dsm
{
namespace share
{
// What a share of maps was solved on: the refined points and tets, hashed (FNV-1a).
inline uint64_t Fingerprint(const RefinedMesh& refined)
{
  uint64_t hash = 1469598103934665603ull;
  const auto add = [&hash](const void* data, size_t bytes) {
    for (size_t i = 0; i < bytes; ++i)
      hash = (hash ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ull;
  };
  add(refined.Tets.Points.data(), refined.Tets.Points.size() * sizeof(Vec3));
  add(refined.Tets.Tets.data(), refined.Tets.Tets.size() * sizeof(std::array<int, 4>));
  return hash;
}

// Counting first (Counting: only Size grows), then writing into bytes reserved at that size: a
// share is about 100 MB on fandisk, and growing it as it is written took a second.
struct ByteWriter
{
  bool Counting = false;
  size_t Size = 0;
  std::string Bytes;
  void Append(const void* data, size_t bytes)
  {
    Size += bytes;
    if (!Counting && bytes > 0)
      Bytes.append(static_cast<const char*>(data), bytes);
  }
  template <class T>
  void Put(const T& value)
  {
    Append(&value, sizeof(T));
  }
  template <class T>
  void PutVector(const std::vector<T>& values)
  {
    Put(uint64_t(values.size()));
    Append(values.data(), values.size() * sizeof(T));
  }
  void PutLists(const std::vector<std::vector<int>>& lists)
  {
    Put(uint64_t(lists.size()));
    for (const auto& list : lists)
      PutVector(list);
  }
  void PutText(const std::string& text) { PutVector(std::vector<char>(text.begin(), text.end())); }
  template <class T>
  void Field(const T& value)
  {
    Put(value);
  }
  template <class T>
  void Field(const std::vector<T>& values)
  {
    PutVector(values);
  }
  void Field(const std::vector<std::vector<int>>& lists) { PutLists(lists); }
  void Field(const std::string& text) { PutText(text); }
};

struct ByteReader
{
  const std::string& Bytes;
  const char* What; // what the bytes hold, for the error
  size_t At = 0;
  void Need(size_t n) const
  {
    if (At + n > Bytes.size())
      throw InputError(std::string("a share of ") + What + " is cut short");
  }
  template <class T>
  T Get()
  {
    Need(sizeof(T));
    T value;
    std::memcpy(&value, Bytes.data() + At, sizeof(T));
    At += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> GetVector()
  {
    const uint64_t n = Get<uint64_t>();
    Need(n); // before n * sizeof(T) could overflow
    Need(n * sizeof(T));
    std::vector<T> values(n);
    if (n > 0) // an empty vector's data() may be null
      std::memcpy(values.data(), Bytes.data() + At, n * sizeof(T));
    At += n * sizeof(T);
    return values;
  }
  std::vector<std::vector<int>> GetLists()
  {
    const uint64_t n = Get<uint64_t>();
    Need(n); // each list takes at least a byte
    std::vector<std::vector<int>> lists(n);
    for (auto& list : lists)
      list = GetVector<int>();
    return lists;
  }
  std::string GetText()
  {
    const std::vector<char> chars = GetVector<char>();
    return std::string(chars.begin(), chars.end());
  }
  template <class T>
  void Field(T& value)
  {
    value = Get<T>();
  }
  template <class T>
  void Field(std::vector<T>& values)
  {
    values = GetVector<T>();
  }
  void Field(std::vector<std::vector<int>>& lists) { lists = GetLists(); }
  void Field(std::string& text) { text = GetText(); }
};

// `write(ByteWriter&)` run twice: counting, then into bytes reserved at that size.
template <class Write>
std::string WrittenBytes(const Write& write)
{
  ByteWriter counter;
  counter.Counting = true;
  write(counter);
  ByteWriter out;
  out.Bytes.reserve(counter.Size);
  write(out);
  return std::move(out.Bytes);
}
}
}

// SPDX-License-Identifier: AGPL-3.0-or-later
// Runs a computation that may crash (TetGen on a hard input) in a forked child process, so that
// a crash becomes an InputError instead of taking ParaView down.
#pragma once

#include "dsm/Types.h"

#include <string>
#include <vector>

namespace dsm
{
// A child that died by a signal: the caller may retry with other input.
class ProcessCrashed : public InputError
{
public:
  using InputError::InputError;
};

// `work` fills a byte buffer (its result); InputError thrown inside is rethrown here with its
// message, and a child that dies by a signal is reported as ProcessCrashed, "<what> crashed
// (signal N)".
std::vector<char> RunIsolated(const std::string& what, const std::function<std::vector<char>()>& work);

// Flat serialization of numeric arrays for RunIsolated's buffer.
class ByteWriter
{
public:
  template <class T>
  void Put(const std::vector<T>& values)
  {
    const size_t n = values.size();
    Append(&n, sizeof n);
    Append(values.data(), n * sizeof(T));
  }
  std::vector<char> Take() { return std::move(Bytes); }

private:
  void Append(const void* data, size_t size);
  std::vector<char> Bytes;
};

class ByteReader
{
public:
  explicit ByteReader(const std::vector<char>& bytes)
    : Bytes(bytes)
  {
  }
  template <class T>
  std::vector<T> Get()
  {
    size_t n = 0;
    Read(&n, sizeof n);
    std::vector<T> values(n);
    Read(values.data(), n * sizeof(T));
    return values;
  }

private:
  void Read(void* data, size_t size);
  const std::vector<char>& Bytes;
  size_t Offset = 0;
};
}

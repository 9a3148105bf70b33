// SPDX-License-Identifier: AGPL-3.0-or-later
// Runs a computation that may crash, hang or exhaust memory (TetGen on a hard input) in its own
// small program: a crash becomes an InputError instead of taking ParaView down, the program is
// started by posix_spawn (nothing of this process, its threads or its heap is shared), it ends
// when this process does, and the caller can give it a time limit.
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

// A child stopped at its time limit.
class ProcessTimedOut : public InputError
{
public:
  using InputError::InputError;
};

// Runs `program` with `request` on its standard input and returns the result it sends (see
// ChildMain). InputError thrown in the child is rethrown here with its message; a child that
// dies by a signal is ProcessCrashed, "<what> crashed (signal N): <the last line it wrote to its
// standard error>" (which goes nowhere else); past `timeLimitSeconds` (> 0) it is killed and
// ProcessTimedOut says so. `whileWaiting` (if any) is called about every 0.1 s until the result
// is in; what it throws (Aborted) kills the child and is thrown again here.
std::vector<char> RunProgram(const std::string& program, const std::vector<char>& request, const std::string& what,
  double timeLimitSeconds = 0, const std::function<void()>& whileWaiting = {});

// The main of such a program: reads the request, watches its standard input so that it exits
// when the parent does (the parent keeps it open until the result is in), runs `work` and sends
// its result, or the message of what it threw.
int ChildMain(const std::function<std::vector<char>(const std::vector<char>&)>& work);

// Flat serialization of numeric arrays for requests and results.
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
    if (n > (Bytes.size() - Offset) / sizeof(T))
      throw InputError("isolated computation: truncated data");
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

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Types.h"

#include <algorithm>
#include <exception>
#include <mutex>

namespace dsm
{
namespace
{
ParallelForFunction& Installed()
{
  static ParallelForFunction function;
  return function;
}
}

void SetParallelFor(ParallelForFunction function)
{
  Installed() = std::move(function);
}

void ParallelFor(long long begin, long long end, const std::function<void(long long, long long)>& body)
{
  if (begin >= end)
  {
    return;
  }
  if (!Installed())
  {
    body(begin, end);
    return;
  }
  // An exception must not leave a chunk: on a worker thread it would reach std::terminate. The
  // first one is kept and thrown again once every chunk is done.
  std::mutex guard;
  std::exception_ptr first;
  Installed()(begin, end, [&](long long b, long long e) {
    try
    {
      body(b, e);
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(guard);
      if (!first)
        first = std::current_exception();
    }
  });
  if (first)
    std::rethrow_exception(first);
}

void ParallelForWithProgress(long long begin, long long end, const std::function<void(long long, long long)>& body,
  const ProgressCallback& progress, int steps)
{
  if (!progress)
  {
    ParallelFor(begin, end, body);
    return;
  }
  const long long count = end - begin;
  steps = int(std::max<long long>(1, std::min<long long>(steps, count)));
  for (int s = 0; s < steps; ++s)
  {
    ParallelFor(begin + count * s / steps, begin + count * (s + 1) / steps, body);
    progress(double(s + 1) / steps);
  }
}
}

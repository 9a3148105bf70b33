// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Types.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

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
  // One loop (slices with barriers between them cost fandisk's 2D maps 0.3-0.7 s): the items
  // done are counted on every thread, and the caller's thread reports each step where it takes
  // part in the loop (a sequential backend; VTK 9.2's STDThread pool runs the loop on its own
  // threads, and then only the end is reported). What the report throws (Aborted) stops the
  // items not yet begun.
  const long long count = end - begin;
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<long long> done{ 0 };
  std::atomic<bool> stop{ false };
  std::exception_ptr stopped; // set on the caller's thread only
  long long reported = 0;     // steps reported, on the caller's thread only
  ParallelFor(begin, end, [&](long long first, long long last) {
    for (long long i = first; i < last && !stop; ++i)
    {
      body(i, i + 1);
      const long long step = (++done) * steps / std::max<long long>(1, count);
      if (std::this_thread::get_id() != caller || step <= reported)
        continue;
      reported = step;
      try
      {
        progress(double(done) / double(count));
      }
      catch (...)
      {
        stopped = std::current_exception();
        stop = true;
      }
    }
  });
  if (stopped)
    std::rethrow_exception(stopped);
  if (reported < steps)
    progress(1.0); // the last items were done on other threads
}
}

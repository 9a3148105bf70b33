// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Types.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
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

namespace
{
// Without an installed backend the loop runs here, in order: each step is reported as it is
// done, and an abort stops the next item.
void SerialWithProgress(long long begin, long long end, const std::function<void(long long, long long)>& body,
  const ProgressCallback& progress, int steps)
{
  const long long count = end - begin;
  long long reported = 0;
  for (long long i = begin; i < end; ++i)
  {
    body(i, i + 1);
    const long long step = (i - begin + 1) * steps / count;
    if (step > reported)
    {
      reported = step;
      progress(double(i - begin + 1) / double(count));
    }
  }
  if (reported < steps)
    progress(1.0);
}
}

void ParallelForWithProgress(long long begin, long long end, const std::function<void(long long, long long)>& body,
  const ProgressCallback& progress, int steps)
{
  if (!progress || begin >= end)
  {
    ParallelFor(begin, end, body);
    if (progress)
      progress(1.0);
    return;
  }
  if (!Installed())
  {
    SerialWithProgress(begin, end, body, progress, steps);
    return;
  }
  // One loop (slices with barriers between them cost fandisk's 2D maps 0.3-0.7 s) on a thread
  // of its own, which hands it to the backend; the caller's thread waits for each step and
  // reports it. A pool (VTK's STDThread) runs the loop on its own threads, so a caller taking
  // part in it could report only the end. What a report throws (Aborted) stops the items not
  // yet begun, and comes out here once the loop has ended.
  const long long count = end - begin;
  std::atomic<long long> done{ 0 };
  std::atomic<bool> stop{ false };
  std::mutex guard;
  std::condition_variable stepped;
  bool finished = false;
  std::exception_ptr failure, stopped;
  std::thread loop([&] {
    try
    {
      ParallelFor(begin, end, [&](long long first, long long last) {
        for (long long i = first; i < last && !stop; ++i)
        {
          body(i, i + 1);
          const long long now = ++done;
          if (now * steps / count > (now - 1) * steps / count)
            stepped.notify_one();
        }
      });
    }
    catch (...)
    {
      failure = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(guard);
      finished = true;
    }
    stepped.notify_one();
  });
  long long reported = 0;
  for (bool last = false; !last;)
  {
    {
      // The timeout covers a notification sent between the check and the wait.
      std::unique_lock<std::mutex> lock(guard);
      stepped.wait_for(lock, std::chrono::milliseconds(50),
        [&] { return finished || done * steps / count > reported; });
      last = finished;
    }
    const long long now = done, step = now * steps / count;
    if (step <= reported || stopped)
      continue;
    reported = step;
    try
    {
      progress(double(now) / double(count));
    }
    catch (...)
    {
      stopped = std::current_exception();
      stop = true;
    }
  }
  loop.join();
  if (stopped)
    std::rethrow_exception(stopped);
  if (failure)
    std::rethrow_exception(failure);
  if (reported < steps)
    progress(1.0);
}
}

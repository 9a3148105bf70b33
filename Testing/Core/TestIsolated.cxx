// SPDX-License-Identifier: AGPL-3.0-or-later
// A crash in an isolated computation (TetGen) is an error, not a dead process; an exception in
// a parallel chunk comes out of ParallelFor.
#include "TestSupport.h"

#include "dsm/Isolated.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

namespace
{
// Runs the test child (IsolatedTestChild.cxx) with `mode` and `payload`.
std::vector<char> RunChild(char mode, const std::vector<char>& payload = {}, double timeLimit = 0)
{
  std::vector<char> request{ mode };
  request.insert(request.end(), payload.begin(), payload.end());
  return dsm::RunProgram(DSM_ISOLATED_TEST_CHILD, request, "the test child", timeLimit);
}
}

TEST(Isolated, ReturnsTheResult)
{
  dsm::ByteWriter w;
  w.Put(std::vector<int>{ 1, 2, 3 });
  w.Put(std::vector<double>{ 0.5 });
  w.Put(std::vector<double>(300000, 2.0)); // larger than a socket buffer both ways
  const auto bytes = RunChild('e', w.Take());
  dsm::ByteReader r(bytes);
  EXPECT_EQ(r.Get<int>(), (std::vector<int>{ 1, 2, 3 }));
  EXPECT_EQ(r.Get<double>(), (std::vector<double>{ 0.5 }));
  EXPECT_EQ(r.Get<double>(), std::vector<double>(300000, 2.0));
}

TEST(Isolated, CrashBecomesAnError)
{
  try
  {
    RunChild('c');
    ADD_FAILURE() << "no error";
  }
  catch (const dsm::ProcessCrashed& e)
  {
    // SIGSEGV (11); under AddressSanitizer its handler aborts instead (6).
    const std::string what = e.what();
    EXPECT_TRUE(what.find("the test child crashed (signal 11)") != std::string::npos ||
      what.find("the test child crashed (signal 6)") != std::string::npos)
      << what;
  }
}

TEST(Isolated, WhatACrashingChildPrintsIsInTheErrorNotOnTheTerminal)
{
  // A crashed TetGen attempt that a retry answers used to leave its assertion on the terminal.
  testing::internal::CaptureStderr();
  std::string what;
  try
  {
    RunChild('a');
  }
  catch (const dsm::ProcessCrashed& e)
  {
    what = e.what();
  }
  const std::string terminal = testing::internal::GetCapturedStderr();
  EXPECT_NE(what.find("the test child crashed (signal 6): tetgen.cxx:16432: fillcavity: Assertion"), std::string::npos)
    << what;
  EXPECT_EQ(terminal.find("Assertion"), std::string::npos) << terminal;
}

TEST(Isolated, ErrorsKeepTheirMessage)
{
  try
  {
    RunChild('t');
    ADD_FAILURE() << "no error";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_STREQ(e.what(), "facet 12 is degenerate");
  }
}

TEST(Isolated, AChildPastItsTimeLimitIsStopped)
{
  const auto start = std::chrono::steady_clock::now();
  try
  {
    RunChild('h', {}, 0.5);
    ADD_FAILURE() << "no error";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("took longer than its time limit of 0.5 s"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(Isolated, AnAbortWhileWaitingKillsTheChildAndComesOut)
{
  // The hanging child, aborted at the third call of `whileWaiting` (about 0.2 s in).
  int calls = 0;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(dsm::RunProgram(DSM_ISOLATED_TEST_CHILD, { 'h' }, "the test child", 0,
                 [&] {
                   if (++calls == 3)
                     throw dsm::Aborted();
                 }),
    dsm::Aborted);
  EXPECT_EQ(calls, 3);
  // RunProgram has reaped it (a child still running would have kept it waiting).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // `whileWaiting` with a result that comes: called, and the result is the child's.
  calls = 0;
  EXPECT_EQ(dsm::RunProgram(DSM_ISOLATED_TEST_CHILD, { 'e', 'x' }, "the test child", 0, [&] { ++calls; }),
    std::vector<char>{ 'x' });
  EXPECT_GE(calls, 1);
}

TEST(Isolated, AMissingProgramIsAnError)
{
  EXPECT_THROW(dsm::RunProgram("/nonexistent/dsm-tetgen", {}, "TetGen"), dsm::InputError);
}

TEST(Isolated, TheTruncatedDataOfARequestIsAnErrorNotAHugeAllocation)
{
  dsm::ByteWriter w;
  w.Put(std::vector<double>{ 1, 2 });
  std::vector<char> bytes = w.Take();
  bytes.resize(bytes.size() - 4);
  dsm::ByteReader r(bytes);
  EXPECT_THROW(r.Get<double>(), dsm::InputError);
  std::vector<char> claim(sizeof(size_t), char(0xff)); // a count of 2^64 - 1
  dsm::ByteReader huge(claim);
  EXPECT_THROW(huge.Get<double>(), dsm::InputError);
}

namespace
{
// A backend that runs each half of a loop on a thread of its own, as vtkSMPTools' pool does.
void UseTwoThreads()
{
  dsm::SetParallelFor([](long long begin, long long end, const std::function<void(long long, long long)>& body) {
    const long long middle = begin + (end - begin) / 2;
    std::thread first([&] { body(begin, middle); });
    std::thread second([&] { body(middle, end); });
    first.join();
    second.join();
  });
}
}

TEST(Parallel, AnExceptionInAChunkComesOutOfParallelForOnItsThread)
{
  // An exception left in a chunk would reach std::terminate on its thread.
  UseTwoThreads();
  std::vector<int> values(10, 0);
  EXPECT_THROW(dsm::ParallelFor(0, 10,
                 [&](long long b, long long e) {
                   for (long long i = b; i < e; ++i)
                     values.at(size_t(i) * 2) = 1; // out_of_range from i = 5 on
                 }),
    std::out_of_range);
  EXPECT_NO_THROW(dsm::ParallelFor(0, 10, [&](long long b, long long e) {
    for (long long i = b; i < e; ++i)
      values.at(size_t(i)) = 2;
  }));
  EXPECT_EQ(values, std::vector<int>(10, 2));
  dsm::SetParallelFor({});
}

TEST(Parallel, ParallelForWithProgressReportsEachStepAndStopsAtAnAbort)
{
  std::vector<int> done(100, 0);
  std::vector<double> seen;
  dsm::ParallelForWithProgress(
    0, 100,
    [&](long long b, long long e) {
      for (long long i = b; i < e; ++i)
        ++done[size_t(i)];
    },
    [&](double p) { seen.push_back(p); }, 10);
  EXPECT_EQ(done, std::vector<int>(100, 1));
  ASSERT_EQ(seen.size(), 10u);
  EXPECT_DOUBLE_EQ(seen.front(), 0.1);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  // An abort at the third report: the items after it do not run.
  std::fill(done.begin(), done.end(), 0);
  int reports = 0;
  EXPECT_THROW(dsm::ParallelForWithProgress(
                 0, 100,
                 [&](long long b, long long e) {
                   for (long long i = b; i < e; ++i)
                     ++done[size_t(i)];
                 },
                 [&](double) {
                   if (++reports == 3)
                     throw dsm::Aborted();
                 },
                 10),
    dsm::Aborted);
  EXPECT_EQ(std::count(done.begin(), done.end(), 1), 30);
}

// A backend that runs the loop on threads of its own (as VTK's STDThread pool does, where the
// caller takes no part): the steps are still reported as they are done, on the caller's thread
// only, ending at 1; an abort at the first report stops the items not yet begun, and an
// exception of an item comes out too.
TEST(Parallel, ProgressComesOnTheCallersThreadWhereAPoolRunsTheLoop)
{
  UseTwoThreads();
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> done{ 0 };
  const auto slowItems = [&](long long b, long long e) {
    for (long long i = b; i < e; ++i)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      ++done;
    }
  };
  std::vector<double> seen;
  bool elsewhere = false;
  dsm::ParallelForWithProgress(0, 200, slowItems,
    [&](double p) {
      elsewhere = elsewhere || std::this_thread::get_id() != caller;
      seen.push_back(p);
    },
    10);
  EXPECT_EQ(done, 200);
  EXPECT_FALSE(elsewhere);
  ASSERT_GE(seen.size(), 5u); // steps done close together are reported once
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_LT(seen.front(), 0.5);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);

  done = 0;
  EXPECT_THROW(dsm::ParallelForWithProgress(0, 200, slowItems, [](double) { throw dsm::Aborted(); }, 10), dsm::Aborted);
  EXPECT_LT(done, 150); // the first report comes at 20; the margin is for a loaded machine

  EXPECT_THROW(dsm::ParallelForWithProgress(
                 0, 10,
                 [](long long b, long long) {
                   if (b == 7)
                     throw std::out_of_range("item 7");
                 },
                 [](double) {}, 10),
    std::out_of_range);
  dsm::SetParallelFor({});
}


// SPDX-License-Identifier: AGPL-3.0-or-later
// A crash in an isolated computation (TetGen) is an error, not a dead process; an exception in
// a parallel chunk comes out of ParallelFor.
#include "TestSupport.h"

#include "dsm/Isolated.h"

#include <csignal>
#include <stdexcept>
#include <thread>

TEST(Isolated, ReturnsTheResult)
{
  const auto bytes = dsm::RunIsolated("copy", [] {
    dsm::ByteWriter w;
    w.Put(std::vector<int>{ 1, 2, 3 });
    w.Put(std::vector<double>{ 0.5 });
    return w.Take();
  });
  dsm::ByteReader r(bytes);
  EXPECT_EQ(r.Get<int>(), (std::vector<int>{ 1, 2, 3 }));
  EXPECT_EQ(r.Get<double>(), (std::vector<double>{ 0.5 }));
}

TEST(Isolated, CrashBecomesAnError)
{
  try
  {
    dsm::RunIsolated("a crashing job", []() -> std::vector<char> {
      std::raise(SIGSEGV);
      return {};
    });
    ADD_FAILURE() << "no error";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("a crashing job crashed (signal 11)"), std::string::npos) << e.what();
  }
}

TEST(Isolated, ErrorsKeepTheirMessage)
{
  try
  {
    dsm::RunIsolated("job", []() -> std::vector<char> { throw dsm::InputError("facet 12 is degenerate"); });
    ADD_FAILURE() << "no error";
  }
  catch (const dsm::InputError& e)
  {
    EXPECT_STREQ(e.what(), "facet 12 is degenerate");
  }
}

TEST(Parallel, AnExceptionInAChunkComesOutOfParallelForOnItsThread)
{
  // A backend that runs each half on a thread of its own, as vtkSMPTools does: an exception
  // left in a chunk would reach std::terminate there.
  dsm::SetParallelFor([](long long begin, long long end, const std::function<void(long long, long long)>& body) {
    const long long middle = begin + (end - begin) / 2;
    std::thread first([&] { body(begin, middle); });
    std::thread second([&] { body(middle, end); });
    first.join();
    second.join();
  });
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

// SPDX-License-Identifier: AGPL-3.0-or-later
// A crash in an isolated computation (TetGen) is an error, not a dead process.
#include "TestSupport.h"

#include "dsm/Isolated.h"

#include <csignal>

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

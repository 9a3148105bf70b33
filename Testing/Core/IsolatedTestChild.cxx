// SPDX-License-Identifier: AGPL-3.0-or-later
// A program for the Isolated tests (dsm/Isolated.h): the request's first byte says what to do
// (echo the rest, crash, throw, run for ever), the way dsm-tetgen may.
#include "dsm/Isolated.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <csignal>
#include <thread>

int main()
{
  return dsm::ChildMain([](const std::vector<char>& request) -> std::vector<char> {
    switch (request.empty() ? 'e' : request[0])
    {
      case 'c':
        std::raise(SIGSEGV);
        return {};
      case 'a': // as TetGen's assertions do
        std::fprintf(stderr, "tetgen.cxx:16432: fillcavity: Assertion `searchtet.tet != midface->tet' failed.\n");
        std::abort();
      case 't':
        throw dsm::InputError("facet 12 is degenerate");
      case 'h':
        for (;;)
          std::this_thread::sleep_for(std::chrono::seconds(1));
      default:
        return std::vector<char>(request.begin() + (request.empty() ? 0 : 1), request.end());
    }
  });
}

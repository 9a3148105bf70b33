// SPDX-License-Identifier: AGPL-3.0-or-later
#include "dsm/Types.h"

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
  if (Installed())
  {
    Installed()(begin, end, body);
  }
  else
  {
    body(begin, end);
  }
}
}

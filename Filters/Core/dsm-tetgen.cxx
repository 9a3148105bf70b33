// SPDX-License-Identifier: AGPL-3.0-or-later
// dsm-tetgen: TetGen in a program of its own, started by dsm::RunTetGen (dsm/TetGen.h). It reads
// one request on its standard input, sends the result on its standard output, and exits when its
// parent does.
#include "dsm/Isolated.h"
#include "dsm/TetGen.h"

int main()
{
  return dsm::ChildMain(dsm::RunTetGenHere);
}

# SPDX-License-Identifier: AGPL-3.0-or-later
"""Abort and progress of Harmonic Primalize (and the domain's reader) in pvpython: an abort set at
a progress event stops the run at the next checkpoint with an empty output and no error, an abort
while TetGen refines kills its child, and the next update computes the mesh as if nothing
happened. Progress rises in steps to 1.0, which it reads only at the end."""
import os
import subprocess
import time

from paraview.simple import *
import dsmtest
from dsmtest import check, data, fetch, validate, watch

dsmtest.load_plugin(globals())


def tetgen_children():
    """The dsm-tetgen processes that are children of this one."""
    listing = subprocess.run(["ps", "-o", "pid=,ppid=,comm=", "-A"], capture_output=True, text=True).stdout
    mine = str(os.getpid())
    return [line for line in listing.splitlines() if line.split()[1:2] == [mine] and "dsm-tetgen" in line]


class AbortAt:
    """A ProgressEvent observer that sets the algorithm's abort at the first progress >= `at` and
    notes when; it records every progress value."""

    def __init__(self, algorithm, at, only_while=None):
        self.algorithm, self.at, self.only_while = algorithm, at, only_while
        self.seen, self.when, self.children = [], None, None
        self.tag = algorithm.AddObserver("ProgressEvent", self)

    def __call__(self, caller, event):
        p = caller.GetProgress()
        self.seen.append(p)
        if self.when is None and p >= self.at and (self.only_while is None or self.only_while()):
            self.children = tetgen_children()
            self.when = time.monotonic()
            caller.SetAbortExecute(1)

    def remove(self):
        self.algorithm.RemoveObserver(self.tag)


reader = DualSheetConfigurationReader(FileName=data("fandisk.json"))
reader.UpdatePipeline()
mesh = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1), SubdivisionOverride=2)
algorithm = mesh.GetClientSideObject()
messages = watch(mesh)

# 1. At the first progress event (the executive's 0.0 before RequestData).
first = AbortAt(algorithm, 0.0)
start = time.monotonic()
mesh.UpdatePipeline()
seconds = time.monotonic() - start
first.remove()
grid = fetch(mesh)
check(first.when is not None and grid.GetNumberOfCells() == 0 and grid.GetNumberOfPoints() == 0,
      "aborted at the first progress event: an empty output (%d hexes)" % grid.GetNumberOfCells())
check(seconds < 1.0, "and back within 1 s (%.3f s)" % seconds)
check(not messages, "no error or warning for an abort (%s)" % messages)

# 2. While TetGen refines along the sheets (its child is running): the child is killed.
mesh.SubdivisionOverride = 3  # a new request, so that the filter runs again
during = AbortAt(algorithm, 0.05, only_while=lambda: bool(tetgen_children()))
start = time.monotonic()
mesh.UpdatePipeline()
total = time.monotonic() - start
during.remove()
after = time.monotonic() - during.when if during.when else float("nan")
grid = fetch(mesh)
check(during.when is not None and during.children, "the abort came while dsm-tetgen ran (%s)" % during.children)
check(grid.GetNumberOfCells() == 0, "aborted during the refinement: an empty output")
check(after < 1.0, "the run ended within 1 s of the abort (%.3f s; %.1f s in all)" % (after, total))
time.sleep(0.2)
check(not tetgen_children(), "no dsm-tetgen child is left (%s)" % tetgen_children())

# 2b. While the 3D maps run on the thread pool (pvpython starts on VTK's sequential backend, the
# filter's update on STDThread, whose threads run the loop): their progress still comes, on
# this thread, and an abort there stops the cells not yet begun.
mesh.SubdivisionOverride = 4
maps = AbortAt(algorithm, 0.7)
start = time.monotonic()
mesh.UpdatePipeline()
maps.remove()
after = time.monotonic() - maps.when if maps.when else float("nan")
grid = fetch(mesh)
during_maps = sorted(set(p for p in maps.seen if 0.3 < p < 0.7))
check(maps.when is not None and grid.GetNumberOfCells() == 0 and after < 1.0,
      "aborted in the 3D maps: an empty output, within 1 s of the abort (%.3f s)" % after)
check(len(during_maps) >= 5, "the maps report their progress in steps (%d values between 0.3 and 0.7: %s)"
      % (len(during_maps), ["%.3f" % p for p in during_maps]))

# 3. The next update is a whole run, its progress rising to 1.0 only at the end.
mesh.SubdivisionOverride = 2
progress = AbortAt(algorithm, 2.0)  # never aborts: records only
mesh.UpdatePipeline()
progress.remove()
grid = fetch(mesh)
seen = progress.seen
check(grid.GetNumberOfCells() == 2496, "after the aborts, the mesh of a run that was never aborted (%d hexes)"
      % grid.GetNumberOfCells())
check(validate(mesh)[0], "and it is valid")
check(all(b >= a for a, b in zip(seen, seen[1:])), "progress never goes back")
ones = seen.index(1.0) if 1.0 in seen else len(seen)
check(seen and seen[-1] == 1.0 and all(p == 1.0 for p in seen[ones:]) and seen[ones - 1] >= 0.95,
      "progress reads 1.0 only at the end, after validation began at 0.95 (%s)" % seen[max(0, ones - 3):])
# Between stages and slices of the 2D and 3D maps and the final adjustment's rounds.
check(len(set(round(p, 3) for p in seen)) >= 30, "progress in steps, not jumps (%d distinct values)"
      % len(set(round(p, 3) for p in seen)))
largest = max(b - a for a, b in zip(seen, seen[1:]))
check(largest <= 0.35, "no jump larger than 0.35 (largest %.2f)" % largest)

# 4. The domain's own TetGen run (the configuration reader) aborts the same way.
reader.TargetEdgeLength = 0.035
reading = AbortAt(reader.GetClientSideObject(), 0.0, only_while=lambda: bool(tetgen_children()))
start = time.monotonic()
reader.UpdatePipeline()
reading.remove()
check(reading.when is not None and fetch(reader).GetNumberOfPoints() == 0,
      "the reader aborted while TetGen tetrahedralized the surface: an empty domain")
check(time.monotonic() - reading.when < 1.0 if reading.when else False, "within 1 s of the abort")
time.sleep(0.2)
check(not tetgen_children(), "and no dsm-tetgen child is left")

dsmtest.finish()

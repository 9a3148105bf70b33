# SPDX-License-Identifier: AGPL-3.0-or-later
"""pvbatch BenchmarkParallelMaps.py PLUGIN CONFIG [SUBDIVISIONS]: one Harmonic Primalize run, timed,
and one table row: ranks, the whole update, the refinement, 2D and 3D map stages (the first rank's
Timings), and how the 2D and 3D maps were shared. scripts/benchmark runs it serially and under
mpiexec -n 2 in one go, so the rows compare."""
import re
import sys
import time

from paraview.simple import *
from paraview import servermanager

plugin, config = sys.argv[1], sys.argv[2]
subdivisions = int(sys.argv[3]) if len(sys.argv) > 3 else 2
LoadPlugin(plugin, remote=False, ns=globals())
reader = DualSheetConfigurationReader(FileName=config)
reader.UpdatePipeline()
mesh = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1), SubdivisionOverride=subdivisions)
start = time.time()
mesh.UpdatePipeline()
wall = time.time() - start
mesh.UpdatePropertyInformation()
timings = mesh.GetProperty("Timings").GetElement(0)


def seconds(stage):
    match = re.search(re.escape(stage) + r" ([0-9.]+) s", timings)
    return float(match.group(1)) if match else float("nan")


def shared(maps):
    match = re.search(maps + r" maps shared by \d+ processes: (.*)", timings)
    return match.group(1) if match else "-"


ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("| %d | %.2f | %.2f | %.2f | %.2f | %s | %s |" % (ranks, wall, seconds("refinement (7.1)"), seconds("2D parameterization (6.1)"),
                                                   seconds("3D parameterization (6.2, 6.3)"), shared("2D"), shared("3D")))

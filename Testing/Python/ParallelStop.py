# SPDX-License-Identifier: AGPL-3.0-or-later
"""Run by TestParallel.py under mpiexec -n 2 pvbatch --symmetric (every rank runs this script, so
one rank alone can be stopped): Harmonic Primalize on the O-grid, one rank aborted while the 2D
maps or the 3D maps are shared. No rank may wait for the stopped one; where the second stops, the
first maps what it did not receive and makes the mesh that both make together."""
import sys

from paraview.simple import *
from vtkmodules.util import numpy_support
from vtkmodules.vtkParallelCore import vtkMultiProcessController

plugin, data = sys.argv[1:3]
LoadPlugin(plugin, remote=False, ns=globals())
rank = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()
reader = DualSheetConfigurationReader(FileName="%s/cylinder-ogrid.json" % data)


def primalize(stopping_rank=None, at=None):
    mesh = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1), SubdivisionOverride=2)
    algorithm = mesh.GetClientSideObject()  # this rank's own filter
    if rank == stopping_rank:
        def stop(caller, event):
            if caller.GetProgress() > at:
                caller.AbortExecuteOn()
        algorithm.AddObserver("ProgressEvent", stop)
    mesh.UpdatePipeline()
    mesh.UpdatePropertyInformation()
    output = algorithm.GetOutput()
    key = None
    if output.GetNumberOfCells() > 0:
        key = (numpy_support.vtk_to_numpy(output.GetPoints().GetData()).tobytes(),
               numpy_support.vtk_to_numpy(output.GetCells().GetConnectivityArray()).tobytes())
    shared = [line.split(":")[0] + ": " + line.split(": ")[1].split(" (")[0]
              for line in mesh.GetProperty("Timings").GetElement(0).splitlines() if "maps shared" in line]
    return output.GetNumberOfCells(), key, shared


hexes, reference, _ = primalize()
print("rank %d: both ranks: %d hexes" % (rank, hexes), flush=True)
# The maps' progress: 2D 0.41-0.54, 3D 0.54-0.75 (dsm::MapsShareOfProgress).
for name, stopping, at in (("second rank stops in the 2D maps", 1, 0.45), ("second rank stops in the 3D maps", 1, 0.6),
                           ("first rank stops in the 2D maps", 0, 0.45)):
    hexes, key, shared = primalize(stopping, at)
    print("rank %d: %s: %d hexes, %s; %s" % (rank, name, hexes, "no mesh" if key is None else "the same mesh" if key == reference else "another mesh",
                                             "; ".join(shared) or "no maps shared"), flush=True)

# SPDX-License-Identifier: AGPL-3.0-or-later
"""Run by TestParallel.py under mpiexec -n 2 pvbatch: the chain on the shipped designs, written
with Save Data from every rank (the writer supports parallel runs), and a surface whose pieces are
spread over the ranks (a sphere source's), which Dual Sheet Domain gathers whole."""
import sys

from paraview.simple import *

plugin, data, temp = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())
for name, subdivisions in (("cylinder-ogrid", 2), ("fandisk", 2)):
    reader = DualSheetConfigurationReader(FileName="%s/%s.json" % (data, name))
    # Fetch before any update used to hang (rank 0 gathering, rank 1 idle).
    domain = servermanager.Fetch(reader)
    print("%s: fetched domain of %d tets" % (name, domain.GetNumberOfCells()))
    mesh = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1),
                             SubdivisionOverride=subdivisions)
    validator = HexMeshValidator(Input=mesh)
    validator.UpdatePipeline()
    validator.UpdatePropertyInformation()
    print("%s: %d hexes; report: %s" % (name, validator.GetDataInformation().GetNumberOfCells(),
                                        validator.GetProperty("Report").GetElement(0).splitlines()[0]))
    mesh.UpdatePropertyInformation()
    timings = mesh.GetProperty("Timings").GetElement(0).splitlines()
    print("%s: %s" % (name, timings[0]))
    for maps in ("2D", "3D"):
        shared = [line for line in timings if line.startswith(maps + " maps shared")]
        print("%s: %s" % (name, shared[0] if shared else maps + " maps not shared"))
    SaveData("%s/%s-mpi.msh" % (temp, name), proxy=validator)
sphere = Sphere(ThetaResolution=24, PhiResolution=24)
domain = DualSheetDomain(Input=sphere)
domain.UpdatePipeline()
whole = servermanager.Fetch(domain)
print("split sphere: domain of %d tets on %d surface points" % (
    whole.GetNumberOfCells(), whole.GetFieldData().GetArray("SurfacePointCount").GetValue(0)))
# An invalid configuration (C4) on two ranks that both map: refused on the first rank, no rank
# left waiting for the other.
print("invalid configuration:", flush=True)
bad = DualSheetConfigurationReader(FileName="%s/cylinder-c4.json" % data)
refused = HarmonicPrimalize(Input=OutputPort(bad, 0), FeatureGraph=OutputPort(bad, 1))
refused.UpdatePipeline()
print("invalid configuration: %d hexes" % refused.GetDataInformation().GetNumberOfCells(), flush=True)

# SPDX-License-Identifier: AGPL-3.0-or-later
"""Run by TestParallel.py: pvpython as the client of a 2-rank pvserver; the O-grid's chain on the
server, saved from the client."""
import sys

from paraview.simple import *

port, plugin, data, output = sys.argv[1:5]
Connect("localhost", int(port))
LoadPlugin(plugin, remote=True, ns=globals())
reader = DualSheetConfigurationReader(FileName=data + "/cylinder-ogrid.json")
mesh = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1), SubdivisionOverride=2)
validator = HexMeshValidator(Input=mesh)
validator.UpdatePipeline()
validator.UpdatePropertyInformation()
print("pvserver: %d hexes; report: %s" % (validator.GetDataInformation().GetNumberOfCells(),
                                          validator.GetProperty("Report").GetElement(0).splitlines()[0]))
SaveData(output, proxy=validator)

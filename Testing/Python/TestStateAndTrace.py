# SPDX-License-Identifier: AGPL-3.0-or-later
"""A session is reproducible: a ParaView state file (.pvsm) and a Python trace of the chain both
rebuild the same hex mesh in a fresh session."""
from paraview import smtrace
from paraview.simple import *

import dsmtest
from dsmtest import check, data, fetch, temp, validate


def fresh_session():
    ResetSession()
    dsmtest.load_plugin(globals())


def hexes(proxy):
    proxy.UpdatePipeline()
    return proxy.GetDataInformation().GetNumberOfCells()


dsmtest.load_plugin(globals())

# The chain, traced as the GUI traces a session.
smtrace.start_trace()
reader = DualSheetConfigurationReader(FileName=data("cube-3-planes.json"))
primal = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1), SubdivisionOverride=2)
Show(primal)
Render()
trace = smtrace.stop_trace()
expected = hexes(primal)
check(expected == 64, "the chain makes 64 hexes (got %d)" % expected)
check(validate(primal)[0], "its mesh is valid")

state = temp("session.pvsm")
SaveState(state)

fresh_session()
check(FindSource("HarmonicPrimalize1") is None, "a fresh session has no pipeline")
LoadState(state)
restored = FindSource("HarmonicPrimalize1")
check(restored is not None and restored.SubdivisionOverride == 2, "the state file restores the primalization")
check(restored is not None and hexes(restored) == expected, "the state file rebuilds the same %d hexes" % expected)
if restored is not None:
    check(validate(restored)[0], "the restored mesh is valid")

fresh_session()
check("HarmonicPrimalize(" in trace and "SubdivisionOverride" in trace, "the trace records the chain")
namespace = dict(globals())
exec(trace, namespace)
replayed = FindSource("HarmonicPrimalize1")
check(replayed is not None and hexes(replayed) == expected, "replaying the trace rebuilds the same %d hexes" % expected)
if replayed is not None:
    check(validate(replayed)[0], "the replayed mesh is valid")
dsmtest.finish()

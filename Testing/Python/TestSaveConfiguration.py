# SPDX-License-Identifier: AGPL-3.0-or-later
"""Sheets designed in the pipeline are saved as a configuration file (File > Save Data, .json) and
open again with the same sheets and the same hex layout; the boundary is saved next to it."""
import json
import os

from paraview.simple import *

import dsmtest
from dsmtest import check, data, fetch, temp, validate

dsmtest.load_plugin(globals())


def sheet_fields(proxy):
    fd = fetch(proxy).GetFieldData()
    ids = fd.GetArray("DualSheetIds")
    names = fd.GetAbstractArray("DualSheetNames")
    subdivisions = fd.GetArray("DualSheetSubdivisions")
    return [(int(ids.GetValue(i)), names.GetValue(i), tuple(int(x) for x in subdivisions.GetTuple2(i)))
            for i in range(ids.GetNumberOfTuples())]


def layout_hexes(domain_port, features=None):
    intersect = DualSheetIntersect(Input=domain_port, FeatureGraph=features) if features else DualSheetIntersect(Input=domain_port)
    return fetch(HexLayoutExtract(Input=intersect)).GetNumberOfCells()


# Every sheet type: freeform, 2D sketch, boundary offset, plane, sphere, cylinder.
domain = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("cube.off")), TargetEdgeLength=0.08, FeatureAngle=40)
free = DualSheet(Input=OutputPort(domain, 0), SheetName="freeform", FrontSubdivisions=2, BackSubdivisions=3)
free.SheetFunction = "Freeform"
free.SheetFunction.Constraints = [0, 0, -0.3, 1, 0, 0.2, 0.05, 0, 0.3, 1, 0, -0.2]
sketch = DualSheet(Input=OutputPort(free, 0), SheetName="sketch")
sketch.SheetFunction = "2D Sketch"
sketch.SheetFunction.Constraints = [-0.3, 0.05, 0.2, 1, 0, -0.02, 0, 1, 0.3, 0.05, -0.2, 1]
offset = BoundaryOffsetSheet(Input=OutputPort(sketch, 0), Distance=0.15, SheetName="shell")
across = DualSheet(Input=OutputPort(offset, 0), SheetName="z", SheetId=7)
across.SheetFunction = "Plane"
across.SheetFunction.Normal = [0, 0, 1]
designed = layout_hexes(OutputPort(across, 0))
check(designed == 7, "the designed configuration has 7 layout hexes (got %d)" % designed)

path = temp("designed.json")
for stale in (path, temp("designed.off")):
    if os.path.exists(stale):
        os.remove(stale)
SaveData(path, proxy=OutputPort(across, 0))
check(os.path.exists(path) and os.path.exists(temp("designed.off")), "File > Save Data writes designed.json and designed.off")
saved = json.load(open(path))
with open(temp("designed.off")) as f:
    words = f.read().split()
vertices, faces = int(words[1]), int(words[2])
corners = set(int(w) for i in range(faces) for w in words[4 + 3 * vertices + 4 * i + 1: 4 + 3 * vertices + 4 * i + 4])
check(corners == set(range(vertices)), "the saved .off holds only the boundary's vertices (%d, %d used)" % (vertices, len(corners)))
check([s["type"] for s in saved["sheets"]] == ["hrbf", "sketch", "offset", "plane"], "every sheet's type is saved")
check(saved["surface"] == "designed.off" and saved["feature_angle"] == 40 and saved["target_edge_length"] == 0.08,
      "the domain's surface and settings are saved (got %s, %s, %s)" % (saved["surface"], saved["feature_angle"],
                                                                        saved.get("target_edge_length")))

reader = DualSheetConfigurationReader(FileName=path)
check(sheet_fields(reader) == sheet_fields(across), "IDs, names and subdivisions come back: %s" % sheet_fields(reader))
reopened = layout_hexes(OutputPort(reader, 0), OutputPort(reader, 1))
check(reopened == designed, "the saved file gives the same %d layout hexes (got %d)" % (designed, reopened))

# A configuration read from a file saves to the same sheets.
ogrid = DualSheetConfigurationReader(FileName=data("cylinder-ogrid.json"))
path2 = temp("ogrid-resaved.json")
SaveData(path2, proxy=OutputPort(ogrid, 0))
again = DualSheetConfigurationReader(FileName=path2)
check(sheet_fields(again) == sheet_fields(ogrid), "a read configuration saves to the same sheets")
hexes = layout_hexes(OutputPort(again, 0), OutputPort(again, 1))
check(hexes == 10, "and to the same 10-hex O-grid (got %d)" % hexes)
# A failed save leaves the earlier one as it was: with designed.off turned into a folder, saving
# again is an error, and designed.json keeps its contents (nothing half-written beside it).
import shutil
with open(path) as f:
    before = f.read()
os.remove(temp("designed.off"))
os.makedirs(temp("designed.off"))
writer = CreateWriter(path, proxy=OutputPort(across, 0))
messages = dsmtest.watch(writer)
writer.UpdatePipeline()
with open(path) as f:
    after = f.read()
leftovers = [n for n in os.listdir(os.path.dirname(path)) if n.startswith(".designed")]
check(any("cannot write" in m and "designed.off" in m for m in messages) and after == before and not leftovers,
      "a save that cannot write the .off is an error naming it, and the earlier .json stays (%s)" % messages)
shutil.rmtree(temp("designed.off"))
# The feature-graph tool's edits are saved with the design: an arc removed by one of its edges
# (two consecutive vertices on the cube's edge x = y = 0.5) is in the file, and the domain
# without that arc has 6 feature nodes, not 8.
with open(data("cube.off")) as f:
    words = f.read().split()
count = int(words[1])
vertices = [tuple(float(w) for w in words[4 + 3 * i:7 + 3 * i]) for i in range(count)]
on_edge = sorted((p[2], i) for i, p in enumerate(vertices) if abs(p[0] - 0.5) < 1e-9 and abs(p[1] - 0.5) < 1e-9)
edge = [on_edge[0][1], on_edge[1][1]]
trimmed = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("cube.off")), RemovedArcEdges=edge)
trimmed_sheet = DualSheet(Input=OutputPort(trimmed, 0), SheetFunction="Plane")
trimmed_sheet.UpdatePipeline()
nodes = fetch(trimmed, 1).GetNumberOfVerts()
SaveData(temp("trimmed.json"), proxy=OutputPort(trimmed_sheet, 0))
with open(temp("trimmed.json")) as f:
    saved_edits = json.load(f).get("feature_edits", {})
check(nodes == 6 and saved_edits.get("removed_arc_edges") == [edge],
      "an arc removed by its edge %s leaves 6 nodes (got %d) and is saved (%s)" % (edge, nodes, saved_edits))

dsmtest.finish()

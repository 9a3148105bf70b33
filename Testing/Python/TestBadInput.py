# SPDX-License-Identifier: AGPL-3.0-or-later
"""Bad input never crashes and never yields data: each case gets an error naming the defect."""
import json
import os

from paraview.simple import *
import dsmtest
from dsmtest import check, data, fetch, temp, watch

dsmtest.load_plugin(globals())


def expect_error(proxy, words, what, port=0):
    messages = watch(proxy)
    output = fetch(proxy, port)
    text = " ".join(messages)
    empty = output is None or output.GetNumberOfPoints() == 0
    check(empty and all(w in text for w in words), "%s: error names %s, no output" % (what, words))


# Surfaces.
expect_error(DualSheetDomain(Input=OFFSurfaceReader(FileName=data("external/cube-ouvert.off"))),
             ["open surface", "vertices ["], "open cube")
expect_error(OFFSurfaceReader(FileName=data("cube-3-planes.json")), ["not an OFF mesh"], "a JSON file read as OFF")
expect_error(OFFSurfaceReader(FileName=data("no-such-file.off")), ["no-such-file.off: no such file"], "a missing file")

cube = [l.split() for l in open(data("cube.off")).read().splitlines()[2:]]
nv = 386
points = [list(map(float, l)) for l in cube[:nv]]
triangles = [list(map(int, l[1:])) for l in cube[nv:]]


def write_off(name, pts, tris):
    with open(temp(name), "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        f.writelines("%r %r %r\n" % tuple(p) for p in pts)
        f.writelines("3 %d %d %d\n" % tuple(t) for t in tris)
    return temp(name)


overlap = points + [[p[0] + 0.3, p[1] + 0.2, p[2] + 0.1] for p in points]
write_off("overlap.off", overlap, triangles + [[v + nv for v in t] for t in triangles])
expect_error(DualSheetDomain(Input=OFFSurfaceReader(FileName=temp("overlap.off"))),
             ["self-intersecting triangles", "triangles ["], "two overlapping cubes")
flipped = [t if i != 7 else [t[0], t[2], t[1]] for i, t in enumerate(triangles)]
write_off("flipped.off", points, flipped)
expect_error(DualSheetDomain(Input=OFFSurfaceReader(FileName=temp("flipped.off"))),
             ["inconsistently oriented", "7"], "one flipped triangle")
fin = points + [[0, 0, 3]]
write_off("fin.off", fin, triangles + [[triangles[0][0], triangles[0][1], nv], [triangles[0][1], triangles[0][0], nv]])
expect_error(DualSheetDomain(Input=OFFSurfaceReader(FileName=temp("fin.off"))), ["non-manifold edge"], "a fin")
write_off("empty.off", [], [])
expect_error(DualSheetDomain(Input=OFFSurfaceReader(FileName=temp("empty.off"))), ["no surface polygons"], "an empty surface")


# Every surface format goes through the configuration: STL, OBJ, PLY, VTP.
def configuration(name, surface, sheets=None, **extra):
    config = {"format": "dual-sheets", "version": 1, "surface": surface,
              "sheets": sheets if sheets is not None else [
                  {"type": "plane", "origin": [0, 0, 0], "normal": [1, 0, 0]},
                  {"type": "plane", "origin": [0, 0, 0], "normal": [0, 1, 0]},
                  {"type": "plane", "origin": [0, 0, 0], "normal": [0, 0, 1]}]}
    config.update(extra)
    with open(temp(name), "w") as f:
        json.dump(config, f)
    return temp(name)


surface = OFFSurfaceReader(FileName=data("cube.off"))
SaveData(temp("cube.stl"), proxy=surface)
SaveData(temp("cube.ply"), proxy=surface)
# Appended mode is not readable back by this ParaView's expat (Data/README.md): inline binary.
SaveData(temp("cube.vtp"), proxy=surface, DataMode="Binary")
with open(temp("cube.obj"), "w") as f:
    f.writelines("v %r %r %r\n" % tuple(p) for p in points)
    f.writelines("f %d %d %d\n" % tuple(v + 1 for v in t) for t in triangles)
for extension in ("stl", "obj", "ply", "vtp"):
    reader = DualSheetConfigurationReader(FileName=configuration("cube-%s.json" % extension, "cube." + extension))
    layout = HexLayoutExtract(Input=DualSheetIntersect(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1)))
    check(fetch(layout).GetNumberOfCells() == 1, "cube read from %s: 1 layout hex" % extension.upper())
with open(temp("garbage.stl"), "w") as f:
    f.write("this is not an STL file\n")
expect_error(DualSheetConfigurationReader(FileName=configuration("garbage.json", "garbage.stl")),
             ["garbage.stl", "not a readable stl"], "a text file named .stl")
expect_error(DualSheetConfigurationReader(FileName=configuration("mesh.json", "cube.xyz")),
             ["no such file"], "a missing surface")

# Configurations.
with open(temp("broken.json"), "w") as f:
    f.write('{"format": "dual-sheets", "version": 1, "surface": "cube.off", "sheets": [')
expect_error(DualSheetConfigurationReader(FileName=temp("broken.json")), ["broken.json", "not valid JSON"], "truncated JSON")
expect_error(DualSheetConfigurationReader(FileName=configuration("badsheet.json", os.path.abspath(data("cube.off")), sheets=[
    {"type": "plane", "origin": [0, 0, 0], "normal": [1, 0, 0]},
    {"type": "cylinder", "name": "core", "center": [0, 0, 0], "radius": 0.2}])),
    ["sheet 1", "'core'", "missing key 'axis'"], "a cylinder without an axis")

# A sheet outside the volume is a diagnostic that names it.
reader = DualSheetConfigurationReader(FileName=configuration("outside.json", os.path.abspath(data("cube.off")), sheets=[
    {"type": "plane", "origin": [0, 0, 0], "normal": [1, 0, 0]},
    {"type": "plane", "origin": [0, 0, 0], "normal": [0, 1, 0]},
    {"type": "plane", "origin": [0, 0, 0], "normal": [0, 0, 1]},
    {"type": "sphere", "id": 12, "name": "lost", "center": [3, 0, 0], "radius": 0.5}]))
intersect = DualSheetIntersect(Input=OutputPort(reader, 0))
messages = watch(intersect)
diagnostics = fetch(intersect, 1)
types = diagnostics.GetPointData().GetAbstractArray("Type")
check(diagnostics.GetNumberOfPoints() == 1 and types.GetValue(0) == "SheetOutsideVolume"
      and diagnostics.GetPointData().GetAbstractArray("SheetIds").GetValue(0) == "12",
      "a sphere outside the cube: SheetOutsideVolume on sheet 12")
check(any("does not cut the volume" in m and "sheet 12" in m for m in messages), "and a message that says so")

# Too few sheets, a freeform sheet without constraints, a duplicated sheet ID.
domain = DualSheetDomain(Input=surface)
one = DualSheet(Input=OutputPort(domain, 0))
expect_error(DualSheetIntersect(Input=OutputPort(one, 0)), ["at least three dual sheets"], "one sheet")
empty = DualSheet(Input=OutputPort(domain, 0))
empty.SheetFunction = "Freeform"
empty.SheetFunction.Constraints = []
expect_error(empty, ["not finite"], "a freeform sheet without constraints")
twice = DualSheet(Input=OutputPort(one, 0), SheetId=0)
expect_error(twice, ["sheet ID 0 is used twice"], "two sheets with ID 0")

dsmtest.finish()

# SPDX-License-Identifier: AGPL-3.0-or-later
"""The filter chain in pvpython: from a JSON configuration, and built proxy by proxy."""
import json

from paraview.simple import *
import dsmtest
from dsmtest import check, data, fetch, field, validate

dsmtest.load_plugin(globals())

# 1. A saved configuration: reader -> intersect (with the feature graph) -> layout.
reader = DualSheetConfigurationReader(FileName=data("cylinder-ogrid.json"))
intersect = DualSheetIntersect(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1))
layout = HexLayoutExtract(Input=OutputPort(intersect, 0))
grid = fetch(layout)
check(grid.GetNumberOfCells() == 10, "cylinder O-grid: 10 layout hexes (got %d)" % grid.GetNumberOfCells())
check(grid.GetNumberOfPoints() == 24, "cylinder O-grid: 24 layout vertices (got %d)" % grid.GetNumberOfPoints())
edges = fetch(layout, 1)
valence = edges.GetCellData().GetArray("Valence")
boundary = edges.GetCellData().GetArray("OnBoundary")
interior3 = sum(1 for i in range(edges.GetNumberOfCells()) if not boundary.GetValue(i) and valence.GetValue(i) == 3)
interior5 = sum(1 for i in range(edges.GetNumberOfCells()) if not boundary.GetValue(i) and valence.GetValue(i) == 5)
check(interior3 == 8 and interior5 == 0, "cylinder O-grid: 8 interior valence-3 edges, no valence 5 (got %d, %d)"
      % (interior3, interior5))
valid, min_sj, _ = validate(layout)
check(valid and min_sj > 0, "cylinder O-grid layout is a valid hex mesh (min scaled Jacobian %.3f)" % min_sj)
diagnostics = fetch(intersect, 1)
check(diagnostics.GetNumberOfPoints() == 0, "a valid configuration reports no diagnostics")
blocks = fetch(intersect, 0)
check(blocks.GetNumberOfBlocks() == 4, "the dual structure has its 4 blocks")
names = [blocks.GetMetaData(i).Get(blocks.NAME()) for i in range(blocks.GetNumberOfBlocks())]
check(names == ["DualVertices", "DualCells", "IntersectionCurves", "SheetPatches"], "block names %s" % names)
check(blocks.GetBlock(0).GetNumberOfPoints() == 10, "10 dual vertices")
codes = blocks.GetBlock(0).GetPointData().GetAbstractArray("CellCode")
check(all(codes.GetValue(i).count("0") == 3 for i in range(codes.GetNumberOfValues())), "cell codes have three zeros")
patches = blocks.GetBlock(3)
check(patches.GetNumberOfCells() > 100 and patches.GetCellData().GetArray("DualFaceId") is not None,
      "sheet patches colored by dual face (%d polygons)" % patches.GetNumberOfCells())

# The refined tet mesh of section 7.1: every tet in one of the 24 dual cells.
refine = DualSheetRefine(Input=OutputPort(reader, 0))
refined = fetch(refine)
cells = refined.GetCellData().GetArray("DualCellId")
check(refined.GetNumberOfCells() > fetch(reader).GetNumberOfCells(), "the refined mesh has more tets than the domain")
check(len(set(cells.GetValue(i) for i in range(cells.GetNumberOfTuples()))) == 24, "its region attributes name 24 dual cells")
check(fetch(refine, 1).GetNumberOfCells() > 0, "the PLC facets are an output")

# 2. The GUI's way: a surface reader, the domain, one Dual Sheet per implicit function.
surface = OFFSurfaceReader(FileName=data("cube.off"))
domain = DualSheetDomain(Input=surface, TargetEdgeLength=0.08)
x = DualSheet(Input=OutputPort(domain, 0), SheetName="x")
x.SheetFunction = "Plane"
x.SheetFunction.Normal = [1, 0, 0]
y = DualSheet(Input=OutputPort(x, 0), SheetName="y")
y.SheetFunction = "Sphere"
y.SheetFunction.Center = [0, -1.0, 0]
y.SheetFunction.Radius = 1.0
z = DualSheet(Input=OutputPort(y, 0), SheetName="z")
z.SheetFunction = "Cylinder"
z.SheetFunction.Center = [0, 0, -1.2]
z.SheetFunction.Axis = [1, 0, 0]
z.SheetFunction.Radius = 1.2
intersect2 = DualSheetIntersect(Input=OutputPort(z, 0), FeatureGraph=OutputPort(domain, 1))
layout2 = HexLayoutExtract(Input=OutputPort(intersect2, 0))
grid2 = fetch(layout2)
check(grid2.GetNumberOfCells() == 1 and grid2.GetNumberOfPoints() == 8,
      "plane + sphere + cylinder sheets in a cube: 1 hex, 8 vertices (got %d, %d)"
      % (grid2.GetNumberOfCells(), grid2.GetNumberOfPoints()))
valid, _, _ = validate(layout2)
check(valid, "that layout is valid")
sheet_surface = fetch(x, 1)
check(sheet_surface.GetNumberOfCells() > 0, "a sheet's zero isosurface is an output (%d cells)" % sheet_surface.GetNumberOfCells())
xs = [sheet_surface.GetPoint(i)[0] for i in range(sheet_surface.GetNumberOfPoints())]
check(max(abs(v) for v in xs) < 1e-9, "the plane sheet's isosurface lies on x = 0")

# Moving a sheet re-executes what depends on it (the function's MTime is the filter's).
before = fetch(intersect2).GetBlock(0).GetPoint(0)
x.SheetFunction.Origin = [0.2, 0, 0]
after = fetch(intersect2).GetBlock(0).GetPoint(0)
check(abs(after[0] - 0.2) < 1e-6 and abs(before[0]) < 1e-6,
      "moving the plane moves the dual vertex (x %.3f -> %.3f)" % (before[0], after[0]))

# 3. Freeform and sketch sheets, as configuration and as proxies.
reader3 = DualSheetConfigurationReader(FileName=data("freeform-sketch.json"))
layout3 = HexLayoutExtract(Input=DualSheetIntersect(Input=OutputPort(reader3, 0), FeatureGraph=OutputPort(reader3, 1)))
check(fetch(layout3).GetNumberOfCells() == 1, "Hermite-RBF + sketch + plane: 1 hex")
check(validate(layout3)[0], "that layout is valid")

free = DualSheet(Input=OutputPort(domain, 0), SheetName="freeform")
free.SheetFunction = "Freeform"
free.SheetFunction.Constraints = [0, 0, -0.3, 1, 0, 0.2, 0.05, 0, 0.3, 1, 0, -0.2]
sketch = DualSheet(Input=OutputPort(free, 0), SheetName="sketch")
sketch.SheetFunction = "2D Sketch"
sketch.SheetFunction.Constraints = [-0.3, 0.05, 0.2, 1, 0, -0.02, 0, 1, 0.3, 0.05, -0.2, 1]
offset = BoundaryOffsetSheet(Input=OutputPort(sketch, 0), Distance=0.15)
# Without a sheet across z, freeform and sketch meet the offset box twice: C4.
check(fetch(DualSheetIntersect(Input=OutputPort(offset, 0)), 1).GetNumberOfPoints() == 1,
      "freeform + sketch + boundary offset: one diagnostic (C4)")
across = DualSheet(Input=OutputPort(offset, 0), SheetName="z")
across.SheetFunction = "Plane"
across.SheetFunction.Normal = [0, 0, 1]
layout4 = HexLayoutExtract(Input=DualSheetIntersect(Input=OutputPort(across, 0)))
cells = fetch(layout4).GetNumberOfCells()
# The offset box and three sheets through its middle: a center hex and one per box face.
check(cells == 7, "freeform + sketch + boundary offset + plane proxies: 7 hexes (got %d)" % cells)
check(validate(layout4)[0], "that layout is valid")

# 4. An invalid configuration stops at the intersection: diagnostics, and no layout.
reader5 = DualSheetConfigurationReader(FileName=data("cylinder-c4.json"))
intersect5 = DualSheetIntersect(Input=OutputPort(reader5, 0), FeatureGraph=OutputPort(reader5, 1))
intersect5_messages = dsmtest.watch(intersect5)
diagnostics = fetch(intersect5, 1)
types = diagnostics.GetPointData().GetAbstractArray("Type")
sheets = diagnostics.GetPointData().GetAbstractArray("SheetIds")
found = [i for i in range(diagnostics.GetNumberOfPoints()) if types.GetValue(i) == "C4"]
check(len(found) == 1 and sheets.GetValue(found[0]) == "0 1 2", "C4 reported on sheets 0 1 2 as data")
message = " ".join(intersect5_messages)
check("C4" in message and "sheets 0 'core', 1 'x=0', 2 'mid'" in message,
      "C4 reported as a readable message, the sheets by ID and name")
layout5 = HexLayoutExtract(Input=OutputPort(intersect5, 0))
layout5_messages = dsmtest.watch(layout5)
check(fetch(layout5).GetNumberOfCells() == 0, "no layout for an invalid configuration")
check("no hex layout: the sheet configuration is invalid" in " ".join(layout5_messages), "the layout filter says why")

# C1's suggestion is the later plane turned to meet the other at 90 degrees, in its place: Add
# Suggested Sheet replaces that sheet (same ID, three sheets still) and the design passes.
cube = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("cube.off")))
first = DualSheet(Input=OutputPort(cube, 0), SheetFunction="Plane")
acute = DualSheet(Input=OutputPort(first, 0), SheetFunction="Plane")
acute.SheetFunction.Normal = [0.9848, 0.1736, 0]
flat = DualSheet(Input=OutputPort(acute, 0), SheetFunction="Plane")
flat.SheetFunction.Normal = [0, 0, 1]
acute_check = DualSheetIntersect(Input=OutputPort(flat, 0), FeatureGraph=OutputPort(cube, 1))
diagnostics = fetch(acute_check, 1)
found = [(diagnostics.GetPointData().GetAbstractArray("Type").GetValue(i),
          diagnostics.GetPointData().GetArray("ReplacesSheet").GetValue(i)) for i in range(diagnostics.GetNumberOfPoints())]
check([f for f in found if f[0] == "C1"] == [("C1", 1)] and all(r == -1 for t, r in found if t != "C1"),
      "two planes at 10 degrees: one C1, whose suggestion replaces sheet 1, the others' none (got %s)" % found)
c1 = [i for i, (t, _) in enumerate(found) if t == "C1"]
turned = AddSuggestedSheet(Input=OutputPort(flat, 0), Diagnostics=OutputPort(acute_check, 1), DiagnosticIndex=c1[0])
turned_check = DualSheetIntersect(Input=OutputPort(turned, 0), FeatureGraph=OutputPort(cube, 1))
ids_array = fetch(turned, 0).GetFieldData().GetArray("DualSheetIds")
ids = [int(ids_array.GetValue(i)) for i in range(ids_array.GetNumberOfValues())]
check(fetch(turned_check, 1).GetNumberOfPoints() == 0 and sorted(ids) == [0, 1, 2],
      "Add Suggested Sheet turns sheet 1 in its place (sheets %s) and the configuration passes" % ids)

# Suggest Sheets on a Dual Sheet Domain: CGAL's pipe gets three planes and a cylinder between its
# rims; the design passes the checks and primalizes into a valid mesh with every arc.
pipe = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("external/pipe.off")))
suggested = SuggestSheets(Input=OutputPort(pipe, 0), FeatureGraph=OutputPort(pipe, 1))
suggested.UpdatePipeline()
suggested.UpdatePropertyInformation()
sheets = json.loads(suggested.GetProperty("SuggestedSheets").GetElement(0))
steps = suggested.GetProperty("Steps").GetElement(0)
check(suggested.GetProperty("Valid").GetElement(0) == 1 and [s["type"] for s in sheets].count("cylinder") == 1
      and len(sheets) == 4 and "cylinder r=" in steps and "between the radii of the rims" in steps,
      "Suggest Sheets on the pipe: 4 sheets, one a cylinder, that pass (%s)" % steps.replace("\n", "; "))
suggested_check = DualSheetIntersect(Input=OutputPort(suggested, 0), FeatureGraph=OutputPort(pipe, 1))
check(fetch(suggested_check, 1).GetNumberOfPoints() == 0 and fetch(suggested, 1).GetNumberOfCells() > 0,
      "Dual Sheet Intersect finds nothing to report; the sheets' surfaces are the second output")
# Saved as a configuration file (Save Data), the design reads back with the same sheets.
saved_path = dsmtest.temp("pipe-suggested-in-paraview.json")
SaveData(saved_path, proxy=OutputPort(suggested, 0))
with open(saved_path) as f:
    saved = json.load(f)
check([s["type"] for s in saved["sheets"]] == [s["type"] for s in sheets],
      "Save Data writes the suggested design as a configuration (%s)" % [s["type"] for s in saved["sheets"]])
pipe_mesh = HarmonicPrimalize(Input=OutputPort(suggested, 0), FeatureGraph=OutputPort(pipe, 1))
valid, _, _ = validate(pipe_mesh)
report = dsmtest.report_of(pipe_mesh)
check(valid and fetch(pipe_mesh).GetNumberOfCells() == 32 and "feature arcs missing 0 of 4" in report,
      "and Harmonic Primalize makes it a valid mesh of 32 hexes with every arc (%s)" % report[:300])

dsmtest.finish()

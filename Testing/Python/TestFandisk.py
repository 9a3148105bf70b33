# SPDX-License-Identifier: AGPL-3.0-or-later
"""CGAL's fandisk through the whole chain from its shipped design: a valid hex mesh with every
sharp feature, an image baseline of it colored by scaled Jacobian, and its quality histogram as
the validator's bar chart shows it."""
from paraview.simple import *
import dsmtest
from dsmtest import check, compare_image, data, fetch, field, scaled_jacobian_view, validate

dsmtest.load_plugin(globals())

config = DualSheetConfigurationReader(FileName=data("fandisk.json"))
intersect = DualSheetIntersect(Input=OutputPort(config, 0), FeatureGraph=OutputPort(config, 1))
layout = HexLayoutExtract(Input=OutputPort(intersect, 0))
# No violation. Warnings where its worst hexes are: two D5, arcs 11 and 28 along two sides of a
# boundary layout quad whose corner is 176-178 degrees; beside arc 28's, a D6 on sheet 10 'left
# wall', whose layout hex there has two faces on the fan's flank, which turns only 9 degrees
# between them (the worst hex of the mesh lies there); and the warnings before the long run: the layers thinner than
# two tets (sheet 8, 1.3 cm under the top face, among them) and the nodes nearer a sheet than a
# tet edge.
diagnostics = fetch(intersect, 1)
data = diagnostics.GetPointData()
kinds = [data.GetAbstractArray("Type").GetValue(i) for i in range(diagnostics.GetNumberOfPoints())]
warned = sorted(data.GetAbstractArray("ArcIds").GetValue(i) for i in range(diagnostics.GetNumberOfPoints())
                if kinds[i] == "D5" and data.GetArray("Warning").GetValue(i) == 1)
thin_top = [data.GetAbstractArray("Message").GetValue(i) for i in range(diagnostics.GetNumberOfPoints())
            if kinds[i] == "ThinRegion" and data.GetAbstractArray("SheetIds").GetValue(i) == "8"]
flat_edges = [i for i in range(diagnostics.GetNumberOfPoints()) if kinds[i] == "D6"]
check(all(data.GetArray("Warning").GetValue(i) == 1 for i in range(diagnostics.GetNumberOfPoints()))
      and warned == ["11", "28"] and set(kinds) == {"D5", "D6", "ThinRegion", "NodeNearSheet"} and len(thin_top) == 1
      and "the layer between sheet 8 'under the top face y=0.243' and the boundary is 0.01" in thin_top[0],
      "the design passes C1-C4 and D1-D6, with D5 warnings on arcs 11 and 28, a D6 warning and the thin layer under the top face "
      "among the warnings before the long run (got %s, %s)" % (warned, sorted(set(kinds))))
flat_message = data.GetAbstractArray("Message").GetValue(flat_edges[0]) if len(flat_edges) == 1 else ""
check(len(flat_edges) == 1 and "10" in data.GetAbstractArray("SheetIds").GetValue(flat_edges[0]).split()
      and "with two faces on a smooth part of the boundary, which turns at most 9.3 degrees" in flat_message,
      "one D6 warning: sheet 10's layout hex at the left wall has two faces on the fan's flank, 9.3 degrees apart (got %s)"
      % [data.GetAbstractArray("Message").GetValue(i) for i in flat_edges])
flat_at = diagnostics.GetPoint(flat_edges[0]) if len(flat_edges) == 1 else (0, 0, 0)
check(fetch(layout).GetNumberOfCells() == 39, "39 layout hexes (got %d)" % fetch(layout).GetNumberOfCells())

mesh = HarmonicPrimalize(Input=OutputPort(config, 0), FeatureGraph=OutputPort(config, 1), SubdivisionOverride=2)
grid = fetch(mesh)
check(grid.GetNumberOfCells() == 39 * 64, "2 subdivisions per side: 2496 hexes (got %d)" % grid.GetNumberOfCells())
valid, min_sj, _ = validate(mesh)
check(valid and min_sj > 0, "the fandisk mesh is valid (min scaled Jacobian %.3f)" % min_sj)
check(0 <= field(grid, "InvertedMapTets") <= 60,
      "the 3D maps keep at most 60 inverted tets of any kind (README 52), which the hex stage untangles (got %s)"
      % field(grid, "InvertedMapTets"))
# The warning points at the worst hex: within two tet edges (0.08) of its center.
quality_array = grid.GetCellData().GetArray("ScaledJacobian")
worst = min(range(grid.GetNumberOfCells()), key=quality_array.GetValue)
worst_center = [sum(grid.GetPoint(grid.GetCell(worst).GetPointId(k))[j] for k in range(8)) / 8 for j in range(3)]
gap = sum((worst_center[j] - flat_at[j]) ** 2 for j in range(3)) ** 0.5
check(gap < 0.08, "the D6 warning at %s is %.3f from the worst hex (scaled Jacobian %.3f) at %s"
      % (flat_at, gap, quality_array.GetValue(worst), worst_center))
report = dsmtest.report_of(mesh)
check("feature nodes missing 0 of 24, feature arcs missing 0 of 34" in report,
      "every feature node is a hex vertex and every arc a run of hex edges")
distance = float(report.split("boundary distance / diagonal ")[1].split()[0])
check(distance < 0.005, "hex boundary within 0.5%% of the diagonal from the surface (%.2g)" % distance)

view = scaled_jacobian_view(mesh, 0.0)
features = Show(OutputPort(config, 1), view)
features.SetRepresentationType("Wireframe")
features.LineWidth = 3
features.AmbientColor = features.DiffuseColor = [0.9, 0.1, 0.1]
features.ColorArrayName = ["POINTS", ""]
view.CameraPosition = [1.8, 1.6, 2.2]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
ResetCamera(view)
view.GetActiveCamera().Dolly(1.2)
compare_image(view, "FandiskHexMesh.png")

# The quality report as ParaView shows it: Hex Mesh Validator's second output, a table of hexes
# per scaled Jacobian bin, in the bar chart its XML asks for. The README prints these figures.
quality = HexMeshValidator(Input=mesh)
table = fetch(quality, 1)
hexes = [table.GetColumnByName("Hexes").GetValue(i) for i in range(table.GetNumberOfRows())]
print("fandisk histogram (<=0, 0-0.1, ..., 0.9-1):", hexes)
fifth = field(fetch(quality), "Percentile5ScaledJacobian")
first = field(fetch(quality), "Percentile1ScaledJacobian")
check(first > 0.55, "fandisk: 1st percentile of the scaled Jacobian > 0.55 (README 0.61; got %.3f)" % first)
check(len(hexes) == 11 and sum(hexes) == 2496 and hexes[0] == 0 and sum(hexes[:4]) <= 13 and hexes[10] >= 2250
      and fifth > 0.78, "fandisk: no hex <= 0, at most 13 below 0.3 (README 10), at least 2250 above 0.9 (2273), 5th percentile > 0.78 (0.82)"
      " (got %s, %.3f)" % (hexes, fifth))
chart = CreateView("XYBarChartView")
chart.ViewSize = [600, 450]
chart.ChartTitle = "fandisk, 2 per side: hexes per scaled Jacobian bin"
chart.LeftAxisTitle = "hexes"
chart.BottomAxisTitle = "scaled Jacobian (bin center; -0.05: inverted)"
bars = Show(OutputPort(quality, 1), chart)
bars.UseIndexForXAxis = 0
bars.XArrayName = "BinCenter"
bars.SeriesVisibility = ["Hexes"]
Render(chart)
compare_image(chart, "FandiskScaledJacobianHistogram.png")

dsmtest.finish()

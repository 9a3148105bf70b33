# SPDX-License-Identifier: AGPL-3.0-or-later
"""Image baselines: the cylinder O-grid layout over its sheets, and fandisk's feature graph."""
from paraview.simple import *
import dsmtest
from dsmtest import check, compare_image, data, fetch, validate

dsmtest.load_plugin(globals())


def view():
    v = CreateView("RenderView")
    v.ViewSize = [600, 450]
    v.OrientationAxesVisibility = 0
    v.Background = [1, 1, 1]
    v.UseColorPaletteForBackground = 0
    return v


# The O-grid: layout hexes (shrunk, by layout cell), singular edges thick, the dual vertices.
reader = DualSheetConfigurationReader(FileName=data("cylinder-ogrid.json"))
intersect = DualSheetIntersect(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1))
layout = HexLayoutExtract(Input=OutputPort(intersect, 0))
check(fetch(layout).GetNumberOfCells() == 10, "10 layout hexes")
check(validate(layout)[0], "the layout is valid")
v = view()
cells = Show(Shrink(Input=layout, ShrinkFactor=0.8), v)
ColorBy(cells, ("CELLS", "LayoutCellId"))
cells.LookupTable = GetColorTransferFunction("LayoutCellId")
cells.LookupTable.ApplyPreset("Rainbow Uniform", True)
cells.LookupTable.RescaleTransferFunction(0, 9)
edges = Show(OutputPort(layout, 1), v)
ColorBy(edges, ("CELLS", "Valence"))
edges.LookupTable = GetColorTransferFunction("Valence")
edges.LookupTable.ApplyPreset("Black-Body Radiation", True)
edges.LookupTable.RescaleTransferFunction(1, 4)
edges.LineWidth = 4
surface = Show(OutputPort(reader, 2), v)
surface.DiffuseColor = [0.6, 0.6, 0.6]
surface.Opacity = 0.15
v.CameraPosition = [1.6, -2.2, 1.4]
v.CameraFocalPoint = [0, 0, 0]
v.CameraViewUp = [0, 0, 1]
ResetCamera(v)
compare_image(v, "CylinderOGridLayout.png")

# Fandisk's feature graph at the default angle: the figure its node and arc counts were checked on.
fandisk = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("external/fandisk.off")))
counts = fetch(fandisk, 1).GetFieldData().GetArray("FeatureCounts").GetTuple2(0)
check(counts == (24, 34), "fandisk: 24 feature nodes, 34 arcs (got %s)" % (counts,))
v2 = view()
body = Show(OutputPort(fandisk, 2), v2)
body.DiffuseColor = [0.75, 0.75, 0.75]
body.Opacity = 0.35
graph = Show(OutputPort(fandisk, 1), v2)
ColorBy(graph, ("CELLS", "ArcId"))
graph.LookupTable = GetColorTransferFunction("ArcId")
graph.LookupTable.ApplyPreset("Rainbow Uniform", True)
graph.LookupTable.RescaleTransferFunction(-1, 33)
graph.LineWidth = 3
graph.PointSize = 9
graph.RenderPointsAsSpheres = 1
v2.CameraPosition = [2, 1.5, 3]
ResetCamera(v2)
compare_image(v2, "FandiskFeatures.png")

dsmtest.finish()

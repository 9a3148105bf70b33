# SPDX-License-Identifier: AGPL-3.0-or-later
"""Image baselines: the cylinder O-grid layout over its sheets, fandisk's feature graph, and the
design Suggest Sheets makes for CGAL's joint with its hex mesh."""
import json

from paraview.simple import *
import dsmtest
from dsmtest import check, compare_image, data, fetch, scaled_jacobian_view, validate

dsmtest.load_plugin(globals())


def view():
    v = CreateView("RenderView")
    v.ViewSize = [600, 450]
    v.OrientationAxesVisibility = 0
    v.Background = [1, 1, 1]
    v.UseColorPaletteForBackground = 0
    return v


def translucent(port, v, opacity):
    """The surface of `port` in light grey, see-through."""
    display = Show(port, v)
    display.DiffuseColor = [0.75, 0.75, 0.75]
    display.Opacity = opacity
    return display


def rainbow(port, v, array, low, high):
    """`port` colored by its cell array `array` from `low` to `high`, one hue per value."""
    display = Show(port, v)
    ColorBy(display, ("CELLS", array))
    display.LookupTable = GetColorTransferFunction(array)
    display.LookupTable.ApplyPreset("Rainbow Uniform", True)
    display.LookupTable.RescaleTransferFunction(low, high)
    return display


# The O-grid: layout hexes (shrunk, by layout cell), singular edges thick, the dual vertices.
reader = DualSheetConfigurationReader(FileName=data("cylinder-ogrid.json"))
intersect = DualSheetIntersect(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1))
layout = HexLayoutExtract(Input=OutputPort(intersect, 0))
check(fetch(layout).GetNumberOfCells() == 10, "10 layout hexes")
check(validate(layout)[0], "the layout is valid")
v = view()
rainbow(Shrink(Input=layout, ShrinkFactor=0.8), v, "LayoutCellId", 0, 9)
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
translucent(OutputPort(fandisk, 2), v2, 0.35)
graph = rainbow(OutputPort(fandisk, 1), v2, "ArcId", -1, 33)
graph.LineWidth = 3
graph.PointSize = 9
graph.RenderPointsAsSpheres = 1
v2.CameraPosition = [2, 1.5, 3]
ResetCamera(v2)
compare_image(v2, "FandiskFeatures.png")

# A starting design with no user input: Suggest Sheets on CGAL's joint (a cylinder in the boss's
# wall, ten planes), each sheet in its own color over the part and its feature graph; then its
# hex mesh at 2 subdivisions per sheet side (the README's table), valid with every feature.
joint = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("external/joint.off")))
suggested = SuggestSheets(Input=OutputPort(joint, 0), FeatureGraph=OutputPort(joint, 1))
suggested.UpdatePipeline()
suggested.UpdatePropertyInformation()
sheets = json.loads(suggested.GetProperty("SuggestedSheets").GetElement(0))
check(suggested.GetProperty("Valid").GetElement(0) == 1 and len(sheets) == 11
      and [s["type"] for s in sheets].count("cylinder") == 1,
      "Suggest Sheets on the joint: 11 sheets, one a cylinder, that pass (%s)" % [s["type"] for s in sheets])
surfaces = fetch(suggested, 1).GetCellData().GetArray("SheetId")
check(surfaces is not None and surfaces.GetRange() == (0.0, 10.0),
      "the sheets' surfaces carry their SheetId per cell (%s)" % (surfaces.GetRange() if surfaces else None,))
v3 = view()
translucent(OutputPort(joint, 2), v3, 0.25)
rainbow(OutputPort(suggested, 1), v3, "SheetId", 0, 10)
edges = Show(OutputPort(joint, 1), v3)
edges.AmbientColor = edges.DiffuseColor = [0, 0, 0]
edges.ColorArrayName = ["POINTS", ""]
edges.LineWidth = 2
camera = dict(CameraPosition=[2.2, -1.6, 1.5], CameraFocalPoint=[0, 0, 0], CameraViewUp=[0, 0, 1])
for name, value in camera.items():
    setattr(v3, name, value)
ResetCamera(v3)
compare_image(v3, "JointSuggestedSheets.png")

joint_mesh = HarmonicPrimalize(Input=OutputPort(suggested, 0), FeatureGraph=OutputPort(joint, 1), SubdivisionOverride=2)
valid, lowest, _ = validate(joint_mesh)
check(valid and fetch(joint_mesh).GetNumberOfCells() == 2496 and lowest > 0.63
      and "feature nodes missing 0 of 12, feature arcs missing 0 of 22" in dsmtest.report_of(joint_mesh),
      "the suggested design primalizes into 2,496 valid hexes with every feature (min %.3f > 0.63)" % lowest)
v4 = scaled_jacobian_view(joint_mesh, 0.5)
for name, value in camera.items():
    setattr(v4, name, value)
ResetCamera(v4)
compare_image(v4, "JointSuggestedHexMesh.png")

dsmtest.finish()

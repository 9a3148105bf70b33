# SPDX-License-Identifier: AGPL-3.0-or-later
"""Run by the ParaView GUI (paraview --script=...): live diagnostics in the GUI's pipeline. A plane
parallel to another leaves regions without a layout vertex (C3): markers with the sheets' IDs;
turning it (what its widget does) removes them; a sheet dragged outside the volume is reported,
the layout refuses, and everything comes back when the sheet does."""
from paraview.simple import *
import dsmtest
from dsmtest import check, compare_image, data, fetch


def main():
    dsmtest.load_plugin(globals())

    def markers(intersect):
        d = fetch(intersect, 1)
        a = d.GetPointData()
        return [(a.GetAbstractArray("Type").GetValue(i), a.GetAbstractArray("SheetIds").GetValue(i))
                for i in range(d.GetNumberOfPoints())]

    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    surface = OFFSurfaceReader(FileName=data("cylinder.off"))
    Show(surface, view).Opacity = 0.2
    domain = DualSheetDomain(Input=surface, TargetEdgeLength=0.06)
    core = DualSheet(Input=OutputPort(domain, 0), SheetName="core", SheetFunction="Cylinder")
    core.SheetFunction.Radius = 0.25
    x = DualSheet(Input=OutputPort(core, 0), SheetName="x=0", SheetFunction="Plane")
    y = DualSheet(Input=OutputPort(x, 0), SheetName="y", SheetFunction="Plane")
    y.SheetFunction.Normal = [1, 0, 0]  # parallel to x=0
    y.SheetFunction.Origin = [0.1, 0, 0]
    mid = DualSheet(Input=OutputPort(y, 0), SheetName="mid", SheetFunction="Plane")
    mid.SheetFunction.Normal = [0, 0, 1]
    for sheet in (core, x, y, mid):
        Show(OutputPort(sheet, 1), view).Opacity = 0.4
    intersect = DualSheetIntersect(Input=OutputPort(mid, 0), FeatureGraph=OutputPort(domain, 1))
    dsmtest.show_markers(intersect, view, 0.04, [1.4, -2.2, 1.6])
    found = markers(intersect)
    check(found and all(t == "C3" and "0" in s.split() for t, s in found),
          "C3 markers (regions without a layout vertex, or meeting the boundary in two pieces) naming the core while y is parallel to x (got %s)" % found[:3])
    compare_image(view, "GuiDiagnosticShown.png")

    # Picking a diagnostic selects the sheets it names in the pipeline browser.
    named = {int(i) for i in found[0][1].split()}
    SelectIDs(IDs=[0, 0], FieldType="POINT", Source=OutputPort(intersect, 1))
    selected = servermanager.ProxyManager().GetSelectionModel("ActiveSources")
    picked = {selected.GetSelectedProxy(i) for i in range(selected.GetNumberOfSelectedProxies())}
    expected = {s.SMProxy for s, i in ((core, 0), (x, 1), (y, 2), (mid, 3)) if i in named}
    check(picked == expected and GetActiveSource().SMProxy in expected,
          "picking the first C3 marker selects its sheets %s (got %d proxies)" % (sorted(named), len(picked)))
    # An empty pick (an ID that is no marker) and a cleared selection select nothing and keep the GUI up.
    SetActiveSource(intersect)
    SelectIDs(IDs=[0, 9999], FieldType="POINT", Source=OutputPort(intersect, 1))
    ClearSelection(OutputPort(intersect, 1))
    check(GetActiveSource().SMProxy == intersect.SMProxy, "an empty pick leaves the selection alone")

    # The user turns the parallel plane to y = 0.
    y.SheetFunction.Normal = [0, 1, 0]
    y.SheetFunction.Origin = [0, 0, 0]
    Render(view)
    check(markers(intersect) == [], "no marker once the plane is y = 0 (got %s)" % markers(intersect))
    compare_image(view, "GuiDiagnosticGone.png")

    # Dragged outside the volume: reported with the sheet's ID, the layout refuses, the GUI stays.
    y.SheetFunction.Origin = [0, 3, 0]
    Render(view)
    found = markers(intersect)
    check(("SheetOutsideVolume", "2") in found, "a sheet outside the volume is named (got %s)" % found)
    layout = HexLayoutExtract(Input=intersect)
    layout.UpdatePipeline()
    check(layout.GetDataInformation().GetNumberOfCells() == 0, "no layout from an invalid configuration")
    y.SheetFunction.Origin = [0, 0, 0]
    layout.UpdatePipeline()
    check(layout.GetDataInformation().GetNumberOfCells() > 0, "the layout comes back once the sheet is back")

    # Add Suggested Sheet: on the cube with a cylinder around z and the planes x = 0 and y = 0, the
    # vertical edges are crossed by no sheet (D4); picking a D4 marker names it, and the filter adds
    # the plane it suggests (z = 0, across the edge's middle): the configuration passes.
    cube = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("cube.off")))
    ring = DualSheet(Input=OutputPort(cube, 0), SheetFunction="Cylinder")
    ring.SheetFunction.Radius = 0.3
    px = DualSheet(Input=OutputPort(ring, 0), SheetFunction="Plane")
    py = DualSheet(Input=OutputPort(px, 0), SheetFunction="Plane")
    py.SheetFunction.Normal = [0, 1, 0]
    before = DualSheetIntersect(Input=OutputPort(py, 0), FeatureGraph=OutputPort(cube, 1))
    found = markers(before)
    d4 = [i for i, (t, _) in enumerate(found) if t == "D4"]
    check(len(d4) == 4, "the cube's 4 vertical edges uncrossed: 4 D4 markers (got %s)" % found)
    SelectIDs(IDs=[0, d4[0]], FieldType="POINT", Source=OutputPort(before, 1))
    added = AddSuggestedSheet(Input=OutputPort(py, 0), Diagnostics=OutputPort(before, 1), DiagnosticIndex=d4[0])
    after = DualSheetIntersect(Input=OutputPort(added, 0), FeatureGraph=OutputPort(cube, 1))
    Show(OutputPort(added, 1), view)
    Render(view)
    added.UpdatePropertyInformation()
    sheet = added.GetProperty("AddedSheet").GetElement(0)
    check(markers(after) == [] and '"normal":[0.0,0.0,' in sheet and '"type":"plane"' in sheet,
          "Add Suggested Sheet on the picked D4 adds the plane z = 0 (%s) and the configuration passes (got %s)"
          % (sheet, markers(after)))
    cube_layout = HexLayoutExtract(Input=OutputPort(after, 0))
    cube_layout.UpdatePipeline()
    check(cube_layout.GetDataInformation().GetNumberOfCells() > 0, "and has a hex layout (%d hexes)"
          % cube_layout.GetDataInformation().GetNumberOfCells())


dsmtest.gui_main(main)

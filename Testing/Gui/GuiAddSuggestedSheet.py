# SPDX-License-Identifier: AGPL-3.0-or-later
"""The set-up of gui.AddSuggestedSheet and gui.AddSuggestedSheetTurn (paraview --script=...
--test-script=GuiAddSuggestedSheet.xml), one diagnostic marker picked as a user would in the view;
the event script then presses Add Suggested Sheet on the plugin's toolbar.
- DSM_GUI_CASE=D4: the cube with a cylinder around z and the planes x = 0 and y = 0, whose vertical
  edges no sheet crosses (4 D4 markers). The action inserts the plane z = 0 before the Intersect;
  the baseline shows it and no marker left.
- DSM_GUI_CASE=C1: the cube with x = 0, z = 0 and a plane 10 degrees off x = 0 (C1). The action
  turns that plane's own source to meet x = 0 at 90 degrees.
- DSM_GUI_CASE=C1File: the same sheets from a configuration file, where the turned plane has no
  source: the action creates the Add Suggested Sheet filter with the picked diagnostic's index.
The set-up's own checks fail the run before the events play."""
from paraview.simple import *
import json
import os
import dsmtest
from dsmtest import check, data, fetch

view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
case = os.environ["DSM_GUI_CASE"]
tilted = [0.9848, 0.1736, 0]  # 10 degrees off x = 0
if case == "C1File":
    config = os.path.join(dsmtest.ARGS.temp, "cube-c1.json")
    with open(config, "w") as f:
        json.dump({"format": "dual-sheets", "version": 1, "surface": data("cube.off"), "feature_angle": 30,
                   "sheets": [{"type": "plane", "name": "z", "origin": [0, 0, 0], "normal": [0, 0, 1]},
                              {"type": "plane", "name": "x", "origin": [0, 0, 0], "normal": [1, 0, 0]},
                              {"type": "plane", "name": "y", "origin": [0, 0, 0], "normal": tilted}]}, f)
    reader = DualSheetConfigurationReader(FileName=config)
    Show(OutputPort(reader, 2), view).Opacity = 0.15
    intersect = DualSheetIntersect(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1))
    dsmtest.show_markers(intersect, view, 0.05, [2.2, -3.0, 2.0])
    wanted_type = "C1"
else:
    cube = DualSheetDomain(Input=OFFSurfaceReader(FileName=data("cube.off")))
    Show(OutputPort(cube, 2), view).Opacity = 0.15
    if case == "D4":
        first = DualSheet(Input=OutputPort(cube, 0), SheetName="ring", SheetFunction="Cylinder")
        first.SheetFunction.Radius = 0.3
    else:
        first = DualSheet(Input=OutputPort(cube, 0), SheetName="z", SheetFunction="Plane")
        first.SheetFunction.Normal = [0, 0, 1]
    px = DualSheet(Input=OutputPort(first, 0), SheetName="x", SheetFunction="Plane")
    px.SheetFunction.Normal = [1, 0, 0]
    py = DualSheet(Input=OutputPort(px, 0), SheetName="y", SheetFunction="Plane")
    py.SheetFunction.Normal = [0, 1, 0] if case == "D4" else tilted
    for sheet in (first, px, py):
        Show(OutputPort(sheet, 1), view).Opacity = 0.5
    intersect = DualSheetIntersect(Input=OutputPort(py, 0), FeatureGraph=OutputPort(cube, 1))
    dsmtest.show_markers(intersect, view, 0.05, [2.2, -3.0, 2.0])
    wanted_type = case
diagnostics = fetch(intersect, 1)
types = [diagnostics.GetPointData().GetAbstractArray("Type").GetValue(i) for i in range(diagnostics.GetNumberOfPoints())]
wanted = [i for i, t in enumerate(types) if t == wanted_type]
check(len(wanted) == (4 if case == "D4" else 1),
      "the %s markers: %s (got %s)" % (case, "the cube's 4 vertical edges uncrossed" if case == "D4" else
                                       "the plane 10 degrees off x = 0", types))
SelectIDs(IDs=[0, wanted[-1]], FieldType="POINT", Source=OutputPort(intersect, 1))
print("GuiAddSuggestedSheet: picked diagnostic %d of %d (%s)" % (wanted[-1], len(types), " ".join(types)), flush=True)
if dsmtest._failures:
    print("set-up failed:", dsmtest._failures, flush=True)
    os._exit(1)

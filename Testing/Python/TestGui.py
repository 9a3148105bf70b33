# SPDX-License-Identifier: AGPL-3.0-or-later
"""Run by the ParaView GUI (paraview --script=...): the plugin loads in the GUI and the chain
renders in its view. The GUI has no exit-after-script option, so this ends the process itself."""
from paraview.simple import *
import dsmtest
from dsmtest import check, compare_image, data


def main():
    dsmtest.load_plugin(globals())
    reader = DualSheetConfigurationReader(FileName=data("cylinder-ogrid.json"))
    layout = HexLayoutExtract(Input=DualSheetIntersect(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1)))
    layout.UpdatePipeline()
    check(layout.GetDataInformation().GetNumberOfCells() == 10, "the GUI builds the 10-hex O-grid layout")
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    display = Show(Shrink(Input=layout, ShrinkFactor=0.8), view)
    ColorBy(display, ("CELLS", "LayoutCellId"))
    view.CameraPosition = [1.6, -2.2, 1.4]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    ResetCamera(view)
    compare_image(view, "GuiCylinderOGridLayout.png")


dsmtest.gui_main(main)

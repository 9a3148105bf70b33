# SPDX-License-Identifier: AGPL-3.0-or-later
"""Shared set-up for the pvpython tests: arguments, plugin, error capture, validation, images."""
import argparse
import math
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

# ctest passes the locations in the environment: pvpython keeps options such as --data for itself.
ARGS = argparse.Namespace(**{name: os.environ["DSM_" + name.upper()]
                             for name in ("plugin", "data", "baselines", "temp", "bin")})
os.makedirs(ARGS.temp, exist_ok=True)

_failures = []


_proxies = {}


def load_plugin(namespace):
    """Loads the plugin; its proxies appear in `namespace` (the test's globals)."""
    LoadPlugin(ARGS.plugin, remote=False, ns=namespace)
    _proxies.update(namespace)


def data(name):
    return os.path.join(ARGS.data, name)


def temp(name):
    return os.path.join(ARGS.temp, name)


def watch(proxy):
    """Collects the errors and warnings of a proxy's VTK object (pvpython's builtin session)."""
    messages = []

    @calldata_type(VTK_STRING)
    def collect(caller, event, text):
        print("%s: %s" % (event, text))
        messages.append(text)

    algorithm = proxy.GetClientSideObject()
    algorithm.AddObserver("ErrorEvent", collect)
    algorithm.AddObserver("WarningEvent", collect)
    return messages


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        _failures.append(what)


def fetch(proxy, port=0):
    return servermanager.Fetch(proxy, idx=port)


def field(data_object, name, index=0):
    array = data_object.GetFieldData().GetAbstractArray(name)
    return None if array is None else array.GetVariantValue(index).ToString() if array.IsA("vtkStringArray") \
        else array.GetTuple1(index)


def report_of(proxy):
    """The Report information property of Harmonic Primalize or Hex Mesh Validator (the meshes
    carry numeric arrays only)."""
    proxy.UpdatePropertyInformation()
    return proxy.GetProperty("Report").GetData()


def validate(proxy, port=0):
    """Runs Hex Mesh Validator on a hex-mesh output; returns (valid, min scaled Jacobian, report)."""
    validator = _proxies["HexMeshValidator"](Input=servermanager.OutputPort(proxy, port))
    grid = fetch(validator)
    report = report_of(validator)
    print(report)
    cross_check_scaled_jacobian(fetch(proxy, port), field(grid, "MinScaledJacobian"), fetch(validator, 1))
    return field(grid, "Valid") == 1, field(grid, "MinScaledJacobian"), report


def cross_check_scaled_jacobian(mesh, reported_min, histogram):
    """VTK's own vtkMeshQuality (Verdict's HexScaledJacobian) against ours: per cell where the mesh
    carries our ScaledJacobian array, the minimum the validator reported, and its histogram table
    (bin 0: <= 0; bin k: ((k-1)/10, k/10])."""
    from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
    if mesh.GetNumberOfCells() == 0:
        return
    quality = vtkMeshQuality()
    quality.SetInputData(mesh)
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    theirs = quality.GetOutput().GetCellData().GetArray("Quality")
    ours = mesh.GetCellData().GetArray("ScaledJacobian")
    cells = range(mesh.GetNumberOfCells())
    worst = max((abs(theirs.GetValue(c) - ours.GetValue(c)) for c in cells), default=0) if ours else 0
    lowest = min(theirs.GetValue(c) for c in cells)
    check(worst < 1e-9 and reported_min is not None and abs(lowest - reported_min) < 1e-9,
          "vtkMeshQuality's HexScaledJacobian agrees with ours on %d hexes (per cell %.1e, min %.6f vs %s)"
          % (mesh.GetNumberOfCells(), worst, lowest, reported_min))
    expected = [0] * 11
    for c in cells:
        q = theirs.GetValue(c)
        expected[0 if q <= 0 else min(10, max(1, math.ceil(q * 10 - 1e-12)))] += 1
    column = histogram.GetColumnByName("Hexes")
    ours_bins = [column.GetValue(i) for i in range(histogram.GetNumberOfRows())] if column else None
    check(ours_bins == expected, "the validator's histogram is vtkMeshQuality's, binned (%s vs %s)" % (ours_bins, expected))


def scaled_jacobian_view(source, lowest):
    """A white 600 x 450 render view showing `source` with its edges, colored by ScaledJacobian
    from `lowest` to 1; returns the view."""
    from paraview.simple import ColorBy, CreateView, GetColorTransferFunction, Show
    view = CreateView("RenderView")
    view.ViewSize = [600, 450]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    view.UseColorPaletteForBackground = 0
    display = Show(source, view)
    display.SetRepresentationType("Surface With Edges")
    ColorBy(display, ("CELLS", "ScaledJacobian"))
    display.LookupTable = GetColorTransferFunction("ScaledJacobian")
    display.LookupTable.ApplyPreset("Viridis (matplotlib)", True)
    display.LookupTable.RescaleTransferFunction(lowest, 1.0)
    return view


def compare_image(view, baseline_name, threshold=10):
    """Saves a screenshot and compares it with Testing/Baselines/<name>; DSM_UPDATE_BASELINES=1 rewrites it."""
    from paraview.simple import SaveScreenshot
    from vtkmodules.vtkImagingCore import vtkImageDifference
    from vtkmodules.vtkIOImage import vtkPNGReader
    shot = temp(baseline_name)
    SaveScreenshot(shot, view, ImageResolution=[600, 450])
    baseline = os.path.join(ARGS.baselines, baseline_name)
    if os.environ.get("DSM_UPDATE_BASELINES") == "1":
        import shutil
        shutil.copyfile(shot, baseline)
        print("updated baseline", baseline)
    if not os.path.exists(baseline):
        check(False, "baseline %s exists (the new image is %s)" % (baseline, shot))
        return
    readers = []
    for path in (shot, baseline):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        readers.append(reader)
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.Update()
    error = difference.GetThresholdedError()
    check(error <= threshold, "image %s matches its baseline (thresholded error %.2f <= %g; new image %s)"
          % (baseline_name, error, threshold, shot))


def show_markers(intersect, view, radius, camera):
    """Dual Sheet Intersect's diagnostics as red spheres in `view`, seen from `camera` (a position
    looking at the origin, z up), rendered."""
    from paraview.simple import OutputPort, ResetCamera, Render, Show
    marker = Show(OutputPort(intersect, 1), view)
    marker.SetRepresentationType("Point Gaussian")
    marker.GaussianRadius = radius
    marker.ColorArrayName = ["POINTS", ""]
    marker.AmbientColor = marker.DiffuseColor = [1, 0, 0]
    view.CameraPosition = camera
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    ResetCamera(view)
    Render(view)


def gui_main(body):
    """For the scripts the ParaView GUI runs (paraview --script=...): the GUI sends print() to its
    output window and has no exit-after-script option, so this points the output at the terminal,
    runs body and ends the process with the checks' verdict."""
    import traceback
    sys.stdout = sys.stderr = sys.__stderr__
    try:
        body()
        failed = len(_failures)
    except Exception:
        traceback.print_exc()
        failed = 1
    print("GUI test", "failed" if failed else "passed", flush=True)
    os._exit(1 if failed else 0)


def finish():
    # Views go before the interpreter does: tearing down their GL contexts at exit trips Xvfb.
    from paraview.simple import Delete, GetViews
    for view in GetViews():
        Delete(view)
    if _failures:
        print("%d check(s) failed:\n  %s" % (len(_failures), "\n  ".join(_failures)))
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)

# SPDX-License-Identifier: AGPL-3.0-or-later
"""Harmonic Primalize in pvpython: valid hex meshes, subdivisions reuse the maps, an image baseline."""
from paraview.simple import *
import dsmtest
from dsmtest import check, compare_image, data, fetch, field, scaled_jacobian_view, validate, watch

dsmtest.load_plugin(globals())

# The cube with its three planes and per-sheet subdivisions (4, 4, [2, 3]): 8 x 8 x 5 hexes.
cube = DualSheetConfigurationReader(FileName=data("cube-3-planes.json"))
cube_mesh = HarmonicPrimalize(Input=OutputPort(cube, 0), FeatureGraph=OutputPort(cube, 1))
grid = fetch(cube_mesh)
check(grid.GetNumberOfCells() == 8 * 8 * 5, "cube: (4+4)(4+4)(2+3) = 320 hexes (got %d)" % grid.GetNumberOfCells())
valid, min_sj, _ = validate(cube_mesh)
check(valid and min_sj > 0.99, "cube mesh is valid, min scaled Jacobian > 0.99 with its features kept (%.4f)" % min_sj)

# The O-grid: 10 layout hexes, 2 subdivisions per side.
reader = DualSheetConfigurationReader(FileName=data("cylinder-ogrid.json"))
mesh = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1), SubdivisionOverride=2)
grid = fetch(mesh)
check(grid.GetNumberOfCells() == 10 * 4 * 4 * 4, "O-grid: 640 hexes (got %d)" % grid.GetNumberOfCells())
types = set(grid.GetCellType(i) for i in range(grid.GetNumberOfCells()))
check(types == {12}, "all cells are VTK_HEXAHEDRON")
valid, min_sj, report = validate(mesh)
check(valid, "O-grid mesh is valid (min scaled Jacobian %.3f)" % min_sj)
check(field(grid, "ReusedMaps") == 0, "the first run computes the maps")
# pvpython starts on VTK's sequential SMP backend: the filter's update runs on the STDThread
# pool and sets the backend back; the mesh is the one dsm-mesh makes on the sequential backend,
# point for point.
import os
import subprocess
from vtkmodules.vtkCommonCore import vtkSMPTools
mesh.UpdatePropertyInformation()
first_line = mesh.GetProperty("Timings").GetElement(0).splitlines()[0]
if not os.environ.get("VTK_SMP_BACKEND_IN_USE"):
    check(first_line.startswith("threads: STDThread") and vtkSMPTools.GetBackend() == "Sequential",
          "the update ran on the STDThread pool, ParaView's backend is sequential again (%s; %s)"
          % (first_line, vtkSMPTools.GetBackend()))
sequential = dict(os.environ, VTK_SMP_BACKEND_IN_USE="Sequential")
subprocess.run([os.path.join(dsmtest.ARGS.bin, "dsm-mesh"), data("cylinder-ogrid.json"), "-o", dsmtest.temp("ogrid-sequential.vtu"),
                "--subdivisions", "2", "--quiet"], env=sequential, check=True)
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
serial_reader = vtkXMLUnstructuredGridReader()
serial_reader.SetFileName(dsmtest.temp("ogrid-sequential.vtu"))
serial_reader.Update()
serial = serial_reader.GetOutput()
same = serial.GetNumberOfPoints() == grid.GetNumberOfPoints() and all(
    serial.GetPoint(i) == grid.GetPoint(i) for i in range(grid.GetNumberOfPoints()))
check(same, "the threaded filter's O-grid is dsm-mesh's on the sequential backend, point for point (%d and %d points)"
      % (grid.GetNumberOfPoints(), serial.GetNumberOfPoints()))
mesh.SubdivisionOverride = 3
grid = fetch(mesh)
check(grid.GetNumberOfCells() == 10 * 6 * 6 * 6, "3 subdivisions: 2160 hexes (got %d)" % grid.GetNumberOfCells())
check(field(grid, "ReusedMaps") == 1, "new subdivisions reuse the maps")
check(validate(mesh)[0], "and the new mesh is valid")
mesh.SubdivisionOverride = 2
# Remesh Folded Cells changes the maps: they are made again, injective, and the same 640 hexes.
mesh.RemeshFoldedCells = 1
grid = fetch(mesh)
check(field(grid, "ReusedMaps") == 0 and field(grid, "InvertedMapTets") == 0 and grid.GetNumberOfCells() == 640
      and validate(mesh)[0], "Remesh Folded Cells maps again: no map tet inverted, 640 valid hexes (%d inverted)"
      % field(grid, "InvertedMapTets"))
mesh.RemeshFoldedCells = 0
grid = fetch(mesh)
check(field(grid, "ReusedMaps") == 0, "and turned off again, maps again")
# Warm Start: the next subdivision starts from the last run's adjustment (its own filter, so that
# the meshes below are the same input's alone).
warm = HarmonicPrimalize(Input=OutputPort(reader, 0), FeatureGraph=OutputPort(reader, 1), SubdivisionOverride=2, WarmStart=1)
fetch(warm)
warm.SubdivisionOverride = 3
grid = fetch(warm)
warm.UpdatePropertyInformation()
timings = warm.GetProperty("Timings").GetElement(0)
check(field(grid, "ReusedMaps") == 1 and grid.GetNumberOfCells() == 2160 and validate(warm)[0]
      and "warm start: the last run's moves taken" in timings,
      "Warm Start: 3 subdivisions from the adjusted 2, the maps reused, 2160 valid hexes (%s)"
      % [l for l in timings.splitlines() if "start" in l])
Delete(warm)

# Only numeric arrays: ParaView's Save Data writes a .vtu that meshio (no string arrays) reads,
# with the element codes as one component per sheet. A layout cell is a dual vertex (three
# sheets meet: three zeros), a dual cell has none.
import meshio
SaveData(dsmtest.temp("ogrid-saved.vtu"), proxy=mesh, DataMode="Binary")
saved = meshio.read(dsmtest.temp("ogrid-saved.vtu"))
hexes = sum(len(block.data) for block in saved.cells if block.type == "hexahedron")
layout_codes = saved.cell_data["LayoutCell"][0]
elements = saved.point_data["LayoutElement"]
check(hexes == 640 and len(saved.cells) == 1 and layout_codes.shape == (640, 5) and elements.shape == (len(saved.points), 5)
      and all(list(c).count(0) == 3 for c in layout_codes) and 0 not in saved.cell_data["DualCell"][0]
      and set(elements.flatten()) == {-1, 0, 1} and len({tuple(c) for c in layout_codes}) == 10
      and len({tuple(c) for c in saved.cell_data["DualCell"][0]}) == 24,
      "meshio reads Save Data's .vtu: 640 hexes, 10 layout cells and 24 dual cells as sign codes over the 5 sheets (got %d hexes, %s)"
      % (hexes, layout_codes.shape))
check("VALID hex mesh: 640 hexes" in dsmtest.report_of(mesh), "the report is the Report property")

# Save Data to the solver formats (Dual Sheet Hex Mesh for Solvers, chosen by the extension), read
# back by readers that are not ours: the O-grid's boundary quads on the cylinder's 3 surface
# patches (the two caps, the side), as sets named patch_0..2, in Gmsh (meshio), Exodus II
# (VTK's IOSS reader: side sets, which it makes into quads from element and side numbers) and CGNS
# (VTK's CGNS reader: boundary patches).
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
surface = vtkDataSetSurfaceFilter()
surface.SetInputData(fetch(mesh))
surface.Update()
boundary_quads = surface.GetOutput().GetNumberOfCells()
face_patch = fetch(mesh).GetCellData().GetArray("BoundaryPatch")
patch_values = [face_patch.GetComponent(h, k) for h in range(face_patch.GetNumberOfTuples()) for k in range(6)]
check(sorted(set(patch_values)) == [-1, 0, 1, 2] and len(patch_values) - patch_values.count(-1) == boundary_quads
      and field(fetch(mesh), "BoundaryPatchCount") == 3,
      "the hex mesh carries each boundary face's patch: 3 patches on the %d boundary quads" % boundary_quads)


def patch_sizes(named):
    return {k: v for k, v in named.items() if k.startswith("patch_")}


# .msh is this writer's alone, so Save Data takes it by the extension; ParaView's own writers also
# take .exo and .cgns, so there the writer is named (as the Save Data dialog's file type does).
SaveData(dsmtest.temp("ogrid-saved.msh"), proxy=mesh)
for extension in ("exo", "cgns"):
    writer = servermanager._getPyProxy(servermanager.ProxyManager().NewProxy("writers", "HexMeshWriter"))
    writer.Input = mesh
    writer.FileName = dsmtest.temp("ogrid-saved." + extension)
    writer.UpdatePipeline()
saved_msh = meshio.read(dsmtest.temp("ogrid-saved.msh"))
gmsh_sets = patch_sizes({name: sum(len(ids) for ids in blocks) for name, blocks in saved_msh.cell_sets.items()})
check(sorted(gmsh_sets) == ["patch_0", "patch_1", "patch_2"] and sum(gmsh_sets.values()) == boundary_quads,
      "Save Data .msh: meshio reads 3 patch sets of the %d boundary quads (%s)" % (boundary_quads, gmsh_sets))
from vtkmodules.vtkIOIOSS import vtkIOSSReader
from vtkmodules.vtkCommonDataModel import vtkPartitionedDataSetCollection
ioss = vtkIOSSReader()
ioss.SetFileName(dsmtest.temp("ogrid-saved.exo"))
ioss.UpdateInformation()
for kind in (ioss.SIDESET, ioss.NODESET):
    selection = ioss.GetEntitySelection(kind)
    for i in range(selection.GetNumberOfArrays()):
        selection.EnableArray(selection.GetArrayName(i))
ioss.Update()
collection = ioss.GetOutputDataObject(0)
exodus_sets = {}
for i in range(collection.GetNumberOfPartitionedDataSets()):
    block = collection.GetPartitionedDataSet(i).GetPartition(0)
    name = collection.GetMetaData(i).Get(vtkPartitionedDataSetCollection.NAME())
    kind = "side" if block.GetCellData().GetArray("element_side") else "node" if name != "volume" else "volume"
    exodus_sets[(kind, name)] = block
sides = {name: b.GetNumberOfCells() for (kind, name), b in exodus_sets.items() if kind == "side"}
quads_only = all(b.GetCellType(c) == 9 for (kind, _), b in exodus_sets.items() if kind == "side" for c in range(b.GetNumberOfCells()))
check(sides == gmsh_sets and quads_only and exodus_sets[("volume", "volume")].GetNumberOfCells() == 640
      and sorted(name for kind, name in exodus_sets if kind == "node") == ["patch_0", "patch_1", "patch_2"],
      "Save Data .exo: the IOSS reader finds the block 'volume' (640 hexes), side sets of quads and node sets by patch name (%s)" % sides)
from vtkmodules.vtkIOCGNSReader import vtkCGNSReader
cgns = vtkCGNSReader()
cgns.SetFileName(dsmtest.temp("ogrid-saved.cgns"))
cgns.UpdateInformation()
cgns.LoadBndPatchOn()
cgns.Update()


def named_blocks(blocks, found):
    for i in range(blocks.GetNumberOfBlocks()):
        name = blocks.GetMetaData(i).Get(blocks.NAME())
        found.setdefault(name, []).append(blocks.GetBlock(i))
        if blocks.GetBlock(i) and blocks.GetBlock(i).IsA("vtkMultiBlockDataSet"):
            named_blocks(blocks.GetBlock(i), found)
    return found


cgns_blocks = named_blocks(cgns.GetOutput(), {})
patches_block = cgns_blocks["Patches"][0]
cgns_sets = {patches_block.GetMetaData(i).Get(patches_block.NAME()): patches_block.GetBlock(i).GetNumberOfCells()
             for i in range(patches_block.GetNumberOfBlocks())}
check(cgns_sets == gmsh_sets and cgns_blocks["Internal"][0].GetNumberOfCells() == 640,
      "Save Data .cgns: the CGNS reader finds 640 hexes and the boundary patches by name (%s)" % cgns_sets)

# Layout preview: the hex edges on the sheets and the boundary; the z sheet's loop, front and back.
preview = HexLayoutPreview(Input=cube_mesh, SelectedSheet=2)
quads = fetch(preview, 0)
on = quads.GetCellData().GetArray("Sheet")
counts = {}
for i in range(on.GetNumberOfTuples()):
    counts[int(on.GetValue(i))] = counts.get(int(on.GetValue(i)), 0) + 1
check(counts == {-1: 2 * (64 + 40 + 40), 0: 40, 1: 40, 2: 64},
      "preview: the boundary's and each sheet's quads (got %s)" % counts)
layout = quads.GetCellData().GetArray("LayoutCellId")
in_mesh = fetch(cube_mesh).GetCellData().GetArray("LayoutCellId")
check(layout is not None and {int(layout.GetValue(i)) for i in range(layout.GetNumberOfTuples())}
      == {int(in_mesh.GetTuple1(i)) for i in range(in_mesh.GetNumberOfTuples())},
      "preview quads colored by layout cell: every layout cell shows")
loops = fetch(preview, 1)
sides = loops.GetCellData().GetArray("Side")
check(loops.GetNumberOfCells() == 2 * 32 and sorted(set(sides.GetValue(i) for i in range(sides.GetNumberOfTuples()))) == [-1, 1],
      "the z sheet's loop (32 edges) drawn in front and behind (got %d segments)" % loops.GetNumberOfCells())

# Dragging a hex vertex (Move Hex Vertex): the cube's center vertex toward a far target stops
# while the hexes around it stay valid; a face vertex slides on its face; a bad ID is an error.
def nearest(grid, x):
    return min(range(grid.GetNumberOfPoints()),
               key=lambda i: sum((a - b) ** 2 for a, b in zip(grid.GetPoint(i), x)))


cube_grid = fetch(cube_mesh)
drag = MoveHexVertex(Input=cube_mesh, Domain=OutputPort(cube, 0), FeatureGraph=OutputPort(cube, 1),
                     PointId=nearest(cube_grid, (0, 0, 0)), TargetPosition=[2, 0, 0])
dragged = fetch(drag)
fraction = field(dragged, "MovedFraction")
check(0 < fraction < 1, "the interior vertex moves part of the way (%.3f)" % fraction)
valid, min_sj, _ = validate(drag)
check(valid and min_sj >= 0.05, "after the drag the mesh is valid, min scaled Jacobian >= 0.05 (%.3f)" % min_sj)
face = nearest(cube_grid, (0.5, 0, 0))
drag.PointId = face
drag.TargetPosition = [0.9, 0.12, 0.0]
dragged = fetch(drag)
x = dragged.GetPoint(face)
check(abs(x[0] - 0.5) < 1e-9 and x[1] > 0.05, "a face vertex slides along its face (%s)" % (x,))
check(validate(drag)[0], "and the mesh stays valid")
drag.PointId = 10 ** 6
messages = watch(drag)
check(fetch(drag).GetNumberOfCells() == 0 and any("does not exist" in m for m in messages),
      "a vertex ID that does not exist: an error, no mesh")

# An invalid configuration: an error, no mesh.
bad = HarmonicPrimalize(Input=OutputPort(DualSheetConfigurationReader(FileName=data("cylinder-c4.json")), 0))
messages = watch(bad)
check(fetch(bad).GetNumberOfCells() == 0 and any("C4" in m for m in messages), "C4 configuration: an error, no mesh")

# The final mesh colored by scaled Jacobian, cut open.
cut = Clip(Input=mesh)
cut.ClipType = "Plane"
cut.ClipType.Normal = [1, 1, 0]
cut.Crinkleclip = 1
view = scaled_jacobian_view(cut, 0.5)
view.CameraPosition = [1.6, -2.2, 1.4]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
compare_image(view, "CylinderOGridHexMesh.png")

dsmtest.finish()

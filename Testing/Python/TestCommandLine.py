# SPDX-License-Identifier: AGPL-3.0-or-later
"""dsm-layout and pvbatch: the main job from the command line, its exit codes and messages."""
import importlib.machinery
import json
import os
import re
import subprocess

from paraview.simple import *
import dsmtest
from dsmtest import ARGS, check, data, fetch, temp, validate

dsmtest.load_plugin(globals())
tool = os.path.join(ARGS.bin, "dsm-layout")


def run(*arguments):
    result = subprocess.run([tool] + list(arguments), capture_output=True, text=True)
    print(result.stdout[-2000:], result.stderr[-2000:])
    return result.returncode, result.stdout + result.stderr


code, out = run(data("cylinder-ogrid.json"), "-o", temp("ogrid.vtu"), "--diagnostics", temp("ogrid-diagnostics.vtp"))
check(code == 0, "dsm-layout on a valid configuration exits 0")
check("layout: 10 hexes, 24 vertices" in out and "VALID hex mesh" in out, "it prints the layout summary and the report")
check("topology extraction: " in out and " s" in out, "it prints stage timings")
check("vtkDualSheetConfigurationReader 100%" in out, "it prints progress")
written = XMLUnstructuredGridReader(FileName=[temp("ogrid.vtu")])
check(fetch(written).GetNumberOfCells() == 10, "the written .vtu reads back in ParaView with 10 hexes")
check(validate(written)[0], "and is a valid hex mesh")

code, out = run(data("cylinder-c4.json"), "-o", temp("c4.vtu"), "--diagnostics", temp("c4-diagnostics.vtp"))
check(code == 2, "an invalid configuration exits 2 (got %d)" % code)
check("C4" in out and "sheets 0 'core', 1 'x=0', 2 'mid'" in out and "INVALID sheet configuration" in out,
      "with the diagnostic, naming the sheets by ID and name")
check(not os.path.exists(temp("c4.vtu")), "and writes no layout")
diagnostics = XMLPolyDataReader(FileName=[temp("c4-diagnostics.vtp")])
check(fetch(diagnostics).GetNumberOfPoints() == 1, "the diagnostics file holds the C4 marker")

# --features: the feature graph a designer places sheets by, without tets (no -o needed).
result = subprocess.run([tool, data("fandisk.json"), "--features", "--json"], stdout=subprocess.PIPE,
                        stderr=subprocess.PIPE, text=True)
features = json.loads(result.stdout)["features"] if result.returncode == 0 else {}
arcs, nodes = features.get("arcs", []), features.get("nodes", [])
check(len(nodes) == 24 and len(arcs) == 34 and features.get("patches") == 12,
      "dsm-layout --features: fandisk's 24 nodes, 34 arcs, 12 patches (%d, %d, %s)"
      % (len(nodes), len(arcs), features.get("patches")))
# Each arc's ends are nodes that list it, its length is the sum of its edges' lengths (positive).
check(all(a["closed_loop"] or all(a["id"] in nodes[n]["arcs"] for n in a["nodes"]) for a in arcs)
      and all(a["length"] > 0 and a["edges"] > 0 for a in arcs)
      and all(-180 <= a["crease_degrees"]["min"] <= a["crease_degrees"]["max"] <= 180 for a in arcs),
      "each arc's end nodes list it; lengths and crease angles are sane")
code, out = run(data("fandisk.json"), "--features")
check(code == 0 and "24 feature nodes, 34 feature arcs, 12 surface patches" in out and "crease angle" in out,
      "and as a table on the terminal")
check(fetch(DualSheetConfigurationReader(FileName=data("fandisk.json")), 1).GetCellData().GetArray("Patches")
      is not None, "the same figures are arrays of the reader's feature graph output (Length, CreaseAngle, Patches)")

# Fandisk with its sheets moved by the perturbation sweep: seed 7 is valid, and its straight-sided
# layout preview has an inverted hex: not an INVALID report. Seed 0 turns three sheets' meeting
# point near the bottom face into a layout hex whose boundary quads have flat corners on arcs 7
# and 31 (D5, found before any meshing; primalized, their hexes had a scaled Jacobian of 0).
sweep = importlib.machinery.SourceFileLoader(
    "sweep", os.path.join(os.path.dirname(os.path.abspath(ARGS.data)), "scripts", "perturbation-sweep")).load_module()
with open(data("fandisk.json")) as f:
    fandisk = json.load(f)
fandisk["surface"] = data(fandisk["surface"])
for seed in (0, 7):
    with open(temp("fandisk-nudged-%d.json" % seed), "w") as f:
        json.dump(sweep.perturb(fandisk, seed, 0.01), f)
code, out = run(temp("fandisk-nudged-7.json"), "-o", temp("nudged-layout.vtu"))
check(code == 0 and "layout: 39 hexes" in out and "layout preview: 1 of 39 straight-sided hexes inverted" in out
      and "INVALID" not in out, "dsm-layout: an inverted layout preview is said to be one, not an INVALID mesh")
check(out.count("D5 warning: feature arc") == 2, "with the design's two D5 warnings")
# --json: one report on stdout that a script reads; --quiet: nothing but errors and warnings.
result = subprocess.run([tool, temp("fandisk-nudged-0.json"), "-o", temp("nudged-0.vtu"), "--json"],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
report = json.loads(result.stdout)
flat = sorted((d["arcs"], d["sheets"]) for d in report["diagnostics"] if d["type"] == "D5" and not d["warning"])
check(result.returncode == 2 and report["exit_code"] == 2 and flat == [([7], [10, 11]), ([31], [1, 11])]
      and report["domain"]["tets"] > 0 and report["written"] == [],
      "dsm-layout --json: exit code, the D5 violations with their arcs and sheets, nothing written (%s)" % flat)
result = subprocess.run([tool, data("cylinder-ogrid.json"), "-o", temp("quiet-layout.vtu"), "--quiet"],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
check(result.returncode == 0 and result.stdout == "" and result.stderr == "" and os.path.exists(temp("quiet-layout.vtu")),
      "dsm-layout --quiet: a valid run prints nothing and writes the layout")
code, out = run(temp("fandisk-nudged-0.json"), "-o", temp("nudged-0.vtu"))
flat = [line for line in out.splitlines() if line.startswith("D5: ")]
check(code == 2 and len(flat) == 2 and "feature arc 7 " in flat[0] + flat[1] and "feature arc 31 " in flat[0] + flat[1]
      and all("180.0 degrees" in line for line in flat) and "sheets 10 'left wall x=-0.435', 11 'between the two creases'" in out,
      "dsm-layout: flat corners of a boundary layout quad are D5 violations with the arcs and sheets (exit %d)" % code)

# D2 counts crossings: fandisk's earlier sheet 6 (theta 128) is crossed twice by arc 11 on one
# boundary dual edge; both crossings would map to the edge's middle (a face map that cannot be
# injective), so the design is refused before meshing, with the arc, the sheet and where.
old_design = json.loads(json.dumps(fandisk))
old_design["sheets"][6]["normal"] = [-0.788405546994279, -0.6064265531957734, 0.10712509670666454]
with open(temp("fandisk-theta128.json"), "w") as f:
    json.dump(old_design, f)
code, out = run(temp("fandisk-theta128.json"), "-o", temp("theta128.vtu"))
d2 = [line for line in out.splitlines() if line.startswith("D2: ")]
check(code == 2 and len(d2) == 1 and "is crossed 2 times by feature arc 11; sheet 6 'fan sector theta=122'; feature arc 11; at (" in d2[0],
      "dsm-layout: an arc crossing one boundary dual edge twice is a D2 violation naming the arc and the sheet (%s)" % d2)

# Diagnostics in the user's terms: a cylinder too large for the cube (it cuts off only the corners) is the probable
# cause of most violations, named first with its name, the others marked; --json says which
# violations name it. The warnings before the long run come with the violations ("And N warnings").
big = {"format": "dual-sheets", "version": 1, "surface": data("cube.off"), "sheets": [
    {"type": "plane", "name": "x=0", "origin": [0, 0, 0], "normal": [1, 0, 0]},
    {"type": "plane", "name": "y=0", "origin": [0, 0, 0], "normal": [0, 1, 0]},
    {"type": "plane", "name": "low", "origin": [0, 0, -0.2], "normal": [0, 0, 1]},
    {"type": "plane", "name": "high", "origin": [0, 0, 0.2], "normal": [0, 0, 1]},
    {"type": "cylinder", "name": "big", "center": [0, 0, 0], "axis": [0, 0, 1], "radius": 0.7}]}
with open(temp("big-cylinder.json"), "w") as f:
    json.dump(big, f)
result = subprocess.run([tool, temp("big-cylinder.json"), "-o", temp("big.vtu"), "--json"], capture_output=True, text=True)
report = json.loads(result.stdout)
violations = [d for d in report["diagnostics"] if not d["warning"]]
marked = [d for d in violations if d.get("probable_cause_sheet") == 4]
check(result.returncode == 2 and "; probable cause: sheet 4 'big', in %d of %d violations" % (len(marked), len(violations))
      in violations[0]["message"] and violations[0]["message"].startswith(violations[0]["type"] + ": ")
      and all(d["message"].endswith("; with the probable cause, sheet 4 'big'") for d in marked[1:]) and violations[:len(marked)] == marked
      and "And 9 warning(s)" in result.stderr and "code +++++ = front of 0 'x=0', 1 'y=0', 2 'low', 3 'high', 4 'big'" in result.stderr,
      "dsm-layout: the probable cause first, by name, its %d violations marked, codes spelled out" % len(marked))
thin = [d for d in report["diagnostics"] if d["type"] == "ThinRegion"]
check(len(thin) == 1 and thin[0]["warning"] and thin[0]["sheets"] == [4]
      and "the layer between sheet 4 'big' and the boundary is 0.0" in thin[0]["message"] and "move the sheet at least" in thin[0]["message"],
      "dsm-layout --json: the thin layer between the cylinder and the cube's faces, a warning with its remedy")

with open(temp("bad.json"), "w") as f:
    f.write('{"format": "dual-sheets", "version": 1, "surface": "nowhere.off", "sheets": []}')
code, out = run(temp("bad.json"), "-o", temp("bad.vtu"))
check(code == 1 and "nowhere.off: no such file" in out, "a missing surface exits 1 and names it")
code, out = run("-o")
check(code == 1 and "usage:" in out, "bad arguments print the usage")
# Surface paths and headers that lie: errors that say what they are (they aborted the tool).
for name in ("loop-a.off", "loop-b.off", "huge.off", "folder.off"):
    path = temp(name)
    if os.path.islink(path) or os.path.isfile(path):
        os.remove(path)
os.symlink(temp("loop-b.off"), temp("loop-a.off"))
os.symlink(temp("loop-a.off"), temp("loop-b.off"))
os.makedirs(temp("folder.off"), exist_ok=True)
with open(temp("huge.off"), "w") as f:
    f.write("OFF\n2000000000 1 0\n0 0 0\n")
for surface, message in (("loop-a.off", "a loop of symbolic links"), ("folder.off", "a folder, not a surface file"),
                         ("huge.off", "file ends after 1 of 2000000000 vertices")):
    with open(temp("lying.json"), "w") as f:
        f.write('{"format": "dual-sheets", "version": 1, "surface": "%s", "sheets": []}' % temp(surface))
    code, out = run(temp("lying.json"), "-o", temp("lying.vtu"))
    check(code == 1 and message in out, "dsm-layout: a surface that is %s exits 1 and says so" % message)

# dsm-mesh: the whole job, to .vtu and Exodus II.
mesher = os.path.join(ARGS.bin, "dsm-mesh")


def run_mesher(*arguments):
    result = subprocess.run([mesher] + list(arguments), capture_output=True, text=True)
    print(result.stdout[-3000:], result.stderr[-2000:])
    return result.returncode, result.stdout + result.stderr


code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("ogrid-mesh.vtu"), "--subdivisions", "2")
check(code == 0 and "VALID hex mesh: 640 hexes" in out, "dsm-mesh writes a valid 640-hex O-grid mesh")
check("refinement (7.1)" in out and "3D parameterization (6.2, 6.3)" in out and "layout: 10 hexes" in out,
      "with stage timings and the layout summary")
check("vtkHarmonicPrimalize 100%" in out, "and progress")
mesh = XMLUnstructuredGridReader(FileName=[temp("ogrid-mesh.vtu")])
check(fetch(mesh).GetNumberOfCells() == 640 and validate(mesh)[0], "the .vtu reads back valid")
import meshio  # a reader that is not ours, and refuses string arrays
written = meshio.read(temp("ogrid-mesh.vtu"))
quality = written.cell_data["ScaledJacobian"][0]
check([block.type for block in written.cells] == ["hexahedron"] and len(written.cells[0].data) == 640
      and len(written.points) == fetch(mesh).GetNumberOfPoints() and written.cell_data["LayoutCell"][0].shape == (640, 5)
      and 0.8 < quality.min() <= quality.max() <= 1,
      "meshio reads dsm-mesh's .vtu: 640 hexes, the layout cells' sign codes, ScaledJacobian")
result = subprocess.run([mesher, data("cylinder-ogrid.json"), "-o", temp("ogrid-json.vtu"), "--subdivisions", "1", "--json"],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
report = json.loads(result.stdout)
check(result.returncode == 0 and report["mesh"]["valid"] and report["mesh"]["hexes"] == 80
      and report["mesh"]["min_scaled_jacobian"] > 0.5 and report["mesh"]["inverted"] == 0
      and report["layout"]["hexes"] == 10 and report["written"] == [temp("ogrid-json.vtu")] and "primalization" in report["timings"],
      "dsm-mesh --json: the mesh's figures, the layout, the timings and the file written")
inverted = re.search(r"inverted map tets \d+ -> (\d+)", result.stderr)
check(inverted and report["maps"]["inverted_map_tets"] == int(inverted.group(1)),
      "dsm-mesh --json: the 3D maps' tets still inverted, as its timing lines say (%s, %s)"
      % (report.get("maps"), inverted.group(0) if inverted else "no line"))
# --remesh-folded-cells: the O-grid's cells whose maps fold after their refinement are remeshed
# inside their faces, and every map is injective (the default leaves tets folded there).
result = subprocess.run([mesher, data("cylinder-ogrid.json"), "-o", temp("ogrid-remeshed.vtu"), "--subdivisions", "2",
                         "--remesh-folded-cells", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
report = json.loads(result.stdout)
remeshed = re.search(r"inverted map tets \d+ -> 0; (\d+) dual cells remeshed inside their faces", result.stderr)
check(result.returncode == 0 and report["mesh"]["valid"] and report["mesh"]["hexes"] == 640
      and report["maps"]["inverted_map_tets"] == 0 and remeshed and int(remeshed.group(1)) > 0
      and report["mesh"]["min_scaled_jacobian"] > 0.84,
      "dsm-mesh --remesh-folded-cells: injective 3D maps, the cells remeshed counted, 640 valid hexes (%s, %s)"
      % (report.get("maps"), report.get("mesh", {}).get("min_scaled_jacobian")))
# --tets-across-walls: the pocket plate's thin rim and floor get smaller tets (about twice as many
# in all; measured 21,888 -> 45,703), and the mesh is the same: valid, with every feature.
sized = {}
for extra in ([], ["--tets-across-walls", "3"]):
    result = subprocess.run([mesher, data("pocket-plate.json"), "-o", temp("pocket-sized.vtu"), "--json"] + extra,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sized[len(extra)] = (result.returncode, json.loads(result.stdout))
(plain_code, plain), (graded_code, graded) = sized[0], sized[2]
check(plain_code == 0 and graded_code == 0 and graded["domain"]["tets"] > 1.8 * plain["domain"]["tets"]
      and graded["mesh"]["valid"] and graded["mesh"]["hexes"] == plain["mesh"]["hexes"] == 136
      and "feature nodes missing 0 of 16, feature arcs missing 0 of 24" in graded["mesh"]["report"]
      and graded["mesh"]["min_scaled_jacobian"] > 0.98,
      "dsm-mesh --tets-across-walls 3: more tets where the pocket plate is thin, the same valid 136 hexes (%s -> %s tets)"
      % (plain["domain"]["tets"], graded["domain"]["tets"]))
code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("ogrid-mesh.exo"), "--subdivisions", "1")
exodus = ExodusIIReader(FileName=[temp("ogrid-mesh.exo")])
exodus.UpdatePipeline()
check(code == 0 and exodus.GetDataInformation().GetNumberOfCells() == 80, "Exodus II output reads back: 80 hexes")

# Solver formats with boundary sets, read by meshio (not ours): the pocket plate's 11 surface
# patches (6 box faces, the top one around the opening, and the pocket's floor and 4 walls) and
# the configuration's groups. Each patch's quads lie in one plane (its face), and a group is the
# union of its patches.
with open(data("pocket-plate.json")) as f:
    plate = json.load(f)
plate["surface"] = data(plate["surface"])
# The pocket's patches are those beside a concave arc (its floor's and corners' edges), as the
# features listing gives them: the IDs a user reads there are the IDs of the mesh's sets.
listing = json.loads(subprocess.run([os.path.join(ARGS.bin, "dsm-layout"), data("pocket-plate.json"), "--features", "--json"],
                                    stdout=subprocess.PIPE, text=True).stdout)["features"]
pocket = sorted({p for arc in listing["arcs"] if arc["crease_degrees"]["mean"] < 0 for p in arc["patches"]})
plate["boundary_groups"] = {"pocket": pocket, "walls": [0, 2]}
with open(temp("plate-groups.json"), "w") as f:
    json.dump(plate, f)
import numpy


def quad_normal(points, quad):
    n = numpy.cross(points[quad[2]] - points[quad[0]], points[quad[3]] - points[quad[1]])
    return n / numpy.linalg.norm(n)


code, out = run_mesher(temp("plate-groups.json"), "-o", temp("plate.msh"))
msh = meshio.read(temp("plate.msh")) if code == 0 else None
patches = sorted(k for k in (msh.cell_sets if msh else {}) if k.startswith("patch_"))
check(code == 0 and len(patches) == 11 and {"volume", "pocket", "walls"} <= set(msh.cell_sets),
      "dsm-mesh -o .msh: meshio reads the volume, 11 patch_<ID> sets and the two groups (%s)" % patches)
if msh:
    quads = [block.data for block in msh.cells if block.type == "quad"]
    faces = {name: numpy.concatenate([quads[i - 1][ids] for i, ids in enumerate(msh.cell_sets[name]) if i > 0 and len(ids)])
             for name in patches + ["pocket", "walls"]}
    flat = all(max(1 - abs(numpy.dot(quad_normal(msh.points, q), quad_normal(msh.points, faces[name][0])))
                   for q in faces[name]) < 1e-9 for name in patches)
    union = sum(len(faces["patch_%d" % p]) for p in pocket) == len(faces["pocket"])
    top = msh.points[:, 2].max()
    in_pocket = len(pocket) == 5 and all(msh.points[q, 2].mean() < top - 1e-6 for q in faces["pocket"])
    hexes = sum(len(block.data) for block in msh.cells if block.type == "hexahedron")
    check(flat and union and in_pocket and hexes == 136 and sum(len(faces[p]) for p in patches) == 184,
          "each patch's quads lie in one plane, 'pocket' is the five patches %s the listing puts beside concave arcs, "
          "all below the top, 184 boundary quads on 136 hexes" % pocket)
code, out = run_mesher(temp("plate-groups.json"), "-o", temp("plate.inp"))
inp = meshio.read(temp("plate.inp")) if code == 0 else None
check(inp is not None and len(inp.points) == len(msh.points) and {"pocket", "walls", "patch_0", "patch_10"} <= set(inp.point_sets)
      and sum(len(b.data) for b in inp.cells if b.type == "hexahedron") == 136
      and len(inp.point_sets["walls"]) == len(set(inp.point_sets["patch_0"]) | set(inp.point_sets["patch_2"])),
      "dsm-mesh -o .inp: meshio reads 136 C3D8 elements and a node set per patch and group")
code, out = run_mesher(temp("plate-groups.json"), "-o", temp("plate.cgns"))
from vtkmodules.vtkIOCGNSReader import vtkCGNSReader
cgns = vtkCGNSReader()
cgns.SetFileName(temp("plate.cgns"))
cgns.UpdateInformation()
cgns.LoadBndPatchOn()
cgns.Update()
bc = {}
blocks = [cgns.GetOutput()]
while blocks:
    b = blocks.pop()
    for i in range(b.GetNumberOfBlocks()):
        if b.GetBlock(i) and b.GetBlock(i).IsA("vtkMultiBlockDataSet"):
            blocks.append(b.GetBlock(i))
        elif b.GetBlock(i):
            bc[b.GetMetaData(i).Get(b.NAME())] = b.GetBlock(i).GetNumberOfCells()
check(code == 0 and bc.get("Internal") == 136 and bc.get("pocket") == len(faces["pocket"]) and bc.get("walls") == len(faces["walls"])
      and sum(n for name, n in bc.items() if name.startswith("patch_")) == 184,
      "dsm-mesh -o .cgns: VTK's CGNS reader finds 136 hexes, the 11 patches' 184 quads and both groups as boundary patches")
plate["boundary_groups"] = {"inlet": [11]}
with open(temp("plate-bad-group.json"), "w") as f:
    json.dump(plate, f)
code, out = run_mesher(temp("plate-bad-group.json"), "-o", temp("plate-bad.msh"))
check(code == 1 and "boundary group 'inlet': patch 11 does not exist (the surface has 11 patches" in out
      and not os.path.exists(temp("plate-bad.msh")), "a group naming a patch that does not exist: exit 1, named, nothing written")

validate_tool = os.path.join(ARGS.bin, "dsm-validate")
for path in (temp("ogrid-mesh.vtu"), temp("ogrid-mesh.exo")):
    result = subprocess.run([validate_tool, path], capture_output=True, text=True)
    check(result.returncode == 0 and "VALID hex mesh" in result.stdout, "dsm-validate accepts %s" % os.path.basename(path))
# The quality report: the histogram and the count below a threshold, in --json, against the
# file's own ScaledJacobian as meshio reads it.
result = subprocess.run([validate_tool, temp("ogrid-mesh.vtu"), "--json", "--quality-threshold", "0.95"],
                        capture_output=True, text=True)
mesh_report = json.loads(result.stdout)["mesh"]
bins = mesh_report["scaled_jacobian_histogram"]
below = int((quality < 0.95).sum())
check(result.returncode == 0 and len(bins) == 11 and bins[0]["bin"] == "<=0" and bins[-1]["bin"] == "0.9-1"
      and sum(b["hexes"] for b in bins) == 640 and bins[-1]["hexes"] == int((quality > 0.9).sum())
      and mesh_report["below_quality_threshold"] == below and mesh_report["quality_threshold"] == 0.95
      and "below 0.95 %d" % below in mesh_report["report"] and "scaled Jacobian histogram: <=0 0 |" in result.stderr,
      "dsm-validate --json --quality-threshold 0.95: the histogram of the 640 hexes and the %d below 0.95" % below)
result = subprocess.run([validate_tool, temp("ogrid-mesh.vtu"), "--quality-threshold", "1"], capture_output=True, text=True)
check(result.returncode == 1 and "--quality-threshold: '1' is not a number in [0, 1)" in result.stderr,
      "dsm-validate: a quality threshold out of range exits 1 and names the option")
# Strict validity: hexes below the scaled-Jacobian floor are degenerate (the O-grid's min is 0.84).
result = subprocess.run([validate_tool, temp("ogrid-mesh.vtu"), "--min-scaled-jacobian", "0.9"], capture_output=True, text=True)
check(result.returncode == 1 and "INVALID hex mesh" in result.stdout and "below the floor 0.9" in result.stdout,
      "dsm-validate: a floor above the worst hex makes the mesh invalid")
result = subprocess.run([validate_tool, temp("ogrid-mesh.vtu"), "--min-scaled-jacobian", "1.5"], capture_output=True, text=True)
check(result.returncode == 1 and "not a number in [0, 1)" in result.stderr, "dsm-validate: a floor out of range exits 1")
code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("floor.vtu"), "--subdivisions", "2", "--min-scaled-jacobian", "0.9",
                       "--refused-mesh", temp("floor-refused.vtu"))
check(code == 1 and "not valid, so it is not output" in out and not os.path.exists(temp("floor.vtu")),
      "dsm-mesh: a mesh with hexes below the floor is refused, nothing written")
# --refused-mesh: the refused mesh, elsewhere, to look at; its hexes below the floor are marked.
refused = fetch(XMLUnstructuredGridReader(FileName=[temp("floor-refused.vtu")]))
quality = refused.GetCellData().GetArray("ScaledJacobian")
below = [c for c in range(refused.GetNumberOfCells()) if quality.GetValue(c) < 0.9]
check(refused.GetNumberOfCells() == 640 and len(below) > 0
      and refused.GetCellData().GetAbstractArray("DualCell") is not None,
      "dsm-mesh --refused-mesh writes the refused 640 hexes with ScaledJacobian (%d below 0.9) and DualCell" % len(below))
check("error: the hex mesh is not valid" in out and "Debug: Off" not in out and "returned failure" not in out
      and "\x1b[" not in out and "(0x" not in out,
      "its error is one plain 'error:' message: no VTK executive dump, address or colour into a pipe")
code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("floor.vtu"), "--min-scaled-jacobian", "-1")
check(code == 1 and "--min-scaled-jacobian" in out, "dsm-mesh: a negative floor exits 1 and names the option")
result = subprocess.run([validate_tool, temp("ogrid.vtu").replace("ogrid.vtu", "no-such.vtu")], capture_output=True, text=True)
check(result.returncode == 1 and "not a readable" in result.stderr, "dsm-validate: a missing file exits 1")
# --smooth 0 turns off the Laplacian sweeps only: feature recovery and the untangling still run.
# The cross plate's 24 nodes and 36 arcs are all kept without smoothing. (Fandisk's lattice, which
# has hexes below the floor, is refused at --smooth 0 since sheet 6 moved off the double crossing
# of arc 11: the untangling stalls on 5 hexes under the top face; see the README's not-done list.)
code, out = run_mesher(data("cross-plate.json"), "-o", temp("cross-smooth0.vtu"), "--smooth", "0")
check(code == 0 and "VALID hex mesh: 40 hexes" in out and "feature nodes missing 0 of 24, feature arcs missing 0 of 36" in out
      and "0 -> 0 after untangling" in out, "dsm-mesh --smooth 0 on the cross plate: valid, every feature")
# Local refinement of the domain (issue 10): three near-axis planes on the cylinder, whose dual
# face +0- the tets of 0.05 cannot represent (not a disk at every snap fraction). With local
# refinement off that is the error, with the face and where; by default the domain is refined
# there, the sheets evaluated from their definitions in the domain, and the mesh is valid.
code, out = run_mesher(data("cylinder-three-planes.json"), "-o", temp("three-planes-off.vtu"), "--local-refinement", "0")
check(code == 1 and "dual face +0- is not a disk" in out and "one at (" in out and "not refined locally" in out
      and not os.path.exists(temp("three-planes-off.vtu")),
      "dsm-mesh --local-refinement 0: a dual face the tets cannot represent is an error naming it and where")
code, out = run_mesher(data("cylinder-three-planes.json"), "-o", temp("three-planes.vtu"))
check(code == 0 and "domain refined locally (dual face +0- is not a disk" in out and "VALID hex mesh: 64 hexes" in out
      and "feature arcs missing 0 of 2" in out,
      "dsm-mesh: the domain is refined locally around it, and the mesh is valid with both rims")
check(validate(XMLUnstructuredGridReader(FileName=[temp("three-planes.vtu")]))[0], "ParaView reads it back as a valid hex mesh")
# A thin-walled part of our own (Data/pocket-plate.off, make_shapes.py): a plate with a pocket whose
# floor, 0.03 thick, is thinner than one tet of the default size (0.047), with a sheet inside it.
code, out = run_mesher(data("pocket-plate.json"), "-o", temp("pocket-plate.vtu"), "--subdivisions", "2")
quality = re.search(r"scaled Jacobian min (\S+), mean (\S+),", out)
check(code == 0 and "VALID hex mesh: 1088 hexes" in out and "feature nodes missing 0 of 16, feature arcs missing 0 of 24" in out
      and quality and float(quality.group(1)) > 0.95 and float(quality.group(2)) > 0.995,
      "dsm-mesh: the pocket plate, floor thinner than a tet, is valid with all 16 nodes and 24 arcs, min > 0.95, mean > 0.995")
code, out = run_mesher(data("pocket-plate.json"), "-o", temp("pocket-plate-plain.vtu"), "--subdivisions", "2",
                       "--shape-optimization", "0")
plain = re.search(r"scaled Jacobian min (\S+), mean (\S+),", out)
check(code == 0 and "VALID hex mesh: 1088 hexes" in out and plain and float(plain.group(1)) < 0.5 and float(plain.group(2)) < 0.9,
      "dsm-mesh --shape-optimization 0: valid, but the worst hex and the mean are far lower (%s, %s)"
      % (plain.group(1) if plain else "-", plain.group(2) if plain else "-"))
# The nested start (the final adjustment of a lattice over 20,000 hexes begins from the adjusted
# lattice at half the subdivisions): the O-grid at 8 per side, 40,960 hexes, with and without it.
nested = {}
for name, extra in (("on", []), ("off", ["--nested-start", "0"])):
    code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("ogrid8-%s.vtu" % name), "--subdivisions", "8", *extra)
    quality = re.search(r"scaled Jacobian min (\S+), mean (\S+),", out)
    nested[name] = (code, "nested start: the coarser lattice's moves taken" in out, quality)
    check(code == 0 and "VALID hex mesh: 40960 hexes" in out and quality and float(quality.group(1)) > 0.85
          and float(quality.group(2)) > 0.995,
          "dsm-mesh: the O-grid at 8 per side, nested start %s: valid, min > 0.85, mean > 0.995" % name)
check(nested["on"][1] and not nested["off"][1], "dsm-mesh says when the nested start's moves were taken; --nested-start 0 turns it off")
code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("nested.vtu"), "--nested-start", "-5")
check(code == 1 and "--nested-start" in out, "dsm-mesh: a negative --nested-start exits 1 and names the option")
# Tolerances follow the model's size: the unit cube scaled by 1e-6 meshes like the unit cube
# (every triangle used to be "degenerate").
with open(data("cube.off")) as f:
    lines = f.read().split("\n")
count = int(lines[1].split()[0])
for i in range(2, 2 + count):
    lines[i] = " ".join(repr(float(x) * 1e-6) for x in lines[i].split())
with open(temp("tiny-cube.off"), "w") as f:
    f.write("\n".join(lines))
with open(temp("tiny-cube.json"), "w") as f:
    json.dump({"format": "dual-sheets", "version": 1, "surface": temp("tiny-cube.off"),
               "sheets": [{"type": "plane", "origin": [0, 0, 0], "normal": n} for n in ([1, 0, 0], [0, 1, 0], [0, 0, 1])]}, f)
code, out = run_mesher(temp("tiny-cube.json"), "-o", temp("tiny-cube.vtu"), "--subdivisions", "2")
check(code == 0 and "VALID hex mesh: 64 hexes" in out and "feature nodes missing 0 of 8, feature arcs missing 0 of 12" in out,
      "dsm-mesh: a cube 1e-6 across meshes valid, every feature kept")
# Resource bounds: refused before the work, naming the key, the estimate and the option.
with open(data("cylinder-ogrid.json")) as f:
    tiny_tets = json.load(f)
tiny_tets["surface"] = data(tiny_tets["surface"])
tiny_tets["target_edge_length"] = 1e-5
with open(temp("tiny-tets.json"), "w") as f:
    json.dump(tiny_tets, f)
code, out = run_mesher(temp("tiny-tets.json"), "-o", temp("tiny-tets.vtu"))
check(code == 1 and "needs at least 6.65e+15 tets" in out and "target_edge_length" in out and "--max-tets" in out,
      "dsm-mesh: a tet edge of 1e-5 is refused before TetGen, with its estimate and the option")
code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("limited.vtu"), "--subdivisions", "2", "--max-hexes", "100")
check(code == 1 and "make 640 hexes, more than the limit of 100" in out and not os.path.exists(temp("limited.vtu")),
      "dsm-mesh --max-hexes: subdivisions past the limit are refused before the lattice")
code, out = run_mesher(data("sphere-offset.json"), "-o", temp("sphere-mesh.vtu"), "--edge-length", "0.08")
check(code == 0 and "VALID hex mesh" in out, "dsm-mesh --edge-length picks subdivisions and writes a valid mesh")
code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("x.vtu"), "--subdivisions", "two")
check(code == 1 and "'two' is not a number" in out, "dsm-mesh: a bad number exits 1 and names it")
code, out = run_mesher(data("cylinder-c4.json"), "-o", temp("c4-mesh.vtu"))
check(code == 2 and "C4" in out and not os.path.exists(temp("c4-mesh.vtu")), "dsm-mesh: invalid configuration exits 2, no file")

# Bad option values and output names are errors that name the option (they were ignored).
for option, value in (("--subdivisions", "0"), ("--subdivisions", "-1"), ("--subdivisions", "1e12"),
                      ("--subdivisions", "nan"), ("--subdivisions", "2.5"), ("--tet-edge-length", "-1"),
                      ("--tet-edge-length", "nan"), ("--smooth", "-5"), ("--edge-length", "-1"),
                      ("--edge-length", "inf"), ("--min-scaled-jacobian", "nan"), ("--tets-across-walls", "0"),
                      ("--tets-across-walls", "-3")):
    code, out = run_mesher(data("cube-3-planes.json"), "-o", temp("bad-option.vtu"), option, value)
    check(code == 1 and option in out and value in out and not os.path.exists(temp("bad-option.vtu")),
          "dsm-mesh %s %s exits 1 and names the option and the value" % (option, value))
code, out = run_mesher(data("cube-3-planes.json"), "-o", temp("bad-option.vtu"), "--edge-length", "1e-300")
check(code == 1 and "needs 5e+299 subdivisions" in out and "at most 64" in out, "dsm-mesh --edge-length 1e-300: the estimate, refused")
code, out = run(data("cube-3-planes.json"), "-o", temp("layout.vtu"), "--tet-edge-length", "-1")
check(code == 1 and "--tet-edge-length" in out, "dsm-layout --tet-edge-length -1 exits 1")
for name in ("x.med", "x.su2", "x"):
    code, out = run_mesher(data("cube-3-planes.json"), "-o", temp(name))
    check(code == 1 and "writes .vtu, .exo, .e, .msh, .inp, .cgns files only" in out and not os.path.exists(temp(name)),
          "dsm-mesh -o %s: an output it does not write is an error" % name)
code, out = run(data("cube-3-planes.json"), "-o", temp("layout.exo"))
check(code == 1 and "writes .vtu files only" in out, "dsm-layout writes .vtu only")

# A failed write is an error, and it leaves an earlier file as it was (temporary file + rename).
import resource
import signal
for tool_run, name in ((run_mesher, "mesh"), (run, "layout")):
    code, out = tool_run(data("cylinder-ogrid.json"), "-o", os.path.join(temp("no-such-folder"), "x.vtu"))
    check(code == 1 and "the folder" in out and "does not exist" in out, "dsm-%s: a missing folder exits 1 and says so" % name)
    code, out = tool_run(data("cylinder-ogrid.json"), "-o", "/dev/full")
    check(code == 1 and "cannot write /dev/full" in out and "wrote" not in out, "dsm-%s: a full device exits 1" % name)
code, out = run_mesher(data("cylinder-ogrid.json"), "-o", temp("kept.vtu"), "--subdivisions", "1")
check(code == 0, "a first mesh is written")
with open(temp("kept.vtu"), "rb") as f:
    earlier = f.read()


folder = os.path.dirname(temp("kept.vtu"))
for stale in [n for n in os.listdir(folder) if ".part-" in n]:  # left by a killed run
    os.remove(os.path.join(folder, stale))


def limited():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # the write fails with EFBIG instead
    resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))


result = subprocess.run([mesher, data("cylinder-ogrid.json"), "-o", temp("kept.vtu"), "--subdivisions", "3"],
                        capture_output=True, text=True, preexec_fn=limited)
print(result.stdout[-1000:], result.stderr[-1000:])
with open(temp("kept.vtu"), "rb") as f:
    check(result.returncode == 1 and f.read() == earlier, "a write cut off by a file-size limit exits 1, the earlier file intact")
check(not [n for n in os.listdir(folder) if ".part-" in n], "and leaves no temporary file")

# TetGen runs as its own program (dsm-tetgen): a time limit stops it, and it does not outlive a
# parent killed with SIGKILL (an orphan at 4.3 GB was seen when it was a fork of the tool).
import time
code, out = run(data("cylinder-ogrid.json"), "-o", temp("slow.vtu"), "--tet-edge-length", "0.01", "--tetgen-time-limit", "0.5")
check(code == 1 and "took longer than its time limit of 0.5 s" in out, "dsm-layout --tetgen-time-limit stops TetGen and says so")


def children(parent, name):
    found = []
    for entry in os.listdir("/proc"):
        try:
            with open("/proc/%s/stat" % entry) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            with open("/proc/%s/comm" % entry) as f:
                comm = f.read().strip()
        except (OSError, IndexError):
            continue
        if comm == name and (parent is None or int(fields[1]) == parent):
            found.append(int(entry))
    return found


parent = subprocess.Popen([tool, data("cylinder-ogrid.json"), "-o", temp("killed.vtu"), "--tet-edge-length", "0.008"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
spawned = []
for _ in range(200):
    spawned = children(parent.pid, "dsm-tetgen")
    if spawned:
        break
    time.sleep(0.05)
parent.kill()
parent.wait()
for _ in range(100):
    if not [pid for pid in spawned if pid in children(None, "dsm-tetgen")]:
        break
    time.sleep(0.05)
left = [pid for pid in spawned if pid in children(None, "dsm-tetgen")]
check(spawned and not left, "dsm-tetgen ends with its parent killed by SIGKILL (spawned %s, left %s)" % (spawned, left))
for pid in left:
    os.kill(pid, signal.SIGKILL)

# dsm-suggest: a starting design with no user input. CGAL's pipe: three planes and a cylinder
# between the rims of each end; the file it writes meshes valid with every arc. CGAL's part.off:
# no design that passes is found, so it exits 2, writes nothing and names what is left.
suggester = os.path.join(ARGS.bin, "dsm-suggest")
result = subprocess.run([suggester, data("external/pipe.off"), "-o", temp("pipe-suggested.json"), "--json"],
                        capture_output=True, text=True)
print(result.stdout[-3000:], result.stderr[-3000:])
report = json.loads(result.stdout)
with open(temp("pipe-suggested.json")) as f:
    suggested = json.load(f)
check(result.returncode == 0 and report["violations"] == 0 and report["written"] == [temp("pipe-suggested.json")]
      and any(s["type"] == "cylinder" for s in suggested["sheets"]) and "VALID sheet configuration" in result.stderr,
      "dsm-suggest pipe.off: a configuration with a cylinder between the rims that passes the checks (%s)"
      % [s["type"] for s in suggested["sheets"]])
code, out = run_mesher(temp("pipe-suggested.json"), "-o", temp("pipe-suggested.vtu"), "--subdivisions", "1")
check(code == 0 and "VALID hex mesh" in out and "feature arcs missing 0 of 4" in out,
      "dsm-mesh meshes the suggested pipe design valid with its 4 arcs")
if os.path.exists(temp("part-suggested.json")):
    os.remove(temp("part-suggested.json"))
result = subprocess.run([suggester, data("external/part.off"), "-o", temp("part-suggested.json")],
                        capture_output=True, text=True)
print(result.stdout[-2000:], result.stderr[-2000:])
check(result.returncode == 2 and not os.path.exists(temp("part-suggested.json"))
      and "INVALID sheet configuration" in result.stdout and "no further suggestion helps" in result.stdout
      and "left: " in result.stderr,
      "dsm-suggest part.off: no design found, exit 2, nothing written, the violations left are named")
code = subprocess.run([suggester, data("external/pipe.off"), "-o", temp("x.vtu")], capture_output=True).returncode
check(code == 1, "dsm-suggest writes .json only (exit %d)" % code)
result = subprocess.run([suggester, data("external/pipe.off"), "-o", temp("pipe-zero.json"), "--candidates", "0"],
                        capture_output=True, text=True)
check(result.returncode == 1 and "--candidates" in result.stderr and not os.path.exists(temp("pipe-zero.json")),
      "dsm-suggest: --candidates 0 exits 1, names the option and writes nothing (exit %d)" % result.returncode)

# Pairs of suggestions (the default) against one at a time (--one-step) on CGAL's fandisk, where
# every suggestion of some rounds alone leaves more violations: the pair is one step of the
# output, and the design it ends with has fewer violations (17 against 20 on 2026-12-25).
left = {}
for flags in ([], ["--one-step"]):
    result = subprocess.run([suggester, data("external/fandisk.off"), "-o", temp("fandisk-suggested.json"),
                             "--keep-invalid", "--json"] + flags, capture_output=True, text=True)
    left[bool(flags)] = (result.returncode, json.loads(result.stdout)["violations"], ", then added sheet" in result.stderr)
check(left[False][0] == 2 and left[True][0] == 2 and left[False][2] and not left[True][2]
      and left[False][1] < left[True][1],
      "dsm-suggest fandisk.off: pairs of suggestions leave fewer violations than --one-step (%s)" % left)

# pvbatch loads the plugin and runs the chain too.
script = temp("batch.py")
with open(script, "w") as f:
    f.write("from paraview.simple import *\n"
            "LoadPlugin(%r, remote=False, ns=globals())\n"
            "r = DualSheetConfigurationReader(FileName=%r)\n"
            "l = HexLayoutExtract(Input=DualSheetIntersect(Input=OutputPort(r, 0)))\n"
            "l.UpdatePipeline()\n"
            "print('pvbatch layout cells', l.GetDataInformation().GetNumberOfCells())\n"
            % (ARGS.plugin, data("cube-3-planes.json")))
result = subprocess.run(["pvbatch", "--force-offscreen-rendering", script], capture_output=True, text=True)
print(result.stdout, result.stderr)
check(result.returncode == 0 and "pvbatch layout cells 1" in result.stdout, "pvbatch runs the chain")

dsmtest.finish()

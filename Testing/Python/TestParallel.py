# SPDX-License-Identifier: AGPL-3.0-or-later
"""Parallel runs: mpiexec -n 2 pvbatch (and a 2-rank pvserver) on the O-grid and fandisk write the meshes a serial run
writes (byte for byte), with no error line on any rank; Fetch works before any update; a surface
spread over the ranks is gathered whole by Dual Sheet Domain; the validator's verdict is that of
the whole mesh."""
import filecmp
import os
import re
import subprocess

import dsmtest
from dsmtest import ARGS, check, data, temp
from pvserverrun import ENVIRONMENT as environment, pvserver

mesher = os.path.join(ARGS.bin, "dsm-mesh")
for name in ("cylinder-ogrid", "fandisk"):
    result = subprocess.run([mesher, data(name + ".json"), "--subdivisions", "2", "-o", temp(name + "-serial.msh"), "--quiet"],
                            capture_output=True, text=True)
    check(result.returncode == 0, "serial %s mesh written (%s)" % (name, result.stderr[-300:]))
    if os.path.exists(temp(name + "-mpi.msh")):
        os.remove(temp(name + "-mpi.msh"))

script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ParallelChain.py")
command = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-n", "2", "pvbatch", script, ARGS.plugin, ARGS.data, ARGS.temp]
result = subprocess.run(command, capture_output=True, text=True, timeout=500, env=environment)
out = result.stdout + result.stderr
print(out[-4000:])
valid_part, _, invalid_part = out.partition("invalid configuration:")
errors = [line for line in valid_part.splitlines() if "ERR|" in line or "Traceback" in line or "WARN|" in line]
check(result.returncode == 0 and not errors, "mpiexec -n 2 pvbatch: exit 0 and no error or warning line on any rank (%s)" % errors[:3])
refusals = [line for line in invalid_part.splitlines() if "ERR| vtkHarmonicPrimalize" in line]
check("invalid configuration: 0 hexes" in invalid_part and len(refusals) == 1 and "pvbatch.1" not in refusals[0],
      "an invalid configuration on two ranks: refused once, by the first rank, and no rank waits (%s)" % refusals[:2])
check("cylinder-ogrid: fetched domain of" in out and "fandisk: fetched domain of" in out,
      "Fetch of a domain before any update returns it")
for name, hexes in (("cylinder-ogrid", 640), ("fandisk", 2496)):
    check("%s: %d hexes; report: VALID hex mesh: %d hexes" % (name, hexes, hexes) in out,
          "%s: the validator's verdict is the whole mesh's (%d hexes, valid)" % (name, hexes))
    # The two ranks share this machine's cores: each update runs on its half of them.
    threads = "%s: threads: STDThread, %d threads" % (name, max(1, (os.cpu_count() or 1) // 2))
    check(threads in out, "%s: each rank's update on its share of the cores (%s)" % (name, threads))
    for maps, items in (("2D", "faces"), ("3D", "cells")):
        match = re.search(r"%s: %s maps shared by 2 processes: (\d+) of (\d+) dual %s mapped here, 0 again" % (name, maps, items), out)
        check(match is not None and 0 < int(match.group(1)) < int(match.group(2)),
              "%s: the two ranks shared the %s maps, none mapped again (%s)" % (name, maps, match.group(0) if match else None))
    written = temp(name + "-mpi.msh")
    check(os.path.exists(written) and filecmp.cmp(written, temp(name + "-serial.msh"), shallow=False),
          "%s: Save Data in the parallel run writes the serial run's .msh, byte for byte" % name)
match = re.search(r"split sphere: domain of (\d+) tets on (\d+) surface points", out)
check(match is not None and int(match.group(1)) > 0 and int(match.group(2)) == 530,
      "a sphere source's pieces on two ranks make one closed surface: its 530 points, a domain of tets (%s)"
      % (match.group(0) if match else None))
# One rank stopped (aborted) while the maps are shared: the other never waits for it; where the
# second stops, the first maps what it did not receive and makes the mesh both make together.
stopper = os.path.join(os.path.dirname(script), "ParallelStop.py")
result = subprocess.run(command[:6] + ["--symmetric", stopper, ARGS.plugin, ARGS.data], capture_output=True, text=True,
                        timeout=300, env=environment)
out = result.stdout + result.stderr
print(out[-3000:])
errors = [line for line in out.splitlines() if "ERR|" in line or "Traceback" in line or "WARN|" in line]
check(result.returncode == 0 and not errors and "rank 0: both ranks: 640 hexes" in out,
      "a rank stopped while the maps are shared: every rank finishes, exit 0, no error line (%s)" % errors[:3])
for expected in ("rank 0: second rank stops in the 2D maps: 640 hexes, the same mesh; 2D maps shared by 2 processes: "
                 "36 of 72 dual faces mapped here, 36 again",
                 "rank 0: second rank stops in the 3D maps: 640 hexes, the same mesh; 2D maps shared by 2 processes: "
                 "36 of 72 dual faces mapped here, 0 again for a missing share; 3D maps shared by 2 processes: "
                 "12 of 24 dual cells mapped here, 12 again",
                 "rank 0: first rank stops in the 2D maps: 0 hexes, no mesh",
                 "rank 1: first rank stops in the 2D maps: 0 hexes, no mesh"):
    check(expected in out, "stopped rank: " + expected)
# A pvserver of two ranks, pvpython its client: the same chain, the same file.
with pvserver(2) as (port, server_lines):
    if os.path.exists(temp("cylinder-ogrid-pvserver.msh")):
        os.remove(temp("cylinder-ogrid-pvserver.msh"))
    client = subprocess.run(["pvpython", os.path.join(os.path.dirname(script), "ParallelClient.py"), str(port), ARGS.plugin,
                             ARGS.data, temp("cylinder-ogrid-pvserver.msh")], capture_output=True, text=True, timeout=300,
                            env=environment)
    print(client.stdout[-2000:], client.stderr[-2000:])
server_errors = [line for line in server_lines if "ERR|" in line or "WARN|" in line]
check(client.returncode == 0 and "pvserver: 640 hexes; report: VALID hex mesh: 640 hexes" in client.stdout
      and filecmp.cmp(temp("cylinder-ogrid-pvserver.msh"), temp("cylinder-ogrid-serial.msh"), shallow=False)
      and not server_errors,
      "a 2-rank pvserver and its pvpython client: the O-grid valid, saved byte for byte as serial, no error on the server (%s)"
      % (server_errors[:2] or client.stderr[-300:]))
dsmtest.finish()

# SPDX-License-Identifier: AGPL-3.0-or-later
"""python3 WithServer.py RANKS PARAVIEW [ARGS...]: a GUI test against a separate pvserver. Starts a
pvserver of RANKS MPI ranks on a free port, runs the ParaView GUI connected to it with ARGS (an
event script, its baseline), and ends with the GUI's exit code, or 1 when the server printed an
error (ERR|: on the server, the filters' own messages go there; warnings are listed, and may be
what a test expects)."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from pvserverrun import ENVIRONMENT, pvserver

ranks, paraview, arguments = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
with pvserver(ranks) as (port, lines):
    client = subprocess.run([paraview, "--server-url=cs://localhost:%d" % port] + arguments, capture_output=True,
                            text=True, timeout=240, env=ENVIRONMENT)
    print(client.stdout, client.stderr, flush=True)
errors = [line for line in lines if "ERR|" in line]
warnings = [line for line in lines if "WARN|" in line]
print("pvserver (%d ranks): %d lines, %d errors, %d warnings" % (ranks, len(lines), len(errors), len(warnings)))
for line in (errors + warnings)[:10]:
    print("  " + line)
sys.exit(client.returncode if client.returncode != 0 else (1 if errors else 0))

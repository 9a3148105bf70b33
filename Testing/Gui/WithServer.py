# SPDX-License-Identifier: AGPL-3.0-or-later
"""python3 WithServer.py RANKS PARAVIEW [ARGS...]: a GUI test against a separate pvserver. Starts a
pvserver of RANKS MPI ranks on a free port, runs the ParaView GUI connected to it with ARGS (an
event script, its baseline), and ends with the GUI's exit code, or 1 when the server printed an
error (ERR|: on the server, the filters' own messages go there; warnings are listed, and may be
what a test expects)."""
import os
import socket
import subprocess
import sys
import time

ranks, paraview, arguments = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
with socket.socket() as probe:
    probe.bind(("localhost", 0))
    port = probe.getsockname()[1]
# A test runner's own Open MPI variables would make mpiexec a part of it.
environment = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
server = subprocess.Popen(["mpiexec", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks), "pvserver",
                           "--server-port=%d" % port], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=environment)
lines = []
for line in server.stdout:  # until it listens
    lines.append(line)
    if "Accepting connection" in line:
        break
try:
    client = subprocess.run([paraview, "--server-url=cs://localhost:%d" % port] + arguments, capture_output=True,
                            text=True, timeout=240, env=environment)
    print(client.stdout, client.stderr, flush=True)
finally:
    time.sleep(1)
    server.terminate()
    try:
        rest = server.communicate(timeout=30)[0]
    except subprocess.TimeoutExpired:
        server.kill()
        rest = server.communicate()[0]
lines += rest.splitlines()
errors = [line.rstrip() for line in lines if "ERR|" in line]
warnings = [line.rstrip() for line in lines if "WARN|" in line]
print("pvserver (%d ranks): %d lines, %d errors, %d warnings" % (ranks, len(lines), len(errors), len(warnings)))
for line in (errors + warnings)[:10]:
    print("  " + line)
sys.exit(client.returncode if client.returncode != 0 else (1 if errors else 0))

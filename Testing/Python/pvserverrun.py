# SPDX-License-Identifier: AGPL-3.0-or-later
"""A pvserver of some MPI ranks for a test's client (plain Python: no paraview module needed)."""
import contextlib
import os
import socket
import subprocess

# A test runner's own Open MPI variables (pvpython is an MPI process) would make mpiexec a part of it.
ENVIRONMENT = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}


@contextlib.contextmanager
def pvserver(ranks):
    """Yields (port, lines): the server listens on `port` once this enters; `lines` holds all it
    printed once this exits (the server stopped)."""
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        port = probe.getsockname()[1]
    server = subprocess.Popen(["mpiexec", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks), "pvserver",
                               "--server-port=%d" % port], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              env=ENVIRONMENT)
    lines = []
    for line in server.stdout:  # until it listens
        lines.append(line.rstrip())
        if "Accepting connection" in line:
            break
    try:
        yield port, lines
    finally:
        server.terminate()
        try:
            rest = server.communicate(timeout=30)[0]
        except subprocess.TimeoutExpired:
            server.kill()
            rest = server.communicate()[0]
        lines += rest.splitlines()

"""Parallel Adapt driven from a ParaView client: this script (pvpython)
starts `mpiexec -n 2 pvserver`, connects to it, runs the adaptation on the
server's ranks, checks what came back and what was written, and stops the
server.

    pvpython TestPvserverAdapt.py <plugin> <mesh> <out dir> <mpiexec> [mpiexec flags...]
"""
import os
import random
import shutil
import socket
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))

plugin, mesh_file, out_dir, mpiexec = sys.argv[1:5]
mpi_flags = sys.argv[5:]
if os.path.isdir(out_dir):
    shutil.rmtree(out_dir)
os.makedirs(out_dir)


def free_port(rng):
    """A port free now, below the ephemeral range: Open MPI's own sockets (the
    2-rank tests that ctest runs beside this one) take ephemeral ports, and one
    of them once took the port between this check and pvserver's bind."""
    while True:
        port = rng.randrange(20000, 30000)
        with socket.socket() as s:
            try:
                s.bind(("localhost", port))
            except OSError:
                continue
        return port


# pvpython is an MPI singleton itself: its Open MPI variables would confuse
# the server's mpiexec.
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
log_path = os.path.join(out_dir, "pvserver.log")
BIND_FAILED = ("Address already in use", "Failed to set up server socket")


def log_text():
    with open(log_path) as f:
        return f.read()


def stop(server):
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()


def start_server(rng):
    """mpiexec -n 2 pvserver listening on a port of its own: a server that could
    not bind its port (taken since free_port) is stopped and started again on
    another, since connecting there would reach whatever took it and wait for
    ever. Returns the server and its port."""
    for attempt in range(5):
        port = free_port(rng)
        with open(log_path, "w") as log:
            server = subprocess.Popen([mpiexec] + mpi_flags + ["-n", "2", "pvserver",
                                      "--server-port=%d" % port],
                                      stdout=log, stderr=subprocess.STDOUT, env=env)
        # "Accepting connection(s)" follows a successful bind only.
        deadline = time.time() + 60
        text, listening, failed = "", False, False
        while time.time() < deadline and server.poll() is None and not (listening or failed):
            time.sleep(0.2)
            text = log_text()
            listening = "Accepting connection" in text
            failed = any(m in text for m in BIND_FAILED)
        if listening and not failed and server.poll() is None:
            return server, port
        last = text.strip().splitlines()[-1] if text.strip() else "no output"
        print("pvserver did not listen on port %d (attempt %d): %s" % (port, attempt + 1, last))
        stop(server)
    raise SystemExit("pvserver could not listen on a port (see %s)" % log_path)


server, port = start_server(random.Random(os.getpid()))
failures = []
try:
    from paraview import servermanager
    from paraview.simple import *  # noqa: F401,F403
    import paraadapt_common as pa

    deadline = time.time() + 60
    connection = None
    while connection is None:
        if server.poll() is not None:
            raise SystemExit("pvserver exited early (see %s)" % log_path)
        try:
            connection = Connect("localhost", port)
        except Exception:
            connection = None
        if connection is None:
            if time.time() > deadline:
                raise SystemExit("could not connect to pvserver on port %d" % port)
            time.sleep(0.5)
    partitions = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print("connected to pvserver with %d ranks" % partitions)
    if partitions != 2:
        failures.append("the server has %d ranks, not 2" % partitions)
    pa.load_plugin(plugin, globals())

    pvtu = os.path.join(out_dir, "adapted.pvtu")
    mesh = OpenDataFile(mesh_file)
    metric = AnalyticMetric(Input=RedistributeDataSet(Input=mesh), MetricName="cube-linear",
                            Complexity=4000)
    adapt = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=pvtu,
                          MinimumTetsPerPart=2000)
    adapt.UpdatePipeline()
    levels = servermanager.Fetch(adapt, 0, None, 1)
    print("levels: %d rows" % levels.GetNumberOfRows())
    if levels.GetNumberOfRows() < 2:
        failures.append("the level table came back with %d rows" % levels.GetNumberOfRows())
    info = adapt.GetDataInformation()
    print("adapted mesh on the server: %d cells" % info.GetNumberOfCells())
    if info.GetNumberOfCells() < 10000:
        failures.append("the adapted mesh has only %d cells" % info.GetNumberOfCells())
    if not os.path.exists(pvtu):
        failures.append("no .pvtu written")
    else:
        back = CleantoGrid(Input=OpenDataFile(pvtu))
        conformity = MetricConformity(Input=AnalyticMetric(Input=back, MetricName="cube-linear",
                                                           Complexity=4000),
                                      Metric=["POINTS", "metric"])
        conformity.PrintReport = 0
        report, valid = pa.conformity_report(conformity)
        print(report, end="")
        if not valid:
            failures.append("the .pvtu read back is not valid")
    Disconnect()
finally:
    stop(server)

if failures:
    sys.stderr.write("error: %s\n" % "\n".join(failures))
    sys.exit(1)
print("pvserver adaptation checked")

"""A rank that dies during Parallel Adapt ends the job with an error, not a
hang, and leaves no .pvtu. Run by a plain Python 3 (the driver): it starts

    mpiexec -n 2 pvbatch TestRankDies.py --job <plugin> <mesh> <out dir>

waits until the adaptation has begun (its scratch directory appears), kills
the rank-1 process with SIGKILL, and checks how the job ends.

    python3 TestRankDies.py <mpiexec> <mpi flags...> -- <pvbatch> <plugin> <mesh> <out dir>
"""
import os
import shutil
import signal
import subprocess
import sys
import time

if "--job" in sys.argv:
    plugin, mesh_file, out_dir = sys.argv[sys.argv.index("--job") + 1:][:3]
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
    import paraadapt_common as pa
    from paraview.simple import *  # noqa: F401,F403
    pa.load_plugin(plugin, globals())
    metric = AnalyticMetric(Input=pa.distribute(OpenDataFile(mesh_file)), MetricName="cube-linear",
                            Complexity=8000)
    adapt = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"],
                          FileName=os.path.join(out_dir, "adapted.pvtu"), MinimumTetsPerPart=2000)
    adapt.UpdatePipeline()
else:
    split = sys.argv.index("--")
    mpiexec = sys.argv[1:split]
    pvbatch, plugin, mesh_file, out_dir = sys.argv[split + 1:split + 5]
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    os.makedirs(out_dir)

    def rank_one(root):
        """The pid of the job's rank-1 process (Open MPI sets OMPI_COMM_WORLD_RANK)."""
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                with open("/proc/%s/environ" % pid, "rb") as f:
                    env = f.read().split(b"\0")
                with open("/proc/%s/cmdline" % pid, "rb") as f:
                    cmd = f.read()
            except OSError:
                continue
            if b"OMPI_COMM_WORLD_RANK=1" in env and b"TestRankDies.py" in cmd and b"--job" in cmd:
                return int(pid)
        return None

    job = subprocess.Popen(mpiexec + ["-n", "2", pvbatch, os.path.abspath(__file__), "--job", plugin,
                                      mesh_file, out_dir], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    start = time.time()
    scratch = os.path.join(out_dir, "adapted.partial")
    victim = None
    while time.time() - start < 120 and job.poll() is None:
        if os.path.isdir(scratch):
            victim = rank_one(job.pid)
            if victim:
                time.sleep(0.5)  # into the remeshing
                os.kill(victim, signal.SIGKILL)
                break
        time.sleep(0.05)
    if victim is None:
        job.kill()
        sys.exit("error: the adaptation never started on rank 1 (nothing to kill)")
    try:
        output, _ = job.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        job.kill()
        sys.exit("error: the job hung after rank 1 was killed (stopped after 120 s)")
    print(output.decode(errors="replace")[-1500:])
    print("killed rank 1 (pid %d); the job ended with exit code %d after %.1f s"
          % (victim, job.returncode, time.time() - start))
    if job.returncode == 0:
        sys.exit("error: the job reported success although a rank died")
    if os.path.exists(os.path.join(out_dir, "adapted.pvtu")):
        sys.exit("error: a .pvtu was written by a job that lost a rank")
    print("a dead rank ends the job")

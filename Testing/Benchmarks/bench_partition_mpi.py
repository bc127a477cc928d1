"""Partition filters under MPI: times and interface faces per level.

    mpiexec -n R pvbatch Testing/Benchmarks/bench_partition_mpi.py <ParaAdapt.so> [n] [parts] [runs] [cube.vtu] [method]

A cube of about 5 n^3 tets (Wavelet of n^3 voxels, Tetrahedralize), spread
over the ranks (RedistributeDataSet). With a .vtu name the cube is made once
on one rank and saved there, then read back by every later run, so that runs
on different rank counts see the same mesh. Then: MeshPartition Hilbert (level 1),
InterfaceExtraction, MeshPartition BFSRestart (or `method`) on the interface (level 2)
and the same again on the interface of level 2 (level 3),
BFSRestart on the level-1 mesh itself (the per-rank BFS approximation, whose
interface faces are compared between rank counts), and level 2 again from an
interface that is not gathered (GatherInterface off: each rank partitions the
interface tets it holds). Global ids are made once,
before the timed steps. Prints the median of
`runs` runs of each step, timed on rank 0 around UpdatePipeline. The
partitioned copy of the cube is written under TMPDIR (default /tmp).
"""
import os
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 120
parts = int(sys.argv[3]) if len(sys.argv) > 3 else 64
runs = int(sys.argv[4]) if len(sys.argv) > 4 else 3
pa.load_plugin(plugin, globals())
_, ranks = pa.rank_info()

half = n // 2
saved = sys.argv[5] if len(sys.argv) > 5 and sys.argv[5] != "-" else None
level2_method = sys.argv[6] if len(sys.argv) > 6 else "BFSRestart"
if saved and os.path.exists(saved):
    cube = OpenDataFile(saved)
else:
    cube = Tetrahedralize(Input=Wavelet(WholeExtent=[-half, n - half, -half, n - half, -half, n - half]))
    if saved:
        if ranks > 1:
            pa.die("make %s with one rank first" % saved)
        writer = XMLUnstructuredGridWriter(Input=cube, FileName=saved, DataMode="Binary",
                                           CompressorType="ZLib")
        writer.UpdatePipeline()
# Point and cell global ids once, written as a partitioned .pvtu and read back:
# the filters then start from a reader, as users' do. Fed directly, a
# GenerateGlobalIds under MPI runs again for every new filter proxy that has an
# array selection (stock Threshold too), and each filter without ids would
# generate its own, which costs more than the partition itself.
scratch = os.path.join(tempfile.gettempdir(), "paraadapt_bench_partition_%d" % ranks)
os.makedirs(scratch, exist_ok=True)
pieces = os.path.join(scratch, "mesh.pvtu")
writer = XMLPUnstructuredGridWriter(Input=GenerateGlobalIds(Input=pa.distribute(cube)),
                                    FileName=pieces, DataMode="Binary", CompressorType="ZLib")
writer.UpdatePipeline()
mesh = XMLPartitionedUnstructuredGridReader(FileName=[pieces])
mesh.UpdatePipeline()
tets = mesh.GetDataInformation().GetNumberOfCells()


def timed(make):
    """Median time of `runs` fresh proxies made by `make` (a fresh proxy always
    executes); returns (median, the last proxy)."""
    times, proxy = [], None
    for _ in range(runs):
        if proxy is not None:
            Delete(proxy)
        proxy = make()
        start = time.perf_counter()
        proxy.UpdatePipeline()
        times.append(time.perf_counter() - start)
    return statistics.median(times), proxy


def faces(proxy):
    a = servermanager.Fetch(proxy, 0).GetFieldData().GetArray("interface_faces")
    return sum(a.GetValue(i) for i in range(a.GetNumberOfTuples())) // 2


def counted_tets(proxy):
    """Tets of a MeshPartition output run without a work array: its part_work
    sums one per tet (the cell count would include the surface triangles)."""
    a = servermanager.Fetch(proxy, 0).GetFieldData().GetArray("part_work")
    return int(round(sum(a.GetValue(i) for i in range(a.GetNumberOfTuples()))))


def partition(source, method):
    return lambda: MeshPartition(Input=source, Method=method, NumberOfParts=parts, Work=["CELLS", "None"])


t1, level1 = timed(partition(mesh, "Hilbert"))
ts, split = timed(lambda: InterfaceExtraction(Input=level1, Partition=["CELLS", "partition"]))
interface = OutputPort(split, 0)
t2, level2 = timed(partition(interface, level2_method))
# Level 3: the interface of level 2, gathered again, cut the same way.
_, split2 = timed(lambda: InterfaceExtraction(Input=level2, Partition=["CELLS", "partition"]))
t3, level3 = timed(partition(OutputPort(split2, 0), level2_method))
tb, bfs1 = timed(partition(mesh, "BFSRestart"))
# Level 2 without the gather: each rank partitions the interface tets it holds.
tsk, kept = timed(lambda: InterfaceExtraction(Input=level1, Partition=["CELLS", "partition"],
                                              GatherInterface=0))
t2k, level2k = timed(partition(OutputPort(kept, 0), "BFSRestart"))

print("ranks %d, %d tets, %d parts, median of %d runs" % (ranks, tets, parts, runs))
print("| step | tets | time (s) | interface faces |")
print("|---|---|---|---|")
print("| level 1, Hilbert | %d | %.3f | %d |" % (tets, t1, faces(level1)))
print("| InterfaceExtraction | %d | %.3f | |" % (tets, ts))
print("| level 2, %s | %d | %.3f | %d |" % (level2_method, counted_tets(level2), t2, faces(level2)))
print("| level 3, %s | %d | %.3f | %d |" % (level2_method, counted_tets(level3), t3, faces(level3)))
print("| level 1, BFSRestart (per rank) | %d | %.3f | %d |" % (tets, tb, faces(bfs1)))
print("| InterfaceExtraction, not gathered | %d | %.3f | |" % (tets, tsk))
print("| level 2, BFSRestart per rank (not gathered) | %d | %.3f | %d |"
      % (counted_tets(level2k), t2k, faces(level2k)))

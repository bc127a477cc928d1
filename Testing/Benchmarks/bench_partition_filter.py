"""MeshPartition alone on a mesh file: the time of each of `runs` fresh filters
(a fresh proxy always executes), for pairing builds of the filter library.

    PARAADAPT_TIMING=1 pvbatch Testing/Benchmarks/bench_partition_filter.py <ParaAdapt.so> <mesh.pvtu> [runs] [method] [parts]

Defaults: 3 runs, Hilbert, 64 parts, unit work. With PARAADAPT_TIMING the
filter prints its own steps (conversion, adjacency, cut, correction).
bench_partition_mpi.py leaves a 5 M-tet mesh.pvtu in the temporary directory.
"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

pa.load_plugin(sys.argv[1], globals())
mesh = XMLPartitionedUnstructuredGridReader(FileName=[sys.argv[2]])
mesh.UpdatePipeline()
runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
method = sys.argv[4] if len(sys.argv) > 4 else "Hilbert"
parts = int(sys.argv[5]) if len(sys.argv) > 5 else 64
times = []
proxy = None
for _ in range(runs):
    if proxy is not None:
        Delete(proxy)
    proxy = MeshPartition(Input=mesh, Method=method, NumberOfParts=parts, Work=["CELLS", "None"])
    start = time.perf_counter()
    proxy.UpdatePipeline()
    times.append(time.perf_counter() - start)
print("MeshPartition %s, %d parts, %d cells: runs %s s" % (method, parts,
      mesh.GetDataInformation().GetNumberOfCells(), ", ".join("%.3f" % t for t in times)))

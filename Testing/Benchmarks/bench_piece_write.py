"""Time and size of writing one mesh as ParallelAdapt writes its pieces (inline
binary, zlib), at each zlib level given, the runs interleaved; prints the median
and every run.

    pvpython Testing/Benchmarks/bench_piece_write.py <mesh.vtu|.pvtu> [runs] [levels...]

Default: 3 runs of levels 1 (what the pieces use) and 5 (VTK's default). The
mesh is read once; the file written goes to a temporary directory.
"""
import os
import statistics
import sys
import tempfile
import time

from vtkmodules.vtkIOXML import (vtkXMLPUnstructuredGridReader,
                                 vtkXMLUnstructuredGridReader,
                                 vtkXMLUnstructuredGridWriter)

if len(sys.argv) < 2:
    sys.exit(__doc__)
path = sys.argv[1]
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
levels = [int(a) for a in sys.argv[3:]] or [1, 5]
if not os.path.exists(path):
    sys.exit("'%s' does not exist" % path)
reader = vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else vtkXMLUnstructuredGridReader()
reader.SetFileName(path)
reader.Update()
grid = reader.GetOutput()
if grid.GetNumberOfCells() == 0:
    sys.exit("'%s' holds no cells" % path)
print("%s: %d cells, %d points" % (path, grid.GetNumberOfCells(), grid.GetNumberOfPoints()))

seconds = {level: [] for level in levels}
sizes = {}
with tempfile.TemporaryDirectory() as scratch:
    out = os.path.join(scratch, "piece.vtu")
    for _ in range(runs):
        for level in levels:
            writer = vtkXMLUnstructuredGridWriter()
            writer.SetInputData(grid)
            writer.SetFileName(out)
            writer.SetDataModeToBinary()
            writer.SetCompressorTypeToZLib()
            writer.SetCompressionLevel(level)
            start = time.perf_counter()
            if writer.Write() != 1:
                sys.exit("cannot write %s" % out)
            seconds[level].append(time.perf_counter() - start)
            sizes[level] = os.path.getsize(out)

print("%5s %10s %12s  %s" % ("level", "median s", "MB", "runs (s)"))
for level in levels:
    print("%5d %10.3f %12.2f  %s" % (level, statistics.median(seconds[level]), sizes[level] / 1e6,
                                      " ".join("%.3f" % s for s in seconds[level])))

"""Solution Metric when a rank holds points but no cells (a piece a filter
emptied of its cells but not of its points): every rank must finish (no
rank may wait alone in a collective), with one field and with two, and the
first rank's cells must get their metric.

    mpiexec -n 2 pvbatch TestSolutionMetricPointsOnlyRank.py <plugin>
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

pa.load_plugin(sys.argv[1], globals())
_, ranks = pa.rank_info()
# The same points on every rank, the 384 tets of a 4^3 cube on the first only.
# (Not named `source`: once the programmable source had run, that name was a
# function here.)
SOURCE = r"""
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.vtkCommonCore import vtkPoints, vtkDoubleArray
from vtkmodules.vtkCommonDataModel import VTK_TETRA
c = vtkMultiProcessController.GetGlobalController()
rank = c.GetLocalProcessId()
out = self.GetOutput()
pts = vtkPoints(); pts.SetDataTypeToDouble()
n = 4
idx = {}
for k in range(n+1):
  for j in range(n+1):
    for i in range(n+1):
      idx[(i,j,k)] = pts.InsertNextPoint(i/n, j/n, k/n)
out.SetPoints(pts)
u = vtkDoubleArray(); u.SetName("u"); v = vtkDoubleArray(); v.SetName("v")
for p in range(pts.GetNumberOfPoints()):
  x = pts.GetPoint(p); u.InsertNextValue(x[0]*x[0]); v.InsertNextValue(x[1]*x[1])
out.GetPointData().AddArray(u); out.GetPointData().AddArray(v)
if rank == 0:
  out.Allocate(6*n**3)
  for k in range(n):
    for j in range(n):
      for i in range(n):
        for axes in ((0,1,2),(0,2,1),(1,0,2),(1,2,0),(2,0,1),(2,1,0)):
          cc=[i,j,k]; t=[idx[tuple(cc)]]
          for a in axes:
            cc[a]+=1; t.append(idx[tuple(cc)])
          P=[pts.GetPoint(q) for q in t]
          a=[P[1][d]-P[0][d] for d in range(3)]; b=[P[2][d]-P[0][d] for d in range(3)]; e=[P[3][d]-P[0][d] for d in range(3)]
          vol=a[0]*(b[1]*e[2]-b[2]*e[1])-a[1]*(b[0]*e[2]-b[2]*e[0])+a[2]*(b[0]*e[1]-b[1]*e[0])
          if vol < 0: t[1],t[2]=t[2],t[1]
          out.InsertNextCell(VTK_TETRA, 4, t)
"""
points_only = ProgrammableSource(OutputDataSetType="vtkUnstructuredGrid", Script=SOURCE)
for more in ([], ["v"]):
    metric = SolutionMetric(Input=points_only, Solution=["POINTS", "u"], MoreSolutions=more, Complexity=500)
    metric.UpdatePipeline()
    first = servermanager.Fetch(metric, 0)
    array = first.GetPointData().GetArray("metric")
    print("%d field(s): %d cells on the first rank, metric %s"
          % (1 + len(more), first.GetNumberOfCells(), "given" if array is not None else "missing"))
    if first.GetNumberOfCells() != 384 or array is None:
        pa.die("%d field(s): the first rank's cells got no metric" % (1 + len(more)))
print("points-only rank checked")

"""Interpolation error of a field on meshes adapted to its SolutionMetric, against
uniform meshes of the same complexity.

    pvbatch Testing/Benchmarks/bench_solution_metric.py <ParaAdapt.so> <cube-linear-00.mesh> [complexities...]

The field u = tanh(40 (x - 0.5)) + 0.1 sin(2 pi y) on the unit cube. For each
complexity N: three rounds of (evaluate u at the points, SolutionMetric at N,
CavityRemesh) from the 162-tet cube, and a uniform isotropic metric at N
remeshed the same way. The L2 error of the linear interpolant of u is summed
over every tet by the 4-point rule of degree 2. The Lp metric's promise is an
error decreasing as N^(-2/3) in 3D, with a constant well below the uniform
mesh's for a field with a front. Prints a table; the figures go to
Documentation/Benchmarks.md.
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

plugin, cube = sys.argv[1:3]
complexities = [float(c) for c in sys.argv[3:]] or [1000.0, 2000.0, 4000.0, 8000.0]
pa.load_plugin(plugin, globals())
expression = "tanh(40*(coordsX-0.5))+0.1*sin(6.283185307179586*coordsY)"


def u(x):
    return np.tanh(40 * (x[..., 0] - 0.5)) + 0.1 * np.sin(2 * np.pi * x[..., 1])


def l2_error(proxy):
    grid = servermanager.Fetch(proxy)
    x = vtk_to_numpy(grid.GetPoints().GetData())
    types = vtk_to_numpy(grid.GetCellTypesArray())
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray())
    offsets = vtk_to_numpy(grid.GetCells().GetOffsetsArray())
    tets = np.where(types == 10)[0]
    v = np.stack([conn[offsets[tets] + k] for k in range(4)], axis=1)
    corners = x[v]                                  # tets x 4 x 3
    values = u(corners)                             # the interpolated values at the corners
    a, b = 0.5854101966249685, 0.1381966011250105   # the 4-point rule of degree 2
    weights = np.full((4, 4), b) + np.eye(4) * (a - b)
    points = np.einsum("qk,tkc->tqc", weights, corners)
    interpolant = np.einsum("qk,tk->tq", weights, values)
    e = corners[:, 1:] - corners[:, :1]
    volume = np.abs(np.linalg.det(e)) / 6.0
    error2 = np.sum(volume * 0.25 * np.sum((u(points) - interpolant) ** 2, axis=1))
    return len(tets), float(np.sqrt(error2))


print("| N | mesh | tets | L2 error | seconds |")
print("|---|---|---|---|---|")
rows = []
for n in complexities:
    for kind in ("SolutionMetric", "uniform"):
        start = time.time()
        mesh = OpenDataFile(cube)
        for _ in range(3):
            if kind == "uniform":
                metric = AnalyticMetric(Input=mesh, MetricName="uniform", Complexity=n)
            else:
                field = Calculator(Input=mesh, ResultArrayName="u", Function=expression)
                metric = SolutionMetric(Input=field, Solution=["POINTS", "u"], Complexity=n)
            mesh = CavityRemesh(Input=metric, Metric=["POINTS", "metric"])
            mesh.UpdatePipeline()
        tets, error = l2_error(mesh)
        rows.append((n, kind, tets, error))
        print("| %g | %s | %d | %.4g | %.1f |" % (n, kind, tets, error, time.time() - start))
        sys.stdout.flush()

for kind in ("SolutionMetric", "uniform"):
    mine = [(n, e) for n, k, _, e in rows if k == kind]
    if len(mine) > 1:
        slope = np.polyfit(np.log([n for n, _ in mine]), np.log([e for _, e in mine]), 1)[0]
        print("%s: error ~ N^%.2f" % (kind, slope))

"""Solution Metric under pvbatch, on 1 or 2 ranks: a metric from a field.

    pvbatch TestSolutionMetric.py <plugin> <mesh> <digest.npy> [--compare]

The field u = tanh(20 (x - 0.5)) (a front across the cube) gives a metric
whose complexity over all ranks is the target; Cavity Remesh to it must put
the small elements at the front: more tets per unit volume there than far
from it, the mesh valid. Then the errors: a missing or a 3-component array.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

plugin, mesh_file, digest_file = sys.argv[1:4]
compare = "--compare" in sys.argv
pa.load_plugin(plugin, globals())
rank, ranks = pa.rank_info()
failures = []
target = 3000.0

mesh = pa.distribute(OpenDataFile(mesh_file))
field = Calculator(Input=mesh, ResultArrayName="u", Function="tanh(20*(coordsX-0.5))")
metric = SolutionMetric(Input=field, Solution=["POINTS", "u"], Complexity=target)
metric.UpdatePipeline()


def tets_of(piece):
    types = vtk_to_numpy(piece.GetCellTypesArray())
    conn = vtk_to_numpy(piece.GetCells().GetConnectivityArray())
    offsets = vtk_to_numpy(piece.GetCells().GetOffsetsArray())
    tets = np.where(types == 10)[0]
    return np.stack([conn[offsets[tets] + k] for k in range(4)], axis=1)


# The complexity over all pieces, by the kernel's quadrature (sqrt(det M)
# linear over each tet), and the metric of every point by position.
def metric_table(proxy):
    complexity = 0.0
    by_position = {}
    for r in range(ranks):
        piece = servermanager.Fetch(proxy, r)
        if piece.GetNumberOfCells() == 0:
            continue
        x = vtk_to_numpy(piece.GetPoints().GetData())
        m = vtk_to_numpy(piece.GetPointData().GetArray("metric"))
        full = np.zeros((len(m), 3, 3))
        for k, (i, j) in enumerate([(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)]):
            full[:, i, j] = full[:, j, i] = m[:, k]
        density = np.sqrt(np.linalg.det(full))
        tets = tets_of(piece)
        a, b, c, d = (x[tets[:, k]] for k in range(4))
        volumes = np.abs(np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a))) / 6.0
        complexity += float(np.sum(volumes * density[tets].mean(axis=1)))
        for i in range(len(x)):
            by_position[tuple(np.round(x[i], 12))] = m[i]
    return complexity, np.array([list(k) + list(v) for k, v in sorted(by_position.items())])


def compare_with_serial(table, digest, what):
    """The metric on the points of the serial one, equal to 1e-9 (recorded on 1 rank)."""
    if not compare:
        np.save(digest, table)
        return
    serial = np.load(digest)
    if serial.shape != table.shape or np.abs(serial[:, :3] - table[:, :3]).max() > 0:
        failures.append("the %d-rank %s is not on the points of the serial one" % (ranks, what))
        return
    scale = np.abs(serial[:, 3:]).max(axis=1)
    worst = float((np.abs(serial[:, 3:] - table[:, 3:]).max(axis=1) / scale).max())
    print("%s with %d ranks against 1 rank: largest relative difference %.3g" % (what, ranks, worst))
    if worst > 1e-9:
        failures.append("the %s depends on the number of ranks (%.3g)" % (what, worst))


complexity, table = metric_table(metric)
print("complexity over %d ranks %.6g (target %g)" % (ranks, complexity, target))
compare_with_serial(table, digest_file, "metric")
if abs(complexity / target - 1.0) > 1e-6:
    failures.append("the metric's complexity is %.6g, not %g" % (complexity, target))

# Not redistributed, the Medit reader leaves every rank but the first empty:
# the filter must not hang, and the first rank's metric is the serial one.
if compare and ranks > 1:
    whole = SolutionMetric(Input=Calculator(Input=OpenDataFile(mesh_file), ResultArrayName="u",
                                            Function="tanh(20*(coordsX-0.5))"),
                           Solution=["POINTS", "u"], Complexity=target)
    whole.UpdatePipeline()
    first = servermanager.Fetch(whole, 0)
    x = vtk_to_numpy(first.GetPoints().GetData())
    m = vtk_to_numpy(first.GetPointData().GetArray("metric"))
    order = np.lexsort((np.round(x[:, 2], 12), np.round(x[:, 1], 12), np.round(x[:, 0], 12)))
    serial = np.load(digest_file)
    if len(order) != len(serial) or np.abs(m[order] - serial[:, 3:]).max() > 1e-9 * np.abs(serial[:, 3:]).max():
        failures.append("with the other ranks empty, the first rank's metric is not the serial one")
    else:
        print("with %d ranks, all cells on the first: the serial metric" % ranks)

# Two fields, fronts across x and across y, the second 100 times larger: the
# metric must be fine across each front (each field counts relative to its
# own range), with the target complexity, the same on any number of ranks.
both = Calculator(Input=field, ResultArrayName="v", Function="100*tanh(20*(coordsY-0.5))")
two = SolutionMetric(Input=both, Solution=["POINTS", "u"], MoreSolutions=["v"], Complexity=target)
two.UpdatePipeline()
complexity_two, table_two = metric_table(two)
print("two fields: complexity %.6g (target %g)" % (complexity_two, target))
if abs(complexity_two / target - 1.0) > 1e-6:
    failures.append("the two fields' metric has the complexity %.6g, not %g" % (complexity_two, target))
compare_with_serial(table_two, digest_file.replace(".npy", "-two.npy"), "two fields' metric")
# The mesh is 0.1 wide in x and y, so the fits smooth the fronts: measure
# against the one-field metric of u (table), which sees the x front only.
x, m, one = table_two[:, :3], table_two[:, 3:], table[:, 3:]
# tanh(20 s) bends most 0.033 off its centre; off the other front.
across_x = (np.abs(np.abs(x[:, 0] - 0.5) - 0.033) < 0.015) & (np.abs(x[:, 1] - 0.5) > 0.3)
across_y = (np.abs(np.abs(x[:, 1] - 0.5) - 0.033) < 0.015) & (np.abs(x[:, 0] - 0.5) > 0.3)
two_x, one_x = (np.median(t[across_x, 0] / t[across_x, 1]) for t in (m, one))
two_y, one_y = (np.median(t[across_y, 1] / t[across_y, 0]) for t in (m, one))
print("M_xx / M_yy across the x front (%d points): %.2f with both fields, %.2f with u alone; "
      "M_yy / M_xx across the y front (%d): %.2f, %.2f" % (across_x.sum(), two_x, one_x,
                                                          across_y.sum(), two_y, one_y))
if not (across_x.sum() > 0 and across_y.sum() > 0 and two_x > 1.2 and two_y > 1.2 and
        two_x > 0.5 * one_x and two_y > 2.0 * one_y):
    failures.append("the two fields' metric is not finer across both fronts")
missing = SolutionMetric(Input=both, Solution=["POINTS", "u"], MoreSolutions=["no-such-array"],
                         Complexity=target)
missing.UpdatePipeline()
out = servermanager.Fetch(missing)
if out is not None and out.GetPointData().GetArray("metric") is not None:
    failures.append("a missing second solution array gave a metric")

# Adapted to it, the mesh is fine at the front and coarse away from it.
remesh = CavityRemesh(Input=metric, Metric=["POINTS", "metric"])
check = MetricConformity(Input=remesh, Metric=["POINTS", "metric"], PrintReport=0)
report, valid = pa.conformity_report(check)
if not valid:
    failures.append("the adapted mesh is not valid")
near = far = 0
for r in range(ranks):
    piece = servermanager.Fetch(remesh, r)
    if piece.GetNumberOfCells() == 0:
        continue
    x = vtk_to_numpy(piece.GetPoints().GetData())
    centres = x[tets_of(piece)].mean(axis=1)[:, 0]
    near += int(np.sum(np.abs(centres - 0.5) < 0.05))
    far += int(np.sum(np.abs(centres - 0.5) > 0.4))
# Per unit of x: the band near the front is 0.1 wide, the far one 0.2.
ratio = (near / 0.1) / max(far / 0.2, 1.0)
print("adapted: %d tets within 0.05 of the front, %d beyond 0.4 (density ratio %.1f)"
      % (near, far, ratio))
if ratio < 20.0:
    failures.append("the front is not refined (density ratio %.1f < 20)" % ratio)

# Ghost cells in the input (another rank's tets) help the fit but count once
# in the complexity: the same metric scale as without them.
if ranks > 1:
    ghosted = SolutionMetric(Input=GhostCellsGenerator(Input=field), Solution=["POINTS", "u"],
                             Complexity=target)
    ghosted.UpdatePipeline()
    plain_max = ghost_max = 0.0
    for r in range(ranks):
        for proxy, which in ((metric, "plain"), (ghosted, "ghost")):
            piece = servermanager.Fetch(proxy, r)
            m = piece.GetPointData().GetArray("metric")
            top = m.GetRange(0)[1] if m is not None and m.GetNumberOfTuples() else 0.0
            if which == "plain":
                plain_max = max(plain_max, top)
            else:
                ghost_max = max(ghost_max, top)
    print("largest M_xx: %.6g without ghost cells, %.6g with" % (plain_max, ghost_max))
    if not abs(ghost_max - plain_max) <= 0.05 * plain_max:
        failures.append("ghost cells changed the metric's scale: largest M_xx %.6g against %.6g"
                        % (ghost_max, plain_max))

# Errors: no output, a message naming the problem.
for name, array in (("missing", ["POINTS", "no-such-array"]), ("vector", ["POINTS", "coords"])):
    source = field if name == "missing" else Calculator(Input=mesh, ResultArrayName="coords",
                                                         Function="coordsX*iHat+coordsY*jHat")
    bad = SolutionMetric(Input=source, Solution=array, Complexity=target)
    bad.UpdatePipeline()
    out = servermanager.Fetch(bad)
    if out is not None and out.GetPointData().GetArray("metric") is not None:
        failures.append("a %s solution array gave a metric" % name)

# Fall off the end when passing: sys.exit(0) under mpiexec ends rank 0 before the others.
if failures:
    pa.die("; ".join(failures))
print("all checks passed")

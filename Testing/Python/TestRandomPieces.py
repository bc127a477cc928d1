"""Cavity Remesh on pieces that are not blocks: the cells of a cube (its
inner points shaken) go to the ranks at random, one by one or in small
clusters, so that each rank's piece is scattered, with pieces that touch
another rank's along single edges and at single points. Each rank remeshes
its piece with the faces it shares frozen; the union must be valid and
conforming (MetricConformity's independent check), tile the cube once (the
pieces' volumes sum to 1), and give one point one global id.

Then the level loop (ParallelAdapt) from the same scattered pieces: its
.pvtu, read back, must be valid and tile the cube once too.

    mpiexec -n 2 pvbatch TestRandomPieces.py <plugin> <seeds> <cells per side> <out dir>
"""
import builtins  # paraview.simple's names shadow max
import os
import sys
from random import Random

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, seeds, side, out_dir = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
pa.load_plugin(plugin, globals())
rank, ranks = pa.rank_info()
if rank == 0:
    os.makedirs(out_dir, exist_ok=True)

# The source runs on every rank with the same seed and keeps that rank's cells.
SOURCE = r"""
import builtins  # the source's namespace has numpy's all() over VTK arrays
import random
from vtkmodules.vtkCommonDataModel import VTK_TETRA, VTK_TRIANGLE
from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkParallelCore import vtkMultiProcessController

n, seed, cluster = %(n)d, %(seed)d, %(cluster)d
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
rng = random.Random(seed)
m = n + 1
def pid(i, j, k):
    return i + m * (j + m * k)
xyz = []
for k in range(m):
    for j in range(m):
        for i in range(m):
            xyz.append([i / n, j / n, k / n])
tets = []
for k in range(n):
    for j in range(n):
        for i in range(n):
            for axes in ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)):
                c = [i, j, k]
                t = [pid(*c)]
                for a in axes:
                    c[a] += 1
                    t.append(pid(*c))
                tets.append(t)
def volume(t, x):
    p = [x[v] for v in t]
    a = [p[1][q] - p[0][q] for q in range(3)]
    b = [p[2][q] - p[0][q] for q in range(3)]
    d = [p[3][q] - p[0][q] for q in range(3)]
    return (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
            + a[2] * (b[0] * d[1] - b[1] * d[0])) / 6.0
for t in tets:
    if volume(t, xyz) < 0:
        t[1], t[2] = t[2], t[1]
# Inner points shaken, by less each time until every tet is positive.
shake = [[rng.uniform(-1, 1) / n for _ in range(3)] for _ in xyz]
inner = [builtins.all(0 < c < 1 for c in p) for p in xyz]
amount = 0.35
for attempt in range(12):
    moved = [[p[q] + (amount * s[q] if ok else 0.0) for q in range(3)]
             for p, s, ok in zip(xyz, shake, inner)]
    if builtins.all(volume(t, moved) > 0 for t in tets):
        xyz = moved
        break
    amount *= 0.5
# Owners: per cell, or per cluster of `cluster` consecutive cubes.
owner = []
for c in range(len(tets)):
    if cluster == 0 or c %% (6 * cluster) == 0:
        r = rng.randrange(ranks)
    owner.append(r)
# Parts for Remesh Each Part: four, cell by cell or by cluster, from their
# own generator (the owners above stay as they were).
part_rng = random.Random(7919 + seed)
part = []
for c in range(len(tets)):
    if cluster == 0 or c %% (6 * cluster) == 0:
        p = 3 * part_rng.randrange(4) + 1
    part.append(p)
# Boundary faces (faces of one tet), outward, with the ref of their plane.
faces = {}
for c, t in enumerate(tets):
    for f in range(4):
        face = [t[q] for q in range(4) if q != f]
        faces.setdefault(tuple(sorted(face)), []).append((c, f))
triangles = []
for key, users in faces.items():
    if len(users) != 1:
        continue
    c, f = users[0]
    t = tets[c]
    a, b, d = [t[q] for q in range(4) if q != f]
    if volume([a, b, d, t[f]], xyz) > 0:  # t[f] on the normal's side: flip
        b, d = d, b
    ref = 0
    for axis in range(3):
        for sidev in (0, 1):
            if builtins.all(xyz[v][axis] == sidev for v in key):
                ref = 2 * axis + sidev + 1
    triangles.append(([a, b, d], ref, owner[c]))
mine = [c for c in range(len(tets)) if owner[c] == rank]
keep = sorted({v for c in mine for v in tets[c]} |
              {v for tri, ref, o in triangles if o == rank for v in tri})
local = {v: i for i, v in enumerate(keep)}
out = self.GetOutput()
points = vtkPoints()
points.SetDataTypeToDouble()
ids = vtkIdTypeArray()
ids.SetName("GlobalPointIds")
for v in keep:
    points.InsertNextPoint(xyz[v])
    ids.InsertNextValue(v)
out.SetPoints(points)
out.GetPointData().SetGlobalIds(ids)
out.Allocate(len(mine) + len(triangles))
refs = vtkIntArray()
refs.SetName("ref")
parts = vtkIntArray()
parts.SetName("partition")
for c in mine:
    out.InsertNextCell(VTK_TETRA, 4, [local[v] for v in tets[c]])
    refs.InsertNextValue(0)
    parts.InsertNextValue(part[c])
for tri, ref, o in triangles:
    if o == rank:
        out.InsertNextCell(VTK_TRIANGLE, 3, [local[v] for v in tri])
        refs.InsertNextValue(ref)
        parts.InsertNextValue(0)
out.GetCellData().AddArray(refs)
out.GetCellData().AddArray(parts)
"""


def part_volumes(proxy):
    """The volume of each part over every rank's tets."""
    volumes = {}
    for r in range(ranks):
        piece = servermanager.Fetch(proxy, r)
        array = piece.GetCellData().GetArray("partition")
        for c, v in pa.tet_volumes(piece):
            key = int(array.GetValue(c))
            volumes[key] = volumes.get(key, 0.0) + v
    return volumes


def piece_volumes(proxy):
    """The summed signed volume of every rank's tets, and the points by global
    id (none when the pieces have no ids)."""
    total = 0.0
    where = {}
    for r in range(ranks):
        piece = servermanager.Fetch(proxy, r)
        ids = piece.GetPointData().GetGlobalIds()
        for i in range(piece.GetNumberOfPoints() if ids is not None else 0):
            where.setdefault(int(ids.GetValue(i)), set()).add(piece.GetPoint(i))
        total += pa.tets_volume(piece)
    return total, where


for seed in range(seeds):
    rng = Random(1000 + seed)
    cluster = rng.choice([0, 0, 1, 3])  # 0: cell by cell
    metric_name = rng.choice(["cube-linear", "polar-1", "polar-2"])
    complexity = rng.choice([300.0, 1000.0, 3000.0])
    source = ProgrammableSource(OutputDataSetType="vtkUnstructuredGrid",
                                Script=SOURCE % {"n": side, "seed": seed, "cluster": cluster})
    metric = AnalyticMetric(Input=source, MetricName=metric_name, Complexity=complexity)
    remesh = CavityRemesh(Input=metric, Metric=["POINTS", "metric"])
    remesh.UpdatePipeline()
    what = "seed %d (%s, %s at %g)" % (seed, "cell by cell" if cluster == 0 else
                                       "clusters of %d cubes" % cluster, metric_name, complexity)
    conformity = MetricConformity(Input=remesh, Metric=["POINTS", "metric"])
    pa.print_report_or_die(conformity, rank, "%s: the remeshed union" % what, always=False)
    total, where = piece_volumes(remesh)
    clashes = [g for g, points in where.items() if len(points) > 1]
    cells = [servermanager.Fetch(remesh, r).GetNumberOfCells() for r in range(ranks)]
    if rank == 0:
        print("%s: valid, volume %.12f, cells per rank %s" % (what, total, cells))
    if abs(total - 1.0) > 1e-9:
        pa.die("%s: the pieces cover a volume of %.12f, not 1" % (what, total))
    if clashes:
        pa.die("%s: %d global ids name different points (e.g. %d)" % (what, len(clashes), clashes[0]))
    Delete(conformity)
    Delete(remesh)
    # Each part on its own (2 threads): the part faces cross the ranks' cuts
    # along single edges and points too. Valid, and every part keeps its volume.
    each = CavityRemesh(Input=metric, Metric=["POINTS", "metric"], RemeshEachPart=1, NumberOfThreads=2)
    each.UpdatePipeline()
    conformity = MetricConformity(Input=each, Metric=["POINTS", "metric"])
    pa.print_report_or_die(conformity, rank, "%s: the union of the remeshed parts" % what,
                           always=False)
    before, after = part_volumes(metric), part_volumes(each)
    worst = builtins.max(abs(before[p] - after.get(p, 0.0)) for p in before)
    if rank == 0:
        print("%s: each part remeshed, valid, %d parts, largest volume change %.2e"
              % (what, len(before), worst))
    if sorted(before) != sorted(after) or worst > 1e-9:
        pa.die("%s: the parts' volumes changed (%s against %s)" % (what, after, before))
    Delete(conformity)
    Delete(each)
    # The level loop from the same scattered pieces: its own partition (cut,
    # distributed correction, moved cells) must mend them.
    pvtu = os.path.join(out_dir, "random-%d.pvtu" % seed)
    adapt = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=pvtu, Overwrite=1,
                          MinimumTetsPerPart=300)
    adapt.UpdatePipeline()
    report, valid = pa.merged_report(pvtu, metric_name, complexity)
    if not valid:
        if rank == 0:
            print(report, end="")
        pa.die("%s: the loop's .pvtu is not valid (see the validity line)" % what)
    merged = CleantoGrid(Input=OpenDataFile(pvtu))
    total, _ = piece_volumes(merged)
    if rank == 0:
        print("%s: the loop's .pvtu valid, volume %.12f" % (what, total))
    if abs(total - 1.0) > 1e-9:
        pa.die("%s: the loop's pieces cover a volume of %.12f, not 1" % (what, total))
    Delete(adapt)
print("random pieces checked")

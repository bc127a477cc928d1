"""Cavity Remesh with Remesh Each Part under pvbatch: the UGAWG cube refined to
cube-linear, partitioned by Mesh Partition, then each part remeshed on its
own (two threads). The union must be valid, the faces between parts must be
those of the input with their points where they were, every part must keep
its volume, and the output must carry the partition array. Without a
partition array the filter must refuse (no output).

    pvbatch TestRemeshEachPart.py <plugin> <cube-linear-00.mesh> <parts>
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, mesh_file, parts = sys.argv[1:4]
parts = int(parts)
pa.load_plugin(plugin, globals())
rank, ranks = pa.rank_info()

# A first adaptation gives the parts something to share; then the parts.
mesh = pa.distribute(OpenDataFile(mesh_file))
metric = AnalyticMetric(Input=mesh, MetricName="cube-linear", Complexity=800)
first = CavityRemesh(Input=metric, Metric=["POINTS", "metric"])
again = AnalyticMetric(Input=first, MetricName="cube-linear", Complexity=3000)
partitioned = MeshPartition(Input=again, Method="Hilbert", NumberOfParts=parts)
remesh = CavityRemesh(Input=partitioned, Metric=["POINTS", "metric"], RemeshEachPart=1,
                      NumberOfThreads=2)
remesh.UpdatePipeline()

inputs = [servermanager.Fetch(partitioned, r) for r in range(ranks)]
outputs = [servermanager.Fetch(remesh, r) for r in range(ranks)]
cells_in = sum(p.GetNumberOfCells() for p in inputs)
cells_out = sum(p.GetNumberOfCells() for p in outputs)
print("ranks %d, %d parts: %d cells in, %d cells out" % (ranks, parts, cells_in, cells_out))
if cells_out < 1.5 * cells_in:
    pa.die("the parts were hardly refined: %d cells for %d" % (cells_out, cells_in))

final = AnalyticMetric(Input=remesh, MetricName="cube-linear", Complexity=3000)
conformity = MetricConformity(Input=final, Metric=["POINTS", "metric"])
pa.print_report_or_die(conformity, rank, "the union of the remeshed parts")

for r, piece in enumerate(outputs):
    array = piece.GetCellData().GetArray("partition")
    if array is None or array.GetNumberOfTuples() != piece.GetNumberOfCells():
        pa.die("rank %d: the output has no partition value on every cell" % r)
    lines = piece.GetFieldData().GetAbstractArray("remesh report")
    if lines is None or not any(lines.GetValue(i).startswith("part ")
                                for i in range(lines.GetNumberOfValues())):
        pa.die("rank %d: the report has no line of a part" % r)

# The faces between parts: the same faces, of the same points, unmoved.
cuts_in = set(key for key, _, _ in pa.part_face_pairs(inputs))
cuts_out = set(key for key, _, _ in pa.part_face_pairs(outputs))
print("faces between parts: %d in, %d out" % (len(cuts_in), len(cuts_out)))
if not cuts_in:
    pa.die("the partition has no faces between parts")
if cuts_in != cuts_out:
    pa.die("the faces between parts changed: %d of the input's are gone, %d are new"
           % (len(cuts_in - cuts_out), len(cuts_out - cuts_in)))


def points_by_id(pieces):
    where = {}
    for piece in pieces:
        ids = piece.GetPointData().GetGlobalIds()
        for i in range(piece.GetNumberOfPoints()):
            where[int(ids.GetValue(i))] = piece.GetPoint(i)
    return where


before, after = points_by_id(inputs), points_by_id(outputs)
moved = [g for key in cuts_in for g in key if before[g] != after[g]]
if moved:
    pa.die("%d points of the faces between parts moved (e.g. id %d)" % (len(moved), moved[0]))


def part_volumes(pieces):
    volumes = {}
    for piece in pieces:
        part = piece.GetCellData().GetArray("partition")
        for c, v in pa.tet_volumes(piece):
            key = int(part.GetValue(c))
            volumes[key] = volumes.get(key, 0.0) + v
    return volumes


volumes_in, volumes_out = part_volumes(inputs), part_volumes(outputs)
if sorted(volumes_in) != sorted(volumes_out):
    pa.die("the parts are %s in and %s out" % (sorted(volumes_in), sorted(volumes_out)))
for p in volumes_in:
    if abs(volumes_in[p] - volumes_out[p]) > 1e-9:
        pa.die("part %d: volume %.12f in, %.12f out" % (p, volumes_in[p], volumes_out[p]))

# No partition array: an error, and no output rather than a wrong one.
refused = CavityRemesh(Input=again, Metric=["POINTS", "metric"], RemeshEachPart=1)
refused.UpdatePipeline()
left = sum(servermanager.Fetch(refused, r).GetNumberOfCells() for r in range(ranks))
if left != 0:
    pa.die("without a partition array the filter gave %d cells" % left)
print("remesh each part checked")

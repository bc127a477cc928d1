"""MetricWork and MeshPartition on the Pragmatic cube-linear mesh.

    pvbatch TestPartition.py <plugin> <mesh> <digest.json> [--compare]

Checks balance, connected components and interface counts for the three
methods; writes (or, with --compare, compares against) a digest of the Hilbert
partition, which must be the same for any number of ranks. With --compare
(more than one rank) it also writes that partition as <digest>-pieces.pvtu.
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, mesh_file, digest_file = sys.argv[1:4]
compare = "--compare" in sys.argv
pa.load_plugin(plugin, globals())
_, ranks = pa.rank_info()
mesh = pa.distribute(OpenDataFile(mesh_file))
metric = AnalyticMetric(Input=mesh, MetricName="cube-linear")
work = MetricWork(Input=metric, Metric=["POINTS", "metric"])
parts = 8
# The script idiom: made before its input has run, with the default work
# selection. It must use the work array, not unit work.
default_work = MeshPartition(Input=work, Method="Hilbert", NumberOfParts=parts)


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


proxies = {}


def partition(method):
    p = MeshPartition(Input=work, Method=method, NumberOfParts=parts, Work=["CELLS", "work"])
    p.UpdatePipeline()
    proxies[method] = p
    # The piece of every rank (field data are the same on all).
    return [servermanager.Fetch(p, r) for r in range(ranks)]


failures = []
digest = {}
for method in ("Hilbert", "BFS", "BFSRestart"):
    pieces = partition(method)
    data = pieces[0]
    part_work = field(data, "part_work")
    before, after = field(data, "components_before"), field(data, "components_after")
    faces = field(data, "interface_faces")
    imbalance = max(part_work) / (sum(part_work) / parts)
    print("%-10s part work %s" % (method, ["%.4g" % w for w in part_work]))
    print("%-10s ranks %d  imbalance %.4f  components %s -> %s  interface faces %d  per part %s"
          % (method, ranks, imbalance, before, after, sum(faces) // 2, faces))
    # The goal for every method: the cut, the correction, then the
    # balancing pass (PartitionBalance.h, our addition to the paper).
    limit = 1.02
    if imbalance > limit:
        failures.append("%s: imbalance %.4f > %.2f" % (method, imbalance, limit))
    if any(a > b for a, b in zip(after, before)):
        failures.append("%s: the correction added components" % method)
    # The restarted front leaves pockets in its last parts on this mesh (the
    # paper's "except the last one(s)"): the count before the correction must
    # be the cut's, not the corrected parts' ones.
    if method == "BFSRestart" and sum(before) == parts:
        failures.append("BFSRestart: components_before %s shows no pocket of the cut" % before)
    if method != "BFS" and ranks == 1 and max(after) != 1:
        failures.append("%s: a part has %d components" % (method, max(after)))
    if sum(faces) == 0 or sum(faces) % 2:
        failures.append("%s: interface face count %d" % (method, sum(faces)))
    counted = pa.faces_between_parts(pieces, parts)
    if counted != faces:
        failures.append("%s: interface faces per part %s, counted from the cells %s"
                        % (method, faces, counted))
    owners = []
    for piece in pieces:
        ids, part = piece.GetCellData().GetGlobalIds(), piece.GetCellData().GetArray("partition")
        owners += [(int(ids.GetValue(i)), int(part.GetValue(i))) for i in range(ids.GetNumberOfTuples())]
    owners.sort()
    if len(set(i for i, _ in owners)) != len(owners):
        failures.append("%s: a cell is on two ranks" % method)
    if any(p < 0 for _, p in owners):
        failures.append("%s: a cell has no part" % method)
    if method == "Hilbert":
        digest = {"parts": [p for _, p in owners], "part_work": part_work, "faces": faces}

default_name = default_work.GetProperty("Work").GetElement(4)
default_part_work = field(servermanager.Fetch(default_work), "part_work")
print("MeshPartition made before its input ran: Work = %r, part work %s"
      % (default_name, ["%.4g" % w for w in default_part_work]))
if default_name != "work" or default_part_work != digest["part_work"]:
    failures.append("the default Work selection (%r) is not the work array" % default_name)

if compare:
    # The pieces as this run holds them, for Pvbatch.PartitionOfPieces to read
    # back on one rank (TestPartitionOfPieces.py).
    pa.write_pvtu(proxies["Hilbert"], os.path.splitext(digest_file)[0] + "-pieces.pvtu")
    serial = json.load(open(digest_file))
    changed = sum(1 for a, b in zip(serial["parts"], digest["parts"]) if a != b)
    print("Hilbert partition with %d ranks vs 1 rank: %d of %d cells differ" % (ranks, changed, len(digest["parts"])))
    if changed or len(serial["parts"]) != len(digest["parts"]) or serial["faces"] != digest["faces"]:
        failures.append("the Hilbert partition depends on the number of ranks")
else:
    json.dump(digest, open(digest_file, "w"))
# Last (a ProgrammableFilter puts numpy's sum in this namespace): a user's
# own point ids (and no cell ids) survive the partition on any number of
# ranks; only the missing cell ids are made. The user's ids here: VTK's,
# renumbered by 3 i + 5.
with_ids = ProgrammableFilter(Input=GenerateGlobalIds(Input=work), Script="""
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
from vtkmodules.vtkCommonCore import vtkIdTypeArray
old = out.GetPointData().GetGlobalIds()
ids = vtkIdTypeArray()
ids.SetName("user_ids")
ids.SetNumberOfTuples(out.GetNumberOfPoints())
for i in range(out.GetNumberOfPoints()):
    ids.SetValue(i, 3 * int(old.GetValue(i)) + 5)
out.GetPointData().SetGlobalIds(ids)
out.GetCellData().SetGlobalIds(None)
""")
given = {}
for r in range(ranks):
    piece = servermanager.Fetch(with_ids, r)
    for i in range(piece.GetNumberOfPoints()):
        given[piece.GetPoint(i)] = piece.GetPointData().GetGlobalIds().GetValue(i)
kept = MeshPartition(Input=with_ids, Method="Hilbert", NumberOfParts=parts, Work=["CELLS", "work"])
kept.UpdatePipeline()
for r in range(ranks):
    piece = servermanager.Fetch(kept, r)
    ids = piece.GetPointData().GetGlobalIds()
    if ids is None or piece.GetNumberOfPoints() == 0:
        failures.append("rank %d: the partition lost the user's point ids" % r)
        continue
    wrong = [i for i in range(piece.GetNumberOfPoints()) if ids.GetValue(i) != given.get(piece.GetPoint(i))]
    if wrong:
        failures.append("rank %d: %d points lost the user's global ids" % (r, len(wrong)))
# BFS parts under MPI follow each rank's work, but a rank holding tets gets
# at least one part and no more parts than tets: a work a million times
# heavier near x = 1 is valid input on any number of ranks.
skewed = ProgrammableFilter(Input=work, Script="""
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkFiltersCore import vtkCellCenters
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
centres = vtkCellCenters()
centres.SetInputData(self.GetInput())
centres.Update()
w = vtkDoubleArray()
w.SetName("skewed")
w.SetNumberOfTuples(out.GetNumberOfCells())
for c in range(out.GetNumberOfCells()):
    w.SetValue(c, 1e6 if centres.GetOutput().GetPoint(c)[0] > 0.9 else 1.0)
out.GetCellData().AddArray(w)
""")
heavy = MeshPartition(Input=skewed, Method="BFSRestart", NumberOfParts=parts, Work=["CELLS", "skewed"])
heavy.UpdatePipeline()
used = set()
for r in range(ranks):
    piece = servermanager.Fetch(heavy, r)
    p = piece.GetCellData().GetArray("partition")
    used |= set(int(p.GetValue(i)) for i in range(p.GetNumberOfTuples())) if p else set()
print("BFSRestart on a skewed work: parts used %s" % sorted(used))
if sorted(used) != list(range(parts)):
    failures.append("BFSRestart on a skewed work used the parts %s, not all %d" % (sorted(used), parts))
if failures:
    pa.die("; ".join(failures))
print("partition checks passed")

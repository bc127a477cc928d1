"""A .pvtu of several pieces read on one rank: the same Hilbert partition as
the whole mesh's.

    pvbatch TestPartitionOfPieces.py <plugin> <pieces.pvtu> <digest.json>

ParaView's reader appends the pieces without merging the points they share
(each piece has its copy, under one global id). MeshPartition must take them
as one point, or every seam is a boundary: parts fall into components and
the cut changes. The pieces are TestPartition.py's 2-rank output, the digest
its 1-rank partition.
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, pieces_file, digest_file = sys.argv[1:4]
pa.load_plugin(plugin, globals())
reader = XMLPartitionedUnstructuredGridReader(FileName=[pieces_file])
given = servermanager.Fetch(reader)
ids = given.GetPointData().GetGlobalIds()
unique = len(set(ids.GetValue(i) for i in range(ids.GetNumberOfTuples())))
failures = []
print("read on one rank: %d points, %d point ids" % (given.GetNumberOfPoints(), unique))
if unique == given.GetNumberOfPoints():
    failures.append("the pieces share no point: nothing to test")
p = MeshPartition(Input=reader, Method="Hilbert", NumberOfParts=8, Work=["CELLS", "work"])
p.UpdatePipeline()
out = servermanager.Fetch(p)
cells, part = out.GetCellData().GetGlobalIds(), out.GetCellData().GetArray("partition")
owners = sorted((int(cells.GetValue(i)), int(part.GetValue(i))) for i in range(cells.GetNumberOfTuples()))
serial = json.load(open(digest_file))
changed = sum(1 for (_, a), b in zip(owners, serial["parts"]) if a != b)
after = out.GetFieldData().GetArray("components_after")
print("Hilbert partition of the pieces vs the whole mesh: %d of %d cells differ; points out %d; "
      "components after %s" % (changed, len(owners), out.GetNumberOfPoints(),
                               [after.GetValue(i) for i in range(after.GetNumberOfTuples())]))
if changed or len(owners) != len(serial["parts"]):
    failures.append("the partition of the pieces is not the whole mesh's")
if out.GetNumberOfPoints() != unique:
    failures.append("%d points out for %d ids: the copies were not merged" % (out.GetNumberOfPoints(), unique))
if failures:
    pa.die("; ".join(failures))
print("ok")

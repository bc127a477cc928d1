"""InterfaceExtraction of a Hilbert partition, and the levels after it.

    pvbatch TestInterfaceExtraction.py <plugin> <mesh> <digest.json> [--compare]

Both sides are valid meshes whose tets add up to the input's, their
constrained faces match, the interface is the same with any number of ranks,
and partitioning it again (BFS with restart) gives a smaller interface.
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
failures = []


def pieces(port):
    port.UpdatePipeline()
    return [servermanager.Fetch(port.Proxy if hasattr(port, "Proxy") else port, r, None, port.Port if hasattr(port, "Port") else 0)
            for r in range(ranks)]


def tets_and_constrained(datasets):
    tets, constrained, ids = 0, 0, []
    for d in datasets:
        c = d.GetCellData().GetArray("constrained")
        g = d.GetCellData().GetGlobalIds()
        for i in range(d.GetNumberOfCells()):
            if d.GetCellType(i) == 10:
                tets += 1
                ids.append(int(g.GetValue(i)))
            elif c.GetValue(i):
                constrained += 1
    return tets, constrained, sorted(ids)


def components_per_part(datasets, parts):
    """Face-connected components of each part's tets, counted from the cells
    (union-find over the tets' sorted point-id triples)."""
    parent, part_of, owner = [], [], {}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for d in datasets:
        p = d.GetCellData().GetArray("partition")
        g = d.GetPointData().GetGlobalIds()
        for i in range(d.GetNumberOfCells()):
            if d.GetCellType(i) != 10:
                continue
            ids = d.GetCell(i).GetPointIds()
            v = [int(g.GetValue(ids.GetId(k))) for k in range(4)]
            t = len(parent)
            parent.append(t)
            part_of.append(int(p.GetValue(i)))
            for f in range(4):
                key = tuple(sorted(v[:f] + v[f + 1:]))
                other = owner.pop(key, None)
                if other is None:
                    owner[key] = t
                elif part_of[other] == part_of[t]:
                    parent[find(other)] = find(t)
    counts = [0] * parts
    for t in range(len(parent)):
        if find(t) == t:
            counts[part_of[t]] += 1
    return counts


def check_valid(port, what):
    conformity = MetricConformity(Input=port, Metric=["POINTS", "metric"])
    conformity.PrintReport = 0
    text, valid = pa.conformity_report(conformity)
    if not valid:
        failures.append("%s is not a valid mesh: %s" % (what, text.splitlines()[-1]))


mesh = AnalyticMetric(Input=pa.distribute(OpenDataFile(mesh_file)), MetricName="cube-linear")
mesh.UpdatePipeline()
total = mesh.GetDataInformation().GetNumberOfCells()
level = MeshPartition(Input=mesh, Method="Hilbert", NumberOfParts=8, Work=["CELLS", "None"])
sizes = []
inherited = 0
for k in (1, 2, 3):
    split = InterfaceExtraction(Input=level, Partition=["CELLS", "partition"])
    interface, completed = OutputPort(split, 0), OutputPort(split, 1)
    it, ic, ids = tets_and_constrained(pieces(interface))
    ct, cc, _ = tets_and_constrained(pieces(completed))
    level.UpdatePipeline()
    lt = sum(1 for d in pieces(OutputPort(level, 0)) for i in range(d.GetNumberOfCells()) if d.GetCellType(i) == 10)
    print("level %d: %d tets -> interface %d tets (%d constrained faces), completed %d tets (%d constrained faces)"
          % (k, lt, it, ic, ct, cc))
    if it + ct != lt:
        failures.append("level %d: interface %d + completed %d != %d tets" % (k, it, ct, lt))
    # The cut's faces are constrained on both sides; those of earlier cuts
    # (on the level's input) go to one side or the other.
    new = ic + cc - inherited
    if new < 0 or new % 2 or (new == 0 and it > 0 and ct > 0):
        failures.append("level %d: constrained faces %d + %d with %d inherited" % (k, ic, cc, inherited))
    inherited = ic
    check_valid(interface, "level %d interface" % k)
    check_valid(completed, "level %d completed part" % k)
    if k == 1:
        digest = {"interface": ids}
    sizes.append(it)
    if it == 0:
        break
    level = MeshPartition(Input=interface, Method="BFSRestart", NumberOfParts=8, Work=["CELLS", "None"])
    # A gathered level is corrected by the kernel alone: the components it
    # reports are those of its parts, also where a part keeps several (a
    # piece of the interface that touches no other part; levels 3 and 4
    # here). The distributed correction would count them right too: this
    # checks the counts, not which path made them.
    level.UpdatePipeline()
    got = pieces(OutputPort(level, 0))
    a = got[0].GetFieldData().GetArray("components_after")
    if a is None:
        failures.append("level %d partition: no components_after" % (k + 1))
        break
    reported = [int(a.GetValue(i)) for i in range(a.GetNumberOfTuples())]
    counted = components_per_part(got, 8)
    print("level %d partition: components per part %s (counted from the cells %s)" % (k + 1, reported, counted))
    if reported != counted:
        failures.append("level %d: components_after %s, counted %s" % (k + 1, reported, counted))

if len(sizes) > 1 and not all(b < a for a, b in zip(sizes, sizes[1:])):
    failures.append("the interface does not shrink level by level: %s" % sizes)
if compare:
    serial = json.load(open(digest_file))
    if serial["interface"] != digest["interface"]:
        failures.append("the level-1 interface depends on the number of ranks")
    else:
        print("level-1 interface with %d ranks equals the 1-rank one (%d tets)" % (ranks, len(digest["interface"])))
else:
    json.dump(digest, open(digest_file, "w"))
if failures:
    pa.die("; ".join(failures))
print("interface checks passed")

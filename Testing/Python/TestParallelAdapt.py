"""Parallel Adapt under pvbatch: the level loop on the UGAWG cube, streamed
to a .pvtu, then checked from the files alone.

    pvbatch TestParallelAdapt.py <plugin> <mesh> <metric> <complexity> <out dir>
                                 <threads per rank> <min unit %> <digest.json> [--compare]

- independent check of the pieces (numpy, by global point ids): every face
  of at most two tets, the faces of one tet exactly the surface triangles, no
  tet of non-positive volume, the volume of the cube, each piece named once;
- the conformity report of the .pvtu read back by ParaView (points merged by
  Clean to Grid): valid, and the unit-edge share at least <min unit %>;
- the per-level table: sizes add up, the last interface is empty;
- with 2 ranks, the input held by rank 0 alone gives the same levels;
- MaximumTetsPerPart at 1/2.5 of a core's share of the estimate: level 1 in
  three parts per core, more level-1 pieces than cores and none above the
  bound, a valid conforming union;
- the digest of the per-level figures, written by the first run and compared
  by the second (1 rank x 2 threads against 2 ranks x 1 thread: the same);
- SingleFile: the one .vtu holds the tets of the pieces, each point once,
  and does not replace a user's .vtu of that name without Overwrite;
- an existing output is not replaced without Overwrite, a failed run leaves
  it whole even with Overwrite, and an unwritable output is an error that
  writes nothing.
"""
import builtins
import json
import os
import shutil
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, mesh_file, metric_name, complexity, out_dir, threads, min_unit, digest_file = sys.argv[1:9]
compare = "--compare" in sys.argv
complexity, threads, min_unit = float(complexity), int(threads), float(min_unit)
pa.load_plugin(plugin, globals())
rank, ranks = pa.rank_info()
if rank == 0:
    os.makedirs(out_dir, exist_ok=True)
pvtu = os.path.join(out_dir, "adapted.pvtu")

mesh = pa.distribute(OpenDataFile(mesh_file))
metric = AnalyticMetric(Input=mesh, MetricName=metric_name, Complexity=complexity)
adapt = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=pvtu, Overwrite=1,
                      ThreadsPerRank=threads, MinimumTetsPerPart=2000, SingleFile=1, Verbosity=1)
adapt.UpdatePipeline()
failures = []

# ---- the per-level table ----
levels = servermanager.Fetch(adapt, 0, None, 1)
rows = levels.GetNumberOfRows()
col = {levels.GetColumnName(i): [levels.GetColumn(i).GetValue(r) for r in range(rows)]
       for i in range(levels.GetNumberOfColumns())}
if rank == 0:
    for r in range(rows):
        print("level %d: %.1f %% done, %d parts, %d cores, %d in, %d finished, %d interface, %.2f s,"
              " %.0f elt/s/core" % tuple(col[k][r] for k in (
                  "level", "percent_done", "parts", "cores", "domain_tets", "finished_tets",
                  "interface_tets", "seconds", "elements_per_second_per_core")))
if rows < 2:
    failures.append("%d levels: the loop should need more than one" % rows)
else:
    if col["interface_tets"][-1] != 0:
        failures.append("the last level left an interface")
    if col["parts"][0] != ranks * threads:
        failures.append("level 1 has %d parts, not ranks x threads" % col["parts"][0])
    for r in range(1, rows):
        if col["domain_tets"][r] != col["interface_tets"][r - 1]:
            failures.append("level %d does not start from the previous interface" % (r + 1))

# ---- independent check of the written pieces, on rank 0 ----
if rank == 0:
    import xml.etree.ElementTree as ET
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    sources = [p.get("Source") for p in ET.parse(pvtu).getroot().iter("Piece")]
    if len(sources) != len(set(sources)) or not sources:
        failures.append("the .pvtu names %d pieces, %d distinct" % (len(sources), len(set(sources))))
    tets, triangles, coords = [], [], {}
    volume = 0.0
    inverted = 0
    for source in sources:
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(out_dir, source))
        reader.Update()
        grid = reader.GetOutput()
        ids = vtk_to_numpy(grid.GetPointData().GetArray("GlobalPointIds")).astype(np.int64)
        x = vtk_to_numpy(grid.GetPoints().GetData())
        conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(np.int64)
        offsets = vtk_to_numpy(grid.GetCells().GetOffsetsArray()).astype(np.int64)
        sizes = np.diff(offsets)
        t = conn[np.repeat(sizes == 4, sizes)].reshape(-1, 4)
        s = conn[np.repeat(sizes == 3, sizes)].reshape(-1, 3)
        a, b, c, d = (x[t[:, k]] for k in range(4))
        v = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0
        inverted += int((v <= 0).sum())
        volume += float(v.sum())
        tets.append(ids[t])
        triangles.append(ids[s])
        # A point shared by pieces must have the same coordinates in each.
        for g, p in zip(ids[np.unique(t)], x[np.unique(t)]):
            q = coords.setdefault(int(g), tuple(p))
            if q != tuple(p):
                failures.append("point %d has two positions" % g)
                break
    tets = np.concatenate(tets)
    triangles = np.concatenate(triangles)
    faces = np.sort(np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]],
                                    tets[:, [0, 1, 2]]]), axis=1)
    unique, counts = np.unique(faces, axis=0, return_counts=True)
    boundary = {tuple(f) for f in unique[counts == 1]}
    surface = {tuple(f) for f in np.sort(triangles, axis=1)}
    print("pieces: %d tets, %d faces (%d boundary), %d surface triangles, volume %.12f"
          % (len(tets), len(unique), len(boundary), len(triangles), volume))
    if inverted:
        failures.append("%d tets of non-positive volume" % inverted)
    if counts.max() > 2:
        failures.append("%d faces of more than two tets" % int((counts > 2).sum()))
    if boundary != surface or len(surface) != len(triangles):
        failures.append("boundary faces and surface triangles differ: %d faces, %d triangles, %d common"
                        % (len(boundary), len(triangles), len(boundary & surface)))
    if abs(volume - 1.0) > 1e-9:
        failures.append("volume %.12f, not the unit cube's" % volume)
    if rows and len(tets) != col["inserted_tets"][-1]:
        failures.append("the pieces hold %d tets, the table says %d" % (len(tets), col["inserted_tets"][-1]))

    # SingleFile: adapted.vtu is the union of the pieces, each shared point once.
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(out_dir, "adapted.vtu"))
    reader.Update()
    single = reader.GetOutput()
    if single.GetNumberOfCells() == 0:
        failures.append("SingleFile wrote no adapted.vtu")
    else:
        ids = vtk_to_numpy(single.GetPointData().GetArray("GlobalPointIds")).astype(np.int64)
        conn = vtk_to_numpy(single.GetCells().GetConnectivityArray()).astype(np.int64)
        sizes = np.diff(vtk_to_numpy(single.GetCells().GetOffsetsArray()).astype(np.int64))
        one = ids[conn[np.repeat(sizes == 4, sizes)].reshape(-1, 4)]
        if len(np.unique(ids)) != len(ids) or len(ids) != len(coords):
            failures.append("adapted.vtu has %d points (%d ids), the pieces %d distinct"
                            % (len(ids), len(np.unique(ids)), len(coords)))
        if not np.array_equal(np.unique(np.sort(one, axis=1), axis=0),
                              np.unique(np.sort(tets, axis=1), axis=0)) or len(one) != len(tets):
            failures.append("adapted.vtu does not hold the tets of the pieces")
        print("single file: %d points, %d tets" % (len(ids), len(one)))

# ---- what ParaView reads back ----
merged = CleantoGrid(Input=OpenDataFile(pvtu))
final = AnalyticMetric(Input=merged, MetricName=metric_name, Complexity=complexity)
conformity = MetricConformity(Input=final, Metric=["POINTS", "metric"])
conformity.PrintReport = 0
report, valid = pa.conformity_report(conformity)
fd = pa.conformity_table(conformity).GetFieldData()
share = 100.0 * fd.GetArray("edges_unit").GetValue(0) / fd.GetArray("edges").GetValue(0)
if rank == 0:
    print(report, end="")
    print("unit edges %.2f %%" % share)
if not valid:
    failures.append("the .pvtu read back is not a valid conforming mesh")
if share < min_unit:
    failures.append("%.2f %% unit edges, expected at least %.2f %%" % (share, min_unit))

# ---- the same figures for 1 rank x 2 threads and 2 ranks x 1 thread ----
if rank == 0 and rows:
    digest = {k: col[k] for k in ("parts", "domain_tets", "interface_tets", "finished_tets")}
    if compare:
        with open(digest_file) as f:
            recorded = json.load(f)
        if recorded != digest:
            failures.append("per-level figures differ from the recorded run:\n%s\n%s" % (recorded, digest))
    else:
        with open(digest_file, "w") as f:
            json.dump(digest, f)

# ---- a rank that holds no input cells (the reader puts the mesh on rank 0) ----
if ranks > 1:
    lopsided_pvtu = os.path.join(out_dir, "lopsided.pvtu")
    # As a Medit reader with its .sol gives it: the empty rank has no arrays
    # at all, not even the metric (the filter crashed on such a rank).
    undistributed = ProgrammableFilter(
        Input=AnalyticMetric(Input=OpenDataFile(mesh_file), MetricName=metric_name, Complexity=complexity),
        Script="o = self.GetOutput(); o.ShallowCopy(self.GetInput())\n"
               "if o.GetNumberOfCells() == 0:\n"
               "    o.GetPointData().Initialize()")
    lopsided = ParallelAdapt(Input=undistributed, Metric=["POINTS", "metric"], FileName=lopsided_pvtu,
                             Overwrite=1, ThreadsPerRank=threads, MinimumTetsPerPart=2000)
    lopsided.UpdatePipeline()
    other = servermanager.Fetch(lopsided, 0, None, 1)
    finished = [other.GetColumnByName("finished_tets").GetValue(r) for r in range(other.GetNumberOfRows())]
    if rank == 0:
        print("input on rank 0 only: finished per level %s" % finished)
    if finished != col["finished_tets"]:
        failures.append("with the input on one rank the levels differ: %s against %s"
                        % (finished, col["finished_tets"]))

# ---- MaximumTetsPerPart: level 1 in three parts per core, remeshed one after another ----
cores = ranks * threads
estimate = col["estimated_tets"][0] if rows else 0.0
if rank == 0 and rows and not 0.5 < col["inserted_tets"][-1] / builtins.max(estimate, 1.0) < 2.0:
    failures.append("level 1's estimate, %.0f tets, is far from the %d made" % (estimate, col["inserted_tets"][-1]))
bounded_pvtu = os.path.join(out_dir, "bounded.pvtu")
bounded = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=bounded_pvtu, Overwrite=1,
                        ThreadsPerRank=threads, MinimumTetsPerPart=2000,
                        MaximumTetsPerPart=estimate / (2.5 * cores))
bounded.UpdatePipeline()
table = servermanager.Fetch(bounded, 0, None, 1)
bounded_parts = table.GetColumnByName("parts").GetValue(0) if table.GetNumberOfRows() else 0
if rank == 0:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader as PieceReader
    level1 = [f for f in os.listdir(os.path.join(out_dir, "bounded")) if f.startswith("bounded_1_")]
    sizes = []
    for name in level1:
        piece_reader = PieceReader()
        piece_reader.SetFileName(os.path.join(out_dir, "bounded", name))
        piece_reader.Update()
        piece = piece_reader.GetOutput()
        sizes.append(builtins.sum(1 for i in range(piece.GetNumberOfCells()) if piece.GetCellType(i) == 10))
    bound = estimate / (2.5 * cores)
    print("MaximumTetsPerPart %.0f: level 1 in %d parts, level-1 pieces of %s tets"
          % (bound, bounded_parts, sorted(sizes)))
    # A piece is the finished share of a part, which the bound is for.
    if sizes and builtins.max(sizes) > bound:
        failures.append("with MaximumTetsPerPart %.0f a level-1 piece has %d tets" % (bound, builtins.max(sizes)))
    if bounded_parts != 3 * cores:
        failures.append("with MaximumTetsPerPart level 1 has %d parts, not 3 x %d" % (bounded_parts, cores))
    # A part may be all interface in this small case (no piece of its own).
    if not cores < len(level1) <= 3 * cores:
        failures.append("with MaximumTetsPerPart %d level-1 pieces were written, for %d parts on %d cores"
                        % (len(level1), 3 * cores, cores))
bounded_conformity = MetricConformity(
    Input=AnalyticMetric(Input=CleantoGrid(Input=OpenDataFile(bounded_pvtu)), MetricName=metric_name,
                         Complexity=complexity), Metric=["POINTS", "metric"])
bounded_conformity.PrintReport = 0
bounded_report, bounded_valid = pa.conformity_report(bounded_conformity)
fd = pa.conformity_table(bounded_conformity).GetFieldData()
bounded_share = 100.0 * fd.GetArray("edges_unit").GetValue(0) / fd.GetArray("edges").GetValue(0)
if rank == 0:
    print("MaximumTetsPerPart: unit edges %.2f %%" % bounded_share)
if not bounded_valid:
    failures.append("with MaximumTetsPerPart the .pvtu is not a valid conforming mesh")
if bounded_share < min_unit:
    failures.append("with MaximumTetsPerPart %.2f %% unit edges, expected at least %.2f %%"
                    % (bounded_share, min_unit))

# ---- the paper's thin interface (InterfaceLayers 1): the same level-1 cut hands fewer tets on ----
if ranks == 1:
    thin_pvtu = os.path.join(out_dir, "thin.pvtu")
    thin = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=thin_pvtu, Overwrite=1,
                         ThreadsPerRank=threads, MinimumTetsPerPart=2000, InterfaceLayers=1)
    thin.UpdatePipeline()
    table = servermanager.Fetch(thin, 0, None, 1)
    thin_col = {table.GetColumnName(i): [table.GetColumn(i).GetValue(r) for r in range(table.GetNumberOfRows())]
                for i in range(table.GetNumberOfColumns())}
    print("one interface layer: interface per level %s (the default two: %s)"
          % (thin_col["interface_tets"], col["interface_tets"]))
    if not thin_col["interface_tets"] or thin_col["interface_tets"][0] >= col["interface_tets"][0]:
        failures.append("one interface layer did not shrink level 1's interface: %s against %s"
                        % (thin_col["interface_tets"], col["interface_tets"]))
    elif thin_col["interface_tets"][-1] != 0:
        failures.append("with one interface layer the last level left an interface")
    thin_conformity = MetricConformity(
        Input=AnalyticMetric(Input=CleantoGrid(Input=OpenDataFile(thin_pvtu)), MetricName=metric_name,
                             Complexity=complexity), Metric=["POINTS", "metric"])
    thin_conformity.PrintReport = 0
    thin_report, thin_valid = pa.conformity_report(thin_conformity)
    if not thin_valid:
        failures.append("with one interface layer the .pvtu is not a valid conforming mesh")

# ---- existing and unwritable outputs ----
before = open(pvtu).read() if rank == 0 else None
stamp = os.path.getmtime(pvtu) if rank == 0 else None
again = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=pvtu, Overwrite=0,
                      ThreadsPerRank=threads, MinimumTetsPerPart=2000)
again.UpdatePipeline()
if rank == 0 and (open(pvtu).read() != before or os.path.getmtime(pvtu) != stamp):
    failures.append("an existing .pvtu was replaced without Overwrite")
if servermanager.Fetch(again, 0).GetNumberOfCells() != 0:
    failures.append("a refused run still produced a mesh")
# A run that fails (a metric that is not SPD) leaves the previous output whole, even with Overwrite.
listing = sorted(os.listdir(os.path.join(out_dir, "adapted"))) if rank == 0 else None
broken = Calculator(Input=metric, ResultArrayName="broken", Function="-1")
failing = ParallelAdapt(Input=broken, Metric=["POINTS", "broken"], FileName=pvtu, Overwrite=1)
failing.UpdatePipeline()
if rank == 0 and (open(pvtu).read() != before or sorted(os.listdir(os.path.join(out_dir, "adapted"))) != listing
                  or os.path.exists(os.path.join(out_dir, "adapted.partial"))):
    failures.append("a failed run with Overwrite changed the previous output")
# An input without tets (as an upstream filter that failed hands on) is an
# error, and the previous output stays, even with Overwrite.
nothing = Threshold(Input=metric, Scalars=["POINTS", "metric"], LowerThreshold=1e30, UpperThreshold=1e31)
emptied = ParallelAdapt(Input=nothing, Metric=["POINTS", "metric"], FileName=pvtu, Overwrite=1)
emptied.UpdatePipeline()
if rank == 0 and (open(pvtu).read() != before or sorted(os.listdir(os.path.join(out_dir, "adapted"))) != listing):
    failures.append("an input without tets replaced the previous output")
# A run whose last step fails leaves the previous output whole, its single
# file too: here a directory stands where the new .pvtu's temporary goes, so
# writing it fails after every piece is on disk.
whole_pvtu = os.path.join(out_dir, "whole.pvtu")
ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=whole_pvtu, Overwrite=1, SingleFile=1,
              ThreadsPerRank=threads, MinimumTetsPerPart=2000).UpdatePipeline()


def whole_output():
    """The previous output's files with their sizes and times (rank 0)."""
    if rank != 0:
        return None
    files = [whole_pvtu, os.path.join(out_dir, "whole.vtu")]
    files += [os.path.join(out_dir, "whole", name) for name in sorted(os.listdir(os.path.join(out_dir, "whole")))]
    return [(f, os.path.getsize(f), os.path.getmtime(f)) for f in files]


kept_whole = whole_output()
blocker = os.path.join(out_dir, "whole.partial", "whole.pvtu.part")
if rank == 0:
    os.makedirs(blocker, exist_ok=True)
late = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=whole_pvtu, Overwrite=1, SingleFile=1,
                     ThreadsPerRank=threads, MinimumTetsPerPart=1000)
late.UpdatePipeline()
if rank == 0:
    if whole_output() != kept_whole:
        failures.append("a run whose .pvtu could not be written changed the previous output")
    shutil.rmtree(os.path.dirname(blocker), ignore_errors=True)
if servermanager.Fetch(late, 0).GetNumberOfCells() != 0:
    failures.append("a run whose .pvtu could not be written still produced a mesh")
# A name with XML's special characters: the .pvtu still reads back.
odd_pvtu = os.path.join(out_dir, "R&D <\"x\">.pvtu")
ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=odd_pvtu, Overwrite=1,
              ThreadsPerRank=threads, MinimumTetsPerPart=2000).UpdatePipeline()
odd = OpenDataFile(odd_pvtu)
odd.UpdatePipeline()
if odd.GetDataInformation().GetNumberOfCells() == 0:
    failures.append("the .pvtu of a name with '&', '<' and '\"' does not read back")
# SingleFile does not replace a user's .vtu of the same stem without Overwrite.
mine = os.path.join(out_dir, "mine.vtu")
if rank == 0:
    with open(mine, "w") as f:
        f.write("the user's file")
kept = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=os.path.join(out_dir, "mine.pvtu"),
                     Overwrite=0, SingleFile=1, MinimumTetsPerPart=2000)
kept.UpdatePipeline()
if rank == 0 and (open(mine).read() != "the user's file" or os.path.exists(os.path.join(out_dir, "mine.pvtu"))):
    failures.append("SingleFile replaced an existing .vtu without Overwrite")
bad = "/proc/paraadapt-no-such-dir/adapted.pvtu"
refused = ParallelAdapt(Input=metric, Metric=["POINTS", "metric"], FileName=bad, Overwrite=1)
refused.UpdatePipeline()
if os.path.exists(bad) or servermanager.Fetch(refused, 0).GetNumberOfCells() != 0:
    failures.append("an unwritable output was not refused")

if failures:
    pa.die("\n".join(failures))
print("parallel adapt checked")

"""Cavity Remesh under pvbatch: two adaptations of the UGAWG cube to an
analytic metric, with 1 or 2 ranks (each rank adapts its piece, the faces
between pieces frozen). The union of the pieces must be valid and conforming,
and on one rank the edges must be mostly unit.

    pvbatch TestCavityRemesh.py <plugin> <cube-linear-00.mesh> <metric> <complexity> <min unit %>
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, mesh_file, metric_name, complexity, min_unit = sys.argv[1:6]
complexity = float(complexity)
min_unit = float(min_unit)
pa.load_plugin(plugin, globals())
rank, ranks = pa.rank_info()

# Without point global ids (the reader gives them): on several ranks the
# filter must make ids that agree where pieces meet.
no_ids = ProgrammableFilter(Input=OpenDataFile(mesh_file), OutputDataSetType="vtkUnstructuredGrid",
                            Script="o = self.GetOutput(); o.ShallowCopy(self.GetInput()); "
                                   "o.GetPointData().SetGlobalIds(None)")
mesh = pa.distribute(no_ids)
cells_in = None
for adaptation in (1, 2):
    metric = AnalyticMetric(Input=mesh, MetricName=metric_name, Complexity=complexity)
    remesh = CavityRemesh(Input=metric, Metric=["POINTS", "metric"])
    remesh.UpdatePipeline()
    mesh = remesh
# The report of the adapted mesh, with the analytic metric at its vertices.
final = AnalyticMetric(Input=mesh, MetricName=metric_name, Complexity=complexity)
conformity = MetricConformity(Input=final, Metric=["POINTS", "metric"])
pa.print_report_or_die(conformity, rank, "the adapted mesh")

table = pa.conformity_table(conformity)
fd = table.GetFieldData()
edges = fd.GetArray("edges").GetValue(0)
unit = fd.GetArray("edges_unit").GetValue(0)
tets = fd.GetArray("tets").GetValue(0)
share = 100.0 * unit / edges
print("rank %d: %d tets, %.2f %% unit edges" % (rank, tets, share))
if tets < 1000:
    pa.die("only %d tets after two adaptations: nothing was refined" % tets)
if ranks == 1 and share < min_unit:
    pa.die("%.2f %% of the edges are unit, expected at least %.2f %%" % (share, min_unit))

# Every pass wrote its line, and every rank adapted its own piece.
for r in range(ranks):
    piece = servermanager.Fetch(mesh, r)
    lines = piece.GetFieldData().GetAbstractArray("remesh report")
    if piece.GetNumberOfCells() == 0 or lines is None or lines.GetNumberOfValues() < 2:
        pa.die("rank %d: no remeshed piece or no report" % r)
    if rank == 0:
        print("rank %d piece: %d cells; %s" % (r, piece.GetNumberOfCells(),
                                               lines.GetValue(lines.GetNumberOfValues() - 1)))
# The pieces' point ids: a point that two ranks hold has one id on both, and
# one id names one point (the input had none: the filter makes them).
where = {}
for r in range(ranks):
    piece = servermanager.Fetch(mesh, r)
    ids = piece.GetPointData().GetGlobalIds()
    if ids is None:
        pa.die("rank %d: the remeshed piece has no point global ids" % r)
    for i in range(piece.GetNumberOfPoints()):
        where.setdefault(int(ids.GetValue(i)), set()).add(piece.GetPoint(i))
clashes = [g for g, points in where.items() if len(points) > 1]
if clashes:
    pa.die("%d global ids name different points on different ranks (e.g. %d)" % (len(clashes), clashes[0]))

# Ghost cells in the input are another rank's to remesh: the pieces still
# tile the cube once.
if ranks > 1:
    ghosted = GhostCellsGenerator(Input=AnalyticMetric(Input=pa.distribute(OpenDataFile(mesh_file)),
                                                       MetricName=metric_name, Complexity=complexity))
    once = CavityRemesh(Input=ghosted, Metric=["POINTS", "metric"])
    once.UpdatePipeline()
    volume = 0.0
    for r in range(ranks):
        piece = servermanager.Fetch(once, r)
        if piece.GetCellGhostArray() is not None:
            pa.die("rank %d: the remeshed piece still has ghost cells" % r)
        volume += pa.tets_volume(piece)
    print("remeshed with ghost cells in the input: total volume %.12f" % volume)
    if abs(volume - 1.0) > 1e-9:
        pa.die("with ghost cells in the input the pieces cover a volume of %.6f, not 1" % volume)
print("cavity remesh checked")

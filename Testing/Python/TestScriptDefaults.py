"""The filters' array selections in the paraview.simple idiom, and the README's example.

    pvbatch TestScriptDefaults.py <plugin> <Data dir> <README.md>

A script makes its filters before anything has run, so their array domains
are empty when the defaults are set. Each filter must then select the array
of the conventions (point array `metric`, cell arrays `work` and `partition`)
and run with it, without the array named in the call. Last, the README's
pvbatch example runs as written (with this build's plugin) and must give a
valid report.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, data, readme = sys.argv[1:4]
pa.load_plugin(plugin, globals())
failures = []

mesh = OpenDataFile(os.path.join(data, "cube-linear-00.mesh"))
metric = AnalyticMetric(Input=mesh, MetricName="cube-linear", Complexity=2000)
work = MetricWork(Input=metric)
partition = MeshPartition(Input=work, NumberOfParts=4)
interface = InterfaceExtraction(Input=partition)
conformity = MetricConformity(Input=metric, PrintReport=0)
remesh = CavityRemesh(Input=metric)
adapt = ParallelAdapt(Input=metric)
solved = SolutionMetric(Input=Calculator(Input=mesh, ResultArrayName="solution", Function="coordsX*coordsX"),
                        Complexity=2000)
# Made once its input has run too: the domain then lists the reader's
# GlobalPointIds first, which must not replace the default name.
mesh.UpdatePipeline()
solved_late = SolutionMetric(Input=mesh, Complexity=2000)
expected = [(solved, "Solution", 0, "solution"), (solved_late, "Solution", 0, "solution"),
            (work, "Metric", 0, "metric"), (partition, "Work", 1, "work"),
            (interface, "Partition", 1, "partition"), (conformity, "Metric", 0, "metric"),
            (remesh, "Metric", 0, "metric"), (adapt, "Metric", 0, "metric")]
for proxy, name, association, array in expected:
    prop = proxy.GetProperty(name)
    got = (int(prop.GetElement(3)), prop.GetElement(4))
    label = "%s.%s" % (proxy.GetXMLName(), name)
    print("%-24s %s" % (label, got))
    if got != (association, array):
        failures.append("%s selects %s, not %s" % (label, got, (association, array)))


def fetched(proxy):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


# Each filter runs with the array it selected.
cells = fetched(work).GetCellData()
if not cells.GetArray("work"):
    failures.append("MetricWork made no work array")
split = fetched(partition)
part_work = split.GetFieldData().GetArray("part_work")
work_array = split.GetCellData().GetArray("work")
part_array = split.GetCellData().GetArray("partition")
sums = [0.0] * 4
for c in range(split.GetNumberOfCells()):
    if split.GetCellType(c) == 10:
        sums[int(part_array.GetValue(c))] += work_array.GetValue(c)
reported = [part_work.GetValue(k) for k in range(4)]
print("MeshPartition part work %s, work array summed per part %s" % (reported, sums))
if any(abs(a - b) > 1e-9 * max(1.0, abs(b)) for a, b in zip(reported, sums)):
    failures.append("MeshPartition did not balance the work array (unit work instead?)")
if fetched(interface).GetNumberOfCells() == 0:
    failures.append("InterfaceExtraction gave no cells")
quality = fetched(conformity).GetCellData().GetArray("quality")
if not quality:
    failures.append("MetricConformity gave no quality array")
tets_in = fetched(metric).GetNumberOfCells()
tets_out = fetched(remesh).GetNumberOfCells()
print("CavityRemesh: %d cells in, %d out" % (tets_in, tets_out))
if tets_out <= tets_in:
    failures.append("CavityRemesh did not refine (%d cells in, %d out)" % (tets_in, tets_out))

# The README's pvbatch example, as written apart from the plugin's path.
text = open(readme).read()
blocks = re.findall(r"In a pvbatch script:\s*```python\n(.*?)```", text, re.S)
if len(blocks) != 1:
    failures.append("the README's pvbatch example was not found")
else:
    code = blocks[0]
    code = re.sub(r'LoadPlugin\("[^"]*"', 'LoadPlugin(%r' % plugin, code)
    code = code.replace('"Data/', '"%s/' % data)
    scope = {}
    exec(compile(code, "README.md example", "exec"), scope)
    names = [k for k, v in scope.items() if hasattr(v, "GetXMLName") and v.GetXMLName() == "MetricConformity"]
    if not names:
        failures.append("the README example makes no MetricConformity")
    else:
        report = servermanager.Fetch(scope[names[0]])
        got = report.GetCellData().GetArray("quality") if report else None
        print("README example: %d cells with a quality array: %s"
              % (report.GetNumberOfCells() if report else 0, got is not None))
        if got is None or got.GetNumberOfTuples() == 0:
            failures.append("the README example gave no report (quality array missing)")

# Fall off the end when passing: sys.exit(0) under mpiexec ends rank 0 before the others.
if failures:
    pa.die("; ".join(failures))
print("all checks passed")

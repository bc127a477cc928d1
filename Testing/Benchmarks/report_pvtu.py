"""The conformity report of a .pvtu already written (e.g. by the main job run with
--no-report), read back as the main job reads its output: the pieces' points
merged into one mesh, the analytic metric evaluated at them.

    pvbatch Testing/Benchmarks/report_pvtu.py <ParaAdapt.so> <out.pvtu> <metric> <complexity>

Exits with 1 when the union is not valid.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402

if len(sys.argv) != 5:
    pa.die(__doc__)
plugin, path, metric, complexity = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
pa.load_plugin(plugin, globals())
if not os.path.exists(path):
    pa.die("'%s' does not exist" % path)
report, valid = pa.merged_report(path, metric, complexity)
print(report, end="")
if not valid:
    pa.die("the mesh is not valid (see the validity line above)")

"""ParaAdapt's main job, run with pvbatch (under mpiexec for several ranks).

    mpiexec -n 2 pvbatch scripts/paraadapt_main.py --plugin <ParaAdapt.so> \
        --input Data/pragmatic-cube-linear.meshb --metric cube-linear --output out.pvtu

Reads a mesh (.mesh/.meshb/.vtu/.pvtu), evaluates the analytic metric at its
points (or uses the mesh's own `metric` point array with --metric none), spreads
it over the ranks, optionally adapts it (--adapt N: N rounds of Cavity Remesh,
each rank on its piece), computes its conformity report, writes the result as a
.pvtu and prints the report. The multi-level parallel loop (issue 5) will take
over --adapt; this command line stays.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraadapt_common as pa  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--plugin", required=True, help="path of the ParaAdapt plugin library")
    p.add_argument("--input", required=True, help="input mesh: .mesh, .meshb, .vtu or .pvtu")
    p.add_argument("--metric", default="cube-linear",
                   help="analytic metric (cube-linear, polar-1, polar-2, uniform) or 'none' to use the input's")
    p.add_argument("--complexity", type=float, default=0.0, help="target complexity of the analytic metric")
    p.add_argument("--adapt", type=int, default=0,
                   help="adaptations by Cavity Remesh before the report (each rank adapts its "
                        "piece, the faces between pieces frozen; the multi-level loop is issue 5)")
    p.add_argument("--output", required=True, help="output .pvtu")
    p.add_argument("--overwrite", action="store_true", help="allow replacing an existing output")
    args = p.parse_args()

    if not args.output.endswith(".pvtu"):
        pa.die("output '%s' must end in .pvtu" % args.output)
    if os.path.exists(args.output) and not args.overwrite:
        pa.die("output '%s' exists; pass --overwrite to replace it" % args.output)
    if not os.path.exists(args.input):
        pa.die("input '%s' does not exist" % args.input)
    pa.load_plugin(args.plugin, globals())

    reader = OpenDataFile(args.input)
    if reader is None:
        pa.die("no reader for '%s'" % args.input)
    mesh = pa.distribute(reader)
    if args.metric != "none":
        mesh = AnalyticMetric(Input=mesh, MetricName=args.metric, Complexity=args.complexity)
    for _ in range(args.adapt):
        mesh = CavityRemesh(Input=mesh, Metric=["POINTS", "metric"])
        if args.metric != "none":
            # The benchmark's procedure: the analytic metric at the new vertices.
            mesh = AnalyticMetric(Input=mesh, MetricName=args.metric, Complexity=args.complexity)
    conformity = MetricConformity(Input=mesh, Metric=["POINTS", "metric"])
    conformity.PrintReport = 0
    report, valid = pa.conformity_report(conformity)
    pa.write_pvtu(OutputPort(conformity, 0), args.output)
    rank, ranks = pa.rank_info()
    if rank == 0:
        print("wrote %s (%d pieces)" % (args.output, ranks))
        print(report, end="")
    if not valid:
        pa.die("the mesh is not valid (see the validity line above)")


if __name__ == "__main__":
    main()

"""ParaAdapt's main job: a parallel adaptation, run with pvbatch (under mpiexec for several ranks).

    mpiexec -n 2 pvbatch scripts/paraadapt_main.py --plugin <ParaAdapt.so> \
        --input Data/pragmatic-cube-linear.meshb --metric cube-linear --complexity 30000 \
        --output out.pvtu

Reads a mesh (.mesh/.meshb/.vtu/.pvtu), evaluates the analytic metric at its
points (or uses the mesh's own `metric` point array with --metric none, or
derives the metric of a solution point array with --solution: the multiscale
Lp metric of its Hessian at --complexity),
spreads it over the ranks and runs Parallel Adapt: level 1 remeshes
ranks x threads parts at once, the next levels the shrinking interfaces,
every finished part streamed to a .vtu piece of the output .pvtu, which is
written last. Prints the per-level table as it goes (the paper's Tables 3-8),
then the conformity report of the .pvtu read back (skip it with --no-report
for outputs too large for one rank's memory). --levels 0 skips the
adaptation: the input and its report are written as they are.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraadapt_common as pa  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403


def huge_pages_hint():
    """A line for users whose kernel gives huge pages only on request and whose
    glibc was not asked for them: the filters' big arrays then fault in 4 KB at a
    time (README, "Huge pages"). None when nothing is to be gained."""
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            if "[madvise]" not in f.read():
                return None
    except OSError:
        return None
    if "glibc.malloc.hugetlb" in os.environ.get("GLIBC_TUNABLES", ""):
        return None
    return ("note: export GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (and mpiexec -x GLIBC_TUNABLES) "
            "for about 2x faster partitioning on this kernel (README, \"Huge pages\")")


def print_levels(adapt):
    table = servermanager.Fetch(adapt, 0, None, 1)
    names = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
    col = {n: table.GetColumnByName(n) for n in names}
    print("%5s %7s %10s %12s %6s %9s %6s %9s %11s" % (
        "level", "% done", "interface", "inserted", "parts", "seconds", "cores", "elt/s", "elt/s/core"))
    for r in range(table.GetNumberOfRows()):
        v = {n: col[n].GetValue(r) for n in names}
        print("%5d %6.1f%% %10d %12d %6d %9.2f %6d %9.0f %11.0f" % (
            v["level"], v["percent_done"], v["interface_tets"], v["inserted_tets"], v["parts"],
            v["seconds"], v["cores"], v["elements_per_second"], v["elements_per_second_per_core"]))
    return table.GetNumberOfRows()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--plugin", required=True, help="path of the ParaAdapt plugin library")
    p.add_argument("--input", required=True, help="input mesh: .mesh, .meshb, .vtu or .pvtu")
    p.add_argument("--metric", default=None,
                   help="analytic metric (cube-linear, polar-1, polar-2, uniform) or 'none' to use the "
                        "input's (default cube-linear)")
    p.add_argument("--solution", default=None,
                   help="a point array of the input: adapt to the metric of its Hessian (Solution Metric) "
                        "at --complexity, instead of --metric; several, comma-separated (u,v): a metric "
                        "that serves each, relative to its range")
    p.add_argument("--norm", type=float, default=2.0, help="with --solution: p of the Lp norm (>= 1)")
    p.add_argument("--complexity", type=float, default=0.0,
                   help="target complexity of the analytic metric, or of the solution's")
    p.add_argument("--output", required=True, help="output .pvtu (its pieces go to the directory of its stem)")
    p.add_argument("--overwrite", action="store_true", help="allow replacing an existing output")
    p.add_argument("--levels", type=int, default=8,
                   help="most levels of the parallel loop (the last is one part); 0: no adaptation")
    p.add_argument("--threads", type=int, default=1, help="parts remeshed at once per rank, in threads")
    p.add_argument("--min-tets-per-part", type=float, default=100000,
                   help="fewest output tets per part from level 2 on (the paper: 100000)")
    p.add_argument("--max-tets-per-part", type=float, default=0,
                   help="most output tets per part at level 1, for a memory bound: each core then "
                        "remeshes several parts one after another (0: one part per core)")
    p.add_argument("--no-cavity-correction", action="store_true",
                   help="interfaces of the vertex balls only, without the cavities of section 3.4")
    p.add_argument("--interface-layers", type=int, default=2, choices=range(1, 5),
                   help="layers of tets in each next interface (1: the paper's; the default 2 "
                        "gives the next level more room beside the frozen faces, for more work)")
    p.add_argument("--hmin", type=float, default=0.0)
    p.add_argument("--hmax", type=float, default=0.0)
    p.add_argument("--gradation", type=float, default=0.0, help="as Mmg's -hgrad (0 = none)")
    p.add_argument("--single-file", action="store_true",
                   help="also gather the pieces into one .vtu of the output's stem (rank 0 holds the whole mesh)")
    p.add_argument("--no-report", action="store_true", help="skip reading the output back for its report")
    args = p.parse_args()
    if args.solution is not None:
        if args.metric is not None:
            pa.die("give --metric or --solution, not both")
        if not args.complexity > 0:
            pa.die("--solution needs a --complexity > 0")
        if not args.norm >= 1:
            pa.die("--norm must be at least 1 (got %g)" % args.norm)
        args.metric = "none"  # the report is in the metric the mesh was adapted to
    elif args.metric is None:
        args.metric = "cube-linear"

    if not args.output.endswith(".pvtu"):
        pa.die("output '%s' must end in .pvtu" % args.output)
    if os.path.exists(args.output) and not args.overwrite:
        pa.die("output '%s' exists; pass --overwrite to replace it" % args.output)
    pieces_dir = os.path.splitext(args.output)[0]
    if os.path.exists(pieces_dir) and not args.overwrite:
        pa.die("'%s' exists (the output's pieces go there); pass --overwrite to replace them" % pieces_dir)
    if not os.path.exists(args.input):
        pa.die("input '%s' does not exist" % args.input)
    pa.load_plugin(args.plugin, globals())
    rank, ranks = pa.rank_info()
    hint = huge_pages_hint()
    if rank == 0 and hint:
        print(hint)

    reader = OpenDataFile(args.input)
    if reader is None:
        pa.die("no reader for '%s'" % args.input)
    if args.input.endswith(".pvtu"):
        # The pieces of a .pvtu (an adaptation's output) repeat their seam
        # points: merged, as the report of an adaptation reads its output;
        # unmerged, every seam face would count as an uncovered boundary face
        # in a report, and stay an internal crack in a re-adaptation. The
        # reader spreads the pieces over the ranks.
        mesh = CleantoGrid(Input=reader)
    else:
        mesh = pa.distribute(reader)
    if args.solution is not None:
        fields = [f for f in args.solution.split(",") if f]
        mesh = SolutionMetric(Input=mesh, Solution=["POINTS", fields[0] if fields else ""],
                              MoreSolutions=fields[1:], Complexity=args.complexity,
                              Norm=args.norm, Hmin=args.hmin, Hmax=args.hmax)
    elif args.metric != "none":
        mesh = AnalyticMetric(Input=mesh, MetricName=args.metric, Complexity=args.complexity)

    # A metric stage that failed (its error is printed above) hands on no
    # cells: stop before anything is written.
    mesh.UpdatePipeline()
    info = mesh.GetDataInformation()
    if info.GetNumberOfCells() == 0 or "metric" not in mesh.PointData.keys():
        pa.die("no mesh with a metric to adapt (see the error above); nothing was written")

    if args.levels == 0:
        conformity = MetricConformity(Input=mesh, Metric=["POINTS", "metric"])
        conformity.PrintReport = 0
        report, valid = pa.conformity_report(conformity)
        print(report, end="")
        if not valid:
            pa.die("the mesh is not valid (see the validity line above); nothing was written")
        error = pa.replace_pvtu(OutputPort(conformity, 0), args.output)
        if error:
            pa.die(error + "; the previous output, if any, is as it was")
        print("wrote %s (%d pieces)" % (args.output, ranks))
        return

    adapt = ParallelAdapt(Input=mesh, Metric=["POINTS", "metric"], FileName=args.output,
                          Overwrite=int(args.overwrite), ThreadsPerRank=args.threads,
                          MinimumTetsPerPart=args.min_tets_per_part,
                          MaximumTetsPerPart=args.max_tets_per_part, MaximumNumberOfLevels=args.levels,
                          CavityCorrection=int(not args.no_cavity_correction),
                          InterfaceLayers=args.interface_layers, Hmin=args.hmin,
                          Hmax=args.hmax, Gradation=args.gradation, OutputMesh=0,
                          SingleFile=int(args.single_file), Verbosity=1)
    adapt.UpdatePipeline()
    rows = print_levels(adapt) if rank == 0 else 1
    if not os.path.exists(args.output) or rows == 0:
        pa.die("the parallel adaptation failed (see the error above); nothing was written")
    if rank == 0:
        print("wrote %s" % args.output)
    if args.no_report:
        return
    report, valid = pa.merged_report(args.output, args.metric, args.complexity)
    if rank == 0:
        print(report, end="")
    if not valid:
        pa.die("the adapted mesh is not valid (see the validity line above)")


if __name__ == "__main__":
    main()

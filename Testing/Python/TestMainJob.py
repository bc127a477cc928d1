"""Runs the README's main job and checks what it wrote.

    pvbatch TestMainJob.py <plugin> <input mesh> <output dir>

With --levels 0: a .pvtu that ParaView reads back with the cell count and the
report of the input, and the Medit round trip. Then the parallel adaptation:
a .pvtu whose pieces ParaView reads back as one valid conforming mesh, and
that --levels 0 reports valid too.
"""
import os
import shutil
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
import paraadapt_common as pa  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

plugin, mesh_file, out_dir = sys.argv[1:4]
pa.load_plugin(plugin, globals())
if os.path.isdir(out_dir):
    shutil.rmtree(out_dir)
os.makedirs(out_dir)
output = os.path.join(out_dir, "main.pvtu")

# The job, in this process (same ranks as the test).
sys.argv = ["paraadapt_main.py", "--plugin", plugin, "--input", mesh_file, "--metric", "cube-linear",
            "--output", output, "--levels", "0"]
import paraadapt_main  # noqa: E402
paraadapt_main.main()

_, ranks = pa.rank_info()
pieces = sorted(f for f in os.listdir(os.path.join(out_dir, "main")) if f.endswith(".vtu"))
if len(pieces) != ranks:
    pa.die("expected %d pieces, found %s" % (ranks, pieces))

original = OpenDataFile(mesh_file)
original.UpdatePipeline()
expected_cells = original.GetDataInformation().GetNumberOfCells()
back = OpenDataFile(output)
back.UpdatePipeline()
cells = back.GetDataInformation().GetNumberOfCells()
print("read back %d cells (input %d)" % (cells, expected_cells))
if cells != expected_cells:
    pa.die("read back %d cells, the input has %d" % (cells, expected_cells))
for name in ("metric", "quality", "volume", "ref"):
    if name not in back.PointData.keys() + back.CellData.keys():
        pa.die("array '%s' missing from the written .pvtu" % name)

# The Medit writer, chosen by SaveData from the extension, and back with its
# metric. Serial only for now: under MPI ParaView offers no writer for .meshb
# (see Documentation/IO.md).
medit = os.path.join(out_dir, "main.meshb")
if ranks == 1:
    SaveData(medit, proxy=back)
    again = OpenDataFile(medit)
    again.UpdatePipeline()
    if again.GetDataInformation().GetNumberOfCells() != expected_cells:
        pa.die("the .meshb written by SaveData has %d cells, expected %d"
               % (again.GetDataInformation().GetNumberOfCells(), expected_cells))
    if "metric" not in again.PointData.keys() or not os.path.exists(os.path.join(out_dir, "main.solb")):
        pa.die("the metric did not travel through main.solb")
    print("Medit round trip through SaveData/OpenDataFile: %d cells" % expected_cells)

# The parallel adaptation, as the README runs it (smaller parts for this small case).
adapted = os.path.join(out_dir, "adapted.pvtu")
sys.argv = ["paraadapt_main.py", "--plugin", plugin, "--input", mesh_file, "--metric", "cube-linear",
            "--complexity", "4000", "--output", adapted, "--min-tets-per-part", "2000"]
paraadapt_main.main()
merged = CleantoGrid(Input=OpenDataFile(adapted))
merged.UpdatePipeline()
tets = merged.GetDataInformation().GetNumberOfCells()
conformity = MetricConformity(Input=AnalyticMetric(Input=merged, MetricName="cube-linear", Complexity=4000),
                              Metric=["POINTS", "metric"])
conformity.PrintReport = 0
report, valid = pa.conformity_report(conformity)
print("adapted: %d cells read back" % tets)
if not valid:
    pa.die("the adapted .pvtu is not a valid conforming mesh")
if tets < 10000:
    pa.die("the adapted mesh has only %d cells: nothing was refined" % tets)

# An output of several pieces (two parts per rank) as the input of a report
# (--levels 0): one valid mesh, not pieces with uncovered seams.
pieced = os.path.join(out_dir, "pieced.pvtu")
sys.argv = ["paraadapt_main.py", "--plugin", plugin, "--input", mesh_file, "--metric", "cube-linear",
            "--complexity", "4000", "--output", pieced, "--min-tets-per-part", "2000", "--threads", "2",
            "--no-report"]
paraadapt_main.main()
written = [f for f in os.listdir(os.path.join(out_dir, "pieced")) if f.endswith(".vtu")]
if len(written) < 2:
    pa.die("expected an output of several pieces, found %s" % written)
reported = os.path.join(out_dir, "reported.pvtu")
sys.argv = ["paraadapt_main.py", "--plugin", plugin, "--input", pieced, "--metric", "cube-linear",
            "--complexity", "4000", "--output", reported, "--levels", "0"]
paraadapt_main.main()
print("an output of %d pieces reported valid with --levels 0" % len(written))
# And re-adapted: its seam points merged first, or they stayed internal cracks
# (the job reads its output back and dies unless it is valid).
sys.argv = ["paraadapt_main.py", "--plugin", plugin, "--input", pieced, "--metric", "cube-linear",
            "--complexity", "4000", "--output", os.path.join(out_dir, "readapted.pvtu"),
            "--min-tets-per-part", "2000"]
paraadapt_main.main()
print("an output of %d pieces re-adapted into a valid mesh" % len(written))

# From a solution instead of a metric: --solution names a point array of the input.
# The Pragmatic mesh (49 k tets) beside the test mesh: the Hessian of each rank's
# piece of a 162-tet cube would be fitted from a handful of points.
with_solution = os.path.join(out_dir, "solution.vtu")
writer = XMLUnstructuredGridWriter(
    Input=Calculator(Input=OpenDataFile(os.path.join(os.path.dirname(mesh_file), "pragmatic-cube-linear.meshb")),
                     ResultArrayName="u", Function="tanh(20*(coordsX-0.5))"),
    FileName=with_solution, DataMode="Binary", CompressorType="ZLib")
writer.UpdatePipeline()
adapted = os.path.join(out_dir, "solution.pvtu")
sys.argv = ["paraadapt_main.py", "--plugin", plugin, "--input", with_solution, "--solution", "u",
            "--complexity", "3000", "--output", adapted, "--min-tets-per-part", "2000"]
paraadapt_main.main()  # dies unless the output reads back valid
solved = OpenDataFile(adapted)
solved.UpdatePipeline()
solved_cells = solved.GetDataInformation().GetNumberOfCells()
print("adapted to the solution's metric: %d cells" % solved_cells)
# A unit mesh has about 6 to 10 tets per unit of complexity (and a few surface triangles).
if not 3 * 3000 <= solved_cells <= 15 * 3000:
    pa.die("the solution's metric at complexity 3000 gave %d cells" % solved_cells)


def refused(arguments, what):
    """The job with these arguments must stop with an error."""
    sys.argv = ["paraadapt_main.py", "--plugin", plugin] + arguments
    try:
        paraadapt_main.main()
    except SystemExit as e:
        if e.code not in (0, None):
            return
    pa.die("%s was accepted" % what)


refused(["--input", with_solution, "--solution", "u", "--metric", "cube-linear", "--complexity", "3000",
         "--output", adapted + "x.pvtu"], "--metric with --solution")
# Several fields: each must be a point array of the input.
refused(["--input", with_solution, "--solution", "u,nope", "--complexity", "3000",
         "--output", adapted + "y.pvtu"], "a second --solution field the input lacks")
if os.path.exists(adapted + "y.pvtu"):
    pa.die("a refused second --solution field left an output")
# The same file must not be overwritten without --overwrite.
refused(["--input", mesh_file, "--output", output], "an existing output without --overwrite")
# Without --overwrite a directory of the output's stem (where its pieces go)
# is refused too, and the user's file in it stays.
lonely_dir = os.path.join(out_dir, "lonely")
os.makedirs(lonely_dir)
with open(os.path.join(lonely_dir, "lonely_0.vtu"), "w") as f:
    f.write("the user's file")
refused(["--input", mesh_file, "--output", lonely_dir + ".pvtu", "--levels", "0"],
        "an existing pieces directory without --overwrite")
if open(os.path.join(lonely_dir, "lonely_0.vtu")).read() != "the user's file":
    pa.die("a refused run changed a file in the output's pieces directory")
# An output that cannot be written (its directory is a plain file) is an error.
with open(os.path.join(out_dir, "afile"), "w") as f:
    f.write("a plain file")
refused(["--input", mesh_file, "--output", os.path.join(out_dir, "afile", "x.pvtu"), "--levels", "0"],
        "an output under a plain file")
# An invalid mesh (its first tet inverted) is reported and not written.
inverted = os.path.join(out_dir, "inverted.mesh")
lines = open(mesh_file).read().split("\n")
at = next(i for i, line in enumerate(lines) if line.strip() == "Tetrahedra") + 2
first = lines[at].split()
first[0], first[1] = first[1], first[0]
lines[at] = " ".join(first)
open(inverted, "w").write("\n".join(lines))
refused(["--input", inverted, "--output", os.path.join(out_dir, "inverted.pvtu"), "--levels", "0"],
        "an inverted mesh")
if os.path.exists(os.path.join(out_dir, "inverted.pvtu")) or os.path.exists(os.path.join(out_dir, "inverted")):
    pa.die("an invalid mesh was written")
# --overwrite replaces the pieces and the .pvtu, and leaves other files of
# the pieces' directory alone.
notes = os.path.join(out_dir, "main", "notes.txt")
with open(notes, "w") as f:
    f.write("the user's notes")
sys.argv = ["paraadapt_main.py", "--plugin", plugin, "--input", mesh_file, "--metric", "cube-linear",
            "--output", output, "--levels", "0", "--overwrite"]
paraadapt_main.main()
again = OpenDataFile(output)
again.UpdatePipeline()
if again.GetDataInformation().GetNumberOfCells() != expected_cells or not os.path.exists(notes):
    pa.die("--overwrite did not replace the output cleanly (cells %d, notes kept: %s)"
           % (again.GetDataInformation().GetNumberOfCells(), os.path.exists(notes)))
if [f for f in os.listdir(out_dir) if f.endswith(".partial")]:
    pa.die("a scratch directory was left behind: %s" % os.listdir(out_dir))
print("main job output checked")

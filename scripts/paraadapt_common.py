"""Helpers shared by ParaAdapt's pvbatch scripts and tests (run under pvbatch/pvpython)."""
import os
import re
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403


_loaded = {}


def load_plugin(path, ns):
    """Loads the ParaAdapt plugin and adds its proxies to the namespace `ns`.

    With pvbatch the session is built in: loading it here loads it on every rank.
    Connected to a remote pvserver, it is loaded on the server too.
    """
    if not path or not os.path.exists(path):
        raise SystemExit("ParaAdapt plugin not found at '%s'" % path)
    if _loaded.get(path):
        # Loading twice is an error in ParaView: only publish the proxies again.
        from paraview import simple
        simple._add_functions(ns)
        return
    _loaded[path] = True
    LoadPlugin(path, remote=False, ns=ns)
    if servermanager.ActiveConnection and servermanager.ActiveConnection.IsRemote():
        LoadPlugin(path, remote=True, ns=ns)
    from paraview import simple
    simple._add_functions(globals())  # for the helpers below


def rank_info():
    pm = servermanager.vtkProcessModule.GetProcessModule()
    return pm.GetPartitionId(), pm.GetNumberOfLocalPartitions()


def distribute(source):
    """Spreads a mesh read on rank 0 over all ranks (no-op on one rank)."""
    _, ranks = rank_info()
    if ranks < 2:
        return source
    from paraview.simple import RedistributeDataSet
    r = RedistributeDataSet(Input=source)
    r.BoundaryMode = "Assign to one region"
    return r


def points_per_rank(source):
    """Number of points each rank holds (shared points counted on each)."""
    source.UpdatePipeline()
    _, ranks = rank_info()
    return [servermanager.Fetch(source, rank).GetNumberOfPoints() for rank in range(ranks)]


def conformity_table(proxy):
    """The histogram table of a MetricConformity proxy, fetched from rank 0
    (the report is the same on every rank)."""
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy, 0, None, 1)


def conformity_report(proxy):
    """(report text, mesh is valid) of a MetricConformity proxy."""
    fd = conformity_table(proxy).GetFieldData()
    text = fd.GetAbstractArray("report").GetValue(0)
    valid = all(fd.GetArray(name).GetValue(0) == 0 for name in (
        "non_positive_tets", "over_shared_faces", "uncovered_faces", "overlapping_faces",
        "orphan_triangles"))
    return text, valid


def print_report_or_die(conformity, rank, what, always=True):
    """Prints the report of a MetricConformity proxy on rank 0 (only when the
    mesh is not valid, if not `always`) and ends the test if `what` (the mesh
    it measures) is not valid."""
    conformity.PrintReport = 0
    report, valid = conformity_report(conformity)
    if rank == 0 and (always or not valid):
        print(report, end="")
    if not valid:
        die("%s is not valid (see the validity line)" % what)


def merged_report(path, metric, complexity):
    """(report text, mesh is valid) of a .pvtu as ParaView shows it: one mesh,
    the pieces' seam points merged; measured in the analytic metric `metric`
    scaled to `complexity`, or in the mesh's own `metric` array (metric "none").
    Needs load_plugin first."""
    source = CleantoGrid(Input=OpenDataFile(path))
    if metric != "none":
        source = AnalyticMetric(Input=source, MetricName=metric, Complexity=complexity)
    conformity = MetricConformity(Input=source, Metric=["POINTS", "metric"])
    conformity.PrintReport = 0
    return conformity_report(conformity)


def write_pvtu(source, filename):
    """Writes a .pvtu with inline binary, zlib-compressed pieces.

    Inline binary, not the default appended mode: Debian 12's expat makes this
    ParaView unable to read back large appended files (see Documentation/IO.md).
    """
    from paraview.simple import XMLPUnstructuredGridWriter
    w = XMLPUnstructuredGridWriter(Input=source, FileName=filename)
    w.DataMode = "Binary"
    w.CompressorType = "ZLib"
    w.UpdatePipeline()
    return w


def replace_pvtu(source, filename):
    """Writes `source` as the .pvtu `filename` (its pieces in the directory of
    its stem) without losing what was there if anything fails: it is written
    whole in a scratch directory beside the target, checked (the .pvtu parses
    and names pieces that are all there), and only then moved into place, the
    pieces first and the .pvtu last. In the pieces' directory only files named
    as its pieces (<stem>_<n>.vtu) are replaced or removed; others stay.
    Returns an error message, or None."""
    directory = os.path.dirname(os.path.abspath(filename))
    stem = os.path.splitext(os.path.basename(filename))[0]
    try:
        scratch = tempfile.mkdtemp(prefix="." + stem + ".", suffix=".partial", dir=directory)
    except OSError as e:
        return "cannot write in %s: %s" % (directory, e.strerror)
    try:
        staged = os.path.join(scratch, stem + ".pvtu")
        write_pvtu(source, staged)
        try:
            sources = [p.get("Source") for p in ElementTree.parse(staged).getroot().iter("Piece")]
        except (OSError, ElementTree.ParseError):
            return "cannot write %s (no readable .pvtu came out of the writer)" % filename
        missing = [s for s in sources if not os.path.isfile(os.path.join(scratch, s))]
        if not sources or missing:
            return "cannot write %s (piece %s missing)" % (filename, (missing or ["list"])[0])
        piece_dir = os.path.join(directory, stem)
        os.makedirs(piece_dir, exist_ok=True)
        ours = re.compile(re.escape(stem) + r"_[0-9]+\.vtu$")
        names = [os.path.basename(s) for s in sources]
        for name in names:
            os.replace(os.path.join(scratch, stem, name), os.path.join(piece_dir, name))
        os.replace(staged, filename)
        for name in os.listdir(piece_dir):
            if ours.match(name) and name not in names:
                os.remove(os.path.join(piece_dir, name))
        return None
    except OSError as e:
        return "cannot write %s: %s" % (filename, e)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def part_face_pairs(pieces, array="partition"):
    """Each tet face that tets of two different parts share, as (the sorted
    global point ids of the face, one part, the other), from the cells of the
    pieces (matched across pieces by the global ids)."""
    open_faces = {}
    for piece in pieces:
        gids = piece.GetPointData().GetGlobalIds()
        part = piece.GetCellData().GetArray(array)
        for c in range(piece.GetNumberOfCells()):
            if piece.GetCellType(c) != 10:  # VTK_TETRA
                continue
            ids = piece.GetCell(c).GetPointIds()
            v = [int(gids.GetValue(ids.GetId(k))) for k in range(4)]
            p = int(part.GetValue(c))
            for f in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
                key = tuple(sorted(v[k] for k in f))
                q = open_faces.pop(key, None)
                if q is None:
                    open_faces[key] = p
                elif q != p:
                    yield key, p, q


def faces_between_parts(pieces, parts):
    """Per part, its tet faces shared with a tet of another part, counted from
    the cells of the pieces and their global point ids (to check the
    `interface_faces` MeshPartition counts its own way)."""
    count = [0] * parts
    for _, p, q in part_face_pairs(pieces):
        count[p] += 1
        count[q] += 1
    return count


def tet_volumes(piece):
    """(cell id, signed volume) of each tet (VTK_TETRA cell) of one piece."""
    for c in range(piece.GetNumberOfCells()):
        if piece.GetCellType(c) != 10:
            continue
        points = piece.GetCell(c).GetPoints()
        p = [points.GetPoint(k) for k in range(4)]
        a = [p[1][k] - p[0][k] for k in range(3)]
        b = [p[2][k] - p[0][k] for k in range(3)]
        d = [p[3][k] - p[0][k] for k in range(3)]
        yield c, (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
                  + a[2] * (b[0] * d[1] - b[1] * d[0])) / 6.0


def tets_volume(piece):
    """The summed signed volume of the tets (VTK_TETRA cells) of one piece."""
    return sum(v for _, v in tet_volumes(piece))


def die(message):
    sys.stderr.write("error: %s\n" % message)
    sys.exit(1)

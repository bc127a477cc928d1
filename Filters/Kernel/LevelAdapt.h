// The seed paper's coarse-grained loop on one process (§1, §3.4): partition,
// remesh every part with its cut frozen, write what is finished, and carry
// the elements around the cuts over to the next level, until nothing is left.
// The steps are public so that the MPI filter can run them rank by rank.
#ifndef paraadapt_LevelAdapt_h
#define paraadapt_LevelAdapt_h

#include "Interface.h"
#include "Partition.h"
#include "Remesher.h"
#include "TetMesh.h"
#include "Work.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace paraadapt
{
struct LevelAdaptOptions
{
  RemeshOptions remesh;
  int parts = 1;   // parts of level 1 (the paper: one per core)
  int threads = 1; // parts remeshed at once
  /// Fewest output tets (estimated by the metric density) a part of level 2
  /// or more must get; the number of parts shrinks to honour it (the paper's
  /// 100 000 tets to insert per core). Level 1 takes `parts` as given.
  double minTetsPerPart = 100000.0;
  int maxLevels = 8; // the last level is remeshed as one part
  WorkMode workMode = WorkMode::Anisotropic;
  /// How levels 2 and more (the interfaces) are cut; level 1 is cut by
  /// Hilbert order. The paper's BFSRestart carried 4-7 % more tets to
  /// level 3 of a 1 M-tet loop in 16 parts (Documentation/Benchmarks.md).
  PartitionMethod interfaceMethod = PartitionMethod::BFSRestartHilbert;
  bool cavityCorrection = true; // enlarge interfaces by the cavities of §3.4
  /// Layers of tets in each next interface: 1 is the paper's (the balls of
  /// the cut's vertices, with the correction), each more adds the tets
  /// sharing a point with it. One layer leaves the next level thin regions
  /// between frozen faces: 1 M-tet loops had 0.5-1.0 point fewer unit edges
  /// than the serial remesher and a worst tet half as good; with 2 they match
  /// it, for 8-20 % more time (Documentation/Benchmarks.md).
  int interfaceLayers = 2;
  /// New point ids start here (above every input id); see NewPointIdBase.
  GlobalId firstNewId = 0;
};

/// The figures of one level (the columns of the paper's Tables 3 to 8).
struct LevelStats
{
  int level = 0;
  int parts = 0;
  int cores = 0;                   // parts remeshed at once (threads x ranks)
  std::int64_t domainTets = 0;     // tets of the level's domain, before remeshing
  std::int64_t interfaceTets = 0;  // tets carried to the next level
  std::int64_t finishedTets = 0;   // tets finished (written) by this level
  std::int64_t totalFinished = 0;  // tets finished so far
  double estimatedTets = 0.0;      // 6 sqrt(2) x metric density: the domain's tets once adapted
  double seconds = 0.0;            // wall time of the level
  double partitionSeconds = 0.0;   // of which partitioning and extraction
  double slowestPartSeconds = 0.0; // the longest remesh + split of one part
  std::vector<double> partSeconds; // per part (this process's), remesh + split
  std::vector<double> partWork;    // per part, the work it was balanced by
  std::vector<std::int64_t> partTetsIn, partTetsOut; // per part, the remesher's
  std::vector<int> partPasses;                       // per part, the remesher's passes
};

/// What AdaptPart made of one part.
struct PartOutcome
{
  TetMesh finished;  // tets no cut touches, with ConstrainedFaceRef on the interface
  TetMesh interface; // tets for the next level (empty when the part had no cut)
  RemeshResult remesh;
  std::int64_t finishedTets = 0; // kept once `finished` is handed over
  double seconds = 0.0;
};

/**
 * Every part of `mesh` as a closed mesh (ExtractTets): faces between two
 * parts carry a `cutRef` triangle on both sides, point global ids are kept
 * (a mesh without ids gets its local ids). A surface triangle lying on a cut
 * goes to one side only (see DropMirroredTriangles). Needs adjacency.
 * One pass over the mesh, then each part's own size (ExtractTetParts).
 */
std::vector<TetMesh> ExtractParts(
  const TetMesh& mesh, const std::vector<int>& part, int parts, int cutRef = CutFaceRef);

/// Removes the non-negative triangles that lie on a face carrying a negative
/// (constrained) triangle of the opposite orientation: such a surface triangle
/// faces out of the tet on the other side of the cut, whose piece keeps it, so
/// that the union of the pieces holds every surface triangle once.
void DropMirroredTriangles(TetMesh& mesh);

/**
 * Per tet slot of a remeshed part, 1 for the tets of the next level's
 * interface: those with a vertex on a CutFaceRef triangle (§3.4, the balls of
 * the cut's vertices), enlarged when `cavityCorrection` is on by what the next
 * level will need around the edges of those tets: both end balls of an edge
 * shorter than options.collapseLength (a collapse), the Delaunay cavity of
 * the metric midpoint of an edge longer than options.splitLength (an
 * insertion; its end balls when the cavity cannot be built). Each of the
 * `layers` beyond the first then adds the tets sharing a point with those
 * kept. Needs adjacency and the metric. O(capacity) flags per layer plus the
 * interface's edges.
 */
std::vector<char> NextInterfaceTets(
  const TetMesh& part, const RemeshOptions& options, bool cavityCorrection, int layers = 1);

/// Renumbers points along the Hilbert curve (ties by coordinates), then tets
/// and triangles by their sorted vertices: the order then depends on the
/// mesh, not on how it was put together (which rank sent it, in which order),
/// so that a part is remeshed the same for any number of ranks and threads.
/// Compacts; builds the adjacency. O(n log n).
void CanonicalOrder(TetMesh& mesh);

/// The id of the first new point of `part` at `level`: new ids are
/// firstNewId + ((level - 1) 2^16 + part) 2^32 + k, unique whatever thread or
/// rank remeshes the part, and the same for any number of them.
/// Levels < 128, parts < 2^16, fewer than 2^32 new points per part.
GlobalId NewPointIdBase(GlobalId firstNewId, int level, int part);

/// Parts of one level, at most (NewPointIdBase gives each its block of ids).
constexpr int MaxPartsPerLevel = 1 << 16;

/**
 * Remeshes `part` in CanonicalOrder (its negative-ref triangles frozen),
 * numbers its new points from NewPointIdBase(level, partIndex), and splits it
 * into its finished tets and the next interface (NextInterfaceTets); `part` is
 * released. A part without cut faces is finished whole. Returns false with
 * `error` when the remesher refused the part (it is then left as it was, in
 * `finished`).
 */
bool AdaptPart(TetMesh& part, const LevelAdaptOptions& options, int level, int partIndex,
  PartOutcome& outcome, std::string& error);

/**
 * One mesh from pieces that share points by global id (every piece must have
 * them). Tets are appended in piece order; a point takes the coordinates and
 * metric of its first piece. Triangles: one per face and orientation;
 * negative-ref triangles on faces that became interior are dropped, so cuts
 * between merged pieces vanish while faces against finished pieces stay
 * constrained. With `droppedRef` negative, only the triangles of that ref are
 * dropped from faces that became interior; other constrained triangles stay
 * wherever they are. The pieces are
 * released as they are read. Adjacency is built.
 */
TetMesh MergeByGlobalId(std::vector<TetMesh>& pieces, int droppedRef = 0);

/// The number of parts of a level's domain: at most `previous`, at least one,
/// and no more than estimatedTets / minTetsPerPart.
int PartsForLevel(double estimatedTets, double minTetsPerPart, int previous);

/**
 * The parts of level 1 on `cores` cores (ranks x threads): one per core, or,
 * with maxTetsPerPart > 0, the smallest multiple of the cores whose parts are
 * expected to make at most maxTetsPerPart tets on average (estimatedTets,
 * from the metric, over the parts; the parts are equal in work, not exactly
 * in tets). The parts of a core are remeshed one after another and each
 * leaves memory once written, so a core holds one part at a time. Still a
 * multiple of the cores when clamped: to MaxPartsPerLevel, and to `tets`
 * (the domain's; fewer tets than cores give `tets` parts); at least 1.
 * ParallelAdapt also caps the parts of the later levels with it, so that
 * they go back to one per core once their interface allows.
 */
int FirstLevelParts(double estimatedTets, int cores, double maxTetsPerPart, long long tets);

/**
 * The parts of the level after `level`, whose domain is an interface of
 * `interfaceTets` tets and `estimatedTets` (EstimatedTets, which the caller
 * also reports): 0 when it is empty (the loop is done); one at
 * options.maxLevels or when it is 90 % or more of `levelTets`, this level's
 * tets once remeshed (finished + interface), so that the loop always ends;
 * otherwise PartsForLevel of its estimate, never more than its tets.
 * (Against the level's input instead, a level that refines a coarse mesh
 * always looked as if it did not shrink.)
 */
int NextLevelParts(Index interfaceTets, double estimatedTets, std::int64_t levelTets, int level,
  int parts, const LevelAdaptOptions& options);

/**
 * Cuts a level's domain into `parts` pieces (ExtractParts): level 1 by the
 * Hilbert order of the points as given, later levels renumbered along the
 * Hilbert curve and cut by `interfaceMethod`, both weighted by `mode`. One part
 * is the domain itself. `domain` is consumed; `partWork`, if given, gets the
 * work of each part. False with `error` when the partition refuses the mesh,
 * which is then left in `domain` (perhaps renumbered), `pieces` empty.
 */
bool CutLevel(TetMesh& domain, int level, int parts, WorkMode mode, PartitionMethod interfaceMethod,
  std::vector<TetMesh>& pieces, std::vector<double>* partWork, std::string& error);

/// Called with every finished piece as soon as it is finished, possibly from
/// several threads at once (the callee serialises what must be). The piece
/// may be moved from. Return false to stop the loop (e.g. the disk is full).
using FinishedPieceSink = std::function<bool(TetMesh& piece, int level, int part)>;

/// What one process made of its parts of a level.
struct LevelRun
{
  bool ok = true;
  std::string error;             // the first failing part's, when !ok
  TetMesh interface;             // the parts' interfaces, merged
  std::int64_t finishedTets = 0; // handed to the sink
  std::vector<double> partSeconds;
  std::vector<std::int64_t> partTetsIn, partTetsOut;
  std::vector<int> partPasses;
};

/// AdaptPart on every piece (part numbers `ids`), options.threads at a time;
/// each finished piece goes to `sink` at once and leaves memory. `pieces` are
/// consumed.
LevelRun RunLevel(std::vector<TetMesh>& pieces, const std::vector<int>& ids,
  const LevelAdaptOptions& options, int level, const FinishedPieceSink& sink);

struct LevelAdaptResult
{
  bool ok = false;
  std::string error;
  std::vector<LevelStats> levels;
  std::int64_t finishedTets = 0;
};

/**
 * The whole loop in this process, with options.threads parts at a time:
 * level 1 partitions `mesh` (Hilbert order of the points, as given) into
 * options.parts, the next levels partition the merged interface (Hilbert
 * renumbered) with BFS with restart into PartsForLevel parts, the last
 * (options.maxLevels, or when the interface stops shrinking below 90 % of its
 * domain) into one. `mesh` is consumed. Every finished piece goes to `sink`;
 * the union of the pieces is one conforming mesh by point global ids.
 */
LevelAdaptResult AdaptInLevels(
  TetMesh& mesh, const LevelAdaptOptions& options, const FinishedPieceSink& sink);

/// Runs task(i) for i in [0, count) on `threads` threads, each taking the
/// next index as it finishes one (parts differ in cost).
void ParallelForEach(int count, int threads, const std::function<void(int)>& task);
} // namespace paraadapt

#endif

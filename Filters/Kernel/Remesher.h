// The sequential anisotropic remesher (seed paper §3): edge split by
// anisotropic Delaunay insertion, edge collapse, edge and face swaps and
// point smoothing, each a reconnection of a cavity, adapting the surface and
// the volume in the same passes, with constrained faces left untouched.
#ifndef paraadapt_Remesher_h
#define paraadapt_Remesher_h

#include "TetMesh.h"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace paraadapt
{
/// What users set, after Mmg's options.
struct RemeshOptions
{
  double hmin = 0.0;        // smallest size asked of the metric (0 = no bound)
  double hmax = 0.0;        // largest size (0 = no bound)
  double gradation = 0.0;   // size growth per unit length, like Mmg's -hgrad (<= 1 = none)
  double ridgeAngle = 45.0; // degrees: a dihedral angle above it makes a ridge (so does any fold: SurfaceFeatures.h)
  int passes = 12;          // most passes of split, collapse, swap, smoothing
  bool insert = true;
  bool collapse = true;
  bool swap = true;
  bool swapSurface = true; // also swap edges of planar surface patches
  bool smooth = true;
  bool freezeSurface = false;  // surface points and triangles stay as they are
  int verbosity = 0;           // 1: one line per pass, 3: and why each refused split was refused
  std::ostream* log = nullptr; // where verbose lines go (none if null)
  /// Called after each pass with the fraction done; returning false aborts
  /// (the mesh is left valid, as after the last finished operation).
  std::function<bool(double)> progress;
  /// Unit-edge bounds: edges above splitLength are split, below
  /// collapseLength collapsed (the benchmark's [1/sqrt2, sqrt2]).
  double splitLength = 1.4142135623730951;
  double collapseLength = 0.7071067811865476;
  /// A point is not inserted closer than this (metric length) to a vertex of
  /// its cavity; short edges would only be collapsed again.
  double insertionDistance = 0.6;
  /// The same for a vertex off the surface (the ridge) of a surface (ridge)
  /// edge being split: 0.6 there left polar-2's ridge edges at 2.4 beside
  /// face points within 0.02 of the ridge (Documentation/Benchmarks.md).
  double featureInsertionDistance = 0.1;
  /// Largest Delaunay cavity (tets): the growth stops there, the cavity is
  /// still corrected; keeps each insertion's work bounded.
  int maxCavityTets = 64;
  /// An insertion (a Delaunay ball or a bisected shell) may make tets worse
  /// than this only if the cavity it replaces had worse ones already.
  double insertionQuality = 0.2;
  /// Volume insertion by the anisotropic Delaunay cavity (seed paper eq. 2);
  /// false bisects the edge's shell, as on the surface.
  bool delaunayInsertion = true;
  /// A collapse may not leave its ball worse than min(old worst, ratio *
  /// collapseQuality): a good ball may get somewhat worse, a poor one never
  /// (with ratio * old worst, repeated collapses halved a bad ball's worst
  /// quality each time, down to flat tets beside the frozen cuts).
  double collapseQuality = 0.4;
  double collapseQualityRatio = 0.5;
  /// A short-edge collapse may make new edges up to this length (or up to the
  /// longest edge of the point it removes): a few edges a little over the
  /// split length cost less than the short ones left when every collapse
  /// that makes one is refused (1.1 sqrt 2: cube-linear 97.0 -> 99.0 % unit
  /// edges, fewer tets, a better worst quality; Documentation/Benchmarks.md).
  double collapseNewEdgeLength = 1.5556349186104046;
  /// The same for a collapse that removes a bad tet (CollapseBadTets): a
  /// bad tet is worth a longer edge. With 2.33 a split's poor tets may be
  /// collapsed back onto an end of its edge, pass after pass; 1.8 stops that
  /// and gains on the serial UGAWG cases, but the parallel loop's last level
  /// then kept tets of 0.40 that only a longer edge removes
  /// (Documentation/Benchmarks.md).
  double badCollapseNewEdgeLength = 1.5 * 1.5556349186104046;
  /// After the last pass, the points of the tets below climbQuality move up
  /// the gradient of their ball's worst quality (a line search, every tet
  /// kept positive, no edge of the point further from unit length, surface
  /// points in their plane, ridge points along their line), for at most
  /// climbRounds rounds over the tets still below it (0 = off). The
  /// smoothing aims at unit lengths and at the ideal apexes, which leaves
  /// some poor tets between points that neither target moves: the speed
  /// case's worst tet went from 0.44 to 0.55 (Documentation/Benchmarks.md).
  double climbQuality = 0.55;
  int climbRounds = 3;
  /// Tets below this quality are candidates for swaps.
  double swapQuality = 0.8;
  /// Tets below this quality after the swaps get a collapse of one of their
  /// edges if it improves their ball (0 = off).
  double badQuality = 0.5;
  /// Renumber points and tets along the Hilbert curve between passes when
  /// the tet count has changed by a quarter (cache locality; the output's
  /// point order is then not the input's).
  bool renumber = true;
  /// Split sweeps per pass (each inserts on the edges still too long).
  int splitSweeps = 8;
  /// A smoothing move must raise the worst quality of the point's ball; one
  /// that raises it by less than this fraction is kept only if it also lowers
  /// the point's worst length deviation, max |l - 1/l| over its edges, by the
  /// fraction smoothLengthGain. With 0 and 0 every gain counts, and most
  /// points of an adapted mesh kept moving by tiny steps in every pass: a
  /// re-adaptation took about twice as long (Documentation/Benchmarks.md).
  double smoothQualityGain = 0.001;
  double smoothLengthGain = 0.0015;
  /// A split whose metric midpoint is closer than insertionDistance to a
  /// vertex of the edge's shell tries the points this fraction of the edge
  /// to either side (0 = no), on edges long enough that both parts keep
  /// collapseLength: polar-1 93.8 against 93.5 % unit edges on average over
  /// remesh_spread.sh's settings (Documentation/Benchmarks.md).
  double splitOffset = 0.05;
  /// A split refused for one interior ring vertex too close to the
  /// midpoint goes on, and that vertex is collapsed onto the new point, in
  /// the passes after one that split fewer edges than splitCollapseCloseAfter
  /// times its tets (a mesh near unit, where a refused split stays refused;
  /// in every pass, the one-shot speed case was 16.5 % slower). Off: polar-1
  /// gains about 0.8 point of unit edges, but re-adaptations churn (the cube-linear
  /// loop is about 20 % slower; Documentation/Benchmarks.md). Infinity: in
  /// every pass, the first too.
  bool splitCollapseClose = false;
  double splitCollapseCloseAfter = 0.02;
  /// Smoothing of a point whose ball has a tet below this quality, and
  /// none of whose edges is longer than smoothIdealApexLength, also tries the
  /// mean of the ideal apexes of its tets (over each face, the apex of a
  /// regular tet in the metric) when the unit-length target does not help
  /// (0 = never). Serially it gains on the polar cases (polar-1 93.9 -> 94.1
  /// % unit edges over 15 perturbed runs; Documentation/Benchmarks.md).
  double smoothIdealApexQuality = 0.5;
  /// 1.1 sqrt 2, a little over splitLength (the bound collapses may make):
  /// a sliver beside an edge just too long, but not splittable, then moves
  /// too. With splitLength itself, cube-linear's worst tet in one perturbed
  /// run was such a sliver (0.44), and the loop's worst quality on
  /// cube-linear fell to 0.43 in one of five runs; with 1.25 sqrt 2 the
  /// one-shot speed case kept edges up to 3.3 (Documentation/Benchmarks.md).
  double smoothIdealApexLength = 1.5556349186104046;
  /// Check the mesh after every pass (RemeshState::CheckTopology: exact
  /// positivity, adjacency, boundary triangles, constrained faces) and stop
  /// with an error naming the first defect. O(tets) a pass; on in Debug
  /// builds.
#ifdef NDEBUG
  bool checkEachPass = false;
#else
  bool checkEachPass = true;
#endif
};

/// Operation counts of one pass.
struct RemeshPassCounts
{
  int pass = 0;
  std::int64_t tetsAtStart = 0;   // live tets when the pass began
  std::int64_t splits = 0;        // volume insertions on long edges
  std::int64_t surfaceSplits = 0; // splits of surface (and ridge) edges
  std::int64_t collapses = 0;
  std::int64_t swaps = 0;   // edge swaps (3-2 included) and face swaps 2-3
  std::int64_t moves = 0;   // points moved by smoothing
  std::int64_t refused = 0; // operations tried and refused (validity or quality)
  /// The swap sweep's work: the tets below swapQuality it tried, and the
  /// edges whose shell it reconnected or tried to.
  std::int64_t swapCandidates = 0, swapEdgesTried = 0;
  /// The smoothing's work: the points it tried to move (active, not known
  /// refused).
  std::int64_t smoothCandidates = 0;
  Index tets = 0;           // live tets after the pass
  double seconds = 0.0;
  /// Of which each sweep (the bad-tet collapse counts with collapses).
  double splitSeconds = 0.0, collapseSeconds = 0.0, swapSeconds = 0.0, smoothSeconds = 0.0;
};

struct RemeshResult
{
  bool ok = false;      // false: bad input, the mesh is unchanged (or a defect
                        // found by checkEachPass: the mesh is not to be used)
  bool aborted = false; // progress returned false
  std::string error;    // names the problem and the first offending id
  std::vector<RemeshPassCounts> passes;
  std::int64_t climbMoves = 0; // points moved by the climb after the passes
  Index inputTets = 0;
  Index outputTets = 0;
  double seconds = 0.0;
};

/**
 * Adapts `mesh` in place to its point metric (mesh.metric), which is kept as
 * the background field: new and moved points take the log-Euclidean
 * interpolation of the input metric. Triangles with a negative ref
 * (ConstrainedFaceRef, CutFaceRef) are constrained: their points, edges and
 * faces never change; from the second pass on, the split, collapse and swap
 * sweeps also leave the tets with a point on a CutFaceRef triangle (the next
 * level's interface, remeshed there) alone, but for swaps of tets below
 * badQuality. Boundary faces without a triangle get one (ref 0) first,
 * so the boundary is always explicit. Point global ids, if any, are kept for
 * the input points and set to -1 for new ones. The output is compacted (no
 * holes), with adjacency.
 *
 * Needs: positive tets, an SPD metric at every point; any defect is reported
 * in `error` and the mesh is not touched.
 */
RemeshResult Remesh(TetMesh& mesh, const RemeshOptions& options = RemeshOptions());

/// The input checks of Remesh: tets, an SPD metric and finite coordinates at
/// every point, positive tets (exact), ids in range, no face of more than two
/// tets (builds the adjacency). The first defect, naming its id, or "".
std::string ValidateRemeshInput(TetMesh& mesh);

/// Mmg-style gradation of the point metric (-hgrad): along every edge the
/// size may grow at most by the factor beta per unit metric length; the
/// metrics are intersected edge by edge until nothing changes. beta <= 1:
/// no-op.
void GradeMetric(TetMesh& mesh, double beta);

/// The per-pass lines printed at verbosity 1, also for the filter's log.
std::string FormatPassCounts(const RemeshPassCounts& counts);
} // namespace paraadapt

#endif

// The unique cavity operator of the seed paper (§3.2, eq. 2 and 3):
// H_{k+1} = H_k - C + R_P, every modification is the reconnection of a point
// P to the boundary of a cavity C. This file builds the anisotropic Delaunay
// cavity of a point, corrects it to be star-shaped from P, and reconnects it
// with exact orientation checks before anything is modified.
#ifndef paraadapt_Cavity_h
#define paraadapt_Cavity_h

#include "TetMesh.h"

#include <cstdint>
#include <vector>

namespace paraadapt
{
/// Outcome of a cavity operation, in the spirit of refine's cavity states:
/// meeting a frozen face is an ordinary outcome, not an error. Every state but
/// Ok leaves the mesh bit-for-bit unchanged.
enum class CavityState
{
  Ok,           // built (star-shaped from P) or applied
  Blocked,      // no valid cavity: a tet that must go cannot be reconnected to P
  Constrained,  // a tet that must go lies across a constrained face (ref -1)
  OnSurface,    // P lies on a surface triangle, a region border or the mesh
                // boundary: the surface step's job, not this volume operator's
  Degenerate,   // P coincides with a vertex of the mesh
  Inconsistent  // bad input: no adjacency or metric, dead seed, seed not
                // containing P or the edge, a cavity that is not connected
};
const char* CavityStateName(CavityState state);

/// Faces that carry a surface triangle, in a hash table keyed by the sorted
/// vertex triple. A per-point triangle count answers most queries before the
/// hash: interior faces have at least one vertex off every surface.
/// One entry per face: when two triangles lie on the same face (both sides of
/// a cut keep their copy) the constrained one wins.
class TriangleFaceIndex
{
public:
  /// Indexes the live triangles. O(triangles + points).
  void Build(const TetMesh& mesh);
  /// True if built from a mesh with these triangle counts (a cheap staleness test).
  bool Matches(const TetMesh& mesh) const;
  /// Triangle lying on the face (a, b, c) in any vertex order, or InvalidIndex.
  Index Find(Index a, Index b, Index c) const;

  /// Keeps the index in step with a triangle the caller has just added to
  /// (or is about to remove from) `mesh`; amortised O(1), the table grows.
  void Add(const TetMesh& mesh, Index s);
  void Remove(const TetMesh& mesh, Index s);
  /// Records the mesh's triangle counts after a sequence of Add/Remove.
  void Sync(const TetMesh& mesh);

private:
  void Insert(Index s, Index a, Index b, Index c, bool constrained);
  void Rehash(std::size_t slots);
  struct Key
  {
    Index a, b, c; // a < b < c; a == InvalidIndex marks an empty slot
  };
  static Key SortedKey(Index a, Index b, Index c);
  std::size_t Slot(const Key& k) const;
  std::vector<Index> PointTriangles; // triangles using each point
  std::vector<Key> Keys;
  std::vector<Index> Values;
  std::vector<char> ConstrainedValue;
  Index IndexedCapacity = -1;
  Index IndexedCount = -1;
};

struct CavityOptions
{
  /// The Delaunay growth stops once the cavity has this many tets. In a
  /// strongly anisotropic metric a coarse isotropic mesh has huge circumspheres:
  /// the bound keeps the work proportional to the front; a truncated cavity is
  /// still corrected, so it stays valid.
  Index maxTets = 512;
};

/// Running totals over the operations of one CavityOperator.
struct CavityCounters
{
  std::int64_t applied = 0;      // successful Reconnect calls
  std::int64_t refused = 0;      // operations that ended in any other state
  std::int64_t tetsCreated = 0;  // new tets of the balls R_P
  std::int64_t tetsRemoved = 0;  // cavity tets destroyed
  std::int64_t correctedTets = 0; // tets the star-shape correction took out
};

/**
 * The cavity operator with its reusable buffers: one per thread, reused for
 * every operation (no heap allocation once the buffers have grown). Per-tet
 * and per-point marks are epoch stamps, so nothing is ever cleared over the
 * whole mesh; every loop runs over the cavity, its boundary or its front.
 *
 * The mesh needs adjacency (BuildAdjacency). Surface triangles are indexed
 * on first use and again whenever their counts change; call Attach after
 * editing triangles in place.
 *
 * Delaunay criterion: a tet is in conflict with P when P is strictly inside
 * its circumsphere in the metric M_P given at P (the classical anisotropic
 * Delaunay kernel). The test is computed in the space mapped by the Cholesky
 * factor R of M_P (M_P = R^T R), where the metric sphere is a Euclidean one.
 * M_P is chosen over a log-Euclidean mean with each tet's vertices because
 * the criterion only proposes a cavity (the correction and the exact
 * orientation checks make it valid), and one factorisation per point is far
 * cheaper than an eigen decomposition per visited tet.
 */
class CavityOperator
{
public:
  explicit CavityOperator(const CavityOptions& options = CavityOptions());

  /// Indexes the mesh's surface triangles (done automatically when stale).
  void Attach(const TetMesh& mesh);
  /// Room in the per-tet and per-point marks for a mesh grown this far.
  void Reserve(std::size_t tets, std::size_t points);

  /// The Delaunay cavity of P (3 doubles) in the metric `metricAtP`, grown
  /// from `seedTet`, whose closure must contain P (LocateTet). Every tet whose
  /// closure contains P is kept (P on a face or an edge), the cavity never
  /// crosses a face carrying a triangle, a region border or the mesh boundary,
  /// and it is corrected to be star-shaped from P and to keep every vertex.
  CavityState BuildDelaunayCavity(const TetMesh& mesh, const double p[3],
    const SymTensor& metricAtP, Index seedTet);
  /// The same, seeded by the shell of the edge ab (every tet containing a and
  /// b, reached from `tetOfEdge`): they must all go, P being on their edge.
  CavityState BuildEdgeCavity(const TetMesh& mesh, const double p[3], const SymTensor& metricAtP,
    Index a, Index b, Index tetOfEdge);
  /// An explicit cavity (for the collapse and swap operators): the `count`
  /// live tets listed, which must be connected through faces carrying no
  /// triangle. No correction; Reconnect does the orientation checks.
  CavityState SetCavity(const TetMesh& mesh, const Index* tets, Index count);

  /// Replaces the current cavity by the ball of the mesh point p: one tet per
  /// boundary face, p in the place of the vertex opposite that face. Every new
  /// tet is checked positive with the exact Orient3d and the boundary is
  /// checked to pair up before the mesh is touched; any failure returns
  /// Blocked (or Inconsistent) with the mesh unchanged. Adjacency is updated
  /// locally; triangles are not touched (no cavity has a triangle inside).
  CavityState Reconnect(TetMesh& mesh, Index p);

  /// BuildDelaunayCavity, then a new point (with metric `metricAtP` if the
  /// mesh has a metric) reconnected to it. The point is only added on success.
  CavityState InsertPoint(TetMesh& mesh, const Point3& p, const SymTensor& metricAtP,
    Index seedTet, Index* newPoint = nullptr);
  /// Inserts the midpoint of the edge ab (`tetOfEdge` contains it) with the
  /// log-Euclidean mean of the end-point metrics, through BuildEdgeCavity.
  /// The mesh must have a metric.
  CavityState SplitEdge(TetMesh& mesh, Index a, Index b, Index tetOfEdge,
    Index* newPoint = nullptr);
  /// The same with the caller's point on (or next to) the edge and its metric
  /// (the remesher interpolates it from the background mesh).
  CavityState SplitEdgeAt(TetMesh& mesh, Index a, Index b, Index tetOfEdge, const Point3& p,
    const SymTensor& metricAtP, Index* newPoint = nullptr);

  /// Adds the point p with its metric and reconnects it to the cavity just
  /// built for it (BuildDelaunayCavity or BuildEdgeCavity at the same p):
  /// lets the caller inspect the cavity first.
  CavityState InsertIntoCavity(TetMesh& mesh, const Point3& p, const SymTensor& metricAtP,
    Index* newPoint = nullptr)
  {
    return this->Commit(mesh, p, metricAtP, newPoint);
  }

  /// The surface triangles as the operator sees them. Operators that edit
  /// triangles (the remesher's surface steps) add and remove them here too,
  /// so that the index is never rebuilt over the whole surface.
  TriangleFaceIndex& Triangles() { return this->TriangleIndex; }
  Index AddTriangle(TetMesh& mesh, Index a, Index b, Index c, int ref);
  void RemoveTriangle(TetMesh& mesh, Index s);

  // ---- the last cavity ----
  /// Its tets: first the required ones (containing P / the edge).
  const std::vector<Index>& Tets() const { return this->CavityTets; }
  /// Its boundary faces, 4 t + f for cavity tet t and its face f.
  const std::vector<Index>& BoundaryFaces() const { return this->Boundary; }
  /// After a successful Reconnect: the new tets, one per boundary face.
  const std::vector<Index>& NewTets() const { return this->Created; }
  /// Whether a boundary face of the cavity carries a constrained triangle: the
  /// operation was limited by the interface (seed paper §3.4).
  bool TouchesConstrainedFace() const { return this->TouchesConstrained; }

  const CavityCounters& Counters() const { return this->Totals; }
  void ResetCounters() { this->Totals = CavityCounters(); }
  const CavityOptions& Options() const { return this->Opts; }

private:
  enum class Wall
  {
    None,
    Boundary,
    Region,
    Surface,
    Constrained
  };
  struct MetricFrame
  {
    double r00, r01, r02, r11, r12, r22; // upper Cholesky factor of M_P
    bool Set(const SymTensor& m);
  };

  CavityState Refuse(CavityState state);
  CavityState Begin(const TetMesh& mesh);
  Wall FaceWall(const TetMesh& mesh, Index t, int f) const;
  static CavityState WallState(Wall wall);
  CavityState SeedPoint(const TetMesh& mesh, const double* p, Index seedTet);
  CavityState SeedEdge(const TetMesh& mesh, Index a, Index b, Index tetOfEdge);
  /// Adds the tet across face f of t to the required tets, unless a wall stops it.
  CavityState RequireAcross(const TetMesh& mesh, Index t, int f);
  CavityState GrowAndCorrect(const TetMesh& mesh, const double* p, CavityState seeded);
  double Conflict(const TetMesh& mesh, Index t, const double* p) const;
  bool TouchesCavityThroughWall(const TetMesh& mesh, Index t) const;
  void Grow(const TetMesh& mesh, const double* p);
  CavityState Correct(const TetMesh& mesh, const double* p);
  void CollectBoundary(const TetMesh& mesh);
  bool ExposeSwallowedVertices(const TetMesh& mesh, bool& removed);
  void KeepConnectedPart(const TetMesh& mesh);
  CavityState CheckReconnection(const TetMesh& mesh, Index p);
  bool PairNewFaces(const TetMesh& mesh, Index p);
  CavityState Commit(TetMesh& mesh, const Point3& p, const SymTensor& metricAtP, Index* newPoint);

  // Tet marks: Stamp + state, valid for the current operation only.
  enum : std::uint32_t
  {
    Required = 1,
    Inside = 2,
    Outside = 3
  };
  std::uint32_t TetState(Index t) const
  {
    const std::uint32_t mark = this->TetMark[t];
    return mark > this->Stamp && mark <= this->Stamp + Outside ? mark - this->Stamp : 0;
  }
  void SetTetState(Index t, std::uint32_t s) { this->TetMark[t] = this->Stamp + s; }
  bool InCavity(Index t) const
  {
    const std::uint32_t s = this->TetState(t);
    return s == Required || s == Inside;
  }

  CavityOptions Opts;
  CavityCounters Totals;
  TriangleFaceIndex TriangleIndex;
  const TetMesh* AttachedMesh = nullptr;
  MetricFrame Frame{};

  std::vector<std::uint32_t> TetMark;   // per tet slot
  std::vector<std::uint32_t> TetReach;  // per tet slot, connectivity sweeps
  std::vector<std::uint32_t> PointMark; // per point, swallowed-vertex checks
  std::uint32_t Stamp = 0;              // multiple of 4
  std::uint32_t ReachStamp = 0;
  std::uint32_t PointStamp = 0;

  std::vector<Index> CavityTets;
  Index RequiredCount = 0;
  std::vector<Index> Boundary;
  std::vector<Index> Scratch;
  std::vector<Index> Created;
  bool TouchesConstrained = false;
  // The boundary already passed the exact orientation test for this point.
  bool BoundaryVerified = false;
  double VerifiedPoint[3] = { 0, 0, 0 };
  const TetMesh* CavityMesh = nullptr;

  // The new tets, recorded before the cavity is destroyed.
  struct PendingTet
  {
    Index v[4];
    Index outer; // link of the boundary face: 4 t + f outside, or InvalidIndex
    int face;    // the boundary face's local index (P takes this vertex's place)
    int ref;
  };
  std::vector<PendingTet> Pending;
  // Pairing of the new faces through P, by the other two vertices.
  std::vector<std::uint64_t> PairKey;
  std::vector<Index> PairFirst;
  std::vector<Index> PairOf; // per 4 i + g: 4 j + h of the matching new face
};
} // namespace paraadapt

#endif

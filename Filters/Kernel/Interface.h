// The interface mesh of a partition (seed paper §2 and Figure 1): the tets
// having a vertex shared by several parts form the next level's domain; the
// others are completed. Both sides are extracted as closed meshes whose faces
// on the cut carry constrained triangles.
#ifndef paraadapt_Interface_h
#define paraadapt_Interface_h

#include "TetMesh.h"

#include <vector>

namespace paraadapt
{
/// The reference of the triangles ExtractTets puts on the faces between kept
/// and dropped tets: the faces of the cut, which the remesher must not touch.
/// Medit references are >= 0, so a negative one cannot clash with a surface.
constexpr int ConstrainedFaceRef = -1;
/// The reference of the faces between the parts of the current level of the
/// parallel loop (LevelAdapt.h): constrained like ConstrainedFaceRef while the
/// parts are remeshed, then the seeds of the next level's interface, whereas
/// ConstrainedFaceRef faces (against finished pieces) stay frozen for good.
constexpr int CutFaceRef = -2;
/// The reference of the faces between the parts that RemeshParts remeshes
/// one by one: constrained while they are, and gone when the parts are put
/// back together, whereas ConstrainedFaceRef triangles (the user's) stay.
constexpr int PartFaceRef = -3;
/// Every negative reference is constrained: no operation touches the face.
constexpr bool IsConstrainedRef(int ref)
{
  return ref < 0;
}

/// Per tet slot, 1 for the live tets with a vertex that tets of several parts
/// share (the level-(k+1) domain), else 0. Tets with a negative part (holes,
/// unassigned tets) are neither kept nor counted. O(capacity + points).
std::vector<char> InterfaceTets(const TetMesh& mesh, const std::vector<int>& part);

/// The two steps of InterfaceTets, for callers that complete the point flags
/// across processes in between: per point, 1 when live tets of several parts
/// (>= 0) use it, and in `firstPart` (if given) the first part seen (-1: none).
std::vector<char> PointsOfSeveralParts(const TetMesh& mesh,
  const std::vector<int>& part,
  std::vector<int>* firstPart);
/// Per tet slot, 1 for the live tets with a flagged vertex.
std::vector<char> TetsTouchingPoints(const TetMesh& mesh, const std::vector<char>& pointFlag);

/**
 * A new mesh of the live tets with keep[t] != 0, in their order (so a tet
 * order by smallest vertex is kept), with tet references.
 *
 * Points: only those the kept tets use, in their old relative order (Hilbert
 * order is kept), with coordinates, metric and global ids; a source without
 * global ids gives its local point ids as global ids, so pieces can be
 * stitched back.
 * Triangles: every source triangle whose 3 points are kept and that is a face
 * of a kept tet (ref kept), plus one triangle of ref `constrainedRef`,
 * oriented out of the kept tet, on every face between a kept and a dropped
 * tet. A source triangle lying on such a face is kept as well, so both sides
 * of a split carry it: whoever stitches them keeps it once.
 * `cutFaces`, if given (per 4 t + f), also marks faces without a neighbour
 * here whose tet on another process is on the other side of the cut: they get a
 * constrained triangle too.
 * Adjacency is built, from the source's links (a copied tet keeps its
 * vertex order, so its faces keep their numbers). `oldTetOfNew`, if given,
 * receives the source tet of each new tet. Needs the source adjacency.
 * O(capacity + points) for the flags, otherwise proportional to the kept
 * part and its boundary.
 */
TetMesh ExtractTets(const TetMesh& mesh,
  const std::vector<char>& keep,
  std::vector<Index>* oldTetOfNew,
  int constrainedRef = ConstrainedFaceRef,
  const std::vector<char>* cutFaces = nullptr);

/**
 * ExtractTets(mesh, keep_k, nullptr, constrainedRef) for every part k in
 * [0, parts), keep_k the live tets with part == k, as the same meshes, but
 * in one pass over the mesh and then the cost of each part (its tets, points
 * and triangles), instead of a pass over the whole mesh per part. Tets with
 * a part outside [0, parts) go nowhere. Needs adjacency.
 */
std::vector<TetMesh> ExtractTetParts(
  const TetMesh& mesh, const std::vector<int>& part, int parts, int constrainedRef);

/// Both sides of the split: the interface tets (InterfaceTets) and the
/// completed ones, each through ExtractTets with `constrainedRef`.
void SplitByInterface(const TetMesh& mesh,
  const std::vector<int>& part,
  TetMesh& interfaceMesh,
  TetMesh& completed,
  int constrainedRef = ConstrainedFaceRef);
} // namespace paraadapt

#endif

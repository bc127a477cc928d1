// What each point of a mesh may do, from its surface triangles: move freely
// (interior), slide on a plane (surface), slide along a line (ridge), or stay
// (corner, constrained). The remesher asks this before every operation.
#ifndef paraadapt_SurfaceFeatures_h
#define paraadapt_SurfaceFeatures_h

#include "TetMesh.h"

#include <cstdint>
#include <unordered_set>
#include <vector>

namespace paraadapt
{
enum class PointKind : unsigned char
{
  Interior, // on no surface triangle
  Surface,  // on triangles of one surface reference, no ridge through it
  Ridge,    // on exactly two ridge edges
  Corner,   // on one or three and more ridge edges
  Frozen,   // on a constrained triangle, or the surface is frozen
  Removed   // collapsed away; dropped when the mesh is compacted
};

/**
 * Point kinds and the set of ridge edges. An edge is a ridge when its two
 * surface triangles carry different references, when their dihedral angle
 * (the angle between their normals) exceeds the ridge angle, when they are
 * not coplanar (CoplanarToRounding: a fold of any angle, since there is no
 * curved surface model yet and a point may only slide on a plane or a line),
 * or when it borders other than two triangles (an open or non-manifold
 * surface edge).
 * Built in O(triangles); the remesher keeps it up to date operation by
 * operation (split and collapse of ridge edges).
 */
class SurfaceFeatures
{
public:
  /// `ridgeAngleDegrees` in [0, 180]; `freezeSurface` makes every surface
  /// point Frozen (only the volume is adapted).
  void Build(const TetMesh& mesh, double ridgeAngleDegrees, bool freezeSurface);

  PointKind Kind(Index p) const { return this->Kinds[p]; }
  void SetKind(Index p, PointKind kind);
  bool IsRidgeEdge(Index a, Index b) const;
  void AddRidgeEdge(Index a, Index b);
  void RemoveRidgeEdge(Index a, Index b);
  Index NumberOfRidgeEdges() const { return static_cast<Index>(this->Ridges.size()); }
  /// After the points are renumbered (oldToNew[p], InvalidIndex for a
  /// dropped point; `count` points remain): kinds and ridge edges follow.
  void Renumber(const std::vector<Index>& oldToNew, Index count);
  /// Counts of each kind (for reports and tests), indexed by PointKind.
  std::vector<Index> KindCounts() const;

private:
  static std::uint64_t Key(Index a, Index b);
  std::vector<PointKind> Kinds;
  std::unordered_set<std::uint64_t> Ridges;
};
} // namespace paraadapt

#endif

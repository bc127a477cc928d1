// Metric conformity of a tet mesh: the field's standard report (edge lengths
// and mean-ratio quality in the metric) plus an independent validity check.
#ifndef paraadapt_ConformityReport_h
#define paraadapt_ConformityReport_h

#include "TetMesh.h"

#include <array>
#include <limits>
#include <cstdint>
#include <string>
#include <vector>

namespace paraadapt
{
/// The figures of the benchmark's report, and the validity counts.
/// Every field can be summed (counts) or min/maxed over pieces.
struct ConformityReport
{
  static constexpr int NumberOfBuckets = 10;
  std::int64_t vertices = 0;
  std::int64_t edges = 0;
  std::int64_t triangles = 0; // all distinct faces of the tets, interior ones too
  std::int64_t tets = 0;

  // Ranges start empty (+inf, -inf) so that Merge is a plain min/max.
  double qualityMin = std::numeric_limits<double>::infinity();
  double qualityMax = -std::numeric_limits<double>::infinity();
  std::int64_t qualityAbove030 = 0;
  std::array<std::int64_t, NumberOfBuckets> qualityHistogram{}; // buckets of 0.1 on [0,1]

  double lengthMin = std::numeric_limits<double>::infinity();
  double lengthMax = -std::numeric_limits<double>::infinity();
  std::int64_t lengthShort = 0; // < 1/sqrt(2), printed "<0.71"
  std::int64_t lengthUnit = 0;  // in [1/sqrt(2), sqrt(2)]
  std::int64_t lengthLong = 0;  // > sqrt(2), printed ">1.41"
  std::array<std::int64_t, NumberOfBuckets> lengthHistogram{}; // buckets of 0.3 on [0,3]

  // Validity. All zero on a valid conforming mesh.
  std::int64_t nonPositiveTets = 0;      // exact orientation <= 0
  std::int64_t overSharedFaces = 0;      // faces of more than two tets
  std::int64_t uncoveredFaces = 0;       // faces of one tet that are no surface triangle
  std::int64_t overlappingFaces = 0;     // two tets on the same side of their face
  std::int64_t orphanTriangles = 0;      // surface triangles that are no tet face
  std::int64_t firstNonPositiveTet = -1; // id of the first non-positive tet, -1 if none

  bool IsValid() const
  {
    return nonPositiveTets == 0 && overSharedFaces == 0 && uncoveredFaces == 0 &&
      overlappingFaces == 0 && orphanTriangles == 0;
  }
  /// Adds the counts of `other` and widens the ranges (reduction over pieces).
  void Merge(const ConformityReport& other);
  /// The report in the benchmark's layout, then one validity line.
  std::string Format() const;

  /// Accumulates one tet quality / one edge length.
  void AddQuality(double q);
  void AddLength(double l);
};

/// Entities of a piece that may also be present in another piece: they are
/// counted by whoever gathers the candidates of all pieces (`FinishCandidates`).
/// Vertices are given by their keys (global ids), edges and faces sorted by key.
struct ConformityCandidates
{
  struct Edge
  {
    GlobalId a, b; // a < b
    double length;
  };
  struct Face
  {
    GlobalId v[3];    // increasing
    int tets;         // tets of the piece on this face
    int positive;     // of which with their 4th vertex on the positive side of (v0,v1,v2)
    int surface;      // surface triangles of the piece on this face
  };
  std::vector<GlobalId> points;
  std::vector<Edge> edges;
  std::vector<Face> faces;

  void Append(const ConformityCandidates& other);
};

/**
 * Evaluates the report on one mesh (or one piece of a distributed mesh).
 * The mesh must carry a metric (std::invalid_argument if not). Tet and
 * triangle holes are skipped.
 *
 * With `mayBeShared` null, every entity is counted here. Otherwise
 * `mayBeShared[p]` flags points that other pieces may hold too; points, edges
 * and faces made only of such points go to `candidates` (keyed by
 * `mesh.pointGlobalIds`, or by the local id when there are none) instead of
 * being counted. Tets are never shared.
 * Costs O(n) time and memory: faces and edges are grouped by smallest vertex.
 */
ConformityReport EvaluateConformity(const TetMesh& mesh, const std::vector<char>* mayBeShared,
  ConformityCandidates* candidates);

/// Counts the candidates gathered from all pieces (duplicates merged by key).
ConformityReport FinishCandidates(ConformityCandidates& candidates);

/// Points lying on a face of the piece that has a single tet in it: the only
/// points another piece can share. Needs nothing but the tets.
std::vector<char> PieceBoundaryPoints(const TetMesh& mesh);
} // namespace paraadapt

#endif

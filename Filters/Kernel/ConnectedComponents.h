// Connected components of tet subsets through face adjacency, and the
// connected-components correction of a partition (seed paper §2.3).
#ifndef paraadapt_ConnectedComponents_h
#define paraadapt_ConnectedComponents_h

#include "TetMesh.h"

#include <vector>

namespace paraadapt
{
/**
 * Labels the components of the tets that share a label: two live tets with
 * the same label >= 0 are in one component when a chain of such tets links
 * them face to face. Tets with a negative label, and holes, get InvalidIndex.
 *
 * Components are numbered from 0 in the order of their smallest tet id.
 * `front` is a work buffer, reused across calls to avoid reallocations.
 * Needs adjacency. O(capacity). Returns the number of components.
 */
Index LabelComponents(const TetMesh& mesh, const std::vector<int>& label,
  std::vector<Index>& component, std::vector<Index>& front);

/// Number of components of each part (parts 0..numberOfParts-1) through
/// interior faces. Tets with a part outside that range are ignored.
std::vector<int> ComponentsPerPart(
  const TetMesh& mesh, const std::vector<int>& part, int numberOfParts);

/**
 * The connected-components correction of §2.3, in place on `part`.
 *
 * The components of the parts (as LabelComponents finds them, numbered
 * differently) and the faces between them make a ComponentGraph (work scaled
 * by a power of two to integers, key = smallest tet id), and
 * CorrectComponentGraph (ComponentGraph.h) applies the paper's rules to it,
 * exactly as the MPI filter does on the graph gathered from its pieces: each
 * part keeps its primary component (most work, then smallest key), every
 * other component joins the face-adjacent part of least work, merges
 * spreading as a front from the primaries; on a piece of the mesh holding no
 * primary the heaviest component is promoted and the others join it. A
 * component with no neighbour at all (an isolated piece of the mesh) stays
 * where it is.
 *
 * `before` and `after` receive the components of each part. `work` is per
 * tet slot; tets with a part < 0 (and holes) are ignored. Needs adjacency.
 * O(capacity): one breadth-first walk per part from its first tet, which
 * ends as soon as the part's tets are all reached (so a part of one component
 * is walked once and no per-tet array is allocated: labels are kept in `part`
 * meanwhile), plus the faces of the components that move.
 */
void CorrectComponents(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  std::vector<int>& part, std::vector<int>& before, std::vector<int>& after);

/// What a partitioner knows of its parts after a cut, to spare the
/// correction its pass over the mesh: per part, one of its tets (InvalidIndex
/// for an empty part), its number of live tets and their work.
struct PartSeeds
{
  std::vector<Index> tet;
  std::vector<Index> count;
  std::vector<double> work;
  bool countTets = false; // every tet counts 1 (work all 0, or all exactly 1): work is not read

  /// One connected component of a part, as found by a walk that grows each
  /// component from a root of its own (BFS with restart: a part's front that
  /// runs dry has reached every free neighbour of its component).
  struct Component
  {
    int part;
    Index root;  // a tet of it
    Index count; // its live tets
    double work;
    Index key; // its smallest tet id
  };
  /// Every component of every part, or empty when the partitioner does not
  /// know them. Given, the correction walks only the components that move.
  std::vector<Component> components;
};

/**
 * CorrectComponents as PartitionTets calls it: `work` may be null (every tet
 * counts 1); `seeds`, if given, must be exact (it is trusted: `part` is then
 * not checked, and must be < 0 on holes); `partWork`, if given, receives
 * every part's work after the correction (summed per component). With
 * `seeds.components` listed, no part is walked whole: only the components
 * that are not their part's primary are labelled and looked at, so the cost
 * is that of the components that move, not of the mesh.
 */
void CorrectComponents(const TetMesh& mesh, const double* work, int numberOfParts,
  std::vector<int>& part, std::vector<int>& before, std::vector<int>& after,
  const PartSeeds* seeds, std::vector<double>* partWork);
} // namespace paraadapt

#endif

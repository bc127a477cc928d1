// Restoring the work balance of a partition after the connected-components
// correction, by diffusion across the part boundaries. Our addition to the
// seed paper's §2: its correction moves whole components, which can leave
// the breadth-first parts tens of percent off the mean, while the paper
// reports a misbalance of about 1e-2 (Table 2).
#ifndef paraadapt_PartitionBalance_h
#define paraadapt_PartitionBalance_h

#include "TetMesh.h"

#include <vector>

namespace paraadapt
{
/// The tolerance PartitionTets balances to: max part work / mean <= 1.02.
constexpr double DefaultBalanceTolerance = 1.02;

struct BalanceStats
{
  int passes = 0;               // diffusion passes run (0: balanced on entry)
  Index movedTets = 0;          // tets that changed part (a tet may move twice)
  double movedWork = 0.0;       // their work
  double imbalanceBefore = 1.0; // max part work / mean part work, on entry
  double imbalanceAfter = 1.0;  // the same on exit
  bool balanced = true;         // every part within tolerance of its group's mean on exit
};

/**
 * Moves tets between face-adjacent parts until every part's work is at most
 * `tolerance` times the mean of its group (the parts linked by faces: a piece
 * of the mesh that shares no face with the others balances on its own), or
 * no pass helps any more.
 *
 * Each pass (at most 24):
 *  1. the parts' adjacency is read from the tets on part boundaries (a list
 *     kept up to date as tets move: one pass over the mesh finds it at the
 *     start, never again);
 *  2. targets: a part over mean * (1 + (tolerance - 1) / 2) is brought down
 *     to that cap, the work over the caps shared among the other parts in
 *     proportion to their room under it (so only what the tolerance needs
 *     moves);
 *  3. a diffusion flow: potentials x solve L x = work - target, L the
 *     Laplacian of the parts weighted by their shared faces (conjugate
 *     gradients), and c_pq (x_p - x_q) goes from part p to part q;
 *  4. parts are visited from the highest potential down, so each has
 *     received its inflow before it sends. A flow from p to q moves a front
 *     of tets of p that starts on the p-q interface and grows into p, layer
 *     by layer, the tets with the most faces on q first, until it has moved
 *     the flow's work (to within half a tet).
 * A pass that leaves more work over the caps than before is undone (the next
 * one sends half the flows), interfaces that could not carry their flow are
 * weighted down for the next passes, and the moved work is bounded (6 times
 * the work over the caps at the start). Last, tets left with more faces on
 * a neighbouring part than on their own join it if it stays within the
 * tolerance (the passes aim lower, to leave that room).
 *
 * A tet moves only to a part it touches by a face, and only if its part
 * stays connected without it: its neighbours in that part are linked around
 * the edges they share with it, or else it takes along the small pieces
 * (up to 64 tets each) it alone held to the rest. So no part gains a
 * component, loses one, or empties; the heaviest part never ends heavier
 * than it began; the result is deterministic; tets with a part < 0 neither
 * move nor receive.
 *
 * `work` is per tet slot (finite, >= 0; all zero counts every tet 1), `part`
 * per tet slot, with parts < numberOfParts. Needs adjacency. Throws
 * std::invalid_argument on bad sizes, parts, or a tolerance < 1. The cost is
 * one pass over the mesh to sum the parts' work, and if they are out of
 * tolerance a second one to find the boundaries, then per pass the boundary
 * tets and the fronts.
 */
void BalanceParts(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  std::vector<int>& part, double tolerance = DefaultBalanceTolerance,
  BalanceStats* stats = nullptr);

/**
 * BalanceParts for callers that know the parts' work: `partWork` (per part,
 * updated as tets move) spares the first pass; `work` may be null (every tet
 * counts 1). The arguments are trusted: only their sizes are checked.
 */
void BalanceParts(const TetMesh& mesh, const double* work, int numberOfParts,
  std::vector<int>& part, std::vector<double>& partWork, double tolerance,
  BalanceStats* stats);
} // namespace paraadapt

#endif

// Work-balanced domain partitioning of a tet mesh (seed paper §2.2-2.4):
// an element order (Hilbert, BFS, BFS with restart) cut into parts of equal
// work, then the connected-components correction, then (our addition) a
// boundary diffusion that restores the balance the correction lost.
#ifndef paraadapt_Partition_h
#define paraadapt_Partition_h

#include "Hilbert.h" // TetsByMinVertex, the Hilbert element order
#include "PartitionBalance.h"
#include "TetMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace paraadapt
{
enum class PartitionMethod
{
  Hilbert,   // tets by smallest vertex id: blocks with even interfaces (level 1)
  BFS,       // one breadth-first front: layers
  BFSRestart, // a new front for every part: compact parts, also on interfaces
  BFSRestartHilbert // the same, each part rooted at the first free tet in Hilbert order
};

/// "Hilbert", "BFS", "BFSRestart", "BFSRestartHilbert".
const char* PartitionMethodName(PartitionMethod method);
/// Returns false (and leaves `method` alone) for any other name.
bool ParsePartitionMethod(const std::string& name, PartitionMethod& method);

struct PartitionResult
{
  std::vector<int> part;             // per tet slot, -1 for holes
  std::vector<double> partWork;      // per part, final: corrected, then balanced
  std::vector<double> cutWork;       // per part, as cut, before the correction
  std::vector<double> correctedWork; // per part, after the correction, before balancing
  std::vector<int> componentsBefore, componentsAfter; // per part, around the correction
  BalanceStats balance;              // what BalanceParts did after the correction
  bool unitWork = false;             // the given work was all zero: one per tet was used
  std::string error;                 // why PartitionTets returned false
};

/**
 * Splits the live tets into `numberOfParts` non-empty parts of (nearly) equal
 * work, without moving any tet.
 *
 * The tets are walked in the method's order and part k is closed when the
 * cumulated work reaches (k+1) total / parts, so the error does not
 * accumulate; a tet goes to the part where its middle falls, and the last
 * part takes the rest. Orders, all from the points' ids (Hilbert-renumbered
 * points are assumed, see Hilbert.h):
 *  - Hilbert: tets by smallest vertex id, ties by tet id (a counting sort,
 *    skipped when the tets are in that order already, as HilbertRenumber
 *    and ExtractTets leave them);
 *  - BFS: a FIFO front from the first tet in Hilbert order; when the front
 *    empties (another connected component), it restarts from the next
 *    unassigned tet in Hilbert order;
 *  - BFSRestart: the same, but the front is reset for every part: the tet at
 *    the head of the front roots the new part and the rest of the front is
 *    dropped (those tets stay unassigned and are reached again later).
 *  - BFSRestartHilbert (ours, not the paper's): BFSRestart, but the new part
 *    is rooted at the first unassigned tet in Hilbert order, the head of the
 *    front going back with the rest. The fronts then fill the pockets they
 *    left behind before they move on, so fewer pieces of parts are cut off:
 *    on the interface meshes of BenchPartition, 0.3-16 % fewer faces at
 *    level 2 and 1-14 % fewer tets at level 3 (Documentation/Benchmarks.md).
 * Then CorrectComponents (ConnectedComponents.h) merges the isolated
 * components of each part into neighbouring parts. The cut is balanced to
 * within one tet's work (`cutWork`); the correction moves whole components,
 * so `correctedWork` is balanced only as far as they are small: Hilbert
 * blocks stay within 1e-3 on a cube, but breadth-first fronts leave pockets
 * behind in their last parts (the paper's "except the last one(s)"), and
 * moving them costs BFSRestart 10-60 % of imbalance on cubes and their
 * interfaces (see Testing/Benchmarks/BenchPartition.cxx).
 *
 * Last, our addition to the paper (which reports a misbalance of about
 * 1e-2, Table 2, without saying how it gets there after the correction):
 * BalanceParts (PartitionBalance.h) with DefaultBalanceTolerance moves tets
 * across the boundaries of the parts that are over max part work / mean =
 * 1.02 towards lighter neighbours, never splitting a part, so that
 * `partWork` ends within 1.02 of the mean wherever the parts' adjacency
 * allows it (`balance` says what it did). It does nothing (and costs no pass
 * over the mesh) when the correction left the parts balanced.
 *
 * `work` is per tet slot (holes ignored) and must be finite and >= 0. If it is
 * zero everywhere, every tet counts 1 and `result.unitWork` is set.
 * Needs adjacency. Returns false, with `result.error` naming the first
 * offending tet, on bad work, numberOfParts < 1 or more parts than live tets.
 * O(capacity + points): a check of the input and of the tet order, one
 * walk, then for Hilbert and BFS one labelling walk per part and a pass to
 * apply the correction (see CorrectComponents); the restarted fronts list
 * their parts' components as they cut, so their correction walks only the
 * stray components. Then the balancing's fronts. The memory of `result.part` is
 * reused: callers that partition repeatedly should keep their result.
 */
bool PartitionTets(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  PartitionMethod method, PartitionResult& result);

/// The cut alone, without the correction: `part`, `partWork` = `cutWork` and
/// `unitWork` are set, the component counts are left empty. Same input rules.
bool CutTets(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  PartitionMethod method, PartitionResult& result);

/// Per part, the faces its tets share with a tet of another part (Table 2 of
/// the paper); each interface face is counted by both its parts, so the
/// number of interface faces is the sum / 2. Tets with part < 0 are ignored.
/// Needs adjacency. Throws std::invalid_argument on a part >= numberOfParts.
std::vector<std::int64_t> CountInterfaceFaces(
  const TetMesh& mesh, const std::vector<int>& part, int numberOfParts);

/// What a partition that needs no correction is reported by (MeshPartition's
/// gathered levels, whose parts the kernel has corrected already).
struct PartSummary
{
  std::vector<std::int64_t> interfaceFaces; // per part, as CountInterfaceFaces
  std::vector<int> trianglePart; // per triangle slot: part of its TetOfEachTriangle tet, or -1
};

/// CountInterfaceFaces and the part of every triangle, in one pass over the
/// tets (a second one only for triangles on interior faces). Needs
/// adjacency. Throws std::invalid_argument as CountInterfaceFaces does.
PartSummary SummarizeParts(const TetMesh& mesh, const std::vector<int>& part, int numberOfParts);
} // namespace paraadapt

#endif

#include "Partition.h"

#include "Hilbert.h"

#include "ConnectedComponents.h"
#include "HugePages.h"
#include "PartitionBalance.h"
#include "TriangleBuckets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace paraadapt
{
namespace
{
/// Cuts a walk of the tets into parts at the absolute thresholds
/// (k+1) total / parts, so that one part's excess is not carried to the next.
class WorkCutter
{
public:
  WorkCutter(double total, int parts, Index tets)
    : Total(total)
    , Parts(parts)
    , Remaining(tets)
    , Threshold(total / parts)
  {
  }
  int Part() const { return this->Current; }

  /// Whether a next tet of work w opens a new part: its middle lies past the
  /// current part's threshold, or every later part needs it.
  bool Opens(double w) const
  {
    return this->Current < this->Parts - 1 && this->InPart > 0 &&
      (this->Remaining <= this->Parts - 1 - this->Current ||
        this->Cumulated + 0.5 * w > this->Threshold);
  }

  /// Part of the next tet of the walk, of work w: a new one if Opens(w), or
  /// if `open` (a walk that decided to start a part at this tet).
  int Take(double w, bool open = false)
  {
    if (this->Current < this->Parts - 1 && this->InPart > 0)
    {
      if (open || this->Opens(w))
      {
        ++this->Current;
        this->InPart = 0;
        this->Threshold = this->Total * (this->Current + 1) / this->Parts;
      }
    }
    this->Cumulated += w;
    ++this->InPart;
    --this->Remaining;
    return this->Current;
  }

private:
  double Total;
  int Parts;
  Index Remaining;
  double Threshold; // of the current part: (Current + 1) Total / Parts
  int Current = 0;
  Index InPart = 0;
  double Cumulated = 0.0;
};

/// Checks the input; returns the total work (negative on error) and, in
/// `sorted`, whether the live tets are in TetsByMinVertex order already (as
/// HilbertRenumber and ExtractTets leave them): the walks then run over the
/// tet slots, and the order list (a counting sort) is not built; in `ones`,
/// whether every live tet's work is exactly 1 (the filter's default when
/// there is no work array), so that the cut, the correction and the
/// balancing count tets instead of reading the array. One pass over the
/// tets, which skips the hole test when there are no holes.
double CheckInput(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  std::string& error, bool& sorted, bool& ones)
{
  std::ostringstream out;
  const Index nt = mesh.TetCapacity();
  if (numberOfParts < 1)
    out << "the number of parts must be at least 1 (got " << numberOfParts << ")";
  else if (mesh.TetCapacity() > 0 && !mesh.HasAdjacency())
    out << "the mesh adjacency is not built (call BuildAdjacency)";
  else if (work.size() != static_cast<std::size_t>(nt))
    out << "the work has " << work.size() << " values for " << nt << " tet slots";
  double total = 0.0;
  Index bad = InvalidIndex;
  if (out.tellp() == 0)
  {
    // One branch-light pass; the offending tet is looked for only on failure.
    const bool holes = mesh.NumberOfTets() < nt;
    bool allFine = true;
    sorted = true;
    ones = true;
    Index last = 0; // smallest vertex of the previous live tet
    for (Index t = 0; t < nt; ++t)
    {
      if (holes && !mesh.IsTetAlive(t))
        continue;
      const Index* v = mesh.Tet(t);
      const Index m = std::min(std::min(v[0], v[1]), std::min(v[2], v[3]));
      sorted &= m >= last;
      last = m;
      const double w = work[t];
      allFine &= w >= 0 && w <= std::numeric_limits<double>::max(); // false for NaN
      ones &= w == 1.0;
      total += w;
    }
    for (Index t = 0; !allFine && bad == InvalidIndex && t < nt; ++t)
      if (mesh.IsTetAlive(t) && !(work[t] >= 0 && std::isfinite(work[t])))
        bad = t;
  }
  if (bad != InvalidIndex)
  {
    const double w = work[bad];
    out << "the work of tet " << bad << " is "
        << (std::isnan(w) ? "NaN" : std::isinf(w) ? "infinite" : "negative");
    if (w < 0 && std::isfinite(w))
      out << " (" << w << ")";
  }
  if (out.tellp() == 0 && numberOfParts > mesh.NumberOfTets())
    out << "more parts (" << numberOfParts << ") than tets (" << mesh.NumberOfTets() << ")";
  if (out.tellp() == 0 && !std::isfinite(total))
    out << "the total work overflows";
  error = out.str();
  return error.empty() ? total : -1.0;
}

/// Work of a tet: one value per slot, or 1 for every tet (`values` null).
struct WorkOf
{
  const double* values;
  double operator()(Index t) const { return this->values ? this->values[t] : 1.0; }
};

/// The cut as tets are taken: the cutter, and per part its first tet, its
/// size and its work, so that neither the correction nor the result needs
/// another pass over the mesh.
struct CutState
{
  WorkCutter cutter;
  PartSeeds seeds;
  std::vector<double> partWork;

  CutState(double total, int parts, Index tets)
    : cutter(total, parts, tets)
    , partWork(parts, 0.0)
  {
    this->seeds.tet.assign(parts, InvalidIndex);
    this->seeds.count.assign(parts, 0);
  }
  int Take(Index t, double w, bool open = false)
  {
    const int p = this->cutter.Take(w, open);
    if (this->seeds.count[p]++ == 0)
      this->seeds.tet[p] = t;
    this->partWork[p] += w;
    return p;
  }
};

/// Breadth-first walk. The FIFO front restarts from `nextRoot()` (the first
/// unassigned tet in min-vertex order) when it empties; with `restart`, it
/// is also reset whenever a part is full: the popped head roots the new
/// part, the rest is dropped; with `sweep` too, `nextRoot()` roots it instead
/// (the head goes back with the rest). The front is marked in `part` itself
/// (Queued), so no per-tet flags are allocated; dropped tets go back to -1.
/// Every enqueue follows the assignment of a neighbour, so O(4 n) in all.
///
/// With `restart` the walk also lists the components of the parts in
/// `state.seeds.components`: every tet it takes is a face neighbour of an
/// earlier tet of the same component, and a front that runs dry within a
/// part has reached every free neighbour of its component, so the next root
/// of that part starts one that touches none of its earlier ones. (Without
/// restart, a part grows from the front its predecessor left, so its tets
/// are not found root by root.)
template <class NextRoot>
void WalkFront(const TetMesh& mesh, WorkOf w, bool restart, bool sweep, CutState& state,
  std::vector<int>& part, NextRoot nextRoot)
{
  constexpr int Queued = -2;
  const Index* neighbours = mesh.tetNeighbors.data();
  std::vector<Index> queue;
  std::size_t head = 0;
  const Index live = mesh.NumberOfTets();
  std::vector<PartSeeds::Component>& components = state.seeds.components;
  components.clear();
  for (Index assigned = 0; assigned < live; ++assigned)
  {
    bool root = false; // t starts a component (if its part does not already)
    if (head == queue.size())
    {
      queue.assign(1, nextRoot()); // nothing is queued now: every tet is -1 or assigned
      part[queue[0]] = Queued;
      head = 0;
      root = true;
    }
    else if (head > 4096 && 2 * head > queue.size())
    {
      // One front would keep every tet it ever held: drop the popped half.
      queue.erase(queue.begin(), queue.begin() + head);
      head = 0;
    }
    // The order jumps around memory: fetch the links and work of the tets
    // ahead, then the parts of their neighbours (as CorrectComponents does).
    if (head + 64 < queue.size())
    {
      Prefetch(neighbours + 4 * std::size_t(queue[head + 64]));
      if (w.values)
        Prefetch(w.values + queue[head + 64]);
    }
    if (head + 16 < queue.size())
    {
      const Index* ahead = neighbours + 4 * std::size_t(queue[head + 16]);
      for (int f = 0; f < 4; ++f)
        Prefetch(part.data() + (ahead[f] >> 2)); // -1 >> 2 is -1: a harmless address
    }
    Index t = queue[head++];
    bool open = false;
    if (sweep && state.cutter.Opens(w(t)))
    {
      // The new part starts where the sweep is, at the first free tet in
      // min-vertex order: pockets the fronts left behind are filled first.
      part[t] = -1;
      for (std::size_t h = head; h < queue.size(); ++h)
        part[queue[h]] = -1;
      t = nextRoot();
      queue.assign(1, t);
      head = 1;
      open = true;
    }
    const int previous = state.cutter.Part();
    const double wt = w(t);
    part[t] = state.Take(t, wt, open);
    if (restart && part[t] != previous)
    {
      for (std::size_t h = head; h < queue.size(); ++h)
        part[queue[h]] = -1;
      queue.clear();
      head = 0;
      root = true;
    }
    if (restart)
    {
      if (root)
        components.push_back({ part[t], t, 0, 0.0, t });
      PartSeeds::Component& c = components.back();
      ++c.count;
      c.work += wt;
      c.key = t < c.key ? t : c.key;
    }
    for (int f = 0; f < 4; ++f)
    {
      const Index n = neighbours[4 * std::size_t(t) + f];
      if (n != InvalidIndex && part[n >> 2] == -1)
      {
        part[n >> 2] = Queued;
        queue.push_back(n >> 2);
      }
    }
  }
}

std::vector<double> SumPerPart(const std::vector<int>& part, WorkOf w, int numberOfParts)
{
  std::vector<double> sums(numberOfParts, 0.0);
  for (std::size_t t = 0; t < part.size(); ++t)
    if (part[t] >= 0)
      sums[part[t]] += w(static_cast<Index>(t));
  return sums;
}

/// The cut into `result` (part, cutWork, unitWork) and the seeds of its parts.
bool Cut(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  PartitionMethod method, PartitionResult& result, PartSeeds& seeds)
{
  std::vector<int> part; // keep the caller's memory: fresh pages are slow to touch
  part.swap(result.part);
  result = PartitionResult();
  bool sorted = false, ones = false;
  const double total = CheckInput(mesh, work, numberOfParts, result.error, sorted, ones);
  if (!result.error.empty())
    return false;
  const Index nt = mesh.TetCapacity();
  const Index live = mesh.NumberOfTets();
  result.unitWork = total == 0.0;
  // Work of exactly 1 everywhere is the same cut as counting tets (the sums
  // are the same integers), without the loads from the array.
  const bool countTets = result.unitWork || ones;
  const WorkOf w{ countTets ? nullptr : work.data() };
  CutState state(countTets ? double(live) : total, numberOfParts, live);
  std::vector<Index> order;
  if (!sorted)
    order = TetsByMinVertex(mesh);
  if (method == PartitionMethod::Hilbert && sorted)
  {
    ReserveHuge(part, nt);
    part.resize(nt); // every slot is written
    if (live < nt)
      for (Index t = 0; t < nt; ++t)
        part[t] = mesh.IsTetAlive(t) ? state.Take(t, w(t)) : -1;
    else
      for (Index t = 0; t < nt; ++t)
        part[t] = state.Take(t, w(t));
  }
  else if (method == PartitionMethod::Hilbert)
  {
    ReserveHuge(part, nt);
    part.assign(nt, -1);
    for (const Index t : order)
      part[t] = state.Take(t, w(t));
  }
  else
  {
    ReserveHuge(part, nt);
    part.assign(nt, -1);
    const bool sweep = method == PartitionMethod::BFSRestartHilbert;
    const bool restart = sweep || method == PartitionMethod::BFSRestart;
    Index cursor = 0; // every live tet before it is assigned
    if (sorted)
      WalkFront(mesh, w, restart, sweep, state, part, [&] {
        while (!mesh.IsTetAlive(cursor) || part[cursor] >= 0)
          ++cursor;
        return cursor;
      });
    else
      WalkFront(mesh, w, restart, sweep, state, part, [&] {
        while (part[order[cursor]] >= 0)
          ++cursor;
        return order[cursor];
      });
  }
  result.part.swap(part);
  result.cutWork = state.partWork;
  result.partWork = state.partWork;
  seeds = std::move(state.seeds);
  seeds.work = state.partWork;
  seeds.countTets = countTets;
  return true;
}
} // namespace

const char* PartitionMethodName(PartitionMethod method)
{
  switch (method)
  {
    case PartitionMethod::Hilbert:
      return "Hilbert";
    case PartitionMethod::BFS:
      return "BFS";
    case PartitionMethod::BFSRestart:
      return "BFSRestart";
    case PartitionMethod::BFSRestartHilbert:
      return "BFSRestartHilbert";
  }
  return "unknown";
}

bool ParsePartitionMethod(const std::string& name, PartitionMethod& method)
{
  for (const PartitionMethod m :
    { PartitionMethod::Hilbert, PartitionMethod::BFS, PartitionMethod::BFSRestart,
      PartitionMethod::BFSRestartHilbert })
  {
    if (name == PartitionMethodName(m))
    {
      method = m;
      return true;
    }
  }
  return false;
}

bool CutTets(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  PartitionMethod method, PartitionResult& result)
{
  PartSeeds seeds;
  return Cut(mesh, work, numberOfParts, method, result, seeds);
}

bool PartitionTets(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  PartitionMethod method, PartitionResult& result)
{
  PartSeeds seeds;
  if (!Cut(mesh, work, numberOfParts, method, result, seeds))
    return false;
  const double* w = seeds.countTets ? nullptr : work.data();
  CorrectComponents(mesh, w, numberOfParts, result.part, result.componentsBefore,
    result.componentsAfter, &seeds, &result.partWork);
  result.correctedWork = result.partWork;
  BalanceParts(mesh, w, numberOfParts, result.part, result.partWork, DefaultBalanceTolerance,
    &result.balance);
  // Exact sums again after moves of fractional work; counted tets are exact.
  if (result.balance.movedTets > 0 && w != nullptr)
    result.partWork = SumPerPart(result.part, WorkOf{ w }, numberOfParts);
  return true;
}

std::vector<std::int64_t> CountInterfaceFaces(
  const TetMesh& mesh, const std::vector<int>& part, int numberOfParts)
{
  const Index nt = mesh.TetCapacity();
  if (mesh.TetCapacity() > 0 && !mesh.HasAdjacency())
    throw std::invalid_argument("CountInterfaceFaces needs the mesh adjacency");
  if (part.size() != static_cast<std::size_t>(nt))
    throw std::invalid_argument("CountInterfaceFaces: one part per tet slot expected");
  std::vector<std::int64_t> faces(std::max(numberOfParts, 0), 0);
  for (Index t = 0; t < nt; ++t)
  {
    const int p = part[t];
    if (!mesh.IsTetAlive(t) || p < 0)
      continue;
    if (p >= numberOfParts)
      throw std::invalid_argument("CountInterfaceFaces: part of tet " + std::to_string(t) +
        " is not below the number of parts");
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      if (n != InvalidIndex && part[n] >= 0 && part[n] != p)
        ++faces[p];
    }
  }
  return faces;
}

PartSummary SummarizeParts(const TetMesh& mesh, const std::vector<int>& part, int numberOfParts)
{
  const Index nt = mesh.TetCapacity();
  if (mesh.TetCapacity() > 0 && !mesh.HasAdjacency())
    throw std::invalid_argument("SummarizeParts needs the mesh adjacency");
  if (part.size() != static_cast<std::size_t>(nt))
    throw std::invalid_argument("SummarizeParts: one part per tet slot expected");
  PartSummary summary;
  summary.interfaceFaces.assign(std::max(numberOfParts, 0), 0);
  summary.trianglePart.assign(mesh.TriangleCapacity(), -1);
  const TriangleBuckets known(mesh);
  std::vector<char> found(mesh.TriangleCapacity(), 0);
  Index open = known.Size();
  const Index* neighbours = mesh.tetNeighbors.data();
  const auto lookUp = [&](Index t, int f, int p)
  {
    const Index* v = mesh.Tet(t);
    Index a = v[TetMesh::FaceVertex(f, 0)], b = v[TetMesh::FaceVertex(f, 1)],
          c = v[TetMesh::FaceVertex(f, 2)];
    SortThree(a, b, c);
    known.ForEach(a, b, c, [&](Index s) {
      if (!found[s])
      {
        found[s] = 1;
        summary.trianglePart[s] = p;
        --open;
      }
    });
  };
  // In tet order, so that a triangle gets the part of its smallest tet, as
  // with TetOfEachTriangle; boundary faces (one tet) first.
  for (Index t = 0; t < nt; ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const int p = part[t];
    if (p >= numberOfParts)
      throw std::invalid_argument("SummarizeParts: part of tet " + std::to_string(t) +
        " is not below the number of parts");
    for (int f = 0; f < 4; ++f)
    {
      const Index n = neighbours[4 * std::size_t(t) + f];
      if (n == InvalidIndex)
      {
        if (open > 0)
          lookUp(t, f, p);
      }
      else if (p >= 0 && part[n >> 2] >= 0 && part[n >> 2] != p)
        ++summary.interfaceFaces[p];
    }
  }
  for (Index t = 0; open > 0 && t < nt; ++t)
    if (mesh.IsTetAlive(t))
      for (int f = 0; f < 4; ++f)
        if (neighbours[4 * std::size_t(t) + f] != InvalidIndex)
          lookUp(t, f, part[t]);
  return summary;
}
} // namespace paraadapt

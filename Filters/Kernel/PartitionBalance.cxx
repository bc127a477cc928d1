#include "PartitionBalance.h"

#include "HugePages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace paraadapt
{
namespace
{
constexpr int MaxPasses = 24;
/// Effort bound: the work moved (undone passes aside) stays below this many
/// times the work over the caps at the start. Cubes and their interface
/// meshes need 2-4; work that must cross tens of parts may stop short.
constexpr double MaxMovedPerExcess = 6.0;
/// Passes must lower the work over the caps by this many tets' work, or the
/// balancing stops after a few: the rest is beyond what moves can fix.
constexpr double MinProgress = 1.0;
constexpr int MaxIdlePasses = 3;
/// A pass that raises the work held over the targets, or the largest part
/// over the largest at the start, is undone, and the next one sends this
/// fraction of the flows (which halves at each undo).
constexpr double UndoStep = 0.5;
/// A pass aims at parts below mean * (1 + CapShare * (tolerance - 1)): the
/// rest of the tolerance absorbs what the fronts miss, and is the room the
/// last smoothing fills.
constexpr double CapShare = 0.5;
/// A pair of parts that carried less than half its flow has its conductance
/// scaled by what it carried (at least by this), so the next pass routes the
/// work through interfaces that can take it.
constexpr double MinDamping = 0.05;

struct WorkOf
{
  const double* values;
  double operator()(Index t) const { return this->values ? this->values[t] : 1.0; }
};

/// The parts' adjacency for one pass, read from the boundary tets: for each
/// part p, entries k in [offsets[p], offsets[p+1]) give a neighbour part,
/// the faces they share, and (in `seeds`, from seedBegin[k] to
/// seedBegin[k+1]) the tets of p that touch it, by increasing id.
struct PartGraph
{
  std::vector<int> offsets{ 0 };
  std::vector<int> neighbour;
  std::vector<double> faces;
  std::vector<double> conductance; // faces, damped where flows got stuck
  std::vector<Index> seedBegin{ 0 };
  std::vector<Index> seeds;
};

/// Tets waiting to move: by layer (the seeds on the interface are layer 0,
/// the neighbours a move exposes are one layer further), then by gain in
/// interface faces (faces on the receiver minus faces on the sender), first
/// come first served within both. Layers keep the front parallel to the
/// interface, so a thin piece of mesh is cut across rather than peeled along;
/// gains fill the front's hollows first, as in Fiduccia-Mattheyses.
class FrontQueue
{
public:
  static constexpr int Lowest = -4, Highest = 4, Gains = Highest - Lowest + 1;
  void Clear()
  {
    for (int k = 0; k < 2 * Gains; ++k)
    {
      this->Buckets[k].clear();
      this->Heads[k] = 0;
    }
    this->Current = 0;
  }
  /// In the current layer (a seed, or a tet whose gain fell), or the next.
  void Push(Index t, int gain, bool nextLayer)
  {
    this->Buckets[(this->Current ^ int(nextLayer)) * Gains + gain - Lowest].push_back(t);
  }
  /// The best of the current layer; once it is done, the next one's.
  bool Pop(Index& t, int& gain)
  {
    for (int round = 0; round < 2; ++round, this->Current ^= 1)
    {
      for (int b = Gains - 1; b >= 0; --b)
      {
        const int k = this->Current * Gains + b;
        if (this->Heads[k] < this->Buckets[k].size())
        {
          t = this->Buckets[k][this->Heads[k]++];
          gain = b + Lowest;
          return true;
        }
        this->Buckets[k].clear(); // done: free for the layer after next
        this->Heads[k] = 0;
      }
    }
    return false;
  }

private:
  std::vector<Index> Buckets[2 * Gains];
  std::size_t Heads[2 * Gains] = {};
  int Current = 0;
};

class Balancer
{
public:
  Balancer(const TetMesh& mesh, WorkOf work, int parts, std::vector<int>& part,
    std::vector<double>& partWork)
    : Mesh(mesh)
    , Work(work)
    , Parts(parts)
    , Part(part)
    , PartWork(partWork)
    , Boundary(parts)
    , SortedSize(parts, 0)
    , Slot(parts, -1)
  {
  }

  /// Runs the passes; returns whether every part ended within tolerance.
  bool Run(double tolerance, BalanceStats& stats);

private:
  int Gain(Index t, int from, int to) const;
  bool OnBoundary(Index t, Index except) const;
  bool Linked(Index t, int f1, int f2, int p) const;
  bool CanLeave(Index t, int p) const;
  void FindBoundary();
  void TidyBoundary(int p);
  void BuildGraph(PartGraph& g);
  void SetGroups(const PartGraph& g, double tolerance);
  void SetTargets();
  std::vector<double> Potentials(const PartGraph& g) const;
  bool Detach(Index t, int p, double room, double& work);
  void Move(Index t, int from, int to, BalanceStats& stats);
  double Send(int from, int to, double amount, const Index* seeds, const Index* seedsEnd,
    BalanceStats& stats);
  void Pass(const PartGraph& g, double step, BalanceStats& stats);
  void Undo(std::size_t size, const std::vector<double>& partWork, BalanceStats& stats);
  void Smooth(BalanceStats& stats);

  const TetMesh& Mesh;
  WorkOf Work;
  int Parts;
  std::vector<int>& Part;
  std::vector<double>& PartWork;
  std::vector<std::vector<Index>> Boundary; // per part: its tets on a boundary, and stale ones
  std::vector<std::size_t> SortedSize;      // per part: the sorted prefix of its list
  std::vector<int> Slot;                    // per part: a bucket while BuildGraph reads a part
  FrontQueue Queue;                         // a front, reused
  std::vector<Index> Walk;                  // Detach's walk, reused
  std::vector<Index> Pieces;                // what Detach found
  std::vector<int> Stamp;                   // per tet, Detach's marks (allocated on first use)
  int Stamps = 0;
  std::vector<std::pair<int, Index>> Touch; // a part's (neighbour part, tet) pairs, reused
  std::map<std::pair<int, int>, double> Damping; // per pair of parts (smaller first), if < 1
  std::vector<int> Group;                   // per part: its group of parts linked by faces
  std::vector<double> Mean;                 // per part: the mean work of its group
  std::vector<double> Cap;                  // per part: what it may hold at the end of a pass
  std::vector<double> Limit;                // per part: what it may hold at the end (mean * tolerance)
  std::vector<double> Target;               // per part: what this pass aims at
  std::vector<std::pair<Index, int>> Log;   // every move kept: tet, part it left
  double Budget = 0.0;                      // work that may still move (MaxMovedPerExcess)
  double TetWork = 1.0;                     // mean work of a tet: flows below half of it wait
};

/// Faces of t on part `to` minus faces on part `from`, or Lowest - 1 when t
/// does not touch `to`.
int Balancer::Gain(Index t, int from, int to) const
{
  int on = 0, off = 0;
  for (int f = 0; f < 4; ++f)
  {
    const Index n = this->Mesh.NeighborTet(t, f);
    if (n != InvalidIndex)
    {
      on += this->Part[n] == to;
      off += this->Part[n] == from;
    }
  }
  return on > 0 ? on - off : FrontQueue::Lowest - 1;
}

/// Whether t has a face on another part (>= 0) than its own, not counting
/// the face shared with `except`.
bool Balancer::OnBoundary(Index t, Index except) const
{
  for (int f = 0; f < 4; ++f)
  {
    const Index n = this->Mesh.NeighborTet(t, f);
    if (n != InvalidIndex && n != except && this->Part[n] >= 0 && this->Part[n] != this->Part[t])
      return true;
  }
  return false;
}

/// Whether the neighbours of t through faces f1 and f2 (both of part p) are
/// linked without t by tets of p turning around the edge the faces share.
bool Balancer::Linked(Index t, int f1, int f2, int p) const
{
  const TetMesh& m = this->Mesh;
  Index edge[2];
  for (int k = 0, e = 0; k < 4; ++k)
    if (k != f1 && k != f2)
      edge[e++] = m.Tet(t)[k];
  const Index goal = m.NeighborTet(t, f2);
  Index link = m.tetNeighbors[4 * std::size_t(t) + f1];
  for (int step = 0; step < 64; ++step) // an edge has far fewer tets
  {
    const Index cur = link >> 2, entered = link & 3;
    if (cur == goal)
      return true;
    if (cur == t || this->Part[cur] != p)
      return false;
    // Leave through the other face holding the edge: the one opposite the
    // vertex that is neither on the edge nor opposite the face entered.
    const Index* v = m.Tet(cur);
    int exit = 0;
    while (exit < 4 && (exit == entered || v[exit] == edge[0] || v[exit] == edge[1]))
      ++exit;
    link = exit < 4 ? m.tetNeighbors[4 * std::size_t(cur) + exit] : InvalidIndex;
    if (link == InvalidIndex)
      return false;
  }
  return false;
}

/// Whether part p stays connected without t, by a quick local test: t has
/// a face neighbour of p, and all such neighbours are linked around the
/// edges between their faces. (Detach answers when this one cannot.)
bool Balancer::CanLeave(Index t, int p) const
{
  int same[4], root[4];
  int count = 0;
  for (int f = 0; f < 4; ++f)
  {
    const Index n = this->Mesh.NeighborTet(t, f);
    if (n != InvalidIndex && this->Part[n] == p)
    {
      root[count] = count;
      same[count++] = f;
    }
  }
  if (count <= 1)
    return count == 1; // alone, t is a component: it would vanish
  int groups = count;
  for (int a = 0; a < count; ++a)
  {
    for (int b = a + 1; b < count; ++b)
    {
      int ra = a, rb = b;
      while (root[ra] != ra)
        ra = root[ra];
      while (root[rb] != rb)
        rb = root[rb];
      if (ra != rb && this->Linked(t, same[a], same[b], p))
      {
        root[rb] = ra;
        --groups;
      }
    }
  }
  return groups == 1;
}

/// The one pass over the mesh: the tets with a face on another part.
void Balancer::FindBoundary()
{
  const Index nt = this->Mesh.TetCapacity();
  const bool holes = this->Mesh.NumberOfTets() < nt;
  const Index* neighbours = this->Mesh.tetNeighbors.data();
  for (Index t = 0; t < nt; ++t)
  {
    const int p = this->Part[t];
    if (p < 0 || (holes && !this->Mesh.IsTetAlive(t)))
      continue;
    bool foreign = false;
    for (int f = 0; f < 4; ++f)
    {
      const Index n = neighbours[4 * std::size_t(t) + f];
      const int q = n == InvalidIndex ? p : this->Part[n >> 2];
      foreign |= q >= 0 && q != p;
    }
    if (foreign)
      this->Boundary[p].push_back(t);
  }
  const double total = std::accumulate(this->PartWork.begin(), this->PartWork.end(), 0.0);
  const Index live = this->Mesh.NumberOfTets();
  this->TetWork = live > 0 && total > 0 ? total / live : 1.0;
}

/// Sorts part p's boundary list (the prefix sorted at the last pass, then
/// what was appended since), drops repeats, tets that left p and tets no
/// longer on a boundary, and lists in Touch the (other part, tet) of every
/// face p shares with another part, by increasing tet.
void Balancer::TidyBoundary(int p)
{
  std::vector<Index>& list = this->Boundary[p];
  const auto middle = list.begin() + this->SortedSize[p];
  std::sort(middle, list.end());
  std::inplace_merge(list.begin(), middle, list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
  this->Touch.clear();
  std::size_t kept = 0;
  for (const Index t : list)
  {
    if (this->Part[t] != p)
      continue;
    const std::size_t before = this->Touch.size();
    for (int f = 0; f < 4; ++f)
    {
      const Index n = this->Mesh.NeighborTet(t, f);
      if (n != InvalidIndex && this->Part[n] >= 0 && this->Part[n] != p)
        this->Touch.emplace_back(this->Part[n], t);
    }
    if (this->Touch.size() > before)
      list[kept++] = t;
  }
  list.resize(kept);
  this->SortedSize[p] = kept;
}

/// Reads the parts' adjacency off their boundary lists (tidied first), in
/// time linear in their length: Touch is bucketed by neighbour part.
void Balancer::BuildGraph(PartGraph& g)
{
  g = PartGraph();
  std::vector<int> others, count;
  std::vector<Index> bucket;
  for (int p = 0; p < this->Parts; ++p)
  {
    this->TidyBoundary(p);
    others.clear();
    for (const auto& touch : this->Touch)
    {
      if (this->Slot[touch.first] < 0)
      {
        this->Slot[touch.first] = 0;
        others.push_back(touch.first);
      }
    }
    std::sort(others.begin(), others.end());
    count.assign(others.size() + 1, 0);
    for (std::size_t r = 0; r < others.size(); ++r)
      this->Slot[others[r]] = static_cast<int>(r);
    for (const auto& touch : this->Touch)
      ++count[this->Slot[touch.first] + 1];
    for (std::size_t r = 0; r < others.size(); ++r)
      count[r + 1] += count[r];
    bucket.resize(this->Touch.size());
    for (const auto& touch : this->Touch) // stable: tets stay in increasing order
      bucket[count[this->Slot[touch.first]]++] = touch.second;
    for (std::size_t r = 0, i = 0; r < others.size(); ++r)
    {
      const int q = others[r];
      const std::size_t end = count[r];
      g.neighbour.push_back(q);
      g.faces.push_back(double(end - i));
      const auto damped = this->Damping.find({ std::min(p, q), std::max(p, q) });
      g.conductance.push_back(
        g.faces.back() * (damped == this->Damping.end() ? 1.0 : damped->second));
      for (; i < end; ++i)
        if (g.seeds.size() == std::size_t(g.seedBegin.back()) || g.seeds.back() != bucket[i])
          g.seeds.push_back(bucket[i]);
      g.seedBegin.push_back(static_cast<Index>(g.seeds.size()));
      this->Slot[q] = -1;
    }
    g.offsets.push_back(static_cast<int>(g.neighbour.size()));
  }
}

/// Groups of parts linked by faces each balance to their own mean. Moves
/// never change the groups (a part never leaves a piece of the mesh, and
/// enters one only next to its own tets), so this is done once.
void Balancer::SetGroups(const PartGraph& g, double tolerance)
{
  this->Group.assign(this->Parts, -1);
  this->Mean.assign(this->Parts, 0.0);
  std::vector<int> members;
  for (int root = 0, groups = 0; root < this->Parts; ++root)
  {
    if (this->Group[root] >= 0)
      continue;
    members.assign(1, root);
    this->Group[root] = groups;
    double sum = 0.0;
    for (std::size_t h = 0; h < members.size(); ++h)
    {
      const int p = members[h];
      sum += this->PartWork[p];
      for (int k = g.offsets[p]; k < g.offsets[p + 1]; ++k)
      {
        if (this->Group[g.neighbour[k]] < 0)
        {
          this->Group[g.neighbour[k]] = groups;
          members.push_back(g.neighbour[k]);
        }
      }
    }
    for (const int p : members)
      this->Mean[p] = sum / members.size();
    ++groups;
  }
  this->Cap.resize(this->Parts);
  this->Limit.resize(this->Parts);
  for (int p = 0; p < this->Parts; ++p)
  {
    this->Cap[p] = this->Mean[p] * (1.0 + CapShare * (tolerance - 1.0));
    this->Limit[p] = this->Mean[p] * tolerance;
  }
}

/// The pass's targets: a part over its cap is brought down to it, and the
/// work over the caps is shared among the other parts of its group in
/// proportion to their room under the cap. Parts move only what the
/// tolerance needs, not all the way to the mean: fewer moves, fewer fronts.
void Balancer::SetTargets()
{
  const int groups = 1 + *std::max_element(this->Group.begin(), this->Group.end());
  std::vector<double> over(groups, 0.0), room(groups, 0.0);
  for (int p = 0; p < this->Parts; ++p)
  {
    const double d = this->PartWork[p] - this->Cap[p];
    (d > 0 ? over : room)[this->Group[p]] += std::abs(d);
  }
  this->Target.resize(this->Parts);
  for (int p = 0; p < this->Parts; ++p)
  {
    const int k = this->Group[p];
    const double d = this->PartWork[p] - this->Cap[p];
    const double share = room[k] > 0 ? std::min(1.0, over[k] / room[k]) : 0.0;
    this->Target[p] = d > 0 ? this->Cap[p] : this->PartWork[p] - d * share;
  }
}

/// Potentials x with L x = work - target, L the Laplacian of the parts
/// weighted by their shared faces: the flow c_pq (x_p - x_q) then brings
/// every part to its target with the least sum of flow^2 / c over the
/// adjacencies. Conjugate gradients; each group's right-hand side sums to 0.
std::vector<double> Balancer::Potentials(const PartGraph& g) const
{
  const int n = this->Parts;
  std::vector<double> x(n, 0.0), r(n), d(n), ld(n);
  for (int p = 0; p < n; ++p)
    r[p] = this->PartWork[p] - this->Target[p];
  d = r;
  auto dot = [n](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (int p = 0; p < n; ++p)
      s += a[p] * b[p];
    return s;
  };
  double rr = dot(r, r);
  const double stop = 1e-24 * rr;
  for (int iteration = 0; iteration < 4 * n + 100 && rr > stop; ++iteration)
  {
    for (int p = 0; p < n; ++p)
    {
      double s = 0.0;
      for (int k = g.offsets[p]; k < g.offsets[p + 1]; ++k)
        s += g.conductance[k] * (d[p] - d[g.neighbour[k]]);
      ld[p] = s;
    }
    const double curvature = dot(d, ld);
    if (!(curvature > 0))
      break;
    const double alpha = rr / curvature;
    for (int p = 0; p < n; ++p)
    {
      x[p] += alpha * d[p];
      r[p] -= alpha * ld[p];
    }
    const double next = dot(r, r);
    for (int p = 0; p < n; ++p)
      d[p] = r[p] + next / rr * d[p];
    rr = next;
  }
  return x;
}

/// When t cannot leave part p without splitting it: whether all the pieces
/// it would cut off but one are small, in which case they (in `Pieces`, of
/// work `work` at most `room`) can leave with it, next to it, and p keeps
/// the rest, in one piece. Each piece is walked from one of t's neighbours
/// in p, at most DetachTets tets: a walk that grows past that, or a piece
/// too heavy to go, stays; a walk that meets one that stays is part of it.
bool Balancer::Detach(Index t, int p, double room, double& work)
{
  constexpr std::size_t DetachTets = 64;
  if (this->Stamp.empty() || this->Stamps > std::numeric_limits<int>::max() - 8)
  {
    ReserveHuge(this->Stamp, this->Mesh.TetCapacity());
    this->Stamp.assign(this->Mesh.TetCapacity(), 0);
    this->Stamps = 0;
  }
  const int base = this->Stamps + 1; // marks t; its walks mark base + 1 to base + 4
  this->Stamps += 5;
  this->Stamp[t] = base;
  this->Pieces.clear();
  work = 0.0;
  int staying = 0; // pieces that stay with p, as far as the walks tell
  std::vector<Index>& walk = this->Walk;
  for (int f = 0; f < 4; ++f)
  {
    const int id = base + 1 + f;
    const Index n = this->Mesh.NeighborTet(t, f);
    if (n == InvalidIndex || this->Part[n] != p || this->Stamp[n] >= base)
      continue; // not in p, or in a piece walked already
    walk.assign(1, n);
    this->Stamp[n] = id;
    double pieceWork = this->Work(n);
    bool met = false;
    for (std::size_t h = 0; h < walk.size() && !met && walk.size() <= DetachTets; ++h)
    {
      for (int g = 0; g < 4; ++g)
      {
        const Index m = this->Mesh.NeighborTet(walk[h], g);
        if (m == InvalidIndex || this->Part[m] != p || this->Stamp[m] == id || m == t)
          continue;
        if (this->Stamp[m] > base) // an earlier walk: one that stays (the others are whole)
        {
          met = true;
          break;
        }
        this->Stamp[m] = id;
        walk.push_back(m);
        pieceWork += this->Work(m);
      }
    }
    if (met)
      continue;
    if (walk.size() > DetachTets || work + pieceWork > room)
    {
      if (++staying > 1)
        return false; // two pieces stay: t holds them together
      continue;
    }
    this->Pieces.insert(this->Pieces.end(), walk.begin(), walk.end());
    work += pieceWork;
  }
  return staying == 1; // none: all of p would leave with t
}

/// Moves tet t from part `from` to part `to`, and queues its neighbours of
/// `from` in the next layer of the front.
void Balancer::Move(Index t, int from, int to, BalanceStats& stats)
{
  this->Part[t] = to;
  this->Log.emplace_back(t, from);
  this->Boundary[to].push_back(t);
  for (int f = 0; f < 4; ++f)
  {
    const Index n = this->Mesh.NeighborTet(t, f);
    if (n != InvalidIndex && this->Part[n] == from)
    {
      this->Queue.Push(n, this->Gain(n, from, to), true); // again, if it waited
      if (!this->OnBoundary(n, t))
        this->Boundary[from].push_back(n); // new on a boundary: listed once
    }
  }
  ++stats.movedTets;
}

/// Moves about `amount` of work from part `from` to part `to`: a front that
/// starts on their interface (`seeds`) and grows into `from` as tets leave.
/// A tet whose leaving would split `from` takes along the pieces it would
/// cut off, if they are small (see Detach). Returns the work moved.
double Balancer::Send(int from, int to, double amount, const Index* seeds, const Index* seedsEnd,
  BalanceStats& stats)
{
  this->Queue.Clear();
  for (const Index* s = seeds; s != seedsEnd; ++s)
  {
    const int gain = this->Gain(*s, from, to);
    if (this->Part[*s] == from && gain >= FrontQueue::Lowest)
      this->Queue.Push(*s, gain, false);
  }
  amount = std::min(amount, this->Budget);
  double moved = 0.0;
  Index t;
  int queued;
  while (moved < amount && this->Queue.Pop(t, queued))
  {
    const int gain = this->Part[t] == from ? this->Gain(t, from, to) : FrontQueue::Lowest - 1;
    if (gain < queued)
    {
      if (gain >= FrontQueue::Lowest)
        this->Queue.Push(t, gain, false); // its neighbours moved: its place is lower now
      continue;
    }
    // Like the cut: a tet goes if its middle falls within the amount.
    const double w = this->Work(t);
    double along = 0.0;
    this->Pieces.clear();
    if (moved + 0.5 * w > amount ||
      (!this->CanLeave(t, from) && !this->Detach(t, from, amount - moved - w, along)))
      continue; // it waits for its neighbours to move
    this->Move(t, from, to, stats);
    for (const Index piece : this->Pieces)
      this->Move(piece, from, to, stats);
    moved += w + along;
  }
  this->PartWork[from] -= moved;
  this->PartWork[to] += moved;
  this->Budget -= moved;
  stats.movedWork += moved;
  return moved;
}

/// One pass: the flows, sent from the highest potential down; a part sends
/// through its narrower interfaces first, before its wider fronts eat them.
void Balancer::Pass(const PartGraph& g, double step, BalanceStats& stats)
{
  const std::vector<double> x = this->Potentials(g);
  std::vector<int> order(this->Parts);
  for (int p = 0; p < this->Parts; ++p)
    order[p] = p;
  std::stable_sort(order.begin(), order.end(), [&x](int a, int b) { return x[a] > x[b]; });
  std::vector<int> entries;
  for (const int p : order)
  {
    entries.clear();
    for (int k = g.offsets[p]; k < g.offsets[p + 1]; ++k)
      if (x[p] > x[g.neighbour[k]])
        entries.push_back(k);
    std::stable_sort(entries.begin(), entries.end(),
      [&g](int a, int b) { return g.faces[a] < g.faces[b]; });
    for (const int k : entries)
    {
      const int q = g.neighbour[k];
      const double flow = step * g.conductance[k] * (x[p] - x[q]);
      if (flow < 0.5 * this->TetWork)
        continue;
      const double moved = this->Send(p, q, flow, g.seeds.data() + g.seedBegin[k],
        g.seeds.data() + g.seedBegin[k + 1], stats);
      if (moved < 0.5 * flow)
      {
        const auto pair = std::make_pair(std::min(p, q), std::max(p, q));
        this->Damping.emplace(pair, 1.0).first->second *= std::max(moved / flow, MinDamping);
      }
    }
  }
}

/// The work parts hold over their caps: what balancing must move at least.
double Excess(const std::vector<double>& partWork, const std::vector<double>& cap)
{
  double excess = 0.0;
  for (std::size_t p = 0; p < partWork.size(); ++p)
    excess += std::max(0.0, partWork[p] - cap[p]);
  return excess;
}

/// Largest part work over its group's mean (1 for groups of no work).
double WorstRatio(const std::vector<double>& partWork, const std::vector<double>& mean)
{
  double worst = 0.0;
  for (std::size_t p = 0; p < partWork.size(); ++p)
    worst = std::max(worst, mean[p] > 0 ? partWork[p] / mean[p] : 1.0);
  return worst;
}

/// Back to the state when the log held `size` moves: the later ones in
/// reverse order, and the parts' work then. The boundary lists only grew
/// meanwhile, so they still hold every boundary tet.
void Balancer::Undo(std::size_t size, const std::vector<double>& partWork, BalanceStats& stats)
{
  double undone = 0.0;
  for (std::size_t i = this->Log.size(); i-- > size;)
  {
    this->Part[this->Log[i].first] = this->Log[i].second;
    undone += this->Work(this->Log[i].first);
  }
  this->Budget += undone;
  stats.movedWork -= undone;
  stats.movedTets -= static_cast<Index>(this->Log.size() - size);
  this->Log.resize(size);
  this->PartWork = partWork;
}

/// Last, the fronts' ragged edges: a boundary tet with more faces on a
/// neighbouring part than on its own joins it (the interface loses faces)
/// if that part stays within the tolerance and its own part stays connected.
/// The limit is the tolerance, not the lower cap the passes aim at: that
/// room takes a few percent more faces off (Documentation/Benchmarks.md).
/// Each move removes faces, so this ends; its front is the moved tets'
/// neighbours, and then the tets that found no room: a part gets room when
/// its own tets leave, so they are visited again while moves go on.
void Balancer::Smooth(BalanceStats& stats)
{
  std::vector<Index> queue, waiting;
  for (const std::vector<Index>& list : this->Boundary)
    queue.insert(queue.end(), list.begin(), list.end());
  Index movedAtRound = stats.movedTets;
  for (std::size_t head = 0;; ++head)
  {
    if (head == queue.size())
    {
      if (waiting.empty() || stats.movedTets == movedAtRound)
        break;
      queue.swap(waiting);
      waiting.clear();
      head = 0;
      movedAtRound = stats.movedTets;
    }
    const Index t = queue[head];
    const int p = this->Part[t];
    int part[4], faces[4], count = 0, own = 0;
    for (int f = 0; f < 4; ++f)
    {
      const Index n = this->Mesh.NeighborTet(t, f);
      const int q = n == InvalidIndex ? -1 : this->Part[n];
      own += q == p;
      if (q < 0 || q == p)
        continue;
      int k = 0;
      while (k < count && part[k] != q)
        ++k;
      if (k == count)
      {
        part[count] = q;
        faces[count++] = 0;
      }
      ++faces[k];
    }
    int best = -1;
    for (int k = 0; k < count; ++k)
      if (faces[k] > own && (best < 0 || faces[k] > faces[best] ||
                              (faces[k] == faces[best] && part[k] < part[best])))
        best = k;
    if (best < 0)
      continue;
    if (this->PartWork[part[best]] + this->Work(t) > this->Limit[part[best]])
    {
      waiting.push_back(t);
      continue;
    }
    if (!this->CanLeave(t, p))
      continue;
    const int q = part[best];
    this->Part[t] = q;
    this->PartWork[p] -= this->Work(t);
    this->PartWork[q] += this->Work(t);
    this->Boundary[q].push_back(t);
    ++stats.movedTets;
    stats.movedWork += this->Work(t);
    for (int f = 0; f < 4; ++f)
    {
      const Index n = this->Mesh.NeighborTet(t, f);
      if (n != InvalidIndex && this->Part[n] >= 0)
        queue.push_back(n);
    }
  }
}

bool Balancer::Run(double tolerance, BalanceStats& stats)
{
  this->FindBoundary();
  PartGraph g;
  this->BuildGraph(g);
  this->SetGroups(g, tolerance);
  const std::vector<double> atStart = this->PartWork;
  const double worstAtStart = WorstRatio(this->PartWork, this->Mean);
  double excess = Excess(this->PartWork, this->Cap);
  this->Budget = MaxMovedPerExcess * excess;
  double step = 1.0;
  int pass = 0;
  for (int idle = 0; WorstRatio(this->PartWork, this->Mean) > tolerance &&
       pass < MaxPasses && idle < MaxIdlePasses && this->Budget >= this->TetWork;
       ++pass)
  {
    if (pass > 0)
      this->BuildGraph(g);
    const std::size_t logged = this->Log.size();
    const std::vector<double> work = this->PartWork;
    this->SetTargets();
    this->Pass(g, step, stats);
    const double now = Excess(this->PartWork, this->Cap);
    if (now > excess) // worse: undone, and the next pass goes half as far
    {
      this->Undo(logged, work, stats);
      step *= UndoStep;
      ++idle;
      continue;
    }
    idle = now > excess - MinProgress * this->TetWork ? idle + 1 : 0;
    excess = now;
  }
  stats.passes = pass;
  // Passes may overshoot on the way; the end must not be worse than the start.
  if (WorstRatio(this->PartWork, this->Mean) > worstAtStart)
    this->Undo(0, atStart, stats);
  else if (!this->Log.empty())
    this->Smooth(stats);
  return WorstRatio(this->PartWork, this->Mean) <= tolerance;
}

double Imbalance(const std::vector<double>& partWork)
{
  const double total = std::accumulate(partWork.begin(), partWork.end(), 0.0);
  return total > 0 ? *std::max_element(partWork.begin(), partWork.end()) * partWork.size() / total
                   : 1.0;
}
} // namespace

void BalanceParts(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  std::vector<int>& part, double tolerance, BalanceStats* stats)
{
  const Index nt = mesh.TetCapacity();
  if (work.size() != static_cast<std::size_t>(nt) || part.size() != work.size())
    throw std::invalid_argument("BalanceParts: one work and one part per tet slot expected");
  std::vector<double> partWork(std::max(numberOfParts, 0), 0.0);
  std::vector<Index> tets(partWork.size(), 0);
  for (Index t = 0; t < nt; ++t)
  {
    const int p = part[t];
    if (p < 0 || !mesh.IsTetAlive(t))
      continue;
    if (p >= numberOfParts)
      throw std::invalid_argument("BalanceParts: part of tet " + std::to_string(t) +
        " is not below the number of parts");
    partWork[p] += work[t];
    ++tets[p];
  }
  const double total = std::accumulate(partWork.begin(), partWork.end(), 0.0);
  if (total == 0.0) // no work at all: every tet counts 1, as in PartitionTets
    partWork.assign(tets.begin(), tets.end());
  BalanceParts(mesh, total == 0.0 ? nullptr : work.data(), numberOfParts, part, partWork,
    tolerance, stats);
}

void BalanceParts(const TetMesh& mesh, const double* work, int numberOfParts,
  std::vector<int>& part, std::vector<double>& partWork, double tolerance,
  BalanceStats* stats)
{
  if (mesh.TetCapacity() > 0 && !mesh.HasAdjacency())
    throw std::invalid_argument("BalanceParts needs the mesh adjacency");
  if (!(tolerance >= 1.0))
    throw std::invalid_argument("BalanceParts: the tolerance must be at least 1");
  if (part.size() != static_cast<std::size_t>(mesh.TetCapacity()) ||
    partWork.size() != static_cast<std::size_t>(std::max(numberOfParts, 0)))
    throw std::invalid_argument("BalanceParts: one part per tet slot, one work per part expected");
  BalanceStats own;
  BalanceStats& s = stats ? *stats : own;
  s = BalanceStats();
  s.imbalanceBefore = s.imbalanceAfter = Imbalance(partWork);
  if (s.imbalanceBefore <= tolerance)
    return; // the usual case after a Hilbert cut: no pass over the mesh
  Balancer balancer(mesh, WorkOf{ work }, numberOfParts, part, partWork);
  s.balanced = balancer.Run(tolerance, s);
  s.imbalanceAfter = Imbalance(partWork);
}
} // namespace paraadapt

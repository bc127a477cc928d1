#include "ConnectedComponents.h"

#include "ComponentGraph.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace paraadapt
{
namespace
{
/// How far ahead, in queue entries, a walk prefetches the neighbours (and the
/// work) of the tets it is about to expand, and the parts of their
/// neighbours: a breadth-first order jumps around memory, and on millions of
/// tets the cache misses, not the comparisons, are what the walk costs.
constexpr std::size_t NeighbourLead = 64;
constexpr std::size_t PartLead = 16;

/// The components of a partition while they are labelled in place: tet t of
/// component c holds part[t] = numberOfParts + c until the correction is
/// applied, so that no per-tet array has to be allocated (and touched).
struct Components
{
  std::vector<int> part;    // per component
  std::vector<double> work; // per component
  std::vector<Index> key;   // per component: its smallest tet id
  std::vector<Index> begin{ 0 }; // per component + 1: its range in `tets`
  std::vector<Index> tets;  // the tets of components of parts that have several

  int Size() const { return static_cast<int>(this->part.size()); }
  bool Kept(int c) const { return this->begin[c] < this->begin[c + 1]; }
};

/// Work of a tet: one value per tet slot, or 1 for every tet (`values` null).
struct WorkOf
{
  const double* values;
  double operator()(Index t) const { return this->values ? this->values[t] : 1.0; }
};

/// Breadth-first walk of the part of `seed` (not yet labelled) through face
/// neighbours of that part: labels what it reaches as a new component and
/// appends it to `g.tets`. Stops expanding as soon as `remaining` (the
/// part's unlabelled tets, decremented here) is 0. The work is summed later,
/// and only for parts of several components.
void Grow(const TetMesh& mesh, int numberOfParts, std::vector<int>& part, Index seed,
  Components& g, Index& remaining)
{
  const int p = part[seed];
  const int label = numberOfParts + g.Size();
  const std::size_t start = g.tets.size();
  const Index* neighbours = mesh.tetNeighbors.data();
  int* parts = part.data();
  g.tets.push_back(seed);
  parts[seed] = label;
  --remaining;
  Index key = seed;
  std::size_t head = start;
  for (; head < g.tets.size() && remaining > 0; ++head)
  {
    if (head + NeighbourLead < g.tets.size())
      Prefetch(neighbours + 4 * std::size_t(g.tets[head + NeighbourLead]));
    if (head + PartLead < g.tets.size())
    {
      const Index* ahead = neighbours + 4 * std::size_t(g.tets[head + PartLead]);
      for (int f = 0; f < 4; ++f)
        Prefetch(parts + (ahead[f] >> 2)); // -1 >> 2 is -1: a harmless address
    }
    const Index t = g.tets[head];
    key = t < key ? t : key;
    for (int f = 0; f < 4; ++f)
    {
      const Index n = neighbours[4 * std::size_t(t) + f];
      if (n != InvalidIndex && parts[n >> 2] == p)
      {
        parts[n >> 2] = label;
        g.tets.push_back(n >> 2);
        --remaining;
      }
    }
  }
  for (; head < g.tets.size(); ++head) // labelled, not expanded
    key = g.tets[head] < key ? g.tets[head] : key;
  g.part.push_back(p);
  g.key.push_back(key);
  g.begin.push_back(static_cast<Index>(g.tets.size()));
}

/// Labels every component of the parts in place. A part is first walked from
/// its seed; if that reaches all its tets (the usual case) its tets are not
/// kept and its work is the seeds', otherwise a scan in tet order seeds its
/// other components, whose works are summed over their kept tets.
void Label(const TetMesh& mesh, WorkOf workOf, int numberOfParts, std::vector<int>& part,
  const PartSeeds& seeds, Components& g)
{
  std::vector<Index> remaining = seeds.count;
  Index unreached = 0;
  for (int p = 0; p < numberOfParts; ++p)
  {
    if (remaining[p] == 0)
      continue;
    const Index start = g.begin.back();
    Grow(mesh, numberOfParts, part, seeds.tet[p], g, remaining[p]);
    if (remaining[p] == 0)
    {
      g.tets.resize(start); // the part's only component: its primary, never walked again
      g.begin.back() = start;
    }
    unreached += remaining[p];
  }
  for (Index t = 0; unreached > 0 && t < mesh.TetCapacity(); ++t)
  {
    const int p = part[t];
    if (p >= 0 && p < numberOfParts && mesh.IsTetAlive(t))
    {
      const Index was = remaining[p];
      Grow(mesh, numberOfParts, part, t, g, remaining[p]);
      unreached -= was - remaining[p];
    }
  }
  g.work.assign(g.Size(), 0.0);
  for (int c = 0; c < g.Size(); ++c)
  {
    if (!g.Kept(c))
      g.work[c] = seeds.work[g.part[c]];
    for (Index i = g.begin[c]; i < g.begin[c + 1]; ++i)
      g.work[c] += workOf(g.tets[i]);
  }
}

/// The graph CorrectComponentGraph works on. Works are scaled by a power of
/// two to integers below 2^61 in total, the form the MPI filter gathers.
/// Faces are listed only for the components that are not their part's
/// primary: faces between two primaries never matter to the rules.
ComponentGraph MakeGraph(const TetMesh& mesh, int numberOfParts, const std::vector<int>& part,
  const Components& g)
{
  const int count = g.Size();
  ComponentGraph graph;
  graph.part = g.part;
  graph.key.assign(g.key.begin(), g.key.end());
  double total = 0.0;
  for (const double w : g.work)
    total += w;
  const double scale = total > 0 ? std::ldexp(1.0, 60 - std::ilogb(total)) : 1.0;
  graph.work.resize(count);
  for (int c = 0; c < count; ++c)
    graph.work[c] = std::llround(g.work[c] * scale);

  std::vector<int> primary(numberOfParts, -1); // CorrectComponentGraph's rule
  for (int c = 0; c < count; ++c)
  {
    const int q = primary[g.part[c]];
    if (q < 0 || graph.work[c] > graph.work[q] ||
      (graph.work[c] == graph.work[q] && graph.key[c] < graph.key[q]))
      primary[g.part[c]] = c;
  }
  std::vector<int> seen(count, -1); // per neighbour: the last component that listed it
  for (int c = 0; c < count; ++c)
  {
    if (!g.Kept(c) || primary[g.part[c]] == c)
      continue;
    for (Index i = g.begin[c]; i < g.begin[c + 1]; ++i)
    {
      for (int f = 0; f < 4; ++f)
      {
        const Index n = mesh.NeighborTet(g.tets[i], f);
        const int d = n == InvalidIndex ? -1 : part[n] - numberOfParts;
        if (d >= 0 && d != c && seen[d] != c)
        {
          seen[d] = c;
          graph.edges.emplace_back(c, d);
        }
      }
    }
  }
  return graph;
}

/// The public entry's checks, and the seeds the partitioner would have given.
PartSeeds CheckAndSeed(
  const TetMesh& mesh, WorkOf workOf, const std::vector<int>& part, int numberOfParts)
{
  const Index nt = mesh.TetCapacity();
  if (mesh.TetCapacity() > 0 && !mesh.HasAdjacency())
    throw std::invalid_argument("connected components need the mesh adjacency");
  if (part.size() != static_cast<std::size_t>(nt))
    throw std::invalid_argument("connected components: one part per tet slot expected");
  PartSeeds seeds;
  seeds.tet.assign(numberOfParts, InvalidIndex);
  seeds.count.assign(numberOfParts, 0);
  seeds.work.assign(numberOfParts, 0.0);
  for (Index t = 0; t < nt; ++t)
  {
    const int p = part[t];
    if (p < 0 || !mesh.IsTetAlive(t))
      continue;
    if (p >= numberOfParts)
      throw std::invalid_argument("connected components: part of tet " + std::to_string(t) +
        " is not below the number of parts");
    if (seeds.count[p]++ == 0)
      seeds.tet[p] = t;
    seeds.work[p] += workOf(t);
  }
  return seeds;
}
} // namespace

Index LabelComponents(const TetMesh& mesh, const std::vector<int>& label,
  std::vector<Index>& component, std::vector<Index>& front)
{
  const Index nt = mesh.TetCapacity();
  if (mesh.TetCapacity() > 0 && !mesh.HasAdjacency())
    throw std::invalid_argument("LabelComponents needs the mesh adjacency");
  if (label.size() != static_cast<std::size_t>(nt))
    throw std::invalid_argument("LabelComponents: one label per tet slot expected");
  // Union-find in tet order rather than breadth-first walks: both passes read
  // the tets in memory order (a walk jumps around), about twice as fast on a
  // 5 M-tet cube. Every set's root is its smallest tet, so numbering the roots
  // in tet order numbers the components by their smallest tet.
  std::vector<Index>& parent = front;
  parent.resize(nt);
  const Index* neighbours = mesh.tetNeighbors.data();
  const auto find = [&parent](Index x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]]; // path halving
    return x;
  };
  for (Index t = 0; t < nt; ++t)
  {
    if (!mesh.IsTetAlive(t) || label[t] < 0)
    {
      parent[t] = InvalidIndex;
      continue;
    }
    parent[t] = t;
    Index root = t; // t's root, kept as links are made
    const int l = label[t];
    for (int f = 0; f < 4; ++f)
    {
      const Index link = neighbours[4 * std::size_t(t) + f];
      const Index n = link >> 2;
      if (link == InvalidIndex || n >= t || label[n] != l)
        continue; // each face once, from its larger tet
      const Index other = find(n);
      if (other < root) // the smaller root stays a root
      {
        parent[root] = other;
        root = other;
      }
      else if (other > root)
        parent[other] = root;
    }
  }
  component.assign(nt, InvalidIndex);
  Index count = 0;
  for (Index t = 0; t < nt; ++t)
    if (parent[t] != InvalidIndex)
    {
      const Index root = find(t);
      component[t] = root == t ? count++ : component[root];
    }
  return count;
}

std::vector<int> ComponentsPerPart(
  const TetMesh& mesh, const std::vector<int>& part, int numberOfParts)
{
  std::vector<Index> component, front;
  const Index count = LabelComponents(mesh, part, component, front);
  std::vector<int> partOf(count, -1);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (component[t] != InvalidIndex)
      partOf[component[t]] = part[t];
  std::vector<int> counts(numberOfParts > 0 ? numberOfParts : 0, 0);
  for (const int p : partOf)
    if (p >= 0 && p < numberOfParts)
      ++counts[p];
  return counts;
}

void CorrectComponents(const TetMesh& mesh, const std::vector<double>& work, int numberOfParts,
  std::vector<int>& part, std::vector<int>& before, std::vector<int>& after)
{
  if (work.size() != part.size())
    throw std::invalid_argument("CorrectComponents: one work per tet slot expected");
  CorrectComponents(mesh, work.data(), numberOfParts, part, before, after, nullptr, nullptr);
}

void CorrectComponents(const TetMesh& mesh, const double* work, int numberOfParts,
  std::vector<int>& part, std::vector<int>& before, std::vector<int>& after,
  const PartSeeds* seeds, std::vector<double>* partWork)
{
  const PartSeeds own =
    seeds ? PartSeeds() : CheckAndSeed(mesh, WorkOf{ work }, part, numberOfParts);
  if (mesh.TetCapacity() > std::numeric_limits<int>::max() - numberOfParts)
    throw std::invalid_argument("CorrectComponents: too many tets to label in place");
  Components g;
  Label(mesh, WorkOf{ work }, numberOfParts, part, seeds ? *seeds : own, g);
  const ComponentCorrection c =
    CorrectComponentGraph(MakeGraph(mesh, numberOfParts, part, g), numberOfParts);
  before = c.componentsBefore;
  after = c.componentsAfter;

  // Back from labels to parts. Every live tet of a part is labelled, and a
  // hole's part was < 0 (PartSeeds' contract) or is checked here.
  const Index nt = mesh.TetCapacity();
  for (Index t = 0; t < nt; ++t)
  {
    const int label = part[t] - numberOfParts;
    if (label >= 0 && (seeds || mesh.IsTetAlive(t)))
      part[t] = c.part[label];
  }
  if (partWork)
  {
    partWork->assign(numberOfParts, 0.0);
    for (int k = 0; k < g.Size(); ++k)
      (*partWork)[c.part[k]] += g.work[k];
  }
}
} // namespace paraadapt

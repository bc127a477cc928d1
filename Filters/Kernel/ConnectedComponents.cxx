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
  std::vector<Index> tets;  // the tets of the components labelled (and kept)

  int Size() const { return static_cast<int>(this->part.size()); }
  bool Kept(int c) const { return this->begin[c] < this->begin[c + 1]; }
};

/// Work of a tet: one value per tet slot, or 1 for every tet (`values` null).
struct WorkOf
{
  const double* values;
  double operator()(Index t) const { return this->values ? this->values[t] : 1.0; }
};

/// Breadth-first walk through the face neighbours of one part: labels the
/// component of `seed` (in the part it holds, not labelled yet) with `label`,
/// appends its tets to `tets` and returns its smallest tet id. Stops
/// expanding as soon as `remaining` (decremented here) is 0.
Index GrowLabel(const TetMesh& mesh, std::vector<int>& part, Index seed, int label,
  std::vector<Index>& tets, Index& remaining)
{
  const int p = part[seed];
  const std::size_t start = tets.size();
  const Index* neighbours = mesh.tetNeighbors.data();
  int* parts = part.data();
  tets.push_back(seed);
  parts[seed] = label;
  --remaining;
  Index key = seed;
  std::size_t head = start;
  for (; head < tets.size() && remaining > 0; ++head)
  {
    if (head + NeighbourLead < tets.size())
      Prefetch(neighbours + 4 * std::size_t(tets[head + NeighbourLead]));
    if (head + PartLead < tets.size())
    {
      const Index* ahead = neighbours + 4 * std::size_t(tets[head + PartLead]);
      for (int f = 0; f < 4; ++f)
        Prefetch(parts + (ahead[f] >> 2)); // -1 >> 2 is -1: a harmless address
    }
    const Index t = tets[head];
    key = t < key ? t : key;
    for (int f = 0; f < 4; ++f)
    {
      const Index n = neighbours[4 * std::size_t(t) + f];
      if (n != InvalidIndex && parts[n >> 2] == p)
      {
        parts[n >> 2] = label;
        tets.push_back(n >> 2);
        --remaining;
      }
    }
  }
  for (; head < tets.size(); ++head) // labelled, not expanded
    key = tets[head] < key ? tets[head] : key;
  return key;
}

/// Labels what GrowLabel reaches from `seed` as the next component of `g`
/// (its tets appended to `g.tets`). `remaining` is the part's unlabelled
/// tets. The work is summed later, and only for parts of several components.
void Grow(const TetMesh& mesh, int numberOfParts, std::vector<int>& part, Index seed,
  Components& g, Index& remaining)
{
  const int p = part[seed];
  const Index key = GrowLabel(mesh, part, seed, numberOfParts + g.Size(), g.tets, remaining);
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

/// The components' works scaled by a power of two to integers below 2^61 in
/// total, the form the MPI filter gathers.
std::vector<std::int64_t> ScaledWork(const Components& g)
{
  double total = 0.0;
  for (const double w : g.work)
    total += w;
  const double scale = total > 0 ? std::ldexp(1.0, 60 - std::ilogb(total)) : 1.0;
  std::vector<std::int64_t> scaled(g.work.size());
  for (std::size_t c = 0; c < g.work.size(); ++c)
    scaled[c] = std::llround(g.work[c] * scale);
  return scaled;
}

/// Per part, its primary component by CorrectComponentGraph's rule (most
/// work, then smallest key); -1 for a part without components.
std::vector<int> Primaries(
  const Components& g, const std::vector<std::int64_t>& work, int numberOfParts)
{
  std::vector<int> primary(numberOfParts, -1);
  for (int c = 0; c < g.Size(); ++c)
  {
    const int q = primary[g.part[c]];
    if (q < 0 || work[c] > work[q] || (work[c] == work[q] && g.key[c] < g.key[q]))
      primary[g.part[c]] = c;
  }
  return primary;
}

/// The graph CorrectComponentGraph works on, from `work` = ScaledWork(g).
/// Faces are listed only for the components that are not their part's
/// primary: faces between two primaries never matter to the rules. A tet
/// left unlabelled (part[t] a part, not numberOfParts + component) is in its
/// part's primary.
ComponentGraph MakeGraph(const TetMesh& mesh, int numberOfParts, const std::vector<int>& part,
  const Components& g, std::vector<std::int64_t> work, const std::vector<int>& primary)
{
  const int count = g.Size();
  ComponentGraph graph;
  graph.part = g.part;
  graph.key.assign(g.key.begin(), g.key.end());
  graph.work = std::move(work);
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
        const int label = n == InvalidIndex ? -1 : part[n];
        const int d = label >= numberOfParts ? label - numberOfParts
          : label >= 0                       ? primary[label]
                                             : -1;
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

/// Label's work when the partitioner listed the components
/// (`seeds.components`): the primaries are left as they are, and only the
/// other components are walked and labelled.
void LabelOthers(const TetMesh& mesh, int numberOfParts, std::vector<int>& part,
  const PartSeeds& seeds, Components& g, std::vector<std::int64_t>& work,
  std::vector<int>& primary)
{
  for (const PartSeeds::Component& c : seeds.components)
  {
    g.part.push_back(c.part);
    g.key.push_back(c.key);
    g.work.push_back(c.work);
  }
  work = ScaledWork(g);
  primary = Primaries(g, work, numberOfParts);
  for (int c = 0; c < g.Size(); ++c)
  {
    if (primary[g.part[c]] != c)
    {
      Index remaining = seeds.components[c].count;
      GrowLabel(mesh, part, seeds.components[c].root, numberOfParts + c, g.tets, remaining);
    }
    g.begin.push_back(static_cast<Index>(g.tets.size()));
  }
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
  std::vector<std::int64_t> scaled;
  std::vector<int> primary;
  const bool listed = seeds && !seeds->components.empty();
  if (listed)
    LabelOthers(mesh, numberOfParts, part, *seeds, g, scaled, primary);
  else
  {
    Label(mesh, WorkOf{ work }, numberOfParts, part, seeds ? *seeds : own, g);
    scaled = ScaledWork(g);
    primary = Primaries(g, scaled, numberOfParts);
  }
  const ComponentCorrection c = CorrectComponentGraph(
    MakeGraph(mesh, numberOfParts, part, g, std::move(scaled), primary), numberOfParts);
  before = c.componentsBefore;
  after = c.componentsAfter;

  // Back from labels to parts: primaries keep their part, so with listed
  // components only the labelled ones (kept in g.tets) are visited. Without,
  // every live tet of a part is labelled, and a hole's part was < 0
  // (PartSeeds' contract) or is checked here.
  if (listed)
  {
    for (int k = 0; k < g.Size(); ++k)
      for (Index i = g.begin[k]; i < g.begin[k + 1]; ++i)
        part[g.tets[i]] = c.part[k];
  }
  else
  {
    const Index nt = mesh.TetCapacity();
    for (Index t = 0; t < nt; ++t)
    {
      const int label = part[t] - numberOfParts;
      if (label >= 0 && (seeds || mesh.IsTetAlive(t)))
        part[t] = c.part[label];
    }
  }
  if (partWork)
  {
    partWork->assign(numberOfParts, 0.0);
    for (int k = 0; k < g.Size(); ++k)
      (*partWork)[c.part[k]] += g.work[k];
  }
}
} // namespace paraadapt

#include "vtkDistributedComponentCorrection.h"

#include "ComponentGraph.h"
#include "ConnectedComponents.h"
#include "Partition.h"
#include "TetMesh.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptStepTimer.h"

#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

using paraadapt::GlobalId;
using paraadapt::Index;
using paraadapt::TetMesh;
using Exchange = vtkParaAdaptExchange;

namespace
{
// A face record for the owner of its key: 3 sorted global point ids, then the
// sender's rank and either (component, part) of a tet or (-1 - triangle, -1).
constexpr size_t FaceWidth = 6;

struct Context
{
  vtkMultiProcessController* controller;
  int ranks, rank;
  std::vector<long long> offsets; // first graph node of every rank's components

  std::vector<long long> ToRoot(const std::vector<long long>& values) const
  {
    std::vector<std::vector<long long>> out(this->ranks);
    out[0] = values;
    return Exchange::AllToAll(out, this->controller);
  }

  void Broadcast(std::vector<int>& values) const
  {
    if (this->ranks < 2)
    {
      return;
    }
    long long n = static_cast<long long>(values.size());
    this->controller->Broadcast(&n, 1, 0);
    values.resize(static_cast<size_t>(n));
    if (n > 0)
    {
      this->controller->Broadcast(values.data(), n, 0);
    }
  }
};

std::array<GlobalId, 3> SortedFace(const TetMesh& mesh, const Index* v, int f)
{
  std::array<GlobalId, 3> g;
  for (int k = 0; k < 3; ++k)
  {
    g[k] = mesh.pointGlobalIds[v[TetMesh::FaceVertex(f, k)]];
  }
  std::sort(g.begin(), g.end());
  return g;
}

std::array<GlobalId, 3> SortedTriangle(const TetMesh& mesh, Index s)
{
  std::array<GlobalId, 3> g;
  for (int k = 0; k < 3; ++k)
  {
    g[k] = mesh.pointGlobalIds[mesh.Triangle(s)[k]];
  }
  std::sort(g.begin(), g.end());
  return g;
}

int OwnerOfFace(const std::array<GlobalId, 3>& g, int ranks)
{
  return Exchange::OwnerOf(Exchange::Combine(Exchange::Combine(g[0], g[1]), g[2]), ranks);
}

/// Faces between graph nodes, kept as (a, b, faces) with a < b: a cut has
/// hundreds of thousands of faces but only hundreds of pairs of components,
/// and rank 0 gathers them all (one record per face took 20 of the 110 ms of
/// a 4 M-tet piece's correction there).
class LinkCounts
{
public:
  void Add(long long a, long long b)
  {
    if (a > b)
    {
      std::swap(a, b);
    }
    // Tets next to each other in memory mostly repeat the last pair.
    if (!this->Links.empty() && this->Links.back()[0] == a && this->Links.back()[1] == b)
    {
      ++this->Links.back()[2];
    }
    else
    {
      this->Links.push_back({ a, b, 1 });
    }
  }

  /// Each pair once, in order, flattened: a, b, faces, a, b, faces, ...
  std::vector<long long> Merged()
  {
    std::sort(this->Links.begin(), this->Links.end());
    std::vector<long long> out;
    for (const auto& l : this->Links)
    {
      if (out.size() >= 3 && out[out.size() - 3] == l[0] && out[out.size() - 2] == l[1])
      {
        out.back() += l[2];
      }
      else
      {
        out.insert(out.end(), l.begin(), l.end());
      }
    }
    return out;
  }

private:
  std::vector<std::array<long long, 3>> Links;
};

/// Rank 0: the correction on the gathered graph (links as LinkCounts::Merged
/// gives them); returns the new part of every node.
std::vector<int> CorrectOnRoot(const std::vector<long long>& nodes,
  const std::vector<long long>& links, int numberOfParts, std::vector<int>& before,
  std::vector<int>& after)
{
  const size_t n = nodes.size() / 3;
  std::vector<size_t> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](size_t x) {
    while (root[x] != x)
    {
      x = root[x] = root[root[x]];
    }
    return x;
  };
  for (size_t i = 0; i + 3 <= links.size(); i += 3)
  {
    const size_t a = links[i], b = links[i + 1];
    if (nodes[3 * a] == nodes[3 * b])
    {
      root[find(a)] = find(b); // same part across ranks: one component
    }
  }
  std::vector<int> graphNode(n, -1);
  paraadapt::ComponentGraph graph;
  for (size_t i = 0; i < n; ++i)
  {
    const size_t r = find(i);
    if (graphNode[r] < 0)
    {
      graphNode[r] = static_cast<int>(graph.part.size());
      graph.part.push_back(static_cast<int>(nodes[3 * r]));
      graph.work.push_back(0);
      graph.key.push_back(nodes[3 * r + 2]);
    }
    const int g = graphNode[r];
    graph.work[g] += nodes[3 * i + 1];
    graph.key[g] = std::min<std::int64_t>(graph.key[g], nodes[3 * i + 2]);
  }
  for (size_t i = 0; i + 3 <= links.size(); i += 3)
  {
    const int a = graphNode[find(links[i])], b = graphNode[find(links[i + 1])];
    if (graph.part[a] != graph.part[b])
    {
      graph.edges.emplace_back(a, b);
    }
  }
  const paraadapt::ComponentCorrection c = paraadapt::CorrectComponentGraph(graph, numberOfParts);
  before = c.componentsBefore;
  after = c.componentsAfter;
  std::vector<int> newPart(n);
  for (size_t i = 0; i < n; ++i)
  {
    newPart[i] = c.part[graphNode[find(i)]];
  }
  return newPart;
}
} // namespace

vtkDistributedComponentCorrection::Result vtkDistributedComponentCorrection::Correct(
  const TetMesh& mesh, const std::vector<long long>& tetGlobalIds,
  const std::vector<std::int64_t>& work, int numberOfParts, std::vector<int>& part,
  vtkMultiProcessController* controller)
{
  Context ctx{ controller, controller ? controller->GetNumberOfProcesses() : 1,
    controller ? controller->GetLocalProcessId() : 0, {} };

  vtkParaAdaptStepTimer timer("ComponentCorrection");
  // Components of the parts in this piece, and their totals.
  std::vector<Index> component, front;
  const Index nc = paraadapt::LabelComponents(mesh, part, component, front);
  timer.Mark("labels");
  std::vector<long long> counts(ctx.ranks, 0), mine(ctx.ranks, 0);
  mine[ctx.rank] = nc;
  if (ctx.ranks > 1)
  {
    controller->AllReduce(mine.data(), counts.data(), ctx.ranks, vtkCommunicator::SUM_OP);
  }
  else
  {
    counts = mine;
  }
  ctx.offsets.assign(ctx.ranks + 1, 0);
  std::partial_sum(counts.begin(), counts.end(), ctx.offsets.begin() + 1);
  const long long offset = ctx.offsets[ctx.rank];

  std::vector<long long> nodes(3 * static_cast<size_t>(nc), 0); // part, work, key
  for (Index c = 0; c < nc; ++c)
  {
    nodes[3 * c + 2] = std::numeric_limits<long long>::max();
  }
  LinkCounts localLinks; // faces between components of this piece
  std::vector<std::vector<long long>> faces(ctx.ranks);
  // Faces and triangles outside every other rank's box meet nothing there.
  const vtkParaAdaptExchange::RankBoxes boxes(mesh.coords, controller);
  const auto elsewhere = [&](Index a, Index b, Index c)
  { return boxes.OnAnotherRank(mesh.PointPtr(a), mesh.PointPtr(b), mesh.PointPtr(c)); };
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
    {
      continue;
    }
    const Index c = component[t];
    nodes[3 * c] = part[t];
    nodes[3 * c + 1] += work[t];
    nodes[3 * c + 2] = std::min(nodes[3 * c + 2], tetGlobalIds[t]);
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.tetNeighbors[4 * t + f];
      if (n != paraadapt::InvalidIndex)
      {
        if (n / 4 > t && component[n / 4] != c)
        {
          localLinks.Add(offset + c, offset + component[n / 4]);
        }
        continue;
      }
      const Index* v = mesh.Tet(t);
      if (!elsewhere(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
            v[TetMesh::FaceVertex(f, 2)]))
      {
        continue;
      }
      const auto g = SortedFace(mesh, v, f);
      auto& out = faces[OwnerOfFace(g, ctx.ranks)];
      out.insert(out.end(), { g[0], g[1], g[2], ctx.rank, c, 0 });
    }
  }
  const std::vector<long long> links = localLinks.Merged();
  timer.Mark("nodes, links and boundary faces");
  // Triangles take the part of their tet: here if it is local, else through the owner.
  Result result;
  result.trianglePart.assign(mesh.TriangleCapacity(), -1);
  std::vector<long long> triangleNode(mesh.TriangleCapacity(), -1);
  const std::vector<Index> tetOfTriangle = mesh.TetOfEachTriangle();
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s))
    {
      continue;
    }
    const Index t = tetOfTriangle[s];
    if (t != paraadapt::InvalidIndex)
    {
      triangleNode[s] = offset + component[t];
      continue;
    }
    const Index* u = mesh.Triangle(s);
    if (!elsewhere(u[0], u[1], u[2]))
    {
      continue; // no tet here, none elsewhere: no part
    }
    const auto g = SortedTriangle(mesh, s);
    auto& out = faces[OwnerOfFace(g, ctx.ranks)];
    out.insert(out.end(), { g[0], g[1], g[2], ctx.rank, -1 - s, -1 });
  }

  timer.Mark("triangles");
  // Owner side: faces met on two ranks link their components; triangles learn their tet.
  std::vector<long long> received = Exchange::AllToAll(faces, controller);
  timer.Mark("face exchange");
  const size_t nf = received.size() / FaceWidth;
  std::vector<size_t> order(nf);
  std::iota(order.begin(), order.end(), 0);
  auto faceKey = [&](size_t i) {
    return std::array<long long, 3>{ received[FaceWidth * i], received[FaceWidth * i + 1],
      received[FaceWidth * i + 2] };
  };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return faceKey(a) < faceKey(b); });
  LinkCounts crossCounts; // faces met here from two ranks
  std::vector<std::vector<long long>> replies(ctx.ranks);
  std::vector<long long> tetNodes;
  for (size_t i = 0; i < nf;)
  {
    size_t j = i;
    tetNodes.clear();
    while (j < nf && faceKey(order[j]) == faceKey(order[i]))
    {
      const long long* r = &received[FaceWidth * order[j]];
      if (r[4] >= 0)
      {
        tetNodes.push_back(ctx.offsets[r[3]] + r[4]);
      }
      ++j;
    }
    if (tetNodes.size() == 2)
    {
      crossCounts.Add(tetNodes[0], tetNodes[1]);
    }
    for (size_t k = i; k < j && !tetNodes.empty(); ++k)
    {
      const long long* r = &received[FaceWidth * order[k]];
      if (r[4] < 0)
      {
        replies[r[3]].insert(replies[r[3]].end(), { -1 - r[4], tetNodes[0] });
      }
    }
    i = j;
  }
  const std::vector<long long> answers = Exchange::AllToAll(replies, controller);
  for (size_t i = 0; i + 2 <= answers.size(); i += 2)
  {
    triangleNode[answers[i]] = answers[i + 1];
  }

  timer.Mark("face matching");
  // The graph on rank 0, its correction broadcast back.
  const std::vector<long long> crossLinks = crossCounts.Merged();
  std::vector<long long> allLinks = links;
  allLinks.insert(allLinks.end(), crossLinks.begin(), crossLinks.end());
  const std::vector<long long> rootNodes = ctx.ToRoot(nodes);
  const std::vector<long long> rootLinks = ctx.ToRoot(allLinks);
  std::vector<int> newPart;
  if (ctx.rank == 0)
  {
    newPart = CorrectOnRoot(
      rootNodes, rootLinks, numberOfParts, result.componentsBefore, result.componentsAfter);
  }
  ctx.Broadcast(newPart);
  ctx.Broadcast(result.componentsBefore);
  ctx.Broadcast(result.componentsAfter);
  timer.Mark("graph on rank 0");

  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (mesh.IsTetAlive(t))
    {
      part[t] = newPart[offset + component[t]];
    }
  }
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    result.trianglePart[s] = triangleNode[s] >= 0 ? newPart[triangleNode[s]] : -1;
  }
  // Interface faces of the corrected partition: local ones here, shared ones at their owner.
  std::vector<long long> interface(numberOfParts, 0);
  for (const std::vector<long long>* pairs : { &links, &crossLinks })
  {
    for (size_t i = 0; i + 3 <= pairs->size(); i += 3)
    {
      const int a = newPart[(*pairs)[i]], b = newPart[(*pairs)[i + 1]];
      if (a != b)
      {
        interface[a] += (*pairs)[i + 2];
        interface[b] += (*pairs)[i + 2];
      }
    }
  }
  timer.Mark("parts");
  result.interfaceFaces = interface;
  if (ctx.ranks > 1)
  {
    controller->AllReduce(
      interface.data(), result.interfaceFaces.data(), numberOfParts, vtkCommunicator::SUM_OP);
  }
  return result;
}

vtkDistributedComponentCorrection::Result vtkDistributedComponentCorrection::Summarize(
  const TetMesh& mesh, int numberOfParts, const std::vector<int>& part,
  const std::vector<long long>& before, const std::vector<long long>& after,
  vtkMultiProcessController* controller)
{
  vtkParaAdaptStepTimer timer("ComponentCorrection");
  Result result;
  paraadapt::PartSummary summary = paraadapt::SummarizeParts(mesh, part, numberOfParts);
  // The faces and the kernel's component counts, in one reduction.
  std::vector<long long> counts(summary.interfaceFaces.begin(), summary.interfaceFaces.end());
  counts.resize(3 * static_cast<std::size_t>(numberOfParts), 0);
  for (int p = 0; p < numberOfParts; ++p)
  {
    counts[numberOfParts + p] = p < static_cast<int>(before.size()) ? before[p] : 0;
    counts[2 * numberOfParts + p] = p < static_cast<int>(after.size()) ? after[p] : 0;
  }
  result.trianglePart.swap(summary.trianglePart);
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    std::vector<long long> sums(counts.size());
    controller->AllReduce(counts.data(), sums.data(), counts.size(), vtkCommunicator::SUM_OP);
    counts.swap(sums);
  }
  result.interfaceFaces.assign(counts.begin(), counts.begin() + numberOfParts);
  // The correction was the kernel's: the counts around it are its own.
  result.componentsBefore.assign(counts.begin() + numberOfParts, counts.begin() + 2 * numberOfParts);
  result.componentsAfter.assign(counts.begin() + 2 * numberOfParts, counts.end());
  timer.Mark("summary of a gathered level");
  return result;
}

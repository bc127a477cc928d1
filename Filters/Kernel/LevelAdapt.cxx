#include "LevelAdapt.h"

#include "Cavity.h"
#include "EdgeMemo.h"
#include "FaceTable.h"
#include "Hilbert.h"
#include "Interface.h"
#include "Metric.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace paraadapt
{
namespace
{
double Now()
{
  using Clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

using FaceKey = std::array<Index, 3>;

FaceKey SortedFace(const Index* v)
{
  FaceKey k = { v[0], v[1], v[2] };
  std::sort(k.begin(), k.end());
  return k;
}

/// +1 or -1: the cyclic order of `v` against the sorted key (even or odd
/// permutation).
int Parity(const Index* v)
{
  int inversions = (v[0] > v[1]) + (v[0] > v[2]) + (v[1] > v[2]);
  return inversions % 2 == 0 ? 1 : -1;
}

constexpr int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

SymTensor MidMetric(const SymTensor& a, const SymTensor& b)
{
  const SymTensor la = MetricLog(a), lb = MetricLog(b);
  SymTensor mean;
  for (int i = 0; i < 6; ++i)
    mean[i] = 0.5 * (la[i] + lb[i]);
  return MetricExp(mean);
}
} // namespace

std::vector<TetMesh> ExtractParts(
  const TetMesh& mesh, const std::vector<int>& part, int parts, int cutRef)
{
  std::vector<TetMesh> out = ExtractTetParts(mesh, part, parts, cutRef);
  for (TetMesh& piece : out)
    DropMirroredTriangles(piece);
  return out;
}

void DropMirroredTriangles(TetMesh& mesh)
{
  FaceTable constrainedParity; // the last constrained triangle of a face wins
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.IsTriangleAlive(s) && IsConstrainedRef(mesh.triRefs[s]))
    {
      const Index* v = mesh.Triangle(s);
      constrainedParity.Set(v[0], v[1], v[2], 0, Parity(v));
    }
  if (constrainedParity.Empty())
    return;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s) || IsConstrainedRef(mesh.triRefs[s]))
      continue;
    const Index* v = mesh.Triangle(s);
    const int parity = constrainedParity.Find(v[0], v[1], v[2], 0, 0);
    if (parity != 0 && parity != Parity(v))
      mesh.RemoveTriangle(s);
  }
}

namespace
{
/// Adds to `keep` the tets sharing a point with a kept tet.
void AddLayer(const TetMesh& part, std::vector<char>& keep)
{
  std::vector<char> points(part.NumberOfPoints(), 0);
  for (Index t = 0; t < part.TetCapacity(); ++t)
    if (keep[t])
      for (int k = 0; k < 4; ++k)
        points[part.Tet(t)[k]] = 1;
  const std::vector<char> touching = TetsTouchingPoints(part, points);
  for (Index t = 0; t < part.TetCapacity(); ++t)
    keep[t] |= touching[t];
}

/// §3.4: the next level's operations simulated on the edges of the kept
/// tets; adds the balls of both ends of a short edge, the Delaunay cavity of
/// a long edge's midpoint (its end balls when the cavity cannot be built).
void AddCavityCorrection(const TetMesh& part, const RemeshOptions& options, std::vector<char>& keep)
{
  std::vector<char> grownBall(part.NumberOfPoints(), 0);
  std::vector<Index> cavityTets;
  EdgeMemo seen;
  CavityOperator cavity;
  cavity.Attach(part);
  for (Index t = 0; t < part.TetCapacity(); ++t)
  {
    if (!keep[t])
      continue;
    const Index* v = part.Tet(t);
    for (const auto& e : TetEdges)
    {
      const Index a = std::min(v[e[0]], v[e[1]]), b = std::max(v[e[0]], v[e[1]]);
      if (seen.Find(a, b, 0) != 0)
        continue;
      seen.Set(a, b, 1);
      const SymTensor ma = part.Metric(a), mb = part.Metric(b);
      const double length = EdgeLength(part.PointPtr(a), part.PointPtr(b), ma, mb);
      if (length < options.collapseLength)
      {
        grownBall[a] = grownBall[b] = 1;
      }
      else if (length > options.splitLength)
      {
        const Point3 pa = part.Point(a), pb = part.Point(b);
        const double mid[3] = { 0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]),
          0.5 * (pa[2] + pb[2]) };
        if (cavity.BuildEdgeCavity(part, mid, MidMetric(ma, mb), a, b, t) == CavityState::Ok)
          cavityTets.insert(cavityTets.end(), cavity.Tets().begin(), cavity.Tets().end());
        else
          grownBall[a] = grownBall[b] = 1;
      }
    }
  }
  const std::vector<char> balls = TetsTouchingPoints(part, grownBall);
  for (Index t = 0; t < part.TetCapacity(); ++t)
    keep[t] |= balls[t];
  for (const Index t : cavityTets)
    keep[t] = 1;
}
} // namespace

std::vector<char> NextInterfaceTets(
  const TetMesh& part, const RemeshOptions& options, bool cavityCorrection, int layers)
{
  std::vector<char> onCut(part.NumberOfPoints(), 0);
  bool anyCut = false;
  for (Index s = 0; s < part.TriangleCapacity(); ++s)
  {
    if (part.IsTriangleAlive(s) && part.triRefs[s] == CutFaceRef)
    {
      const Index* v = part.Triangle(s);
      onCut[v[0]] = onCut[v[1]] = onCut[v[2]] = 1;
      anyCut = true;
    }
  }
  if (!anyCut)
    return std::vector<char>(part.TetCapacity(), 0);
  std::vector<char> keep = TetsTouchingPoints(part, onCut);
  if (cavityCorrection)
    AddCavityCorrection(part, options, keep);
  for (int layer = 1; layer < layers; ++layer)
    AddLayer(part, keep);
  return keep;
}

void CanonicalOrder(TetMesh& mesh)
{
  mesh.Compact();
  // Points along the Hilbert curve, ties by coordinates.
  const std::vector<std::uint64_t> keys = HilbertKeys(mesh.coords);
  std::vector<Index> points(mesh.NumberOfPoints());
  std::iota(points.begin(), points.end(), Index(0));
  std::sort(points.begin(), points.end(),
    [&](Index a, Index b)
    {
      if (keys[a] != keys[b])
        return keys[a] < keys[b];
      return mesh.Point(a) < mesh.Point(b);
    });
  RenumberPoints(mesh, points);
  // Tets and triangles by their sorted vertices, then their refs (keys made
  // once, not in every comparison).
  std::vector<std::array<Index, 5>> tetKeys(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Index* v = mesh.Tet(t);
    tetKeys[t] = { v[0], v[1], v[2], v[3], mesh.tetRefs[t] };
    std::sort(tetKeys[t].begin(), tetKeys[t].begin() + 4);
  }
  std::vector<Index> tets(mesh.TetCapacity());
  std::iota(tets.begin(), tets.end(), Index(0));
  std::sort(tets.begin(), tets.end(), [&](Index a, Index b) { return tetKeys[a] < tetKeys[b]; });
  mesh.PermuteTets(tets);
  std::vector<std::array<Index, 5>> triangleKeys(mesh.TriangleCapacity());
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    const FaceKey f = SortedFace(mesh.Triangle(s));
    triangleKeys[s] = { f[0], f[1], f[2], mesh.triRefs[s], Parity(mesh.Triangle(s)) };
  }
  std::vector<Index> triangles(mesh.TriangleCapacity());
  std::iota(triangles.begin(), triangles.end(), Index(0));
  std::sort(triangles.begin(), triangles.end(),
    [&](Index a, Index b) { return triangleKeys[a] < triangleKeys[b]; });
  std::vector<Index> vertices(mesh.triVertices.size());
  std::vector<int> refs(mesh.triRefs.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
  {
    std::copy_n(mesh.triVertices.begin() + 3 * triangles[i], 3, vertices.begin() + 3 * i);
    refs[i] = mesh.triRefs[triangles[i]];
  }
  mesh.triVertices.swap(vertices);
  mesh.triRefs.swap(refs);
  mesh.BuildAdjacency();
}

GlobalId NewPointIdBase(GlobalId firstNewId, int level, int part)
{
  static_assert(MaxPartsPerLevel == (1 << 16), "a part's block of ids is 16 bits of it");
  if (level < 1 || level >= 128 || part < 0 || part >= MaxPartsPerLevel)
    throw std::invalid_argument("NewPointIdBase: level in [1, 127], part in [0, 65535]");
  const std::uint64_t block =
    (static_cast<std::uint64_t>(level - 1) << 16) | static_cast<std::uint64_t>(part);
  return firstNewId + static_cast<GlobalId>(block << 32);
}

bool AdaptPart(TetMesh& part, const LevelAdaptOptions& options, int level, int partIndex,
  PartOutcome& outcome, std::string& error)
{
  const double start = Now();
  outcome = PartOutcome();
  if (part.pointGlobalIds.size() != static_cast<std::size_t>(part.NumberOfPoints()))
  {
    error = "part " + std::to_string(partIndex) + " has no point global ids";
    return false;
  }
  CanonicalOrder(part); // the remesher depends on the order; the part, not its
                        // origin, decides
  outcome.remesh = Remesh(part, options.remesh);
  if (!outcome.remesh.ok)
  {
    error = "part " + std::to_string(partIndex) + " of level " + std::to_string(level) + ": " +
      outcome.remesh.error;
    outcome.finished = std::move(part);
    return false;
  }
  GlobalId next = NewPointIdBase(options.firstNewId, level, partIndex);
  for (GlobalId& id : part.pointGlobalIds)
    if (id < 0)
      id = next++;

  std::vector<char> keep =
    NextInterfaceTets(part, options.remesh, options.cavityCorrection, options.interfaceLayers);
  const bool anyInterface = std::any_of(keep.begin(), keep.end(), [](char k) { return k != 0; });
  if (!anyInterface)
  {
    outcome.finished = std::move(part);
  }
  else
  {
    outcome.interface = ExtractTets(part, keep, nullptr, ConstrainedFaceRef);
    for (Index t = 0; t < part.TetCapacity(); ++t)
      keep[t] = part.IsTetAlive(t) && !keep[t];
    outcome.finished = ExtractTets(part, keep, nullptr, ConstrainedFaceRef);
    DropMirroredTriangles(outcome.interface);
    DropMirroredTriangles(outcome.finished);
  }
  part = TetMesh(); // its memory goes now, not when the level ends
  outcome.seconds = Now() - start;
  return true;
}

TetMesh MergeByGlobalId(std::vector<TetMesh>& pieces, int droppedRef)
{
  const auto dropped = [droppedRef](int ref)
  { return droppedRef < 0 ? ref == droppedRef : IsConstrainedRef(ref); };
  TetMesh out;
  std::size_t points = 0, tets = 0;
  bool metric = true;
  for (const TetMesh& piece : pieces)
  {
    if (piece.pointGlobalIds.size() != static_cast<std::size_t>(piece.NumberOfPoints()))
      throw std::invalid_argument("MergeByGlobalId: every piece needs point global ids");
    points += piece.NumberOfPoints();
    tets += piece.NumberOfTets();
    metric = metric && piece.HasMetric();
  }
  std::unordered_map<GlobalId, Index> merged;
  merged.reserve(points);
  out.coords.reserve(3 * points);
  out.tetVertices.reserve(4 * tets);
  out.tetRefs.reserve(tets);
  struct Tri
  {
    Index v[3];
    int ref;
  };
  std::vector<Tri> triangles;
  for (TetMesh& piece : pieces)
  {
    std::vector<Index> local(piece.NumberOfPoints());
    for (Index p = 0; p < piece.NumberOfPoints(); ++p)
    {
      const auto inserted = merged.emplace(piece.pointGlobalIds[p], out.NumberOfPoints());
      if (inserted.second)
      {
        out.coords.insert(
          out.coords.end(), piece.coords.begin() + 3 * p, piece.coords.begin() + 3 * p + 3);
        out.pointGlobalIds.push_back(piece.pointGlobalIds[p]);
        if (metric)
          out.metric.insert(
            out.metric.end(), piece.metric.begin() + 6 * p, piece.metric.begin() + 6 * p + 6);
      }
      local[p] = inserted.first->second;
    }
    for (Index t = 0; t < piece.TetCapacity(); ++t)
    {
      if (!piece.IsTetAlive(t))
        continue;
      const Index* v = piece.Tet(t);
      out.AddTet(local[v[0]], local[v[1]], local[v[2]], local[v[3]], piece.tetRefs[t]);
    }
    for (Index s = 0; s < piece.TriangleCapacity(); ++s)
    {
      if (!piece.IsTriangleAlive(s))
        continue;
      const Index* v = piece.Triangle(s);
      triangles.push_back({ { local[v[0]], local[v[1]], local[v[2]] }, piece.triRefs[s] });
    }
    piece.Clear();
    piece = TetMesh();
  }
  out.BuildAdjacency();

  // Constrained faces that are interior now (the cuts between the pieces):
  // their triangles go. Only the constrained faces are hashed, and only the
  // interior faces whose three points are on one are looked up (a lookup
  // per interior face cost most of the merge of a 1.5 M-tet interface).
  FaceTable constrained(triangles.size()), interior;
  std::vector<char> onConstrained(static_cast<std::size_t>(out.NumberOfPoints()), 0);
  for (const Tri& tri : triangles)
    if (dropped(tri.ref))
    {
      constrained.Insert(tri.v[0], tri.v[1], tri.v[2], 0);
      for (const Index p : tri.v)
        onConstrained[p] = 1;
    }
  for (Index t = 0; !constrained.Empty() && t < out.TetCapacity(); ++t)
  {
    const Index* v = out.Tet(t);
    if (onConstrained[v[0]] + onConstrained[v[1]] + onConstrained[v[2]] + onConstrained[v[3]] < 3)
      continue;
    for (int f = 0; f < 4; ++f)
    {
      if (out.tetNeighbors[4 * t + f] == InvalidIndex || out.tetNeighbors[4 * t + f] / 4 < t)
        continue;
      const Index face[3] = { v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
        v[TetMesh::FaceVertex(f, 2)] };
      if (!onConstrained[face[0]] || !onConstrained[face[1]] || !onConstrained[face[2]])
        continue;
      if (constrained.Contains(face[0], face[1], face[2], 0))
        interior.Insert(face[0], face[1], face[2], 0);
    }
  }
  // One triangle per face, orientation and kind (constrained or surface):
  // the first of each, found in buckets by smallest point (a hash set of
  // every triangle cost as much as the rest of the merge).
  struct Sorted
  {
    Index b, c;
    int tag; // parity and kind; -1: dropped
  };
  std::vector<Sorted> sorted(triangles.size());
  std::vector<Index> offsets(static_cast<std::size_t>(out.NumberOfPoints()) + 1, 0),
    lowest(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
  {
    const Tri& tri = triangles[i];
    const bool isConstrained = IsConstrainedRef(tri.ref);
    FaceKey key = SortedFace(tri.v);
    const bool gone = dropped(tri.ref) && interior.Contains(key[0], key[1], key[2], 0);
    sorted[i] = { key[1], key[2],
      gone ? -1 : (Parity(tri.v) > 0 ? 0 : 1) + (isConstrained ? 2 : 0) };
    lowest[i] = key[0];
    ++offsets[key[0] + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<Index> bucket(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) // in input order within a bucket
    bucket[offsets[lowest[i]]++] = static_cast<Index>(i);
  for (Index begin = 0, p = 0; p < out.NumberOfPoints(); ++p) // offsets[p] is now its end
  {
    for (Index j = begin; j < offsets[p]; ++j)
    {
      Sorted& x = sorted[bucket[j]];
      for (Index k = begin; k < j && x.tag >= 0; ++k)
      {
        const Sorted& y = sorted[bucket[k]];
        if (y.tag == x.tag && y.b == x.b && y.c == x.c)
          x.tag = -1;
      }
    }
    begin = offsets[p];
  }
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (sorted[i].tag >= 0)
      out.AddTriangle(triangles[i].v[0], triangles[i].v[1], triangles[i].v[2], triangles[i].ref);
  return out;
}

int PartsForLevel(double estimatedTets, double minTetsPerPart, int previous)
{
  int parts = std::max(1, previous);
  if (minTetsPerPart > 0.0)
  {
    const double fit = std::floor(estimatedTets / minTetsPerPart);
    if (fit < parts)
      parts = std::max(1, static_cast<int>(fit));
  }
  return parts;
}

int FirstLevelParts(double estimatedTets, int cores, double maxTetsPerPart, long long tets)
{
  cores = std::max(1, std::min(cores, MaxPartsPerLevel));
  long long perCore = 1;
  if (maxTetsPerPart > 0.0 && estimatedTets > cores * maxTetsPerPart)
    perCore = static_cast<long long>(std::min(
      std::ceil(estimatedTets / (cores * maxTetsPerPart)), double(MaxPartsPerLevel / cores)));
  long long parts = cores * std::max<long long>(1, perCore);
  // Fewer tets than parts: the most whole rounds of the cores they allow.
  if (parts > tets)
    parts = tets >= cores ? tets / cores * cores : tets;
  return static_cast<int>(std::max<long long>(1, parts));
}

void ParallelForEach(int count, int threads, const std::function<void(int)>& task)
{
  threads = std::max(1, std::min(threads, count));
  if (threads == 1)
  {
    for (int i = 0; i < count; ++i)
      task(i);
    return;
  }
  std::atomic<int> next(0);
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&]()
  {
    for (int i = next++; i < count; i = next++)
    {
      try
      {
        task(i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure)
          failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k)
    pool.emplace_back(worker);
  for (std::thread& th : pool)
    th.join();
  if (failure)
    std::rethrow_exception(failure);
}

int NextLevelParts(Index interfaceTets, double estimatedTets, std::int64_t levelTets, int level,
  int parts, const LevelAdaptOptions& options)
{
  if (interfaceTets == 0)
    return 0;
  if (level + 1 >= options.maxLevels || interfaceTets >= 0.9 * levelTets)
    return 1;
  const int next = PartsForLevel(estimatedTets, options.minTetsPerPart, parts);
  return static_cast<int>(std::min<Index>(next, interfaceTets));
}

bool CutLevel(TetMesh& domain, int level, int parts, WorkMode mode, PartitionMethod interfaceMethod,
  std::vector<TetMesh>& pieces, std::vector<double>* partWork, std::string& error)
{
  pieces.clear();
  if (parts <= 1)
  {
    pieces.push_back(std::move(domain));
    domain = TetMesh();
    return true;
  }
  if (level > 1)
  {
    HilbertRenumber(domain);
    domain.BuildAdjacency();
  }
  PartitionResult partition;
  const PartitionMethod method = level == 1 ? PartitionMethod::Hilbert : interfaceMethod;
  if (!PartitionTets(domain, ComputeTetWork(domain, mode), parts, method, partition))
  {
    error = "level " + std::to_string(level) + ": " + partition.error;
    return false;
  }
  pieces = ExtractParts(domain, partition.part, parts);
  if (partWork)
    *partWork = partition.partWork;
  domain = TetMesh();
  return true;
}

LevelRun RunLevel(std::vector<TetMesh>& pieces, const std::vector<int>& ids,
  const LevelAdaptOptions& options, int level, const FinishedPieceSink& sink)
{
  LevelRun run;
  std::vector<PartOutcome> outcomes(pieces.size());
  std::vector<std::string> errors(pieces.size());
  std::vector<char> failed(pieces.size(), 0);
  ParallelForEach(static_cast<int>(pieces.size()), options.threads,
    [&](int k)
    {
      if (!AdaptPart(pieces[k], options, level, ids[k], outcomes[k], errors[k]))
      {
        failed[k] = 1;
        return;
      }
      const Index finished = outcomes[k].finished.NumberOfTets();
      if (finished > 0 && !sink(outcomes[k].finished, level, ids[k]))
      {
        failed[k] = 1;
        errors[k] = "the output of part " + std::to_string(ids[k]) + " of level " +
          std::to_string(level) + " could not be stored";
      }
      outcomes[k].finished = TetMesh(); // out of core: its memory goes now
      outcomes[k].finishedTets = finished;
    });
  std::vector<TetMesh> interfaces;
  for (std::size_t k = 0; k < pieces.size(); ++k)
  {
    if (failed[k] && run.ok)
    {
      run.ok = false;
      run.error = errors[k];
    }
    run.finishedTets += outcomes[k].finishedTets;
    run.partSeconds.push_back(outcomes[k].seconds);
    run.partTetsIn.push_back(outcomes[k].remesh.inputTets);
    run.partTetsOut.push_back(outcomes[k].remesh.outputTets);
    run.partPasses.push_back(static_cast<int>(outcomes[k].remesh.passes.size()));
    if (outcomes[k].interface.NumberOfTets() > 0)
      interfaces.push_back(std::move(outcomes[k].interface));
  }
  pieces.clear();
  run.interface = MergeByGlobalId(interfaces);
  return run;
}

LevelAdaptResult AdaptInLevels(
  TetMesh& mesh, const LevelAdaptOptions& options, const FinishedPieceSink& sink)
{
  LevelAdaptResult result;
  if (!mesh.HasMetric())
  {
    result.error = "the mesh has no metric";
    return result;
  }
  if (mesh.pointGlobalIds.empty())
  {
    mesh.pointGlobalIds.resize(mesh.NumberOfPoints());
    std::iota(mesh.pointGlobalIds.begin(), mesh.pointGlobalIds.end(), GlobalId(0));
  }
  LevelAdaptOptions opts = options;
  if (opts.firstNewId <= 0)
    opts.firstNewId = 1 + *std::max_element(mesh.pointGlobalIds.begin(), mesh.pointGlobalIds.end());
  if (!mesh.HasAdjacency())
    mesh.BuildAdjacency();
  if (mesh.NumberOfTriangles() == 0)
    mesh.AddMissingBoundaryTriangles(0);

  int parts = opts.maxLevels <= 1 ? 1 : std::max(1, opts.parts);
  parts = static_cast<int>(std::min<Index>(parts, mesh.NumberOfTets())); // 0: nothing to do
  double estimate = EstimatedTets(mesh); // of the level's domain, once remeshed
  for (int level = 1; parts > 0; ++level)
  {
    const double start = Now();
    LevelStats stats;
    stats.level = level;
    stats.parts = parts;
    stats.cores = std::min(parts, std::max(1, opts.threads));
    stats.domainTets = mesh.NumberOfTets();
    stats.estimatedTets = estimate;
    std::vector<TetMesh> pieces;
    if (!CutLevel(mesh, level, parts, opts.workMode, opts.interfaceMethod, pieces, &stats.partWork,
          result.error))
      return result;
    stats.partitionSeconds = Now() - start;
    std::vector<int> ids(pieces.size());
    std::iota(ids.begin(), ids.end(), 0);
    LevelRun run = RunLevel(pieces, ids, opts, level, sink);
    if (!run.ok)
    {
      result.error = run.error;
      return result;
    }
    mesh = std::move(run.interface);
    stats.finishedTets = run.finishedTets;
    stats.partSeconds = run.partSeconds;
    stats.partTetsIn = run.partTetsIn;
    stats.partTetsOut = run.partTetsOut;
    stats.partPasses = run.partPasses;
    for (const double t : run.partSeconds)
      stats.slowestPartSeconds = std::max(stats.slowestPartSeconds, t);
    stats.interfaceTets = mesh.NumberOfTets();
    result.finishedTets += stats.finishedTets;
    stats.totalFinished = result.finishedTets;
    stats.seconds = Now() - start;
    result.levels.push_back(stats);
    estimate = mesh.NumberOfTets() > 0 ? EstimatedTets(mesh) : 0.0;
    parts = NextLevelParts(
      mesh.NumberOfTets(), estimate, stats.finishedTets + stats.interfaceTets, level, parts, opts);
  }
  result.ok = true;
  return result;
}
} // namespace paraadapt

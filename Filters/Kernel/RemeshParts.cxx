#include "RemeshParts.h"

#include "Interface.h"
#include "LevelAdapt.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <ostream>
#include <sstream>

namespace paraadapt
{
PartsRemeshResult RemeshParts(
  TetMesh& mesh, const std::vector<int>& part, const RemeshOptions& options, int threads)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  PartsRemeshResult result;
  result.inputTets = mesh.NumberOfTets();
  const Index capacity = mesh.TetCapacity();
  if (part.size() != static_cast<std::size_t>(capacity))
  {
    result.error = "the part array has " + std::to_string(part.size()) + " values for " +
      std::to_string(capacity) + " tet slots";
    return result;
  }
  std::vector<int>& values = result.partValues;
  for (Index t = 0; t < capacity; ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    if (part[t] < 0)
    {
      result.error = "tet " + std::to_string(t) + " has part " + std::to_string(part[t]) +
        " (parts are numbered from 0)";
      return result;
    }
    values.push_back(part[t]);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  const int parts = static_cast<int>(values.size());
  if (parts == 0)
  {
    result.error = "the mesh has no tets";
    return result;
  }
  std::vector<int> dense(static_cast<std::size_t>(capacity), -1);
  for (Index t = 0; t < capacity; ++t)
    if (mesh.IsTetAlive(t))
      dense[t] = static_cast<int>(
        std::lower_bound(values.begin(), values.end(), part[t]) - values.begin());
  if (!mesh.HasAdjacency())
    mesh.BuildAdjacency();

  // The pieces meet again by point ids: local ones (what the extraction
  // gives a mesh without ids), whatever ids the input has; the input's are
  // put back after.
  const Index inputPoints = mesh.NumberOfPoints();
  const bool hasIds = mesh.pointGlobalIds.size() == static_cast<std::size_t>(inputPoints);
  std::vector<GlobalId> inputIds;
  mesh.pointGlobalIds.swap(inputIds);
  std::vector<TetMesh> pieces = ExtractParts(mesh, dense, parts, PartFaceRef);
  mesh.pointGlobalIds.swap(inputIds);

  threads = std::max(1, std::min(threads, parts));
  result.parts.resize(static_cast<std::size_t>(parts));
  std::vector<std::ostringstream> logs(threads > 1 ? parts : 0);
  std::vector<double> done(static_cast<std::size_t>(parts), 0.0);
  std::mutex progressMutex;
  std::atomic<bool> stop(false);
  // Under the mutex: the fraction of every part's passes, to the caller.
  const auto report = [&](int k, double fraction)
  {
    std::lock_guard<std::mutex> lock(progressMutex);
    done[k] = fraction;
    const double all = std::accumulate(done.begin(), done.end(), 0.0) / parts;
    if (options.progress && !stop && !options.progress(all))
      stop = true;
    return !stop;
  };
  ParallelForEach(parts, threads,
    [&](int k)
    {
      RemeshOptions own = options;
      if (threads > 1 && options.log)
        own.log = &logs[k];
      if (own.log && own.verbosity >= 1)
        *own.log << "part " << values[k] << ":\n";
      own.progress = [&report, k](double fraction) { return report(k, fraction); };
      result.parts[k] = Remesh(pieces[k], own);
      report(k, 1.0); // a part may stop before its last pass
    });
  if (options.log)
    for (const std::ostringstream& log : logs)
      *options.log << log.str();
  for (int k = 0; k < parts; ++k)
  {
    const RemeshResult& r = result.parts[k];
    if (!r.ok)
    {
      result.error = "part " + std::to_string(values[k]) + ": " + r.error;
      return result; // `mesh` was only read
    }
    result.aborted = result.aborted || r.aborted;
  }

  // New points: ids after the input's, part after part, for the merge.
  GlobalId next = inputPoints;
  for (int k = 0; k < parts; ++k)
  {
    for (GlobalId& id : pieces[k].pointGlobalIds)
      if (id < 0)
        id = next++;
    result.partOfTet.insert(
      result.partOfTet.end(), static_cast<std::size_t>(pieces[k].NumberOfTets()), values[k]);
  }
  TetMesh merged = MergeByGlobalId(pieces, PartFaceRef);
  if (!hasIds)
    merged.pointGlobalIds.clear();
  else
    for (GlobalId& id : merged.pointGlobalIds)
      id = id < inputPoints ? mesh.pointGlobalIds[static_cast<std::size_t>(id)] : GlobalId(-1);
  const std::vector<Index> tetOf = merged.TetOfEachTriangle();
  result.partOfTriangle.reserve(tetOf.size());
  for (const Index t : tetOf)
    result.partOfTriangle.push_back(t == InvalidIndex ? -1 : result.partOfTet[t]);
  mesh = std::move(merged);
  result.outputTets = mesh.NumberOfTets();
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.ok = true;
  return result;
}
} // namespace paraadapt

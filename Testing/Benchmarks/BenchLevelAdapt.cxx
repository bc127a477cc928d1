// The level loop (LevelAdapt.h) against the serial remesher on the same
// input, in one process: the per-level table (the paper's Tables 3 to 8) and
// the conformity of the union of the finished pieces beside the serial one.
//
//   BenchLevelAdapt <cube-linear|polar-1|polar-2> <complexity, 0 = unscaled>
//                   <input.mesh | cube:n> <serial adaptations first>
//                   <parts> <threads> [min tets per part = 100000] [serial:
//                   1/0] [work mode = Anisotropic] [interface method =
//                   BFSRestartHilbert] [interface layers = 2]
//
// The input is first adapted serially the given number of times (a start
// close to the metric, like a solver's adaptation loop); then one more
// adaptation runs both ways. The union is measured in memory (the pieces
// are kept here only to measure them; the filter streams them to disk).
// With PARAADAPT_PIECES=1, each finished piece is also measured alone, in
// the analytic metric and in the metric the remesher interpolated (its own).
#include "AnalyticMetric.h"
#include "ConformityReport.h"
#include "LevelAdapt.h"
#include "MeditIO.h"
#include "MeshFixtures.h"
#include "BenchCase.h"
#include "RemeshOverrides.h"
#include "Remesher.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>
#include <sys/resource.h>

using namespace paraadapt;

namespace
{
double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double PeakMB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

ConformityReport PrintConformity(
  const char* what, TetMesh mesh, double seconds, AnalyticMetricKind kind, double scale)
{
  SetAnalyticMetric(mesh, kind, scale);
  const ConformityReport r = EvaluateConformity(mesh, nullptr, nullptr);
  std::printf("%-12s %10d %9.2f %10.0f %8.2f %8.3f %5.2f-%-5.2f %s\n", what, mesh.NumberOfTets(),
    seconds, mesh.NumberOfTets() / std::max(seconds, 1e-9),
    100.0 * r.lengthUnit / std::max<std::int64_t>(r.edges, 1), r.qualityMin, r.lengthMin,
    r.lengthMax, r.IsValid() ? "valid" : ("INVALID " + r.Format()).c_str());
  return r;
}

/// One finished piece alone: in the analytic metric (as the union is judged)
/// and in its own metric, the one the remesher interpolated and adapted to.
void PrintPiece(int level, int part, TetMesh piece, AnalyticMetricKind kind, double scale)
{
  const ConformityReport own = EvaluateConformity(piece, nullptr, nullptr);
  SetAnalyticMetric(piece, kind, scale);
  const ConformityReport r = EvaluateConformity(piece, nullptr, nullptr);
  std::printf("piece L%d part %-3d %10d %8.2f %8.3f %5.2f-%-5.2f own metric: %8.3f %5.2f-%-5.2f\n",
    level, part, piece.NumberOfTets(), 100.0 * r.lengthUnit / std::max<std::int64_t>(r.edges, 1),
    r.qualityMin, r.lengthMin, r.lengthMax, own.qualityMin, own.lengthMin, own.lengthMax);
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 7)
  {
    std::cerr << "usage: " << argv[0]
              << " <metric> <complexity> <input.mesh|cube:n> <serial "
                 "adaptations> <parts> <threads>"
                 " [min tets per part] [serial 1/0] [work mode] [interface method]"
                 " [interface layers]\n";
    return 2;
  }
  LevelAdaptOptions options;
  options.parts = std::atoi(argv[5]);
  options.threads = std::atoi(argv[6]);
  if (argc > 7)
    options.minTetsPerPart = std::atof(argv[7]);
  const bool serial = argc > 8 ? std::atoi(argv[8]) != 0 : true;
  if (const char* verbose = std::getenv("PARAADAPT_VERBOSE"))
  {
    options.remesh.verbosity = std::atoi(verbose); // the remesher's lines per pass
    options.remesh.log = &std::cout;
  }
  std::string unknown; // PARAADAPT_REMESH: the remesher's options, in every run here
  if (!paraadapt_bench::ApplyRemeshOverrides(options.remesh, unknown))
  {
    std::cerr << "unknown option " << unknown << "\n";
    return 2;
  }
  if (argc > 9 && !ParseWorkMode(argv[9], options.workMode))
  {
    std::cerr << "work mode: Anisotropic, Isotropic or Density\n";
    return 2;
  }
  if (argc > 10 && !ParsePartitionMethod(argv[10], options.interfaceMethod))
  {
    std::cerr << "interface method: Hilbert, BFS, BFSRestart or BFSRestartHilbert\n";
    return 2;
  }
  if (argc > 11)
    options.interfaceLayers = std::max(1, std::atoi(argv[11]));

  // The start's adaptations take the same options (PARAADAPT_REMESH), quietly.
  paraadapt_bench::StartedCase input;
  if (!paraadapt_bench::StartCase(argv, options.remesh, input))
    return 1;
  const AnalyticMetricKind kind = input.kind;
  const double scale = input.scale;
  TetMesh& mesh = input.mesh;
  std::printf("input: %d tets; %d parts, %d threads, min %.0f tets per part\n\n",
    mesh.NumberOfTets(), options.parts, options.threads, options.minTetsPerPart);

  std::printf("%-12s %10s %9s %10s %8s %8s %11s\n", "run", "tets", "seconds", "tets/s", "unit %",
    "min q", "lengths");
  if (serial)
  {
    TetMesh copy = mesh;
    const auto start = std::chrono::steady_clock::now();
    if (!Remesh(copy, options.remesh).ok)
      return 1;
    PrintConformity("serial", copy, Seconds(start), kind, scale);
    std::fflush(stdout);
  }

  std::vector<TetMesh> pieces;
  std::vector<std::pair<int, int>> pieceLevelPart;
  std::mutex mutex;
  const auto start = std::chrono::steady_clock::now();
  const LevelAdaptResult result = AdaptInLevels(mesh, options,
    [&](TetMesh& piece, int level, int part)
    {
      std::lock_guard<std::mutex> lock(mutex);
      pieces.push_back(std::move(piece));
      pieceLevelPart.emplace_back(level, part);
      return true;
    });
  const double seconds = Seconds(start);
  if (!result.ok)
  {
    std::cerr << result.error << "\n";
    return 1;
  }
  const double peak = PeakMB();
  const char* perPiece = std::getenv("PARAADAPT_PIECES");
  if (perPiece && std::atoi(perPiece) != 0)
    for (std::size_t k = 0; k < pieces.size(); ++k)
      PrintPiece(pieceLevelPart[k].first, pieceLevelPart[k].second, pieces[k], kind, scale);
  const ConformityReport levels =
    PrintConformity("levels", MergeByGlobalId(pieces), seconds, kind, scale);

  std::printf("\n%5s %6s %8s %12s %12s %12s %9s %9s %6s %10s %10s\n", "level", "% done", "parts",
    "domain tets", "interface", "finished", "seconds", "slowest", "cores", "elt/s", "elt/s/core");
  for (const LevelStats& s : result.levels)
  {
    const double rate = s.finishedTets / std::max(s.seconds, 1e-9);
    std::printf("%5d %6.1f %8d %12lld %12lld %12lld %9.2f %9.2f %6d %10.0f %10.0f\n", s.level,
      100.0 * s.totalFinished / std::max<std::int64_t>(result.finishedTets, 1), s.parts,
      static_cast<long long>(s.domainTets), static_cast<long long>(s.interfaceTets),
      static_cast<long long>(s.totalFinished), s.seconds, s.slowestPartSeconds, s.cores, rate,
      rate / s.cores);
  }
  // Time per part against the work it was balanced by (the paper's Table 1).
  const LevelStats& first = result.levels.front();
  if (first.partSeconds.size() > 1)
  {
    double sum = 0.0, most = 0.0;
    for (const double t : first.partSeconds)
    {
      sum += t;
      most = std::max(most, t);
    }
    std::printf("\nlevel 1, balanced by %s work: part seconds", WorkModeName(options.workMode));
    for (const double t : first.partSeconds)
      std::printf(" %.2f", t);
    std::printf("; max / mean %.3f; part work", most / (sum / first.partSeconds.size()));
    for (const double w : first.partWork)
      std::printf(" %.4g", w);
    std::printf("\n");
    for (std::size_t k = 0; k < first.partTetsOut.size(); ++k)
      std::printf("  part %zu: %lld tets in, %lld out, %d passes, %.0f tets out/s\n", k,
        static_cast<long long>(first.partTetsIn[k]), static_cast<long long>(first.partTetsOut[k]),
        first.partPasses[k], first.partTetsOut[k] / std::max(first.partSeconds[k], 1e-9));
  }
  std::printf("\npeak memory %.0f MB (the finished pieces are kept here to "
              "measure them)\n",
    peak);
  // The union's unrounded figures, as BenchRemesh prints them: what
  // remesh_spread.sh reads (through level_adapt_case.sh).
  if (levels.IsValid())
    std::printf("exact: unit %.6f %% lengths %.6f %.6f min q %.6f\n",
      100.0 * levels.lengthUnit / std::max<std::int64_t>(levels.edges, 1), levels.lengthMin,
      levels.lengthMax, levels.qualityMin);
  return 0;
}

// RemeshParts (the Cavity Remesh filter's Remesh Each Part) against the
// serial remesher on the same input, in one process: wall time, tets and the
// conformity of the whole output, for each number of threads.
//
//   BenchRemeshParts <cube-linear|polar-1|polar-2> <complexity, 0 = unscaled>
//                    <input.mesh | cube:n> <serial adaptations first>
//                    <parts> <threads, e.g. 1,2> [runs = 3]
//
// The input is first adapted serially the given number of times (a start
// close to the metric, as in a solver's loop), then cut into Hilbert parts
// of equal tet counts (PartitionTets), then adapted once more: whole (the
// "serial" row) and part by part. Each row gives the median of the runs.
// PARAADAPT_VERBOSE=1 prints the timed runs' pass lines, PARAADAPT_REMESH
// sets remesher options (RemeshOverrides.h).
#include "AnalyticMetric.h"
#include "ConformityReport.h"
#include "MeditIO.h"
#include "MeshFixtures.h"
#include "Partition.h"
#include "BenchCase.h"
#include "RemeshOverrides.h"
#include "RemeshParts.h"
#include "Remesher.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace paraadapt;

namespace
{
/// Median wall seconds of `runs` calls of `adapt` on copies of `mesh`; the
/// last run's output in `out`.
double MedianSeconds(
  const TetMesh& mesh, int runs, const std::function<bool(TetMesh&)>& adapt, TetMesh& out)
{
  std::vector<double> seconds;
  for (int r = 0; r < runs; ++r)
  {
    out = mesh;
    const auto start = std::chrono::steady_clock::now();
    if (!adapt(out))
      return -1.0;
    seconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

void PrintRow(const std::string& what, TetMesh mesh, double seconds, AnalyticMetricKind kind,
  double scale)
{
  SetAnalyticMetric(mesh, kind, scale);
  const ConformityReport r = EvaluateConformity(mesh, nullptr, nullptr);
  std::printf("%-12s %10d %9.2f %10.0f %8.2f %8.3f %5.2f-%-5.2f %s\n", what.c_str(),
    mesh.NumberOfTets(), seconds, mesh.NumberOfTets() / std::max(seconds, 1e-9),
    100.0 * r.lengthUnit / std::max<std::int64_t>(r.edges, 1), r.qualityMin, r.lengthMin,
    r.lengthMax, r.IsValid() ? "valid" : ("INVALID " + r.Format()).c_str());
  std::fflush(stdout);
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 7)
  {
    std::cerr << "usage: " << argv[0]
              << " <metric> <complexity> <input.mesh|cube:n> <serial adaptations> <parts>"
                 " <threads,...> [runs]\n";
    return 2;
  }
  const int parts = std::atoi(argv[5]);
  std::vector<int> threadCounts;
  {
    std::istringstream list(argv[6]);
    for (std::string item; std::getline(list, item, ',');)
      threadCounts.push_back(std::max(1, std::atoi(item.c_str())));
  }
  const int runs = argc > 7 ? std::max(1, std::atoi(argv[7])) : 3;
  RemeshOptions options;
  std::string unknown; // PARAADAPT_REMESH: the remesher's options, in every run here
  if (!paraadapt_bench::ApplyRemeshOverrides(options, unknown))
  {
    std::cerr << "unknown option " << unknown << "\n";
    return 2;
  }

  paraadapt_bench::StartedCase start;
  if (!paraadapt_bench::StartCase(argv, options, start))
    return 1;
  const AnalyticMetricKind kind = start.kind;
  const double scale = start.scale;
  TetMesh& mesh = start.mesh;
  if (const char* verbose = std::getenv("PARAADAPT_VERBOSE")) // the timed runs' pass lines
  {
    options.verbosity = std::atoi(verbose);
    options.log = &std::cout;
  }
  mesh.BuildAdjacency();
  PartitionResult cut;
  if (!PartitionTets(mesh, std::vector<double>(mesh.TetCapacity(), 1.0), parts,
        PartitionMethod::Hilbert, cut))
  {
    std::cerr << cut.error << "\n";
    return 1;
  }
  std::int64_t faces = 0;
  for (const std::int64_t f : CountInterfaceFaces(mesh, cut.part, parts))
    faces += f;
  std::printf("input: %d tets; %d Hilbert parts, %lld faces between them; median of %d runs\n\n",
    mesh.NumberOfTets(), parts, static_cast<long long>(faces / 2), runs);
  std::printf("%-12s %10s %9s %10s %8s %8s %11s\n", "run", "tets", "seconds", "tets/s", "unit %",
    "min q", "lengths");

  TetMesh out;
  double seconds =
    MedianSeconds(mesh, runs, [&](TetMesh& m) { return Remesh(m, options).ok; }, out);
  if (seconds < 0)
    return 1;
  PrintRow("serial", out, seconds, kind, scale);
  for (const int threads : threadCounts)
  {
    seconds = MedianSeconds(mesh, runs,
      [&](TetMesh& m)
      {
        const PartsRemeshResult r = RemeshParts(m, cut.part, options, threads);
        if (!r.ok)
          std::cerr << r.error << "\n";
        return r.ok;
      },
      out);
    if (seconds < 0)
      return 1;
    PrintRow("parts, " + std::to_string(threads) + "t", out, seconds, kind, scale);
  }
  return 0;
}

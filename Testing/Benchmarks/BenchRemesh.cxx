// The UGAWG adaptation loop on the kernel's remesher: evaluate an analytic
// metric at the vertices, remesh, repeat; one line of figures per
// adaptation, then the benchmark report of the last mesh.
//
//   BenchRemesh <cube-linear|polar-1|polar-2> <input.mesh> [adaptations=6]
//               [complexity=0 (unscaled)] [output.meshb]
#include "AnalyticMetric.h"
#include "ConformityReport.h"
#include "MeditIO.h"
#include "RemeshOverrides.h"
#include "Remesher.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/resource.h>

using namespace paraadapt;

namespace
{
double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0]
              << " <cube-linear|polar-1|polar-2> <input.mesh> [adaptations] [complexity] [out]\n";
    return 2;
  }
  AnalyticMetricKind kind;
  if (!ParseAnalyticMetricName(argv[1], kind))
  {
    std::cerr << "unknown metric " << argv[1] << "\n";
    return 2;
  }
  const int adaptations = argc > 3 ? std::atoi(argv[3]) : 6;
  const double complexity = argc > 4 ? std::atof(argv[4]) : 0.0;
  const double scale = complexity > 0 ? ComplexityScaleFactor(kind, complexity) : 1.0;
  TetMesh mesh;
  std::string error;
  if (!ReadMeditMesh(argv[2], mesh, error))
  {
    std::cerr << error << "\n";
    return 1;
  }
  RemeshOptions options;
  options.verbosity = std::getenv("PARAADAPT_VERBOSE") ? std::atoi(std::getenv("PARAADAPT_VERBOSE")) : 0;
  options.log = &std::cout;
  // Option overrides for experiments: PARAADAPT_REMESH="name=value,...".
  std::string unknown;
  if (!paraadapt_bench::ApplyRemeshOverrides(options, unknown))
  {
    std::cerr << "unknown option " << unknown << "\n";
    return 2;
  }
  // The last two columns use the metric the remesher adapted to (the input's,
  // interpolated at the new points) rather than the analytic one: they tell
  // the remesher's own error from the input's interpolation of the metric.
  std::printf("%4s %10s %10s %9s %9s %8s %8s %10s %8s %6s %9s %9s %9s\n", "adap", "tets in",
    "tets out", "seconds", "tets/s", "unit %", "min q", "len range", "peak MB", "", "own unit",
    "own max", "own min q");
  ConformityReport report;
  for (int i = 1; i <= adaptations; ++i)
  {
    SetAnalyticMetric(mesh, kind, scale);
    const RemeshResult result = Remesh(mesh, options);
    if (!result.ok)
    {
      std::cerr << "remesh failed: " << result.error << "\n";
      return 1;
    }
    const double peak = PeakMegabytes(); // the remesher's, before the reports' edge lists
    const ConformityReport own = EvaluateConformity(mesh, nullptr, nullptr);
    SetAnalyticMetric(mesh, kind, scale);
    report = EvaluateConformity(mesh, nullptr, nullptr);
    char range[32];
    std::snprintf(range, sizeof(range), "%.2f-%.2f", report.lengthMin, report.lengthMax);
    std::printf("%4d %10d %10d %9.3f %9.0f %8.2f %8.3f %10s %8.0f %6s %9.2f %9.2f %9.3f\n", i,
      result.inputTets, result.outputTets, result.seconds, result.outputTets / result.seconds,
      100.0 * report.lengthUnit / std::max<std::int64_t>(report.edges, 1), report.qualityMin,
      range, peak, report.IsValid() ? "valid" : "INVALID",
      100.0 * own.lengthUnit / std::max<std::int64_t>(own.edges, 1), own.lengthMax,
      own.qualityMin);
    std::fflush(stdout);
  }
  std::cout << report.Format();
  // Unrounded, for judging the goals: the table's 0.500 may be 0.4997.
  std::printf("exact: unit %.6f %% lengths %.6f %.6f min q %.6f\n",
    100.0 * report.lengthUnit / std::max<std::int64_t>(report.edges, 1), report.lengthMin,
    report.lengthMax, report.qualityMin);
  if (argc > 5 && !WriteMeditMesh(argv[5], mesh, error))
  {
    std::cerr << error << "\n";
    return 1;
  }
  return report.IsValid() ? 0 : 1;
}

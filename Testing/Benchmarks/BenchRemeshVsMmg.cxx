// The UGAWG procedure run by ParaAdapt's remesher and by Mmg's mmg3d in the
// same process, side by side: per adaptation the tets out, wall time, tets
// per second, peak memory (mmg3d: its largest child process), and both
// conformity figures with the analytic metric at the output vertices.
//
//   BenchRemeshVsMmg <cube-linear|polar-1|polar-2> <complexity, 0 = unscaled>
//                    <input.mesh | cube:n> <adaptations> <work dir> [mmg3d]
//
// Without the mmg3d path (or when it does not exist) only ParaAdapt runs.
#include "AnalyticMetric.h"
#include "ConformityReport.h"
#include "MeditIO.h"
#include "MeshFixtures.h"
#include "BenchCase.h"
#include "RemeshOverrides.h"
#include "Remesher.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>

using namespace paraadapt;

namespace
{
void PrintRow(const char* code, int adaptation, const TetMesh& mesh, double seconds,
  double peakMB, AnalyticMetricKind kind, double scale)
{
  TetMesh measured = mesh;
  SetAnalyticMetric(measured, kind, scale);
  const ConformityReport r = EvaluateConformity(measured, nullptr, nullptr);
  std::printf("%-10s %4d %10d %9.2f %10.0f %9.1f %8.2f %8.3f %5.2f-%-5.2f %s\n", code,
    adaptation, mesh.NumberOfTets(), seconds, mesh.NumberOfTets() / seconds, peakMB,
    100.0 * r.lengthUnit / std::max<std::int64_t>(r.edges, 1), r.qualityMin, r.lengthMin,
    r.lengthMax, r.IsValid() ? "valid" : "INVALID");
}

/// One adaptation by mmg3d of `mesh` with its metric, through Medit files.
bool RunMmg(const std::string& mmg, const std::string& dir, TetMesh& mesh, double& seconds)
{
  std::string error;
  const std::string in = dir + "/input.meshb", sol = dir + "/input.solb", out = dir + "/mmg.meshb";
  MeditSolution field;
  field.numberOfComponents = 6;
  field.values = mesh.metric;
  if (!WriteMeditMesh(in, mesh, error) ||
    !WriteMeditSolution(sol, { field }, mesh.NumberOfPoints(), error))
  {
    std::cerr << error << "\n";
    return false;
  }
  // No gradation: the remesher here has none by default either.
  const std::string command = mmg + " -in " + in + " -sol " + sol + " -out " + out +
    " -hgrad -1 -v 0 > " + dir + "/mmg.log 2>&1";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  TetMesh result;
  if (status != 0 || !ReadMeditMesh(out, result, error))
  {
    std::cerr << "mmg3d failed (" << status << "): " << error << "\n";
    return false;
  }
  mesh = std::move(result);
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 6)
  {
    std::cerr << "usage: " << argv[0]
              << " <metric> <complexity, 0 = unscaled> <input.mesh> <adaptations> <work dir> [mmg3d]\n";
    return 2;
  }
  AnalyticMetricKind kind;
  double scale = 1.0;
  if (!paraadapt_bench::ParseMetricCase(argv[1], std::atof(argv[2]), kind, scale))
    return 2;
  const int adaptations = std::atoi(argv[4]);
  const std::string dir = argv[5];
  const std::string mmg = argc > 6 ? argv[6] : "";
  paraadapt::RemeshOptions remeshOptions; // ParaAdapt's side: the defaults, or PARAADAPT_REMESH
  std::string unknown;
  if (!paraadapt_bench::ApplyRemeshOverrides(remeshOptions, unknown))
  {
    std::cerr << "unknown option " << unknown << "\n";
    return 2;
  }
  TetMesh input;
  if (!paraadapt_bench::LoadInput(argv[3], input))
    return 1;
  std::printf("%-10s %4s %10s %9s %10s %9s %8s %8s %11s\n", "code", "adap", "tets", "seconds",
    "tets/s", "peak MB", "unit %", "min q", "lengths");
  struct stat info;
  const bool haveMmg = !mmg.empty() && stat(mmg.c_str(), &info) == 0;
  if (!haveMmg)
    std::printf("(no mmg3d given or found: ParaAdapt alone)\n");
  for (const bool useMmg : { true, false })
  {
    if (useMmg && !haveMmg)
      continue;
    TetMesh mesh = input;
    for (int i = 1; i <= adaptations; ++i)
    {
      SetAnalyticMetric(mesh, kind, scale);
      double seconds = 0.0;
      if (useMmg)
      {
        if (!RunMmg(mmg, dir, mesh, seconds))
          return 1;
      }
      else
      {
        const auto start = std::chrono::steady_clock::now();
        const RemeshResult result = Remesh(mesh, remeshOptions);
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!result.ok)
        {
          std::cerr << result.error << "\n";
          return 1;
        }
      }
      rusage usage{};
      getrusage(useMmg ? RUSAGE_CHILDREN : RUSAGE_SELF, &usage);
      PrintRow(useMmg ? "mmg3d" : "ParaAdapt", i, mesh, seconds, usage.ru_maxrss / 1024.0, kind, scale);
      std::fflush(stdout);
    }
  }
  return 0;
}

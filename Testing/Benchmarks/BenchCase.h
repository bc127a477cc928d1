// What the UGAWG table drivers share: the analytic metric of a case scaled to
// a complexity, and the input mesh (a Medit file, or cube:n for the
// structured cube of 6 n^3 tets).
#ifndef paraadapt_BenchCase_h
#define paraadapt_BenchCase_h

#include "AnalyticMetric.h"
#include "MeditIO.h"
#include "MeshFixtures.h"
#include "Remesher.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace paraadapt_bench
{
/// The metric `name` (cube-linear, polar-1, polar-2) and the factor that
/// scales it to `complexity` (0 or less: unscaled, factor 1); false, with a
/// message, on an unknown name.
inline bool ParseMetricCase(
  const char* name, double complexity, paraadapt::AnalyticMetricKind& kind, double& scale)
{
  if (!paraadapt::ParseAnalyticMetricName(name, kind))
  {
    std::cerr << "unknown metric " << name << "\n";
    return false;
  }
  scale = complexity > 0 ? paraadapt::ComplexityScaleFactor(kind, complexity) : 1.0;
  return true;
}

/// The input mesh of `source`: cube:n, or a Medit file; false, with the
/// reader's error, when it cannot be read.
inline bool LoadInput(const std::string& source, paraadapt::TetMesh& mesh)
{
  std::string error;
  if (source.rfind("cube:", 0) == 0)
    mesh = paraadapt::MakeCubeMesh(std::atoi(source.c_str() + 5));
  else if (!paraadapt::ReadMeditMesh(source, mesh, error))
  {
    std::cerr << error << "\n";
    return false;
  }
  return true;
}
/// The start of a table driver's runs, from its first four arguments
/// <metric> <complexity> <input> <serial adaptations first>: the input
/// adapted that many times with `options` (quietly), the metric then set at
/// its vertices: a start close to the metric, as in a solver's loop.
struct StartedCase
{
  paraadapt::AnalyticMetricKind kind;
  double scale = 1.0;
  paraadapt::TetMesh mesh;
};

/// False, with a message, on a bad name, an unreadable input or a refused
/// adaptation.
inline bool StartCase(char** argv, paraadapt::RemeshOptions options, StartedCase& c)
{
  if (!ParseMetricCase(argv[1], std::atof(argv[2]), c.kind, c.scale) ||
    !LoadInput(argv[3], c.mesh))
    return false;
  options.verbosity = 0;
  options.log = nullptr;
  for (int i = 0, n = std::atoi(argv[4]); i < n; ++i)
  {
    paraadapt::SetAnalyticMetric(c.mesh, c.kind, c.scale);
    const paraadapt::RemeshResult r = paraadapt::Remesh(c.mesh, options);
    if (!r.ok)
    {
      std::cerr << r.error << "\n";
      return false;
    }
  }
  paraadapt::SetAnalyticMetric(c.mesh, c.kind, c.scale);
  return true;
}
} // namespace paraadapt_bench

#endif

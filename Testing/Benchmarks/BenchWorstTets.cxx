// The worst tets of a mesh in an analytic metric: where a remesher change
// should look when a run's worst quality falls (Documentation/Benchmarks.md,
// "Ideal apexes while the edges are near unit").
//
//   BenchWorstTets <cube-linear|polar-1|polar-2> <mesh.mesh|.meshb> [count = 10]
//
// For each of the `count` worst tets (mean-ratio quality in the metric at
// the vertices): its quality, its points with their kind (interior,
// surface, ridge or corner, the remesher's own classification with a 45
// degree ridge angle) and the metric lengths of its six edges.
#include "AnalyticMetric.h"
#include "MeditIO.h"
#include "Metric.h"
#include "SurfaceFeatures.h"
#include "TetMesh.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

using namespace paraadapt;

namespace
{
const char* KindName(PointKind kind)
{
  switch (kind)
  {
    case PointKind::Interior:
      return "interior";
    case PointKind::Surface:
      return "surface";
    case PointKind::Ridge:
      return "ridge";
    case PointKind::Corner:
      return "corner";
    case PointKind::Frozen:
      return "frozen";
    case PointKind::Removed:
      return "removed";
  }
  return "?";
}
} // namespace

int main(int argc, char** argv)
{
  AnalyticMetricKind kind;
  if (argc < 3 || !ParseAnalyticMetricName(argv[1], kind))
  {
    std::fprintf(stderr, "usage: %s <cube-linear|polar-1|polar-2> <mesh> [count]\n", argv[0]);
    return 2;
  }
  TetMesh mesh;
  std::string error;
  if (!ReadMeditMesh(argv[2], mesh, error))
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const int count = argc > 3 ? std::max(1, std::atoi(argv[3])) : 10;
  SetAnalyticMetric(mesh, kind);
  SurfaceFeatures features;
  features.Build(mesh, 45.0, false);

  std::vector<std::pair<double, Index>> qualities;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    const double* p[4];
    SymTensor m[4];
    const SymTensor* mp[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = mesh.PointPtr(v[k]);
      m[k] = mesh.Metric(v[k]);
      mp[k] = &m[k];
    }
    qualities.emplace_back(MeanRatioQuality(p, mp), t);
  }
  const std::size_t shown = std::min<std::size_t>(count, qualities.size());
  std::partial_sort(qualities.begin(), qualities.begin() + shown, qualities.end());
  std::printf("%zu tets; the %zu worst in %s:\n", qualities.size(), shown, argv[1]);
  for (std::size_t i = 0; i < shown; ++i)
  {
    const Index t = qualities[i].second;
    const Index* v = mesh.Tet(t);
    std::printf("tet %lld, quality %.4f\n", static_cast<long long>(t), qualities[i].first);
    for (int k = 0; k < 4; ++k)
    {
      const double* x = mesh.PointPtr(v[k]);
      std::printf("  point %lld (%.4f, %.4f, %.4f) %s\n", static_cast<long long>(v[k]), x[0],
        x[1], x[2], KindName(features.Kind(v[k])));
    }
    std::printf("  edge lengths:");
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        std::printf(" %d-%d %.3f", a, b,
          EdgeLength(mesh.PointPtr(v[a]), mesh.PointPtr(v[b]), mesh.Metric(v[a]),
            mesh.Metric(v[b])));
    std::printf("\n");
  }
  return 0;
}

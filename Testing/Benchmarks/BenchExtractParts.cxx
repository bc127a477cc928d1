// Cutting a mesh into its parts as closed meshes: one ExtractTets per part
// (a pass over the whole mesh each) against ExtractTetParts (one pass, then
// each part's own size), on a Hilbert-partitioned cube with its boundary
// triangles, for several numbers of parts. Both give the same meshes.
//
//   BenchExtractParts [n = 60] [runs = 3]
#include "Hilbert.h"
#include "Interface.h"
#include "MeshFixtures.h"
#include "Partition.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace paraadapt;

namespace
{
using Clock = std::chrono::steady_clock;

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool SameMeshes(const std::vector<TetMesh>& a, const std::vector<TetMesh>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].coords != b[k].coords || a[k].tetVertices != b[k].tetVertices ||
      a[k].tetNeighbors != b[k].tetNeighbors || a[k].triVertices != b[k].triVertices ||
      a[k].triRefs != b[k].triRefs || a[k].pointGlobalIds != b[k].pointGlobalIds)
      return false;
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 60;
  const int runs = std::max(argc > 2 ? std::atoi(argv[2]) : 3, 1);
  TetMesh mesh = MakeCubeMesh(n);
  HilbertRenumber(mesh);
  mesh.BuildAdjacency();
  mesh.AddMissingBoundaryTriangles(1);
  const std::vector<double> work(mesh.TetCapacity(), 1.0);
  std::printf("cube n = %d: %d tets, median of %d runs\n", n, mesh.NumberOfTets(), runs);
  std::printf("| parts | one ExtractTets per part (s) | ExtractTetParts (s) | ratio | same meshes |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const int parts : { 2, 16, 128, 1024 })
  {
    PartitionResult partition;
    if (!PartitionTets(mesh, work, parts, PartitionMethod::Hilbert, partition))
      return 1;
    std::vector<double> perPart, once;
    bool same = true;
    for (int r = 0; r < runs; ++r)
    {
      const Clock::time_point start = Clock::now();
      std::vector<TetMesh> a(parts);
      std::vector<char> keep(mesh.TetCapacity());
      for (int k = 0; k < parts; ++k)
      {
        for (Index t = 0; t < mesh.TetCapacity(); ++t)
          keep[t] = mesh.IsTetAlive(t) && partition.part[t] == k;
        a[k] = ExtractTets(mesh, keep, nullptr, -5);
      }
      const Clock::time_point middle = Clock::now();
      const std::vector<TetMesh> b = ExtractTetParts(mesh, partition.part, parts, -5);
      perPart.push_back(std::chrono::duration<double>(middle - start).count());
      once.push_back(std::chrono::duration<double>(Clock::now() - middle).count());
      same = same && SameMeshes(a, b);
    }
    std::printf("| %d | %.3f | %.3f | %.2f | %s |\n", parts, Median(perPart), Median(once),
      Median(perPart) / Median(once), same ? "yes" : "NO");
  }
  return 0;
}

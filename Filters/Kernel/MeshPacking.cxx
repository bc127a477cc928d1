#include "MeshPacking.h"

#include <cstdint>
#include <cstring>

namespace paraadapt
{
namespace
{
constexpr std::uint64_t Magic = 0x5041524141445054ULL; // "PARAADPT"

template<typename T>
void Put(std::vector<char>& out, const T* values, std::size_t count)
{
  const std::size_t at = out.size();
  out.resize(at + count * sizeof(T));
  if (count > 0)
    std::memcpy(out.data() + at, values, count * sizeof(T));
}

struct Reader
{
  const char* data;
  std::size_t size, at = 0;
  template<typename T>
  bool Get(T* values, std::size_t count)
  {
    if (count > (size - at) / sizeof(T))
      return false;
    if (count > 0)
      std::memcpy(values, data + at, count * sizeof(T));
    at += count * sizeof(T);
    return true;
  }
};
} // namespace

std::vector<char> PackMesh(const TetMesh& mesh)
{
  std::vector<Index> tets, triangles;
  std::vector<int> tetRefs, triRefs;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
    {
      tets.insert(tets.end(), mesh.Tet(t), mesh.Tet(t) + 4);
      tetRefs.push_back(mesh.tetRefs[t]);
    }
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.IsTriangleAlive(s))
    {
      triangles.insert(triangles.end(), mesh.Triangle(s), mesh.Triangle(s) + 3);
      triRefs.push_back(mesh.triRefs[s]);
    }
  const std::uint64_t header[6] = { Magic, static_cast<std::uint64_t>(mesh.NumberOfPoints()),
    mesh.HasMetric() && mesh.NumberOfPoints() > 0 ? 1u : 0u,
    mesh.pointGlobalIds.size() == static_cast<std::size_t>(mesh.NumberOfPoints()) ? 1u : 0u,
    tetRefs.size(), triRefs.size() };
  std::vector<char> out;
  Put(out, header, 6);
  Put(out, mesh.coords.data(), mesh.coords.size());
  if (header[2])
    Put(out, mesh.metric.data(), mesh.metric.size());
  if (header[3])
    Put(out, mesh.pointGlobalIds.data(), mesh.pointGlobalIds.size());
  Put(out, tets.data(), tets.size());
  Put(out, tetRefs.data(), tetRefs.size());
  Put(out, triangles.data(), triangles.size());
  Put(out, triRefs.data(), triRefs.size());
  return out;
}

bool UnpackMesh(
  const char* data, std::size_t size, TetMesh& mesh, std::string& error, bool adjacency)
{
  Reader in{ data, size };
  std::uint64_t header[6];
  mesh = TetMesh();
  if (!in.Get(header, 6) || header[0] != Magic)
  {
    error = "not a packed mesh";
    return false;
  }
  const std::size_t points = header[1], tets = header[4], triangles = header[5];
  mesh.coords.resize(3 * points);
  mesh.metric.resize(header[2] ? 6 * points : 0);
  mesh.pointGlobalIds.resize(header[3] ? points : 0);
  mesh.tetVertices.resize(4 * tets);
  mesh.tetRefs.resize(tets);
  mesh.triVertices.resize(3 * triangles);
  mesh.triRefs.resize(triangles);
  const bool ok = in.Get(mesh.coords.data(), mesh.coords.size()) &&
    in.Get(mesh.metric.data(), mesh.metric.size()) &&
    in.Get(mesh.pointGlobalIds.data(), mesh.pointGlobalIds.size()) &&
    in.Get(mesh.tetVertices.data(), mesh.tetVertices.size()) &&
    in.Get(mesh.tetRefs.data(), mesh.tetRefs.size()) &&
    in.Get(mesh.triVertices.data(), mesh.triVertices.size()) &&
    in.Get(mesh.triRefs.data(), mesh.triRefs.size()) && in.at == size;
  if (!ok)
  {
    error = "a packed mesh of the wrong size";
    mesh = TetMesh();
    return false;
  }
  for (const std::vector<Index>* ids : { &mesh.tetVertices, &mesh.triVertices })
    for (const Index v : *ids)
      if (v < 0 || static_cast<std::size_t>(v) >= points)
      {
        error = "a packed mesh with a vertex id out of range";
        mesh = TetMesh();
        return false;
      }
  if (adjacency)
    mesh.BuildAdjacency();
  return true;
}
} // namespace paraadapt

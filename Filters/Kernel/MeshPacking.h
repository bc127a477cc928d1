// A TetMesh as one flat byte buffer, to send a part to another process.
#ifndef paraadapt_MeshPacking_h
#define paraadapt_MeshPacking_h

#include "TetMesh.h"

#include <cstddef>
#include <string>
#include <vector>

namespace paraadapt
{
/// Points (coordinates, metric, global ids), live tets with refs and live
/// triangles with refs, in this machine's byte order (both ends run the same
/// build). Holes are dropped; the adjacency is not sent.
std::vector<char> PackMesh(const TetMesh& mesh);

/// The inverse of PackMesh, with the adjacency built unless `adjacency` is
/// false (a piece about to be merged, which builds its own). Returns false
/// with `error` on a buffer that is not one (wrong size, ids out of range).
bool UnpackMesh(
  const char* data, std::size_t size, TetMesh& mesh, std::string& error, bool adjacency = true);
} // namespace paraadapt

#endif

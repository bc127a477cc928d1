// The parts of a partitioned mesh remeshed each on its own, several at a
// time, with the faces between parts frozen (issue 4: the Cavity Remesh
// filter on a `partition` array; the shared-memory case of the seed paper's
// partition remeshing, §1), then put back together.
#ifndef paraadapt_RemeshParts_h
#define paraadapt_RemeshParts_h

#include "Remesher.h"
#include "TetMesh.h"

#include <string>
#include <vector>

namespace paraadapt
{
struct PartsRemeshResult
{
  bool ok = false;      // false: `mesh` is as it was (bad part ids, or a part refused)
                        // but for its adjacency
  bool aborted = false; // progress returned false: each part stopped at its next pass
  std::string error;    // names the problem and the first offending id
  std::vector<int> partValues;           // the parts' values, increasing
  std::vector<RemeshResult> parts;       // the remesher's figures, per part (as partValues)
  std::vector<int> partOfTet;            // per tet of the output, its part's value
  std::vector<int> partOfTriangle;       // per triangle of the output, the value of a tet it bounds
  Index inputTets = 0, outputTets = 0;
  double seconds = 0.0;
};

/**
 * Remeshes every part of `mesh` (part[t] per tet slot: any value >= 0; the
 * parts need not be connected nor numbered densely) as a closed mesh of its
 * own, `threads` parts at a time. The faces between two parts are frozen
 * like constrained faces while the parts are remeshed, then the parts are put
 * back together in `mesh` (compact, adjacency built; tets part by part, in
 * increasing part value): those faces are interior again, with the points,
 * edges and faces they had, and no triangle. Every other triangle is as the
 * remesher left it, constrained ones (negative ref) as they were.
 *
 * Points keep their global ids (a mesh without them keeps none); new points
 * get -1, as from Remesh. The result for each part is the same whatever the
 * number of threads.
 *
 * `options` as for Remesh. With threads > 1, `options.log` gets each part's
 * lines once every part is done, part after part (with one thread, as they
 * come); `options.progress` is called from the worker threads, one call at a
 * time, with the fraction of all the parts' passes done, and returning false
 * stops every part at its next pass.
 *
 * Needs adjacency (built if missing). On a part value < 0, a part array of
 * another size than the tet slots, or a part the remesher refuses, `ok` is
 * false and `mesh` is unchanged (but for its adjacency, which may be built). Memory: the parts are copies of the mesh
 * while they are remeshed.
 */
PartsRemeshResult RemeshParts(TetMesh& mesh, const std::vector<int>& part,
  const RemeshOptions& options = RemeshOptions(), int threads = 1);
} // namespace paraadapt

#endif

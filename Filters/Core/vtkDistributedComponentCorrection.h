/**
 * @class vtkDistributedComponentCorrection
 * @brief The connected-components correction (§2.3) of a partition spread over ranks.
 *
 * Each rank labels the components of the parts in its piece; components of
 * the same part that touch across ranks (matched by the global point ids of
 * their faces, through an all-to-all exchange keyed by face) are one; the
 * small graph of components is gathered on rank 0, corrected there by the
 * kernel's CorrectComponentGraph, and the new part of every component is
 * broadcast. With one rank it is the serial correction, so both give the
 * same partition. Also counts the interface faces of every part (Table 2).
 */
#ifndef vtkDistributedComponentCorrection_h
#define vtkDistributedComponentCorrection_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro

#include <cstdint>
#include <vector>

class vtkMultiProcessController;

namespace paraadapt
{
class TetMesh;
}

class PARAADAPTFILTERSCORE_EXPORT vtkDistributedComponentCorrection
{
public:
  struct Result
  {
    std::vector<int> componentsBefore, componentsAfter; // per part
    std::vector<long long> interfaceFaces;              // per part, each face counted by both parts
    std::vector<int> trianglePart;                      // per triangle slot, -1 if no tet has it
  };

  /**
   * Corrects `part` (per tet slot) in place. `mesh` needs adjacency and point
   * global ids; `tetGlobalIds` are unique over ranks; `work` is per tet slot
   * (integers, see QuantizeWork). Collective.
   */
  static Result Correct(const paraadapt::TetMesh& mesh, const std::vector<long long>& tetGlobalIds,
    const std::vector<std::int64_t>& work, int numberOfParts, std::vector<int>& part,
    vtkMultiProcessController* controller);

  /**
   * The result of a level whose correction is done: one rank holds every tet
   * (a gathered level) and PartitionTets corrected its parts. Counts the
   * interface faces and gives each triangle the part of its tet, without
   * labelling components or gathering their graph (Documentation/Benchmarks.md:
   * 70 of the 200 ms of a 2.3 M-tet level 2 on 2 ranks). `before` and
   * `after` (per part, the components of the kernel's cut and what its
   * correction left; zeros on a rank without tets) are summed over the ranks
   * into componentsBefore and componentsAfter. Collective.
   */
  static Result Summarize(const paraadapt::TetMesh& mesh, int numberOfParts,
    const std::vector<int>& part, const std::vector<long long>& before,
    const std::vector<long long>& after, vtkMultiProcessController* controller);
};

#endif

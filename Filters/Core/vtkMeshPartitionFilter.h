/**
 * @class vtkMeshPartitionFilter
 * @brief Splits a tet mesh into parts of equal work (§2.2-2.3 of the paper).
 *
 * Adds the cell array `partition` (tets, and triangles with the part of their
 * tet). Elements are ordered, then the ordered list is cut into parts of equal
 * total work (the cell array chosen by SetInputArrayToProcess, by default
 * `work` from MetricWork; without it every tet counts 1), then the
 * connected-components correction merges the stray components of each part
 * into a neighbouring part. Orders:
 * - Hilbert: by the Hilbert key of the element's first vertex along the curve
 *   (level 1). Under MPI the cut is exact and the partition is the same for any
 *   number of ranks: nothing is gathered (see CutOrderedWork).
 * - BFS: a breadth-first front; BFSRestart: a new front for each part (levels
 *   k >= 2); BFSRestartHilbert: the same, each new front rooted at the first
 *   free tet in Hilbert order (ours, see Partition.h). Under MPI they run on each rank's piece, which gets a share of the
 *   parts in proportion to its work: parts do not span ranks, and the result
 *   depends on how the mesh is spread (partition by Hilbert and redistribute
 *   first for compact pieces).
 * NumberOfParts is independent of the number of ranks. With Redistribute on,
 * cells move so that rank r holds parts [r P / R, (r+1) P / R).
 * Field data of the output: `part_work`, `components_before`,
 * `components_after`, `interface_faces` (per part, each face counted by both).
 */
#ifndef vtkMeshPartitionFilter_h
#define vtkMeshPartitionFilter_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro
#include <vtkUnstructuredGridAlgorithm.h>

class vtkMultiProcessController;

class PARAADAPTFILTERSCORE_EXPORT vtkMeshPartitionFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMeshPartitionFilter* New();
  vtkTypeMacro(vtkMeshPartitionFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    HILBERT = 0,
    BFS = 1,
    BFS_RESTART = 2,
    BFS_RESTART_HILBERT = 3
  };

  ///@{
  /**
   * The element order. Default is HILBERT.
   */
  vtkSetClampMacro(Method, int, HILBERT, BFS_RESTART_HILBERT);
  vtkGetMacro(Method, int);
  void SetMethodToHilbert() { this->SetMethod(HILBERT); }
  void SetMethodToBFS() { this->SetMethod(BFS); }
  void SetMethodToBFSRestart() { this->SetMethod(BFS_RESTART); }
  void SetMethodToBFSRestartHilbert() { this->SetMethod(BFS_RESTART_HILBERT); }
  ///@}

  ///@{
  /**
   * Number of parts, whatever the number of ranks. Default is 8.
   */
  vtkSetClampMacro(NumberOfParts, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfParts, int);
  ///@}

  ///@{
  /**
   * Move cells so that each rank holds whole parts. Default is off.
   */
  vtkSetMacro(Redistribute, bool);
  vtkGetMacro(Redistribute, bool);
  vtkBooleanMacro(Redistribute, bool);
  ///@}

  ///@{
  /**
   * The controller; by default the global one.
   */
  void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkMeshPartitionFilter();
  ~vtkMeshPartitionFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMeshPartitionFilter(const vtkMeshPartitionFilter&) = delete;
  void operator=(const vtkMeshPartitionFilter&) = delete;

  int Method = HILBERT;
  int NumberOfParts = 8;
  bool Redistribute = false;
  vtkMultiProcessController* Controller = nullptr;
};

#endif

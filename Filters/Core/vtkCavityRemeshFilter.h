/**
 * @class vtkCavityRemeshFilter
 * @brief Adapts a tetrahedral mesh to its metric with the cavity remesher (§3 of the paper).
 *
 * Edge split by anisotropic Delaunay insertion, edge collapse, edge and face
 * swaps (surface edges of planar patches too) and point smoothing, all as
 * reconnections of a cavity checked with exact orientation predicates. The
 * surface is adapted in the same passes as the volume: points on a planar
 * patch stay on it, ridge points (on a fold of the surface, or a change of
 * `ref`) move along their ridge, corners stay: the surface never leaves its
 * input facets.
 *
 * Constrained faces: triangles with `ref` -1 (as InterfaceExtraction writes
 * them) are never changed, nor their points. Under MPI each rank remeshes its
 * own piece; faces of the piece's boundary that carry no input triangle (the
 * faces between pieces) are constrained, so that pieces still match.
 *
 * With RemeshEachPart, each part of the partition cell array (input array 1,
 * `partition` by default, as MeshPartition writes it) is remeshed on its own,
 * NumberOfThreads parts at a time, with the faces between parts frozen
 * (RemeshParts.h); the output then carries the array too, each cell's part.
 *
 * The input metric is the background field: new and moved points take its
 * log-Euclidean interpolation; other point arrays are interpolated linearly
 * (vtkProbeFilter) onto the new mesh. Output: the adapted mesh with `metric`,
 * `ref` and point global ids (-1 on new points), and a field-data string
 * array `remesh report` with one line per pass.
 */
#ifndef vtkCavityRemeshFilter_h
#define vtkCavityRemeshFilter_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro
#include <vtkUnstructuredGridAlgorithm.h>

#include <string> // for the parts' report
#include <vector> // for the parts' report

class vtkMultiProcessController;
class vtkUnstructuredGrid;
namespace paraadapt
{
class TetMesh;
struct RemeshResult;
}

class PARAADAPTFILTERSCORE_EXPORT vtkCavityRemeshFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCavityRemeshFilter* New();
  vtkTypeMacro(vtkCavityRemeshFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Smallest and largest sizes asked of the metric (0 = no bound), as Mmg's -hmin/-hmax.
  vtkSetClampMacro(Hmin, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Hmin, double);
  vtkSetClampMacro(Hmax, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Hmax, double);
  ///@}
  ///@{
  /// Size growth per unit length (Mmg's -hgrad); 0 or 1 = no gradation.
  vtkSetClampMacro(Gradation, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Gradation, double);
  ///@}
  ///@{
  /// Dihedral angle (degrees) above which a surface edge is a ridge. Default 45.
  /// Until curved surfaces are supported every fold is a ridge whatever its
  /// angle (SurfaceFeatures.h), so only values near 0 change the output.
  vtkSetClampMacro(RidgeAngle, double, 0.0, 180.0);
  vtkGetMacro(RidgeAngle, double);
  ///@}
  ///@{
  /// Most passes of split, collapse, swap and smoothing. Default 12.
  vtkSetClampMacro(NumberOfPasses, int, 1, 1000);
  vtkGetMacro(NumberOfPasses, int);
  ///@}
  ///@{
  /// Operation toggles (all on by default) and the frozen surface (off).
  vtkSetMacro(Insert, bool);
  vtkGetMacro(Insert, bool);
  vtkSetMacro(Collapse, bool);
  vtkGetMacro(Collapse, bool);
  vtkSetMacro(Swap, bool);
  vtkGetMacro(Swap, bool);
  vtkSetMacro(Smooth, bool);
  vtkGetMacro(Smooth, bool);
  vtkSetMacro(FreezeSurface, bool);
  vtkGetMacro(FreezeSurface, bool);
  ///@}
  ///@{
  /// Remesh each part of the partition cell array on its own, the faces
  /// between parts frozen (off: the rank's piece as one).
  vtkSetMacro(RemeshEachPart, bool);
  vtkGetMacro(RemeshEachPart, bool);
  vtkBooleanMacro(RemeshEachPart, bool);
  ///@}
  ///@{
  /// Parts remeshed at once with RemeshEachPart (0: one per core). Default 1.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}
  ///@{
  /// 0: quiet; 1: one line per pass on standard output; 3: also every refused split.
  vtkSetClampMacro(Verbosity, int, 0, 3);
  vtkGetMacro(Verbosity, int);
  ///@}

  ///@{
  /// The controller (the global one by default).
  void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkCavityRemeshFilter();
  ~vtkCavityRemeshFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Converts, freezes the piece's cut faces and remeshes; false on bad input.
  /// With RemeshEachPart, `partOfCell` gets the part of each output tet, then
  /// of each triangle, and `partReport` the lines of the parts' passes.
  bool AdaptPiece(vtkUnstructuredGrid* input, int ranks, paraadapt::TetMesh& mesh,
    paraadapt::RemeshResult& result, std::vector<int>& partOfCell,
    std::vector<std::string>& partReport);
  /// Unique global ids for the new points, over all ranks.
  void NumberNewPoints(paraadapt::TetMesh& mesh);

private:
  vtkCavityRemeshFilter(const vtkCavityRemeshFilter&) = delete;
  void operator=(const vtkCavityRemeshFilter&) = delete;

  double Hmin = 0.0;
  double Hmax = 0.0;
  double Gradation = 0.0;
  double RidgeAngle = 45.0;
  int NumberOfPasses = 12;
  bool Insert = true;
  bool Collapse = true;
  bool Swap = true;
  bool Smooth = true;
  bool FreezeSurface = false;
  bool RemeshEachPart = false;
  int NumberOfThreads = 1;
  int Verbosity = 0;
  vtkMultiProcessController* Controller = nullptr;
};

#endif

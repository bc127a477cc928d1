/**
 * @class vtkSolutionMetricFilter
 * @brief A metric from a solution: the multiscale Lp metric of its Hessian.
 *
 * For a point scalar array u (a solution, or any field whose linear
 * interpolation error is to be controlled), adds the 6-component point array
 * `metric` (XX, YY, ZZ, XY, YZ, XZ):
 *   M = D det(|H|)^(-1 / (2p + 3)) |H|,
 * H the Hessian of u recovered at every point by a least-squares quadratic
 * fit over its neighbours (kernel: SolutionMetric.h), p the Norm, and D the
 * factor that gives the metric the target Complexity (the integral of
 * sqrt(det M), about the number of vertices of the adapted mesh; 6 to 10 tets
 * per unit). Sizes are clipped to [Hmin, Hmax] when set, D then found again.
 *
 * With more fields (AddSolution), each field's |H| is divided by its range
 * over the whole mesh and the fields' tensors are intersected point by point
 * before the Lp weighting (IntersectHessians): the metric then controls every
 * field's interpolation error relative to its own size.
 *
 * Under MPI the complexity is summed over the ranks, and the Hessians are
 * fitted on each piece with two layers of ghost cells (vtkGhostCellsGenerator),
 * so that a point on a piece's boundary sees its whole 2-ring.
 */
#ifndef vtkSolutionMetricFilter_h
#define vtkSolutionMetricFilter_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro
#include <vtkUnstructuredGridAlgorithm.h>

#include <array>  // for the Hessians
#include <string> // for the errors
#include <vector> // for the Hessians

class vtkMultiProcessController;

class PARAADAPTFILTERSCORE_EXPORT vtkSolutionMetricFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkSolutionMetricFilter* New();
  vtkTypeMacro(vtkSolutionMetricFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** p of the Lp norm (>= 1; a large value approaches the L-infinity metric). Default 2. */
  vtkSetClampMacro(Norm, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Norm, double);
  ///@}

  ///@{
  /** Target complexity of the whole mesh (all ranks). Default 10000. */
  vtkSetClampMacro(Complexity, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Complexity, double);
  ///@}

  ///@{
  /** Smallest and largest sizes (0: no bound). Default 0. */
  vtkSetClampMacro(Hmin, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Hmin, double);
  vtkSetClampMacro(Hmax, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Hmax, double);
  ///@}

  ///@{
  /**
   * More 1-component point arrays whose Hessians the metric must serve too,
   * beside the Solution array (input array 0). None by default.
   */
  void AddSolution(const char* name);
  void ClearSolutions();
  ///@}

  ///@{
  /** The controller that sums the complexity over ranks. Default: the global one. */
  void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkSolutionMetricFilter();
  ~vtkSolutionMetricFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  /// The Hessians of each named field at `input`'s points, fitted on the
  /// piece with two ghost layers (collective); "" or an error.
  std::string FitWithGhosts(vtkUnstructuredGrid* input, const std::vector<std::string>& names,
    vtkMultiProcessController* c, std::vector<std::vector<std::array<double, 6>>>& hessians);

  vtkSolutionMetricFilter(const vtkSolutionMetricFilter&) = delete;
  void operator=(const vtkSolutionMetricFilter&) = delete;

  double Norm = 2.0;
  double Complexity = 10000.0;
  double Hmin = 0.0;
  double Hmax = 0.0;
  std::vector<std::string> MoreSolutions;
  vtkMultiProcessController* Controller = nullptr;
};

#endif

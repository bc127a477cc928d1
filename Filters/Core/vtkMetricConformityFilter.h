/**
 * @class vtkMetricConformityFilter
 * @brief Reports how well a tet mesh conforms to a metric, and whether it is valid.
 *
 * Input: a vtkUnstructuredGrid of tetrahedra (and surface triangles) with a
 * metric point array (chosen with SetInputArrayToProcess; by default `metric`).
 *
 * Output 0: the mesh with cell arrays `quality` (the benchmark's mean ratio in
 * the metric), `volume` (Euclidean, signed), and `shortest_edge` and
 * `longest_edge` (the tet's edge lengths in the metric, the report's formula);
 * all NaN on triangles.
 * Output 1: a vtkTable of the two histograms (10 buckets each), with the
 * report's counts as field data.
 *
 * The report, in the field's layout (see Documentation/Conventions.md), is kept
 * in ReportText and printed on rank 0 when PrintReport is on. It also counts
 * validity defects: tets of non-positive volume (exact orientation), faces of
 * more than two tets, boundary faces that are no surface triangle, faces whose
 * two tets lie on the same side, and surface triangles that are no tet face.
 *
 * Under MPI each point, edge and face held by several pieces is counted once
 * (pieces are matched by point global ids, generated when absent), so the report
 * is the same whatever the number of ranks.
 */
#ifndef vtkMetricConformityFilter_h
#define vtkMetricConformityFilter_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro
#include <vtkUnstructuredGridAlgorithm.h>

#include <string> // for ReportText

class vtkMultiProcessController;

class PARAADAPTFILTERSCORE_EXPORT vtkMetricConformityFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMetricConformityFilter* New();
  vtkTypeMacro(vtkMetricConformityFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Print the report on rank 0 after each execution. Default is on.
   */
  vtkSetMacro(PrintReport, bool);
  vtkGetMacro(PrintReport, bool);
  vtkBooleanMacro(PrintReport, bool);
  ///@}

  ///@{
  /**
   * The controller; by default the global one.
   */
  void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// The last report (the same on every rank).
  const std::string& GetReportText() const { return this->ReportText; }
  /// True when the last report found no validity defect.
  bool GetMeshIsValid() const { return this->MeshIsValid; }

protected:
  vtkMetricConformityFilter();
  ~vtkMetricConformityFilter() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMetricConformityFilter(const vtkMetricConformityFilter&) = delete;
  void operator=(const vtkMetricConformityFilter&) = delete;

  bool PrintReport = true;
  bool MeshIsValid = false;
  std::string ReportText;
  vtkMultiProcessController* Controller = nullptr;
};

#endif

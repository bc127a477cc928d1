#include "vtkSolutionMetricFilter.h"

#include "SolutionMetric.h"
#include "TetMesh.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkCellType.h>
#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkGhostCellsGenerator.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkSolutionMetricFilter);
vtkCxxSetObjectMacro(vtkSolutionMetricFilter, Controller, vtkMultiProcessController);

vtkSolutionMetricFilter::vtkSolutionMetricFilter()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "solution");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkSolutionMetricFilter::~vtkSolutionMetricFilter()
{
  this->SetController(nullptr);
}

int vtkSolutionMetricFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  vtkMultiProcessController* c =
    this->Controller && this->Controller->GetNumberOfProcesses() > 1 ? this->Controller : nullptr;
  std::string error;
  vtkDataArray* solution = this->GetInputArrayToProcess(0, inputVector);
  if (!solution && input->GetNumberOfCells() == 0)
  {
    // An empty piece (a rank holding no cells) has no arrays: nothing to fit.
  }
  else if (!solution)
  {
    error = "no solution point array: set Solution to a 1-component point array";
  }
  else if (solution->GetNumberOfComponents() != 1)
  {
    error = std::string("the solution array '") + (solution->GetName() ? solution->GetName() : "") +
      "' has " + std::to_string(solution->GetNumberOfComponents()) + " components, not 1";
  }
  else
  {
    error = vtkParaAdaptMeshConverter::ArraySizeError(
      solution, "solution", input->GetNumberOfPoints(), "point");
  }
  paraadapt::TetMesh mesh;
  std::vector<double> field;
  vtkParaAdaptMeshConverter::Options convert;
  convert.deriveBoundaryTriangles = false;
  convert.requirePositiveTets = true;
  if (error.empty() && input->GetNumberOfCells() > 0 &&
    vtkParaAdaptMeshConverter::ToTetMesh(input, nullptr, convert, mesh, error))
  {
    field.resize(mesh.NumberOfPoints());
    for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
      field[p] = solution->GetComponent(p, 0);
  }
  std::vector<paraadapt::SymTensor> hessians, metric;
  if (!c)
  {
    if (error.empty())
      error = paraadapt::RecoverHessians(mesh, field, hessians);
  }
  else
  {
    // Collective: every rank comes here, with or without an error.
    // Under MPI a point on a piece's boundary would see only its side of its
    // ring: the fit is made on the piece with two layers of ghost cells (the
    // 2-ring of every own point) and matched back by point global id. The
    // field is checked here first, so that an error names this piece's point.
    if (error.empty())
      error = paraadapt::CheckSolution(field, static_cast<paraadapt::Index>(field.size()));
    hessians.assign(field.size(), paraadapt::SymTensor{ 0, 0, 0, 0, 0, 0 });
    int anyError = error.empty() ? 0 : 1, globalError = anyError;
    c->AllReduce(&anyError, &globalError, 1, vtkCommunicator::MAX_OP);
    if (!globalError)
      error = this->FitWithGhosts(
        input, solution && solution->GetName() ? solution->GetName() : "", c, hessians);
  }
  // Every rank takes part in the sums below, or none: agree on failure first.
  int failed = error.empty() ? 0 : 1, anyFailed = failed;
  if (c)
    c->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
  if (anyFailed)
  {
    vtkErrorMacro(<< (error.empty() ? std::string("another rank failed: see its message") : error));
    return 0;
  }
  paraadapt::LpMetricOptions options;
  options.norm = this->Norm;
  options.complexity = this->Complexity;
  options.hmin = this->Hmin;
  options.hmax = this->Hmax;
  if (c)
  {
    options.globalSum = [c](double v) {
      double s = v;
      c->AllReduce(&v, &s, 1, vtkCommunicator::SUM_OP);
      return s;
    };
    options.globalMax = [c](double v) {
      double s = v;
      c->AllReduce(&v, &s, 1, vtkCommunicator::MAX_OP);
      return s;
    };
  }
  // Ghost cells of the input are another rank's: they helped the fit, but
  // the complexity integral counts each tet once, on its owner.
  if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
  {
    paraadapt::Index t = 0;
    for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
    {
      if (input->GetCellType(cell) != VTK_TETRA)
        continue;
      if ((ghosts->GetValue(cell) & vtkDataSetAttributes::DUPLICATECELL) && t < mesh.TetCapacity())
        mesh.RemoveTet(t);
      ++t;
    }
  }
  error = paraadapt::LpMetric(mesh, hessians, options, metric);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkNew<vtkDoubleArray> array;
  array->SetName(vtkParaAdaptMeshConverter::MetricArrayName());
  array->SetNumberOfComponents(6);
  array->SetNumberOfTuples(input->GetNumberOfPoints());
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
    for (int k = 0; k < 6; ++k)
      array->SetTypedComponent(p, k, metric.empty() ? 0.0 : metric[p][k]);
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(array);
  // Active tensors: ParaView's array pickers and Tensor Glyph default to it.
  output->GetPointData()->SetTensors(array);
  return 1;
}

std::string vtkSolutionMetricFilter::FitWithGhosts(vtkUnstructuredGrid* input,
  const char* solutionName, vtkMultiProcessController* c,
  std::vector<paraadapt::SymTensor>& hessians)
{
  vtkSmartPointer<vtkUnstructuredGrid> withIds = vtkParaAdaptExchange::WithGlobalIds(input, false, c);
  vtkNew<vtkGhostCellsGenerator> ghosts;
  ghosts->SetController(c);
  ghosts->BuildIfRequiredOff();
  ghosts->SetNumberOfGhostLayers(2);
  ghosts->SetInputData(withIds);
  ghosts->Update();
  vtkUnstructuredGrid* ghosted = vtkUnstructuredGrid::SafeDownCast(ghosts->GetOutputDataObject(0));
  vtkDataArray* ids = withIds->GetPointData()->GetGlobalIds();
  vtkDataArray* ghostedIds = ghosted ? ghosted->GetPointData()->GetGlobalIds() : nullptr;
  vtkDataArray* ghostedSolution =
    ghosted ? ghosted->GetPointData()->GetArray(solutionName ? solutionName : "") : nullptr;
  if (input->GetNumberOfCells() == 0)
    return "";
  if (!ids || !ghostedIds || !ghostedSolution)
    return "the ghost cells of the piece lack the solution or the point global ids";
  paraadapt::TetMesh mesh;
  std::string error;
  vtkParaAdaptMeshConverter::Options convert;
  convert.deriveBoundaryTriangles = false;
  if (!vtkParaAdaptMeshConverter::ToTetMesh(ghosted, nullptr, convert, mesh, error))
    return "with ghost cells: " + error;
  std::vector<double> field(mesh.NumberOfPoints());
  for (vtkIdType p = 0; p < ghosted->GetNumberOfPoints(); ++p)
    field[p] = ghostedSolution->GetComponent(p, 0);
  std::vector<paraadapt::SymTensor> all;
  error = paraadapt::RecoverHessians(mesh, field, all);
  if (!error.empty())
    return "with ghost cells: " + error;
  std::unordered_map<long long, vtkIdType> pointOfId;
  for (vtkIdType p = 0; p < ghosted->GetNumberOfPoints(); ++p)
    pointOfId.emplace(static_cast<long long>(ghostedIds->GetComponent(p, 0)), p);
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    const auto found = pointOfId.find(static_cast<long long>(ids->GetComponent(p, 0)));
    if (found != pointOfId.end())
      hessians[p] = all[found->second];
  }
  return "";
}

void vtkSolutionMetricFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Norm: " << this->Norm << "\n";
  os << indent << "Complexity: " << this->Complexity << "\n";
  os << indent << "Hmin: " << this->Hmin << "\n";
  os << indent << "Hmax: " << this->Hmax << "\n";
}

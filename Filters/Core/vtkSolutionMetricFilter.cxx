#include "vtkSolutionMetricFilter.h"

#include "SolutionMetric.h"
#include "TetMesh.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>

#include <string>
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
  if (!solution)
  {
    error = "no solution point array: set Solution to a 1-component point array";
  }
  else if (solution->GetNumberOfComponents() != 1)
  {
    error = std::string("the solution array '") + (solution->GetName() ? solution->GetName() : "") +
      "' has " + std::to_string(solution->GetNumberOfComponents()) + " components, not 1";
  }
  paraadapt::TetMesh mesh;
  std::vector<double> field;
  if (error.empty() && input->GetNumberOfCells() > 0)
  {
    vtkParaAdaptMeshConverter::Options options;
    options.deriveBoundaryTriangles = false;
    options.requirePositiveTets = true;
    if (vtkParaAdaptMeshConverter::ToTetMesh(input, nullptr, options, mesh, error))
    {
      field.resize(mesh.NumberOfPoints());
      for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
        field[p] = solution->GetComponent(p, 0);
    }
  }
  std::vector<paraadapt::SymTensor> hessians, metric;
  if (error.empty())
    error = paraadapt::RecoverHessians(mesh, field, hessians);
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

void vtkSolutionMetricFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Norm: " << this->Norm << "\n";
  os << indent << "Complexity: " << this->Complexity << "\n";
  os << indent << "Hmin: " << this->Hmin << "\n";
  os << indent << "Hmax: " << this->Hmax << "\n";
}

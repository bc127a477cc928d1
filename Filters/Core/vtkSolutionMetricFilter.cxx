#include "vtkSolutionMetricFilter.h"

#include "SolutionMetric.h"
#include "TetMesh.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptMeshConverter.h"
#include "vtkParaAdaptSeams.h"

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

#include <algorithm>
#include <limits>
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
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  vtkMultiProcessController* c =
    this->Controller && this->Controller->GetNumberOfProcesses() > 1 ? this->Controller : nullptr;
  std::string error;
  // Pieces appended on this rank are one mesh: a seam must not cut the
  // patches of the fit. The output has the merged points.
  vtkSmartPointer<vtkUnstructuredGrid> merged =
    vtkParaAdaptSeams::MergeRepeatedPoints(vtkUnstructuredGrid::GetData(inputVector[0]), error);
  vtkUnstructuredGrid* input = merged;
  // The fields: Solution, then the others by name (the same names on every
  // rank, for the collective fit below).
  vtkDataArray* solution = this->GetInputArrayToProcess(0, input);
  std::vector<std::string> names{ solution && solution->GetName()
      ? std::string(solution->GetName())
      : vtkParaAdaptMeshConverter::SelectedArrayName(this, 0) };
  names.insert(names.end(), this->MoreSolutions.begin(), this->MoreSolutions.end());
  std::vector<vtkDataArray*> fields;
  if (error.empty() && input->GetNumberOfCells() > 0) // an empty piece has no arrays
  {
    if (!solution)
      error = "no solution point array: set Solution to a 1-component point array";
    fields.push_back(solution);
    for (std::size_t i = 1; i < names.size() && error.empty(); ++i)
    {
      fields.push_back(input->GetPointData()->GetArray(names[i].c_str()));
      if (!fields.back())
        error = "no point array '" + names[i] + "' for the solutions";
    }
    for (std::size_t i = 0; i < fields.size() && error.empty(); ++i)
    {
      if (fields[i]->GetNumberOfComponents() != 1)
        error = "the solution array '" + names[i] + "' has " +
          std::to_string(fields[i]->GetNumberOfComponents()) + " components, not 1";
      else
        error = vtkParaAdaptMeshConverter::ArraySizeError(
          fields[i], "solution", input->GetNumberOfPoints(), "point");
    }
  }
  paraadapt::TetMesh mesh;
  std::vector<std::vector<double>> values(fields.size());
  vtkParaAdaptMeshConverter::Options convert;
  convert.deriveBoundaryTriangles = false;
  convert.requirePositiveTets = true;
  if (error.empty() && input->GetNumberOfCells() > 0 &&
    vtkParaAdaptMeshConverter::ToTetMesh(input, nullptr, convert, mesh, error))
  {
    for (std::size_t i = 0; i < fields.size(); ++i)
    {
      values[i].resize(mesh.NumberOfPoints());
      for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
        values[i][p] = fields[i]->GetComponent(p, 0);
    }
  }
  // The fields' values are checked here, on the piece as given, so that an
  // error names this piece's point (and the field, when there are several).
  for (std::size_t i = 0; i < values.size() && error.empty(); ++i)
  {
    error = paraadapt::CheckSolution(values[i], static_cast<paraadapt::Index>(values[i].size()));
    if (!error.empty() && names.size() > 1)
      error = "'" + names[i] + "': " + error;
  }
  std::vector<std::vector<paraadapt::SymTensor>> perField(names.size());
  if (!c)
  {
    for (std::size_t i = 0; i < values.size() && error.empty(); ++i)
      error = paraadapt::RecoverHessians(mesh, values[i], perField[i]);
  }
  else
  {
    // Collective: every rank comes here, with or without an error.
    // Under MPI a point on a piece's boundary would see only its side of its
    // ring: the fit is made on the piece with two layers of ghost cells (the
    // 2-ring of every own point) and matched back by point global id.
    int anyError = error.empty() ? 0 : 1, globalError = anyError;
    c->AllReduce(&anyError, &globalError, 1, vtkCommunicator::MAX_OP);
    if (!globalError)
      error = this->FitWithGhosts(input, names, c, perField);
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
  options.globalMax = [](double v) { return v; };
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
  // Several fields: each one's curvature relative to its range over the
  // whole mesh, intersected (one field alone is used as it is).
  std::vector<paraadapt::SymTensor> hessians, metric;
  if (perField.size() == 1)
    hessians = std::move(perField[0]);
  else
  {
    std::vector<double> scales;
    const std::vector<std::vector<double>> none(names.size()); // an empty piece's
    const std::vector<std::vector<double>>& own = values.empty() ? none : values;
    for (const std::vector<double>& v : own)
    {
      double high = -std::numeric_limits<double>::infinity(), low = high; // low: -min
      for (const double x : v)
      {
        high = std::max(high, x);
        low = std::max(low, -x);
      }
      // An empty mesh has no range (0: LpMetric then says why), and a range
      // past the largest double is the largest double.
      const double range = options.globalMax(high) + options.globalMax(low);
      scales.push_back(range >= 0.0 ? std::min(range, std::numeric_limits<double>::max()) : 0.0);
    }
    error = paraadapt::IntersectHessians(perField, scales, hessians);
  }
  if (error.empty())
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
  const std::vector<std::string>& names, vtkMultiProcessController* c,
  std::vector<std::vector<paraadapt::SymTensor>>& hessians)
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
  // One Hessian per point of the piece's kernel mesh: none on a piece
  // without cells (even if it has points), as LpMetric expects there.
  const vtkIdType points = input->GetNumberOfCells() > 0 ? input->GetNumberOfPoints() : 0;
  hessians.assign(
    names.size(), std::vector<paraadapt::SymTensor>(points, paraadapt::SymTensor{ 0, 0, 0, 0, 0, 0 }));
  if (points == 0)
    return "";
  if (!ids || !ghostedIds)
    return "the ghost cells of the piece lack the point global ids";
  paraadapt::TetMesh mesh;
  std::string error;
  vtkParaAdaptMeshConverter::Options convert;
  convert.deriveBoundaryTriangles = false;
  if (!vtkParaAdaptMeshConverter::ToTetMesh(ghosted, nullptr, convert, mesh, error))
    return "with ghost cells: " + error;
  std::unordered_map<long long, vtkIdType> pointOfId;
  for (vtkIdType p = 0; p < ghosted->GetNumberOfPoints(); ++p)
    pointOfId.emplace(static_cast<long long>(ghostedIds->GetComponent(p, 0)), p);
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    vtkDataArray* ghostedField = ghosted->GetPointData()->GetArray(names[i].c_str());
    if (!ghostedField)
      return "the ghost cells of the piece lack the solution '" + names[i] + "'";
    std::vector<double> field(mesh.NumberOfPoints());
    for (vtkIdType p = 0; p < ghosted->GetNumberOfPoints(); ++p)
      field[p] = ghostedField->GetComponent(p, 0);
    std::vector<paraadapt::SymTensor> all;
    error = paraadapt::RecoverHessians(mesh, field, all);
    if (!error.empty())
      return "with ghost cells: " + error;
    for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
    {
      const auto found = pointOfId.find(static_cast<long long>(ids->GetComponent(p, 0)));
      if (found != pointOfId.end())
        hessians[i][p] = all[found->second];
    }
  }
  return "";
}

void vtkSolutionMetricFilter::AddSolution(const char* name)
{
  if (name && *name)
  {
    this->MoreSolutions.emplace_back(name);
    this->Modified();
  }
}

void vtkSolutionMetricFilter::ClearSolutions()
{
  if (!this->MoreSolutions.empty())
  {
    this->MoreSolutions.clear();
    this->Modified();
  }
}

void vtkSolutionMetricFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Norm: " << this->Norm << "\n";
  os << indent << "Complexity: " << this->Complexity << "\n";
  os << indent << "Hmin: " << this->Hmin << "\n";
  os << indent << "Hmax: " << this->Hmax << "\n";
  os << indent << "MoreSolutions:";
  for (const std::string& name : this->MoreSolutions)
    os << " " << name;
  os << "\n";
}

#include "vtkCavityRemeshFilter.h"

#include "Interface.h"
#include "RemeshParts.h"
#include "Remesher.h"
#include "TetMesh.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptMeshConverter.h"
#include "vtkParaAdaptSeams.h"

#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkProbeFilter.h>
#include <vtkRemoveGhosts.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <iostream>
#include <new>
#include <stdexcept>
#include <vector>
#include <sstream>
#include <string>
#include <thread>

vtkStandardNewMacro(vtkCavityRemeshFilter);
vtkCxxSetObjectMacro(vtkCavityRemeshFilter, Controller, vtkMultiProcessController);

vtkCavityRemeshFilter::vtkCavityRemeshFilter()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkParaAdaptMeshConverter::MetricArrayName());
  this->SetInputArrayToProcess(
    1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "partition");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkCavityRemeshFilter::~vtkCavityRemeshFilter()
{
  this->SetController(nullptr);
}

namespace
{
/// Interpolates the input's point arrays (but the metric and the global ids,
/// which the remesher carries) onto the output points.
void InterpolatePointArrays(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output,
  const char* metricName)
{
  vtkPointData* in = input->GetPointData();
  std::vector<std::string> names;
  for (int i = 0; i < in->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = in->GetAbstractArray(i);
    // An input array named like the output's metric (another array chosen as
    // the metric) would replace the adapted metric: it is not carried.
    if (a && a->GetName() && a != in->GetGlobalIds() &&
      !(metricName && std::string(a->GetName()) == metricName) &&
      std::string(a->GetName()) != vtkParaAdaptMeshConverter::MetricArrayName())
      names.emplace_back(a->GetName());
  }
  if (names.empty())
    return;
  vtkNew<vtkUnstructuredGrid> points;
  points->SetPoints(output->GetPoints());
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(points);
  probe->SetSourceData(input);
  probe->SetSnapToCellWithClosestPoint(true);
  probe->Update();
  vtkPointData* probed = probe->GetOutput()->GetPointData();
  for (const std::string& name : names)
    if (vtkAbstractArray* b = probed->GetAbstractArray(name.c_str()))
      output->GetPointData()->AddArray(b);
}
} // namespace

int vtkCavityRemeshFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* given = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  const int ranks = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
  // Ghost cells belong to another rank's piece, which remeshes them: each
  // rank adapts its own cells only. Points shared by pieces need one global
  // id on every rank (new points are numbered after them), as in the other
  // parallel filters.
  vtkSmartPointer<vtkUnstructuredGrid> owned = given;
  if (given->GetCellGhostArray())
  {
    vtkNew<vtkRemoveGhosts> remove;
    remove->SetInputData(given);
    remove->Update();
    owned = vtkUnstructuredGrid::SafeDownCast(remove->GetOutputDataObject(0));
  }
  vtkSmartPointer<vtkUnstructuredGrid> source =
    vtkParaAdaptExchange::WithGlobalIds(owned, false, this->Controller);
  // Pieces appended on this rank are one mesh: their seams are not surfaces.
  std::string seamError;
  source = vtkParaAdaptSeams::MergeRepeatedPoints(source, seamError);
  if (!seamError.empty())
    vtkErrorMacro(<< vtkParaAdaptExchange::OnRank(this->Controller, seamError));
  vtkUnstructuredGrid* input = source;
  paraadapt::TetMesh mesh;
  paraadapt::RemeshResult result;
  // A rank without cells has nothing to adapt, but takes part in the
  // collective steps below.
  const bool empty = input->GetNumberOfCells() == 0;
  std::vector<int> partOfCell;
  std::vector<std::string> partReport;
  bool ok = seamError.empty() &&
    (empty || this->AdaptPiece(input, ranks, mesh, result, partOfCell, partReport));
  if (ranks > 1)
  {
    // Every rank learns whether one failed, so none waits for it below.
    int local = ok ? 1 : 0, all = 1;
    this->Controller->AllReduce(&local, &all, 1, vtkCommunicator::MIN_OP);
    if (!all && ok)
      vtkErrorMacro("another rank could not remesh its piece");
    ok = all != 0;
  }
  if (!ok)
    return 0;
  this->NumberNewPoints(mesh);
  if (empty)
  {
    output->ShallowCopy(input);
    return 1;
  }
  vtkParaAdaptMeshConverter::FromTetMesh(mesh, output);
  InterpolatePointArrays(input, output, this->GetInputArrayToProcess(0, input)->GetName());
  if (!partOfCell.empty())
  {
    // The parts as they came in, for colouring and for the next filter.
    // Under the array's name, unless that would replace the output's refs.
    std::string name = vtkParaAdaptMeshConverter::SelectedArrayName(this, 1);
    if (name.empty() || name == vtkParaAdaptMeshConverter::RefArrayName())
      name = "partition";
    vtkNew<vtkIntArray> parts;
    parts->SetName(name.c_str());
    parts->SetNumberOfTuples(static_cast<vtkIdType>(partOfCell.size()));
    std::copy(partOfCell.begin(), partOfCell.end(), parts->GetPointer(0));
    output->GetCellData()->AddArray(parts);
  }
  vtkNew<vtkStringArray> report;
  report->SetName("remesh report");
  for (const auto& pass : result.passes)
    report->InsertNextValue(paraadapt::FormatPassCounts(pass));
  for (const std::string& line : partReport)
    report->InsertNextValue(line);
  std::ostringstream summary;
  summary << result.inputTets << " tets in, " << result.outputTets << " tets out, "
          << result.seconds << " s" << (result.aborted ? " (aborted)" : "");
  report->InsertNextValue(summary.str());
  output->GetFieldData()->AddArray(report);
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkCavityRemeshFilter::AdaptPiece(vtkUnstructuredGrid* input, int ranks,
  paraadapt::TetMesh& mesh, paraadapt::RemeshResult& result, std::vector<int>& partOfCell,
  std::vector<std::string>& partReport)
{
  vtkDataArray* metric = this->GetInputArrayToProcess(0, input);
  if (!metric)
  {
    vtkErrorMacro("no metric point array: set the input array to a 1-, 6- or 9-component point array");
    return false;
  }
  vtkMultiProcessController* naming = ranks > 1 ? this->Controller : nullptr;
  vtkDataArray* partition = this->RemeshEachPart ? this->GetInputArrayToProcess(1, input) : nullptr;
  if (this->RemeshEachPart && !partition)
  {
    const std::string named = vtkParaAdaptMeshConverter::SelectedArrayName(this, 1);
    vtkErrorMacro("RemeshEachPart is on, but there is no partition cell array" +
      (named.empty() || named == "None" ? std::string() : " '" + named + "'") +
      " (run MeshPartition first, or turn RemeshEachPart off)");
    return false;
  }
  std::string error;
  vtkParaAdaptMeshConverter::Options convert;
  convert.deriveBoundaryTriangles = false;
  convert.requirePositiveTets = true;
  std::vector<long long> cellOfTet;
  std::vector<int> part;
  if (!vtkParaAdaptMeshConverter::ToTetMesh(input, metric, convert, mesh, error, &cellOfTet) ||
    (partition && !vtkParaAdaptMeshConverter::TetParts(input, partition, cellOfTet, part, error)))
  {
    // Under MPI the ids are of this rank's piece (global ids are named too
    // where the input has them): say which rank.
    vtkErrorMacro(<< vtkParaAdaptExchange::OnRank(naming, error));
    return false;
  }
  if (mesh.pointGlobalIds.empty())
  {
    mesh.pointGlobalIds.resize(mesh.NumberOfPoints());
    for (paraadapt::Index p = 0; p < mesh.NumberOfPoints(); ++p)
      mesh.pointGlobalIds[p] = p;
  }
  if (ranks > 1 || mesh.NumberOfTriangles() > 0)
  {
    // Boundary faces without an input triangle: on every piece of a
    // distributed mesh they are (also) where this piece meets another, and
    // with triangles given they are where the user gave no surface: frozen.
    mesh.BuildAdjacency();
    mesh.AddMissingBoundaryTriangles(paraadapt::ConstrainedFaceRef);
  }

  paraadapt::RemeshOptions options;
  options.hmin = this->Hmin;
  options.hmax = this->Hmax;
  options.gradation = this->Gradation;
  options.ridgeAngle = this->RidgeAngle;
  options.passes = this->NumberOfPasses;
  options.insert = this->Insert;
  options.collapse = this->Collapse;
  options.swap = this->Swap;
  options.smooth = this->Smooth;
  options.freezeSurface = this->FreezeSurface;
  options.verbosity = this->Verbosity;
  options.log = &std::cout;
  // With threads, parts call it from their workers: those only look at the
  // abort flag (progress events are for the thread that runs the pipeline,
  // which waits for the workers: no events until the parts are done).
  const std::thread::id pipelineThread = std::this_thread::get_id();
  options.progress = [this, pipelineThread](double fraction) {
    if (std::this_thread::get_id() != pipelineThread)
      return !this->GetAbortExecute();
    this->UpdateProgress(0.95 * fraction);
    return !this->CheckAbort();
  };
  if (!partition)
    result = paraadapt::Remesh(mesh, options);
  else
  {
    const int threads = this->NumberOfThreads > 0
      ? this->NumberOfThreads
      : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    paraadapt::PartsRemeshResult parts;
    try
    {
      parts = paraadapt::RemeshParts(mesh, part, options, threads);
    }
    catch (const std::bad_alloc&)
    {
      parts.error = "out of memory while remeshing the parts (each part is a copy: try fewer threads)";
    }
    catch (const std::exception& e)
    {
      parts.error = e.what();
    }
    result.ok = parts.ok;
    result.error = parts.error;
    result.aborted = parts.aborted;
    result.inputTets = parts.inputTets;
    result.outputTets = parts.outputTets;
    result.seconds = parts.seconds;
    partOfCell = std::move(parts.partOfTet);
    partOfCell.insert(
      partOfCell.end(), parts.partOfTriangle.begin(), parts.partOfTriangle.end());
    for (std::size_t k = 0; k < parts.parts.size(); ++k)
      for (const paraadapt::RemeshPassCounts& pass : parts.parts[k].passes)
        partReport.push_back(
          "part " + std::to_string(parts.partValues[k]) + ": " + paraadapt::FormatPassCounts(pass));
  }
  if (!result.ok)
  {
    vtkErrorMacro(<< vtkParaAdaptExchange::OnRank(naming, "cannot remesh: " + result.error));
    return false;
  }
  return true;
}

void vtkCavityRemeshFilter::NumberNewPoints(paraadapt::TetMesh& mesh)
{
  // New points have global id -1: give them ids after every id in use, rank
  // after rank, so that the pieces' ids stay unique and kept points keep theirs.
  long long top = -1, fresh = 0;
  for (const paraadapt::GlobalId g : mesh.pointGlobalIds)
  {
    top = std::max<long long>(top, g);
    fresh += g < 0;
  }
  long long first = top + 1;
  const int ranks = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
  if (ranks > 1)
  {
    long long globalTop = top;
    this->Controller->AllReduce(&top, &globalTop, 1, vtkCommunicator::MAX_OP);
    std::vector<long long> counts(ranks, 0);
    this->Controller->AllGather(&fresh, counts.data(), 1);
    first = globalTop + 1;
    for (int r = 0; r < this->Controller->GetLocalProcessId(); ++r)
      first += counts[r];
  }
  for (paraadapt::GlobalId& g : mesh.pointGlobalIds)
    if (g < 0)
      g = first++;
}

void vtkCavityRemeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Hmin: " << this->Hmin << "\n"
     << indent << "Hmax: " << this->Hmax << "\n"
     << indent << "Gradation: " << this->Gradation << "\n"
     << indent << "RidgeAngle: " << this->RidgeAngle << "\n"
     << indent << "NumberOfPasses: " << this->NumberOfPasses << "\n"
     << indent << "Insert/Collapse/Swap/Smooth: " << this->Insert << this->Collapse << this->Swap
     << this->Smooth << "\n"
     << indent << "FreezeSurface: " << this->FreezeSurface << "\n"
     << indent << "RemeshEachPart: " << this->RemeshEachPart << "\n"
     << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n"
     << indent << "Verbosity: " << this->Verbosity << "\n";
}

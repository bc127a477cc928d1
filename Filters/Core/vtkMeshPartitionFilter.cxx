#include "vtkMeshPartitionFilter.h"

#include "Hilbert.h"
#include "OrderedWorkCut.h"
#include "Partition.h"
#include "TetMesh.h"
#include "vtkDistributedComponentCorrection.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptMeshConverter.h"
#include "vtkParaAdaptSeams.h"
#include "vtkParaAdaptStepTimer.h"

#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

using paraadapt::Index;
using paraadapt::TetMesh;

vtkStandardNewMacro(vtkMeshPartitionFilter);

vtkCxxSetObjectMacro(vtkMeshPartitionFilter, Controller, vtkMultiProcessController);

namespace
{
/// Collectives that degrade to the identity on one rank.
struct Collective
{
  vtkMultiProcessController* controller;
  int ranks;

  template <class T>
  T Reduce(T value, int op) const
  {
    T result = value;
    if (this->ranks > 1)
    {
      this->controller->AllReduce(&value, &result, 1, op);
    }
    return result;
  }
  bool Any(bool flag) const { return this->Reduce<int>(flag ? 1 : 0, vtkCommunicator::MAX_OP) != 0; }
  void SumInPlace(std::vector<long long>& values) const
  {
    if (this->ranks > 1 && !values.empty())
    {
      std::vector<long long> sums(values.size());
      this->controller->AllReduce(
        values.data(), sums.data(), values.size(), vtkCommunicator::SUM_OP);
      values.swap(sums);
    }
  }
};

/// Work per tet slot from the cell array (or 1), checked; "" or an error naming the cell.
std::string ReadWork(vtkDataArray* array, vtkUnstructuredGrid* input, const TetMesh& mesh,
  const std::vector<long long>& cellOfTet, std::vector<double>& work)
{
  const vtkIdType cells = input->GetNumberOfCells();
  work.assign(mesh.TetCapacity(), 1.0);
  if (!array)
  {
    return "";
  }
  const std::string size = vtkParaAdaptMeshConverter::ArraySizeError(array, "work", cells, "cell");
  if (!size.empty())
  {
    return size;
  }
  for (size_t t = 0; t < cellOfTet.size(); ++t)
  {
    const double w = array->GetComponent(cellOfTet[t], 0);
    if (!std::isfinite(w) || w < 0)
    {
      return "work of " + vtkParaAdaptMeshConverter::CellName(input, cellOfTet[t]) + " is " + std::to_string(w) +
        ": work must be finite and >= 0";
    }
    work[t] = w;
  }
  return "";
}

/// Level-1 order: Hilbert key of each tet's first vertex on the curve (in the
/// all-reduced bounding box), then that vertex's global id, then the tet's.
std::vector<paraadapt::OrderKey> HilbertOrderKeys(
  const TetMesh& mesh, const std::vector<long long>& tetIds, const Collective& all)
{
  double box[6];
  for (int c = 0; c < 3; ++c)
  {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      lo = std::min(lo, mesh.coords[3 * p + c]);
      hi = std::max(hi, mesh.coords[3 * p + c]);
    }
    box[2 * c] = all.Reduce(lo, vtkCommunicator::MIN_OP);
    box[2 * c + 1] = all.Reduce(hi, vtkCommunicator::MAX_OP);
  }
  return paraadapt::TetOrderKeys(mesh, paraadapt::HilbertKeys(mesh.coords, box), tetIds);
}

/// BFS orders on each rank's piece: parts shared out by work (largest remainder).
bool PartitionPieceByFront(const TetMesh& mesh, const std::vector<double>& work, int parts,
  paraadapt::PartitionMethod method, const Collective& all, std::vector<int>& part,
  std::vector<long long>& componentsBefore, std::vector<long long>& componentsAfter,
  std::string& error)
{
  componentsBefore.assign(parts, 0);
  componentsAfter.assign(parts, 0);
  const int rank = all.controller ? all.controller->GetLocalProcessId() : 0;
  // Each rank's work and tets: its share of the parts follows its work, but
  // a rank holding tets gets at least one part and never more parts than
  // tets (a rank of few heavy tets, or of very little work, is still valid
  // input). Largest deficit first, ties to the lower rank: with every share
  // between 1 and the tet count this is the largest-remainder rounding.
  std::vector<double> mine(2 * all.ranks, 0.0), sums(2 * all.ranks, 0.0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    mine[rank] += work[t];
  }
  mine[all.ranks + rank] = mesh.NumberOfTets();
  sums = mine;
  if (all.ranks > 1)
  {
    all.controller->AllReduce(mine.data(), sums.data(), 2 * all.ranks, vtkCommunicator::SUM_OP);
  }
  const double total = std::accumulate(sums.begin(), sums.begin() + all.ranks, 0.0);
  const double allTets = std::accumulate(sums.begin() + all.ranks, sums.end(), 0.0);
  std::vector<int> share(all.ranks, 0);
  std::vector<double> target(all.ranks, 0.0);
  int given = 0;
  for (int r = 0; r < all.ranks; ++r)
  {
    const double tets = sums[all.ranks + r];
    target[r] = total > 0 ? parts * sums[r] / total : allTets > 0 ? parts * tets / allTets : 0.0;
    share[r] = tets > 0 ? 1 : 0;
    given += share[r];
  }
  for (; given < parts; ++given)
  {
    int best = -1;
    for (int r = 0; r < all.ranks; ++r)
      if (share[r] < sums[all.ranks + r] &&
        (best < 0 || target[r] - share[r] > target[best] - share[best]))
        best = r;
    if (best < 0)
      break; // more parts than tets: PartitionTets below says so
    ++share[best];
  }
  if (given > parts)
  {
    error = "NumberOfParts (" + std::to_string(parts) + ") is below the number of ranks holding tets (" +
      std::to_string(given) + "): use fewer ranks or more parts";
    return false;
  }
  const int first = std::accumulate(share.begin(), share.begin() + rank, 0);
  part.assign(mesh.TetCapacity(), -1);
  if (share[rank] == 0)
  {
    if (mesh.NumberOfTets() > 0)
    {
      error = "this rank's piece got no part: use fewer ranks or more parts";
      return false;
    }
    return true;
  }
  paraadapt::PartitionResult result;
  if (!paraadapt::PartitionTets(mesh, work, share[rank], method, result))
  {
    error = result.error;
    return false;
  }
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    part[t] = result.part[t] < 0 ? -1 : first + result.part[t];
  }
  // The components the cut made, before the kernel's correction (the
  // distributed one after it sees only what that left).
  for (std::size_t k = 0; k < result.componentsBefore.size() && first + k < componentsBefore.size(); ++k)
  {
    componentsBefore[first + k] = result.componentsBefore[k];
    // The balancing after the correction keeps each part's components.
    componentsAfter[first + k] = result.componentsAfter[k];
  }
  return true;
}

void AddFieldArray(vtkFieldData* fd, const char* name, const std::vector<long long>& values)
{
  vtkNew<vtkTypeInt64Array> a;
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  fd->AddArray(a);
}

} // namespace

vtkMeshPartitionFilter::vtkMeshPartitionFilter()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "work");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkMeshPartitionFilter::~vtkMeshPartitionFilter()
{
  this->SetController(nullptr);
}

int vtkMeshPartitionFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  const Collective all{ this->Controller,
    this->Controller ? this->Controller->GetNumberOfProcesses() : 1 };
  const int parts = this->NumberOfParts;
  vtkParaAdaptStepTimer timer("MeshPartition");

  // Global ids tie pieces together; a serial mesh uses its own numbering.
  vtkSmartPointer<vtkUnstructuredGrid> source =
    vtkParaAdaptExchange::WithGlobalIds(input, true, this->Controller);
  timer.Mark("global ids");
  TetMesh mesh;
  std::string error;
  std::vector<long long> cellOfTet, cellOfTriangle;
  vtkParaAdaptMeshConverter::Options options;
  options.deriveBoundaryTriangles = false;
  std::vector<double> work;
  std::vector<long long> tetIds;
  source = vtkParaAdaptSeams::MergeRepeatedPoints(source, error);
  if (error.empty() &&
    vtkParaAdaptMeshConverter::ToTetMesh(
      source, nullptr, options, mesh, error, &cellOfTet, &cellOfTriangle))
  {
    vtkDataArray* workArray = this->GetInputArrayToProcess(0, source);
    // A name other than the default that the input does not have is a
    // mistake to report, not a reason to count every tet 1. The GUI's
    // "None (unit work)" (the XML's none_string) and "None" (what a proxy
    // sets when the input has no cell array to offer) choose unit work.
    const std::string named = vtkParaAdaptMeshConverter::SelectedArrayName(this, 0);
    if (!workArray && !named.empty() && named != "work" && named != "None" &&
      named != "None (unit work)" &&
      source->GetNumberOfCells() > 0)
      error = "no cell array '" + named + "' for the work";
    else
      error = ReadWork(workArray, source, mesh, cellOfTet, work);
  }
  if (all.Any(!error.empty()))
  {
    vtkErrorMacro(<< (error.empty() ? std::string("another rank failed")
                                    : vtkParaAdaptExchange::OnRank(all.controller, error)));
    return 0;
  }
  tetIds = vtkParaAdaptMeshConverter::GlobalIdsOfTets(source, cellOfTet, mesh);
  const long long tets = all.Reduce<long long>(mesh.NumberOfTets(), vtkCommunicator::SUM_OP);
  if (tets == 0)
  {
    output->ShallowCopy(source);
    return 1;
  }
  if (parts > tets)
  {
    vtkErrorMacro("more parts (" << parts << ") than tets (" << tets << ")");
    return 0;
  }
  if (!this->GetInputArrayToProcess(0, source) &&
    (!this->Controller || this->Controller->GetLocalProcessId() == 0))
  {
    vtkWarningMacro("no work cell array: every tet counts 1 (run MetricWork first)");
  }
  timer.Mark("conversion");
  mesh.BuildAdjacency();
  timer.Mark("adjacency");
  this->UpdateProgress(0.2);

  const double maxWork =
    all.Reduce(work.empty() ? 0.0 : *std::max_element(work.begin(), work.end()),
      vtkCommunicator::MAX_OP);
  const std::vector<std::int64_t> quantized = paraadapt::QuantizeWork(work, maxWork, tets);
  timer.Mark("work");
  std::vector<int> part;
  std::vector<long long> frontBefore; // BFS methods: per part, components of the cut
  std::vector<long long> frontAfter;  // and after the kernel's correction (on this rank)
  if (this->Method == HILBERT)
  {
    std::vector<paraadapt::OrderKey> keys = HilbertOrderKeys(mesh, tetIds, all);
    timer.Mark("order keys");
    paraadapt::CutOrderedWork(keys, quantized, parts,
      [&](std::vector<std::int64_t>& v) {
        std::vector<long long> w(v.begin(), v.end());
        all.SumInPlace(w);
        std::copy(w.begin(), w.end(), v.begin());
      },
      part);
  }
  else
  {
    const auto method = this->Method == BFS ? paraadapt::PartitionMethod::BFS
      : this->Method == BFS_RESTART_HILBERT ? paraadapt::PartitionMethod::BFSRestartHilbert
                                            : paraadapt::PartitionMethod::BFSRestart;
    PartitionPieceByFront(mesh, work, parts, method, all, part, frontBefore, frontAfter, error);
  }
  if (all.Any(!error.empty()))
  {
    vtkErrorMacro(<< (error.empty() ? std::string("another rank failed")
                                    : vtkParaAdaptExchange::OnRank(all.controller, error)));
    return 0;
  }
  timer.Mark("cut");
  this->UpdateProgress(0.6);
  // A gathered level (one rank holds every tet, and no other rank a
  // triangle) whose parts the kernel has corrected (a BFS method): the
  // correction is done. A part may still have several components there (a
  // piece of the mesh that touches no other part), but correcting again
  // could only move a whole primary, unbalanced, where the kernel chose not
  // to; the loop (LevelAdapt) corrects its gathered levels once too.
  const bool holder = mesh.NumberOfTets() > 0;
  const bool trianglesOnly = !holder && mesh.NumberOfTriangles() > 0;
  const int holders = all.Reduce<int>(holder ? 1 : 0, vtkCommunicator::SUM_OP);
  const bool gathered = this->Method != HILBERT && holders == 1 && !all.Any(trianglesOnly);
  const auto corrected = gathered
    ? vtkDistributedComponentCorrection::Summarize(
        mesh, parts, part, frontBefore, frontAfter, this->Controller)
    : vtkDistributedComponentCorrection::Correct(
        mesh, tetIds, quantized, parts, part, this->Controller);
  timer.Mark("correction");
  this->UpdateProgress(0.8);

  vtkNew<vtkIntArray> partition;
  partition->SetName("partition");
  partition->SetNumberOfTuples(source->GetNumberOfCells());
  partition->Fill(-1);
  std::vector<long long> partWork(parts, 0);
  std::vector<double> partWorkDouble(parts, 0.0);
  for (size_t t = 0; t < cellOfTet.size(); ++t)
  {
    partition->SetValue(cellOfTet[t], part[t]);
    partWorkDouble[part[t]] += work[t];
  }
  for (size_t s = 0; s < cellOfTriangle.size(); ++s)
  {
    partition->SetValue(cellOfTriangle[s], corrected.trianglePart[s]);
  }
  output->ShallowCopy(source);
  output->GetCellData()->AddArray(partition);
  // Active scalars: ParaView colours by it and InterfaceExtraction's picker defaults to it.
  output->GetCellData()->SetActiveScalars("partition");

  if (all.ranks > 1)
  {
    std::vector<double> sums(parts);
    this->Controller->AllReduce(
      partWorkDouble.data(), sums.data(), parts, vtkCommunicator::SUM_OP);
    partWorkDouble = sums;
  }
  vtkNew<vtkDoubleArray> workArray;
  workArray->SetName("part_work");
  for (double w : partWorkDouble)
  {
    workArray->InsertNextValue(w);
  }
  output->GetFieldData()->AddArray(workArray);
  // Hilbert cuts are corrected by the distributed correction alone, which
  // counts their components; a BFS cut was corrected on its rank first.
  std::vector<long long> before(corrected.componentsBefore.begin(), corrected.componentsBefore.end());
  if (this->Method != HILBERT && frontBefore.size() == before.size())
  {
    all.SumInPlace(frontBefore);
    before = frontBefore;
  }
  AddFieldArray(output->GetFieldData(), "components_before", before);
  AddFieldArray(output->GetFieldData(), "components_after",
    std::vector<long long>(corrected.componentsAfter.begin(), corrected.componentsAfter.end()));
  AddFieldArray(output->GetFieldData(), "interface_faces", corrected.interfaceFaces);

  timer.Mark("output");
  if (this->Redistribute && all.ranks > 1)
  {
    std::vector<int> rankOfCell(output->GetNumberOfCells(), 0);
    for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
    {
      const int p = partition->GetValue(c);
      rankOfCell[c] = p < 0 ? this->Controller->GetLocalProcessId()
                            : static_cast<int>(static_cast<long long>(p) * all.ranks / parts);
    }
    vtkSmartPointer<vtkUnstructuredGrid> moved = vtkParaAdaptExchange::MoveCells(output, rankOfCell, this->Controller);
    vtkNew<vtkFieldData> fields;
    fields->ShallowCopy(output->GetFieldData());
    output->ShallowCopy(moved);
    output->SetFieldData(fields);
  }
  return 1;
}

void vtkMeshPartitionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "NumberOfParts: " << this->NumberOfParts << "\n";
  os << indent << "Redistribute: " << this->Redistribute << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}

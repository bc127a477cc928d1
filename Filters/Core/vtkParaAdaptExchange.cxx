#include "vtkParaAdaptExchange.h"

#include "LevelAdapt.h"
#include "MeshPacking.h"
#include "TetMesh.h"
#include "vtkParaAdaptStepTimer.h"

#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDIYDataExchanger.h>
#include <vtkExtractCells.h>
#include <vtkFieldData.h>
#include <vtkGenerateGlobalIds.h>
#include <vtkIdList.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cstring>
#include <limits>

std::vector<long long> vtkParaAdaptExchange::AllToAll(
  const std::vector<std::vector<long long>>& outgoing, vtkMultiProcessController* controller)
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (ranks < 2)
  {
    return outgoing.empty() ? std::vector<long long>() : outgoing[0];
  }
  // vtkDIYDataExchanger moves datasets: each record vector rides as field data
  // of an empty grid (the serializer wants a Points element).
  std::vector<vtkSmartPointer<vtkDataSet>> sendBuffer, recvBuffer;
  std::vector<int> sendCounts(ranks, 1), recvCounts;
  for (int r = 0; r < ranks; ++r)
  {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    vtkNew<vtkPoints> none;
    grid->SetPoints(none);
    vtkNew<vtkTypeInt64Array> values;
    values->SetName("records");
    if (r < static_cast<int>(outgoing.size()))
    {
      values->SetNumberOfValues(static_cast<vtkIdType>(outgoing[r].size()));
      std::copy(outgoing[r].begin(), outgoing[r].end(), values->GetPointer(0));
    }
    grid->GetFieldData()->AddArray(values);
    sendBuffer.push_back(grid);
  }
  vtkNew<vtkDIYDataExchanger> exchanger;
  exchanger->SetController(controller);
  exchanger->AllToAll(sendBuffer, sendCounts, recvBuffer, recvCounts);
  std::vector<long long> received;
  for (const auto& ds : recvBuffer)
  {
    auto* values =
      ds ? vtkTypeInt64Array::SafeDownCast(ds->GetFieldData()->GetArray("records")) : nullptr;
    if (values)
    {
      received.insert(
        received.end(), values->GetPointer(0), values->GetPointer(0) + values->GetNumberOfValues());
    }
  }
  return received;
}

std::string vtkParaAdaptExchange::OnRank(
  vtkMultiProcessController* controller, const std::string& message)
{
  return RanksOf(controller) > 1 ? "rank " + std::to_string(RankOf(controller)) + ": " + message
                                 : message;
}

bool vtkParaAdaptExchange::AnyRank(bool flag, vtkMultiProcessController* controller)
{
  int local = flag ? 1 : 0, global = local;
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    controller->AllReduce(&local, &global, 1, vtkCommunicator::MAX_OP);
  }
  return global != 0;
}

vtkSmartPointer<vtkUnstructuredGrid> vtkParaAdaptExchange::WithGlobalIds(
  vtkUnstructuredGrid* grid, bool cellIdsToo, vtkMultiProcessController* controller)
{
  // An empty piece has nothing to number: the ranks left empty by a gathered
  // interface would otherwise make every rank generate ids again.
  const bool missing = grid->GetNumberOfPoints() > 0 &&
    (!grid->GetPointData()->GetGlobalIds() ||
      (cellIdsToo && grid->GetNumberOfCells() > 0 && !grid->GetCellData()->GetGlobalIds()));
  if (!controller || controller->GetNumberOfProcesses() < 2 || !AnyRank(missing, controller))
  {
    return grid;
  }
  // The ids a user gave are kept where every rank has them: only the missing
  // kind comes from vtkGenerateGlobalIds, which makes both.
  const bool pointIdsEverywhere = !AnyRank(
    grid->GetNumberOfPoints() > 0 && !grid->GetPointData()->GetGlobalIds(), controller);
  const bool cellIdsEverywhere =
    !AnyRank(grid->GetNumberOfCells() > 0 && !grid->GetCellData()->GetGlobalIds(), controller);
  vtkNew<vtkGenerateGlobalIds> ids;
  ids->SetController(controller);
  ids->SetInputData(grid);
  ids->Update();
  vtkSmartPointer<vtkUnstructuredGrid> out =
    vtkUnstructuredGrid::SafeDownCast(ids->GetOutputDataObject(0));
  if (out && pointIdsEverywhere && grid->GetPointData()->GetGlobalIds() &&
    out->GetNumberOfPoints() == grid->GetNumberOfPoints())
  {
    out->GetPointData()->SetGlobalIds(grid->GetPointData()->GetGlobalIds());
  }
  if (out && cellIdsEverywhere && grid->GetCellData()->GetGlobalIds() &&
    out->GetNumberOfCells() == grid->GetNumberOfCells())
  {
    out->GetCellData()->SetGlobalIds(grid->GetCellData()->GetGlobalIds());
  }
  return out;
}

vtkSmartPointer<vtkUnstructuredGrid> vtkParaAdaptExchange::MoveCells(vtkUnstructuredGrid* grid,
  const std::vector<int>& rankOfCell, vtkMultiProcessController* controller)
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (ranks < 2)
  {
    return grid;
  }
  vtkParaAdaptStepTimer timer("MoveCells");
  std::vector<vtkNew<vtkIdList>> ids(ranks);
  for (vtkIdType cell = 0; cell < grid->GetNumberOfCells(); ++cell)
  {
    ids[rankOfCell[cell]]->InsertNextId(cell);
  }
  std::vector<vtkSmartPointer<vtkDataSet>> sendBuffer, recvBuffer;
  std::vector<int> sendCounts(ranks, 1), recvCounts;
  for (int r = 0; r < ranks; ++r)
  {
    vtkNew<vtkExtractCells> extract;
    extract->SetInputData(grid);
    extract->SetCellList(ids[r]);
    extract->Update();
    sendBuffer.emplace_back(extract->GetOutput());
  }
  timer.Mark("extract");
  vtkNew<vtkDIYDataExchanger> exchanger;
  exchanger->SetController(controller);
  exchanger->AllToAll(sendBuffer, sendCounts, recvBuffer, recvCounts);
  timer.Mark("exchange");
  vtkNew<vtkAppendFilter> append;
  append->MergePointsOn(); // by GlobalPointIds, which every piece carries
  for (auto& ds : recvBuffer)
  {
    if (ds && ds->GetNumberOfCells() > 0)
    {
      append->AddInputData(ds);
    }
  }
  auto result = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (append->GetNumberOfInputConnections(0) > 0)
  {
    append->Update();
    result->ShallowCopy(append->GetOutput());
  }
  timer.Mark("append");
  return result;
}

namespace
{
constexpr int SizeTag = 93071;
constexpr int DataTag = 93072;
constexpr vtkIdType Chunk = vtkIdType(1) << 28; // MPI counts are ints: send in 256 MB chunks
} // namespace

void vtkParaAdaptExchange::SendBlob(
  vtkMultiProcessController* controller, const std::vector<char>& blob, int to)
{
  const vtkIdType size = static_cast<vtkIdType>(blob.size());
  controller->Send(&size, 1, to, SizeTag);
  for (vtkIdType at = 0; at < size; at += Chunk)
  {
    controller->Send(blob.data() + at, std::min(Chunk, size - at), to, DataTag);
  }
}

std::vector<char> vtkParaAdaptExchange::ReceiveBlob(vtkMultiProcessController* controller, int from)
{
  vtkIdType size = 0;
  controller->Receive(&size, 1, from, SizeTag);
  std::vector<char> blob(static_cast<std::size_t>(size));
  for (vtkIdType at = 0; at < size; at += Chunk)
  {
    controller->Receive(blob.data() + at, std::min(Chunk, size - at), from, DataTag);
  }
  return blob;
}

void vtkParaAdaptExchange::MergeOnRankZero(
  paraadapt::TetMesh& mesh, vtkMultiProcessController* controller, std::string& error)
{
  const int rank = RankOf(controller), ranks = RanksOf(controller);
  if (rank != 0)
  {
    SendBlob(controller, paraadapt::PackMesh(mesh), 0);
    mesh = paraadapt::TetMesh();
    return;
  }
  vtkParaAdaptStepTimer timer("MergeOnRankZero");
  std::vector<paraadapt::TetMesh> pieces;
  pieces.push_back(std::move(mesh));
  for (int r = 1; r < ranks; ++r)
  {
    const std::vector<char> blob = ReceiveBlob(controller, r);
    paraadapt::TetMesh piece;
    std::string why;
    // The merge builds the adjacency of the whole: none for the pieces.
    if (!paraadapt::UnpackMesh(blob.data(), blob.size(), piece, why, false) && error.empty())
    {
      error = "the mesh from rank " + std::to_string(r) + " did not unpack: " + why;
    }
    pieces.push_back(std::move(piece));
  }
  timer.Mark("receive and unpack");
  mesh = paraadapt::MergeByGlobalId(pieces);
  timer.Mark("merge");
}

vtkParaAdaptExchange::RankBoxes::RankBoxes(
  const std::vector<double>& coords, vtkMultiProcessController* controller)
  : Rank(RankOf(controller))
{
  const double inf = std::numeric_limits<double>::infinity();
  double mine[6] = { inf, inf, inf, -inf, -inf, -inf }; // empty: holds nothing
  for (std::size_t i = 0; i + 3 <= coords.size(); i += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      mine[k] = std::min(mine[k], coords[i + k]);
      mine[3 + k] = std::max(mine[3 + k], coords[i + k]);
    }
  }
  const int ranks = RanksOf(controller);
  this->Boxes.assign(6 * static_cast<std::size_t>(ranks), 0.0);
  if (ranks < 2)
  {
    std::copy(mine, mine + 6, this->Boxes.begin());
    return;
  }
  controller->AllGather(mine, this->Boxes.data(), 6);
}

bool vtkParaAdaptExchange::RankBoxes::OnAnotherRank(const double* x) const
{
  return this->OneBoxHolds(&x, 1);
}

bool vtkParaAdaptExchange::RankBoxes::OnAnotherRank(
  const double* a, const double* b, const double* c) const
{
  const double* points[3] = { a, b, c };
  return this->OneBoxHolds(points, 3);
}

bool vtkParaAdaptExchange::RankBoxes::OneBoxHolds(const double* const* points, int count) const
{
  const int ranks = static_cast<int>(this->Boxes.size() / 6);
  for (int r = 0; r < ranks; ++r)
  {
    if (r == this->Rank)
    {
      continue;
    }
    const double* box = this->Boxes.data() + 6 * static_cast<std::size_t>(r);
    bool inside = true;
    for (int i = 0; inside && i < count; ++i)
    {
      for (int k = 0; inside && k < 3; ++k)
      {
        inside = points[i][k] >= box[k] && points[i][k] <= box[3 + k];
      }
    }
    if (inside)
    {
      return true;
    }
  }
  return false;
}

int vtkParaAdaptExchange::RankOf(vtkMultiProcessController* controller)
{
  return controller ? controller->GetLocalProcessId() : 0;
}

int vtkParaAdaptExchange::RanksOf(vtkMultiProcessController* controller)
{
  return controller ? controller->GetNumberOfProcesses() : 1;
}

int vtkParaAdaptExchange::OwnerOf(std::uint64_t key, int ranks)
{
  key += 0x9e3779b97f4a7c15ULL;
  key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
  key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
  key ^= key >> 31;
  return static_cast<int>(key % static_cast<std::uint64_t>(ranks));
}

std::uint64_t vtkParaAdaptExchange::Combine(std::uint64_t a, std::uint64_t b)
{
  return a * 0x100000001b3ULL ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
}

long long vtkParaAdaptExchange::FromDouble(double value)
{
  long long bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

double vtkParaAdaptExchange::ToDouble(long long bits)
{
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

#include "vtkInterfaceExtractionFilter.h"

#include "ConformityReport.h"
#include "Interface.h"
#include "TetMesh.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptMeshConverter.h"
#include "vtkParaAdaptSeams.h"
#include "vtkParaAdaptStepTimer.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataObject.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>
#include <string>

using paraadapt::GlobalId;
using paraadapt::Index;
using paraadapt::TetMesh;
using Exchange = vtkParaAdaptExchange;

vtkStandardNewMacro(vtkInterfaceExtractionFilter);
vtkCxxSetObjectMacro(vtkInterfaceExtractionFilter, Controller, vtkMultiProcessController);

namespace
{
/// Points of several parts, also when the parts meet on another rank: piece
/// boundary points tell the owner of their id the part they see here.
void MarkSharedAcrossRanks(const TetMesh& mesh, const std::vector<int>& firstPart,
  std::vector<char>& several, const Exchange::RankBoxes& boxes, vtkMultiProcessController* c)
{
  const int ranks = Exchange::RanksOf(c);
  if (ranks < 2)
  {
    return;
  }
  const std::vector<char> boundary = paraadapt::PieceBoundaryPoints(mesh);
  std::vector<std::vector<long long>> out(ranks);
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    if (boundary[p] && firstPart[p] >= 0 && boxes.OnAnotherRank(mesh.PointPtr(p)))
    {
      const GlobalId g = mesh.pointGlobalIds[p];
      auto& o = out[Exchange::OwnerOf(g, ranks)];
      // A point already of several parts here sends -1: it is shared whatever the others say.
      o.insert(o.end(), { g, several[p] ? -1 : firstPart[p], Exchange::RankOf(c), p });
    }
  }
  const std::vector<long long> in = Exchange::AllToAll(out, c);
  std::vector<size_t> order(in.size() / 4);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return in[4 * a] < in[4 * b]; });
  std::vector<std::vector<long long>> replies(ranks);
  for (size_t i = 0; i < order.size();)
  {
    size_t j = i;
    bool shared = false;
    while (j < order.size() && in[4 * order[j]] == in[4 * order[i]])
    {
      shared = shared || in[4 * order[j] + 1] < 0 || in[4 * order[j] + 1] != in[4 * order[i] + 1];
      ++j;
    }
    for (size_t k = i; shared && k < j; ++k)
    {
      replies[in[4 * order[k] + 2]].push_back(in[4 * order[k] + 3]);
    }
    i = j;
  }
  for (long long p : Exchange::AllToAll(replies, c))
  {
    several[p] = 1;
  }
}

/// Sorted global ids of three local points.
std::array<GlobalId, 3> GlobalFace(const TetMesh& mesh, Index a, Index b, Index c)
{
  std::array<GlobalId, 3> g = { mesh.pointGlobalIds[a], mesh.pointGlobalIds[b],
    mesh.pointGlobalIds[c] };
  std::sort(g.begin(), g.end());
  return g;
}

/**
 * Matches the faces of the piece boundary across ranks, through the owner of
 * their ids. Returns the faces whose tet on another rank is on the other side
 * of the split (per 4 t + f). Surface triangles whose tet is on another rank
 * (a redistribution may separate them) move to that rank, so that they end up
 * on the side of their tet.
 */
std::vector<char> MatchFacesAcrossRanks(TetMesh& mesh, const std::vector<char>& keep,
  const Exchange::RankBoxes& boxes, vtkMultiProcessController* c)
{
  const int ranks = Exchange::RanksOf(c);
  std::vector<char> cut(mesh.tetVertices.size(), 0);
  if (ranks < 2)
  {
    return cut;
  }
  // Record: 3 ids, side (0/1 for a tet face, -1 for a triangle), rank, 4t+f or triangle, ref.
  constexpr size_t W = 7;
  std::vector<std::vector<long long>> out(ranks);
  // A face or triangle outside every other rank's box meets nothing there.
  auto elsewhere = [&](Index a, Index b, Index d)
  { return boxes.OnAnotherRank(mesh.PointPtr(a), mesh.PointPtr(b), mesh.PointPtr(d)); };
  auto send = [&](const std::array<GlobalId, 3>& g, long long side, long long id, long long ref)
  {
    auto& o = out[Exchange::OwnerOf(Exchange::Combine(Exchange::Combine(g[0], g[1]), g[2]), ranks)];
    o.insert(o.end(), { g[0], g[1], g[2], side, Exchange::RankOf(c), id, ref });
  };
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    for (int f = 0; mesh.IsTetAlive(t) && f < 4; ++f)
    {
      if (mesh.tetNeighbors[4 * t + f] != paraadapt::InvalidIndex)
      {
        continue;
      }
      const Index* v = mesh.Tet(t);
      const Index a = v[TetMesh::FaceVertex(f, 0)], b = v[TetMesh::FaceVertex(f, 1)],
                  d = v[TetMesh::FaceVertex(f, 2)];
      if (elsewhere(a, b, d))
      {
        send(GlobalFace(mesh, a, b, d), keep[t] ? 1 : 0, 4LL * t + f, 0);
      }
    }
  }
  // Triangles that may lack a local tet: on the piece boundary, or on points no local tet uses.
  const std::vector<char> onPieceBoundary = paraadapt::PieceBoundaryPoints(mesh);
  std::vector<char> used(mesh.NumberOfPoints(), 0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    for (int k = 0; mesh.IsTetAlive(t) && k < 4; ++k)
    {
      used[mesh.Tet(t)[k]] = 1;
    }
  }
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    const Index* v = mesh.Triangle(s);
    const bool unused = !used[v[0]] || !used[v[1]] || !used[v[2]];
    if (mesh.IsTriangleAlive(s) &&
      (unused || (onPieceBoundary[v[0]] && onPieceBoundary[v[1]] && onPieceBoundary[v[2]])) &&
      elsewhere(v[0], v[1], v[2]))
    {
      send(GlobalFace(mesh, v[0], v[1], v[2]), -1, s, mesh.triRefs[s]);
    }
  }
  const std::vector<long long> in = Exchange::AllToAll(out, c);
  const size_t n = in.size() / W;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](size_t i) {
    return std::array<long long, 3>{ in[W * i], in[W * i + 1], in[W * i + 2] };
  };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  // Replies: (kind 0, 4t+f) a cut face; (kind 1, 4t+f, ref) adopt a triangle; (kind 2, s) drop it.
  std::vector<std::vector<long long>> replies(ranks);
  for (size_t i = 0; i < n;)
  {
    size_t j = i;
    std::vector<const long long*> tets, triangles;
    for (; j < n && key(order[j]) == key(order[i]); ++j)
    {
      const long long* r = &in[W * order[j]];
      (r[3] < 0 ? triangles : tets).push_back(r);
    }
    if (tets.size() == 2 && tets[0][3] != tets[1][3])
    {
      for (const long long* r : tets)
      {
        replies[r[4]].insert(replies[r[4]].end(), { 0, r[5], 0 });
      }
    }
    for (const long long* tri : triangles)
    {
      const bool local =
        std::any_of(tets.begin(), tets.end(), [&](const long long* r) { return r[4] == tri[4]; });
      if (!tets.empty() && !local)
      {
        replies[tets[0][4]].insert(replies[tets[0][4]].end(), { 1, tets[0][5], tri[6] });
        replies[tri[4]].insert(replies[tri[4]].end(), { 2, tri[5], 0 });
      }
    }
    i = j;
  }
  const std::vector<long long> answers = Exchange::AllToAll(replies, c);
  for (size_t i = 0; i + 3 <= answers.size(); i += 3)
  {
    const long long what = answers[i], id = answers[i + 1];
    if (what == 0)
    {
      cut[id] = 1;
    }
    else if (what == 1)
    {
      const Index* v = mesh.Tet(static_cast<Index>(id / 4));
      const int f = static_cast<int>(id % 4);
      mesh.AddTriangle(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
        v[TetMesh::FaceVertex(f, 2)], static_cast<int>(answers[i + 2]));
    }
    else
    {
      mesh.RemoveTriangle(static_cast<Index>(id));
    }
  }
  return cut;
}

/// The extracted side as a grid: `constrained` marks the cut's triangles; tets
/// keep their global cell ids.
vtkSmartPointer<vtkUnstructuredGrid> ToGrid(
  const TetMesh& side, const std::vector<Index>& sourceTet, const std::vector<long long>& tetIds)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkParaAdaptMeshConverter::FromTetMesh(side, grid);
  const vtkIdType nt = side.NumberOfTets(), nc = grid->GetNumberOfCells();
  vtkNew<vtkIntArray> constrained;
  constrained->SetName("constrained");
  vtkParaAdaptMeshConverter::SizeForFilling(constrained, nc);
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalCellIds");
  vtkParaAdaptMeshConverter::SizeForFilling(cellIds, nc);
  vtkDataArray* refs = grid->GetCellData()->GetArray(vtkParaAdaptMeshConverter::RefArrayName());
  for (vtkIdType cell = 0; cell < nc; ++cell)
  {
    const bool isTet = cell < nt;
    constrained->SetValue(
      cell, !isTet && refs->GetComponent(cell, 0) == paraadapt::ConstrainedFaceRef);
    // Triangles have no id of their own across pieces: -1.
    cellIds->SetValue(cell, isTet ? tetIds[sourceTet[cell]] : -1);
  }
  grid->GetCellData()->AddArray(constrained);
  grid->GetCellData()->SetGlobalIds(cellIds);
  return grid;
}

/**
 * The interfaces of all ranks on rank 0, as one grid (an empty one
 * elsewhere): the tets' global ids go first, then the kernel meshes, merged
 * by point global id (vtkParaAdaptExchange::MergeOnRankZero). Through
 * vtkDIYDataExchanger and vtkAppendFilter (MoveCells) this gather took 1.9 s
 * of the filter's 3.5 s on 2 ranks for 5 M tets (Documentation/Benchmarks.md).
 * Collective.
 */
vtkSmartPointer<vtkUnstructuredGrid> GatherOnRankZero(TetMesh side,
  const std::vector<Index>& sourceTet, const std::vector<long long>& tetIds,
  vtkMultiProcessController* c, std::string& error)
{
  const int rank = Exchange::RankOf(c), ranks = Exchange::RanksOf(c);
  std::vector<long long> ids(static_cast<size_t>(side.NumberOfTets()));
  for (size_t t = 0; t < ids.size(); ++t)
  {
    ids[t] = tetIds[sourceTet[t]];
  }
  if (rank != 0)
  {
    const char* bytes = reinterpret_cast<const char*>(ids.data());
    Exchange::SendBlob(c, std::vector<char>(bytes, bytes + ids.size() * sizeof(long long)), 0);
  }
  else
  {
    for (int r = 1; r < ranks; ++r)
    {
      const std::vector<char> theirs = Exchange::ReceiveBlob(c, r);
      const size_t count = theirs.size() / sizeof(long long);
      const size_t at = ids.size();
      ids.resize(at + count);
      std::memcpy(ids.data() + at, theirs.data(), count * sizeof(long long));
    }
  }
  // The pieces' tets are merged in rank order, so ids[t] is tet t's.
  Exchange::MergeOnRankZero(side, c, error);
  if (rank != 0 || !error.empty())
  {
    return vtkSmartPointer<vtkUnstructuredGrid>::New();
  }
  std::vector<Index> identity(static_cast<size_t>(side.NumberOfTets()));
  std::iota(identity.begin(), identity.end(), Index(0));
  return ToGrid(side, identity, ids);
}

} // namespace

vtkInterfaceExtractionFilter::vtkInterfaceExtractionFilter()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "partition");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkInterfaceExtractionFilter::~vtkInterfaceExtractionFilter()
{
  this->SetController(nullptr);
}

int vtkInterfaceExtractionFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* interfaceOut = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkUnstructuredGrid* completedOut = vtkUnstructuredGrid::GetData(outputVector, 1);
  vtkMultiProcessController* c = this->Controller;
  vtkParaAdaptStepTimer timer("InterfaceExtraction");

  vtkSmartPointer<vtkUnstructuredGrid> source = Exchange::WithGlobalIds(input, true, c);
  timer.Mark("global ids");
  std::string error;
  source = vtkParaAdaptSeams::MergeRepeatedPoints(source, error);
  vtkDataArray* partition = this->GetInputArrayToProcess(0, source);
  TetMesh mesh;
  std::vector<long long> cellOfTet;
  vtkParaAdaptMeshConverter::Options options;
  options.deriveBoundaryTriangles = false;
  vtkDataArray* metric =
    source->GetPointData()->GetArray(vtkParaAdaptMeshConverter::MetricArrayName());
  const std::string named = vtkParaAdaptMeshConverter::SelectedArrayName(this, 0);
  if (error.empty() && !partition && source->GetNumberOfCells() > 0)
  {
    error = "no partition cell array" +
      (named.empty() || named == "None" ? std::string() : " '" + named + "'") +
      " (run MeshPartition first)";
  }
  if (error.empty())
  {
    vtkParaAdaptMeshConverter::ToTetMesh(source, metric, options, mesh, error, &cellOfTet);
  }
  timer.Mark("conversion");
  std::vector<int> part(mesh.TetCapacity(), -1);
  if (error.empty() && partition)
    vtkParaAdaptMeshConverter::TetParts(source, partition, cellOfTet, part, error);
  if (Exchange::AnyRank(!error.empty(), c))
  {
    vtkErrorMacro(<< (error.empty() ? std::string("another rank failed") : Exchange::OnRank(c, error)));
    return 0;
  }
  const std::vector<long long> tetIds =
    vtkParaAdaptMeshConverter::GlobalIdsOfTets(source, cellOfTet, mesh);
  timer.Mark("parts and tet ids");
  mesh.BuildAdjacency();
  timer.Mark("adjacency");

  std::vector<int> firstPart;
  std::vector<char> several = paraadapt::PointsOfSeveralParts(mesh, part, &firstPart);
  timer.Mark("points of several parts");
  const Exchange::RankBoxes boxes(mesh.coords, c);
  MarkSharedAcrossRanks(mesh, firstPart, several, boxes, c);
  timer.Mark("points shared across ranks");
  const std::vector<char> keep = paraadapt::TetsTouchingPoints(mesh, several);
  const std::vector<char> cut = MatchFacesAcrossRanks(mesh, keep, boxes, c);
  timer.Mark("faces across ranks");
  this->UpdateProgress(0.5);

  std::vector<char> drop(keep.size());
  for (size_t t = 0; t < keep.size(); ++t)
  {
    drop[t] = mesh.IsTetAlive(static_cast<Index>(t)) && !keep[t];
  }
  std::vector<Index> interfaceTets, completedTets;
  TetMesh interfaceMesh =
    paraadapt::ExtractTets(mesh, keep, &interfaceTets, paraadapt::ConstrainedFaceRef, &cut);
  const TetMesh completed =
    paraadapt::ExtractTets(mesh, drop, &completedTets, paraadapt::ConstrainedFaceRef, &cut);
  timer.Mark("extraction");
  // The interface first: the other ranks send theirs before making their
  // completed grids, so rank 0 does not wait for those.
  interfaceOut->ShallowCopy(this->GatherInterface && Exchange::RanksOf(c) > 1
      ? GatherOnRankZero(std::move(interfaceMesh), interfaceTets, tetIds, c, error)
      : ToGrid(interfaceMesh, interfaceTets, tetIds));
  timer.Mark("interface grid");
  completedOut->ShallowCopy(ToGrid(completed, completedTets, tetIds));
  timer.Mark("completed grid");
  if (!error.empty())
  {
    // Only rank 0 unpacks: the other ranks' outputs are empty anyway.
    vtkErrorMacro(<< error);
    completedOut->Initialize();
    return 0;
  }
  return 1;
}

void vtkInterfaceExtractionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GatherInterface: " << this->GatherInterface << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}

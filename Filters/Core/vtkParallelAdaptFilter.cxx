#include "vtkParallelAdaptFilter.h"

#include "Interface.h"
#include "LevelAdapt.h"
#include "MeshPacking.h"
#include "Remesher.h"
#include "TetMesh.h"
#include "vtkMeshPartitionFilter.h"
#include "vtkMetricWorkFilter.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptMeshConverter.h"
#include "vtkParaAdaptSeams.h"

#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkLongLongArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLUtilities.h>
#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <unordered_map>

#ifdef __linux__
#include <sched.h>
#endif

vtkStandardNewMacro(vtkParallelAdaptFilter);
vtkCxxSetObjectMacro(vtkParallelAdaptFilter, Controller, vtkMultiProcessController);

using paraadapt::GlobalId;
using paraadapt::Index;
using paraadapt::TetMesh;
using Exchange = vtkParaAdaptExchange;

namespace
{
/// Cores this process may run on (its CPU affinity), or 0 if unknown.
int UsableCores()
{
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0)
    return CPU_COUNT(&set);
#endif
  return 0;
}

/// The part counts and ids sent beside the packed parts.
constexpr int CountTag = 93073;

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Only when empty: a directory of the same name may hold a user's files.
void RemoveEmptyDirectory(const std::string& path)
{
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

bool AnyRank(bool flag, vtkMultiProcessController* c)
{
  return Exchange::RanksOf(c) > 1 ? Exchange::AnyRank(flag, c) : flag;
}

/// Faces this piece shares with a piece of another rank (per 4 t + f), by
/// the sorted global ids of their points, matched at the owner of their key.
std::vector<char> FacesSharedWithOtherRanks(const TetMesh& mesh, vtkMultiProcessController* c)
{
  std::vector<char> shared(mesh.tetVertices.size(), 0);
  const int ranks = Exchange::RanksOf(c);
  if (ranks < 2)
    return shared;
  std::vector<std::vector<long long>> out(ranks);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    for (int f = 0; mesh.IsTetAlive(t) && f < 4; ++f)
    {
      if (mesh.tetNeighbors[4 * t + f] != paraadapt::InvalidIndex)
        continue;
      const Index* v = mesh.Tet(t);
      std::array<long long, 3> g = { mesh.pointGlobalIds[v[TetMesh::FaceVertex(f, 0)]],
        mesh.pointGlobalIds[v[TetMesh::FaceVertex(f, 1)]],
        mesh.pointGlobalIds[v[TetMesh::FaceVertex(f, 2)]] };
      std::sort(g.begin(), g.end());
      auto& o =
        out[Exchange::OwnerOf(Exchange::Combine(Exchange::Combine(g[0], g[1]), g[2]), ranks)];
      o.insert(o.end(), { g[0], g[1], g[2], Exchange::RankOf(c), 4LL * t + f });
    }
  }
  const std::vector<long long> in = Exchange::AllToAll(out, c);
  constexpr std::size_t W = 5;
  std::map<std::array<long long, 3>, std::vector<std::size_t>> byFace;
  for (std::size_t i = 0; i + W <= in.size(); i += W)
    byFace[{ in[i], in[i + 1], in[i + 2] }].push_back(i);
  std::vector<std::vector<long long>> replies(ranks);
  for (const auto& face : byFace)
    if (face.second.size() == 2 && in[face.second[0] + 3] != in[face.second[1] + 3])
      for (const std::size_t i : face.second)
        replies[in[i + 3]].push_back(in[i + 4]);
  for (const long long id : Exchange::AllToAll(replies, c))
    shared[static_cast<std::size_t>(id)] = 1;
  return shared;
}

/// Cut triangles on the faces shared with other ranks (the rank boundary is
/// a cut of level 1), surface triangles (ref 0) on the remaining faces
/// without one.
void MarkRankCuts(TetMesh& mesh, vtkMultiProcessController* c)
{
  const std::vector<char> shared = FacesSharedWithOtherRanks(mesh, c);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    for (int f = 0; mesh.IsTetAlive(t) && f < 4; ++f)
      if (shared[4 * static_cast<std::size_t>(t) + f])
      {
        const Index* v = mesh.Tet(t);
        mesh.AddTriangle(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
          v[TetMesh::FaceVertex(f, 2)], paraadapt::CutFaceRef);
      }
  mesh.AddMissingBoundaryTriangles(0);
  paraadapt::DropMirroredTriangles(mesh);
}

/// Writes a finished piece (its surface triangles, not the constrained ones)
/// in inline binary with zlib (appended data trips Debian 12's expat), at
/// zlib's fastest level: a 725 k-tet piece writes in 0.54 s instead of 0.94 s
/// at VTK's default level 5, for a file 4.6 % larger (Benchmarks.md, "Writing
/// the pieces").
bool WritePiece(TetMesh& piece, const std::string& path, std::string& error)
{
  for (Index s = 0; s < piece.TriangleCapacity(); ++s)
    if (piece.IsTriangleAlive(s) && paraadapt::IsConstrainedRef(piece.triRefs[s]))
      piece.RemoveTriangle(s);
  vtkNew<vtkUnstructuredGrid> grid;
  vtkParaAdaptMeshConverter::FromTetMesh(piece, grid);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
  {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

std::string XmlTypeOf(vtkDataArray* a)
{
  switch (a->GetDataType())
  {
    case VTK_DOUBLE:
      return "Float64";
    case VTK_FLOAT:
      return "Float32";
    case VTK_INT:
      return "Int32";
    case VTK_ID_TYPE:
      return sizeof(vtkIdType) == 8 ? "Int64" : "Int32";
    case VTK_LONG_LONG:
      return "Int64";
    default:
      return "Float64";
  }
}

/// Moves a finished temporary file onto `path` (a reader never sees half of
/// it); on failure the temporary goes.
bool RenameOver(const std::string& temporary, const std::string& path, std::string& error)
{
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    error = "cannot rename " + temporary + " to " + path;
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

/// The pieces `paths` as one mesh in `path` (a temporary: the caller renames
/// it), points merged by global id (so exactly, never by coordinates). The
/// whole mesh is in memory here, twice at the merge.
bool WriteGathered(
  const std::vector<std::string>& paths, const std::string& path, std::string& error)
{
  std::vector<TetMesh> pieces(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i)
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(paths[i].c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    vtkParaAdaptMeshConverter::Options convert;
    convert.deriveBoundaryTriangles = false;
    if (reader->GetErrorCode() != 0 || !grid || !grid->GetPointData()->GetGlobalIds() ||
      !vtkParaAdaptMeshConverter::ToTetMesh(grid,
        grid->GetPointData()->GetArray(vtkParaAdaptMeshConverter::MetricArrayName()), convert,
        pieces[i], error))
    {
      error = "cannot gather " + paths[i] + (error.empty() ? std::string() : ": " + error);
      return false;
    }
  }
  TetMesh whole = paraadapt::MergeByGlobalId(pieces);
  if (!WritePiece(whole, path, error))
  {
    vtksys::SystemTools::RemoveFile(path);
    return false;
  }
  return true;
}


/// The .pvtu naming `pieces` (paths relative to the .pvtu it becomes), with
/// the arrays of a piece as written by WritePiece, in `path` (a temporary:
/// the caller renames it, so that a reader never sees half of it).
bool WriteSummary(
  const std::string& path, const std::vector<std::string>& pieces, std::string& error)
{
  TetMesh sample;
  sample.coords = { 0, 0, 0 };
  sample.metric = { 1, 1, 1, 0, 0, 0 };
  sample.pointGlobalIds = { 0 };
  vtkNew<vtkUnstructuredGrid> grid;
  vtkParaAdaptMeshConverter::FromTetMesh(sample, grid);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n    "
         "<PPointData>\n";
  for (int i = 0; i < grid->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = grid->GetPointData()->GetArray(i);
    xml << "      <PDataArray type=\"" << XmlTypeOf(a) << "\" Name=\"" << a->GetName()
        << "\" NumberOfComponents=\"" << a->GetNumberOfComponents() << "\"/>\n";
  }
  xml << "    </PPointData>\n    <PCellData>\n";
  for (int i = 0; i < grid->GetCellData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = grid->GetCellData()->GetArray(i);
    xml << "      <PDataArray type=\"" << XmlTypeOf(a) << "\" Name=\"" << a->GetName()
        << "\" NumberOfComponents=\"" << a->GetNumberOfComponents() << "\"/>\n";
  }
  xml << "    </PCellData>\n    <PPoints>\n      <PDataArray type=\"Float64\" "
         "Name=\"Points\" "
         "NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (const std::string& piece : pieces)
  {
    // The name as an attribute: &, <, > and quotes become entities.
    xml << "    <Piece Source=\"";
    vtkXMLUtilities::EncodeString(piece.c_str(), VTK_ENCODING_NONE, xml, VTK_ENCODING_NONE, 1);
    xml << "\"/>\n";
  }
  xml << "  </PUnstructuredGrid>\n</VTKFile>\n";
  std::ofstream file(path);
  file << xml.str();
  file.close();
  if (!file)
  {
    error = "cannot write " + path;
    vtksys::SystemTools::RemoveFile(path);
    return false;
  }
  return true;
}

} // namespace

vtkParallelAdaptFilter::vtkParallelAdaptFilter()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkParaAdaptMeshConverter::MetricArrayName());
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkParallelAdaptFilter::~vtkParallelAdaptFilter()
{
  this->SetController(nullptr);
}

int vtkParallelAdaptFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

vtkTable* vtkParallelAdaptFilter::GetLevelTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkParallelAdaptFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiProcessController* c =
    Exchange::RanksOf(this->Controller) > 1 ? this->Controller : nullptr;
  const int rank = Exchange::RankOf(c), ranks = Exchange::RanksOf(c);
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  const double start = Now();

  // ---- the output names, checked on rank 0 before any work ----
  std::string error;
  const std::string pvtu = this->FileName;
  const std::string directory = vtksys::SystemTools::GetFilenamePath(pvtu);
  const std::string stem = vtksys::SystemTools::GetFilenameWithoutLastExtension(pvtu);
  const std::string prefix = directory.empty() ? std::string() : directory + "/";
  // Pieces are written to a scratch directory and moved beside the .pvtu only
  // once all are on disk: a failed run leaves the user's previous output whole.
  const std::string pieceDir = prefix + stem;
  const std::string scratchDir = pieceDir + ".partial";
  const std::string singleFile = prefix + stem + ".vtu"; // with SingleFile
  auto isOurPiece = [&](const std::string& name)
  {
    return name.rfind(stem + "_", 0) == 0 &&
      vtksys::SystemTools::GetFilenameLastExtension(name) == ".vtu";
  };
  auto removeOurPieces = [&](const std::string& dir, const std::vector<std::string>& keep)
  {
    vtksys::Directory listing;
    if (listing.Load(dir))
      for (unsigned long i = 0; i < listing.GetNumberOfFiles(); ++i)
      {
        const std::string name = listing.GetFile(i);
        if (isOurPiece(name) && std::find(keep.begin(), keep.end(), name) == keep.end())
          vtksys::SystemTools::RemoveFile(dir + "/" + name);
      }
  };
  if (pvtu.empty() || vtksys::SystemTools::GetFilenameLastExtension(pvtu) != ".pvtu")
    error = "FileName must name a .pvtu file (got '" + pvtu + "')";
  else if (rank == 0)
  {
    const bool exists = vtksys::SystemTools::FileExists(pvtu);
    const bool dirExists = vtksys::SystemTools::FileExists(pieceDir);
    if ((exists || dirExists) && !this->Overwrite)
      error = (exists ? pvtu : pieceDir) + " exists: turn Overwrite on to replace it";
    else if (this->SingleFile && vtksys::SystemTools::FileExists(singleFile) && !this->Overwrite)
      error = singleFile + " exists: turn Overwrite on to replace it";
  }
  if (AnyRank(!error.empty(), c))
  {
    vtkErrorMacro(<< (error.empty() ? "another rank failed: see its message" : error));
    return 0;
  }

  // ---- input checks on the input as given (ids are the user's) ----
  // Under MPI the ids are of this rank's piece (global ids are named too
  // where the input has them): say which rank.
  const std::string badInput =
    ranks > 1 ? "bad input on rank " + std::to_string(rank) + ": " : std::string("bad input: ");
  vtkDataArray* metric = this->GetInputArrayToProcess(0, inputVector);
  vtkSmartPointer<vtkUnstructuredGrid> source = input;
  double estimatedTets = 0.0; // the output's, from the metric density (EstimatedTets)
  {
    TetMesh check;
    vtkParaAdaptMeshConverter::Options convert;
    convert.deriveBoundaryTriangles = false;
    convert.requirePositiveTets = true;
    if (!metric && input->GetNumberOfCells() > 0)
      error = "no metric point array: set the input array to a 1-, 6- or "
              "9-component point array";
    else if (input->GetNumberOfCells() > 0 &&
      !vtkParaAdaptMeshConverter::ToTetMesh(input, metric, convert, check, error))
      error = badInput + error;
    else if (input->GetNumberOfCells() > 0)
    {
      const std::string invalid = paraadapt::ValidateRemeshInput(check);
      if (!invalid.empty())
        error = badInput + invalid;
      else
        estimatedTets = paraadapt::EstimatedTets(check);
    }
  }
  if (AnyRank(!error.empty(), c))
  {
    vtkErrorMacro(<< (error.empty() ? "another rank has bad input: see its message" : error));
    return 0;
  }
  // No tets on any rank (an upstream filter that failed hands on an empty
  // mesh): nothing to adapt, and an empty output must not replace the user's.
  long long tets = 0;
  for (vtkIdType i = 0; i < input->GetNumberOfCells(); ++i)
    tets += input->GetCellType(i) == VTK_TETRA;
  if (c)
  {
    long long all = tets;
    c->AllReduce(&tets, &all, 1, vtkCommunicator::SUM_OP);
    tets = all;
    double estimate = estimatedTets;
    c->AllReduce(&estimatedTets, &estimate, 1, vtkCommunicator::SUM_OP);
    estimatedTets = estimate;
  }
  if (tets == 0)
  {
    vtkErrorMacro("the input has no tets (did a filter before this one fail?): nothing was "
                  "written, and a previous output is as it was");
    return 0;
  }
  // ---- the scratch directory, once the input is known to be good ----
  if (rank == 0)
  {
    if (!vtksys::SystemTools::MakeDirectory(scratchDir))
      error = "cannot create the piece directory " + scratchDir;
    else
    {
      removeOurPieces(scratchDir, {}); // left by a run that died
      const std::string probe = scratchDir + "/.paraadapt-write-test";
      std::ofstream test(probe);
      test << "ok\n";
      test.close();
      if (!test)
        error = "cannot write in " + scratchDir;
      vtksys::SystemTools::RemoveFile(probe);
      if (!error.empty())
        RemoveEmptyDirectory(scratchDir);
    }
  }
  if (AnyRank(!error.empty(), c))
  {
    vtkErrorMacro(<< (error.empty() ? "another rank failed: see its message" : error));
    return 0;
  }
  if (c)
    source = Exchange::WithGlobalIds(input, false, c);
  // Pieces appended on this rank are one mesh: their seams are not surfaces.
  source = vtkParaAdaptSeams::MergeRepeatedPoints(source, error);
  if (AnyRank(!error.empty(), c))
  {
    vtkErrorMacro(<< (error.empty() ? "another rank failed: see its message" : badInput + error));
    if (rank == 0)
      RemoveEmptyDirectory(scratchDir);
    return 0;
  }

  // ---- level 1: work, Hilbert partition into ranks x threads parts (or a
  // multiple, for MaximumTetsPerPart), redistributed ----
  const int threads = this->ThreadsPerRank;
  // One level only: it is the last, remeshed as one part (gathered on rank 0).
  // Never more parts than tets (a coarse input on many cores).
  // Decided on rank 0 and broadcast: the estimate is a floating-point sum,
  // and every rank must cut the same number of parts.
  int firstParts = this->MaximumNumberOfLevels == 1
    ? 1
    : paraadapt::FirstLevelParts(estimatedTets, ranks * threads, this->MaximumTetsPerPart, tets);
  if (c)
    c->Broadcast(&firstParts, 1, 0);
  if (rank == 0 && this->MaximumTetsPerPart > 0.0 &&
    firstParts * this->MaximumTetsPerPart < estimatedTets)
    vtkWarningMacro("MaximumTetsPerPart " << this->MaximumTetsPerPart << " is not met: "
      << estimatedTets << " tets are expected in " << firstParts << " parts at level 1"
      << (this->MaximumNumberOfLevels == 1 ? " (one level: one part)" : " (the input has too few tets or the parts are at their limit)"));
  // The metric's name, the same on every rank: an empty piece has no arrays.
  std::string metricName = metric && metric->GetName()
    ? metric->GetName()
    : vtkParaAdaptMeshConverter::SelectedArrayName(this, 0);
  if (metricName.empty())
    metricName = vtkParaAdaptMeshConverter::MetricArrayName();
  const int usableCores = UsableCores();
  if (threads > 1 && usableCores > 0 && usableCores < threads)
  {
    // Open MPI binds each rank to one core by default: the threads would take
    // turns on it (a 1-rank, 2-thread run took twice the serial time here).
    vtkWarningMacro("ThreadsPerRank is "
      << threads << " but this process may run on " << usableCores
      << " core(s) (its CPU affinity): the threads will share them. "
      << "Under Open MPI start with mpiexec --bind-to none.");
  }
  paraadapt::LevelAdaptOptions options;
  options.parts = firstParts;
  options.threads = threads;
  options.minTetsPerPart = this->MinimumTetsPerPart;
  options.maxLevels = this->MaximumNumberOfLevels;
  options.cavityCorrection = this->CavityCorrection;
  options.interfaceLayers = this->InterfaceLayers;
  options.remesh.hmin = this->Hmin;
  options.remesh.hmax = this->Hmax;
  options.remesh.gradation = this->Gradation;
  options.remesh.ridgeAngle = this->RidgeAngle;
  options.remesh.passes = this->NumberOfPasses;

  vtkSmartPointer<vtkUnstructuredGrid> local = source;
  if (firstParts > 1 || ranks > 1)
  {
    vtkNew<vtkMetricWorkFilter> work;
    work->SetInputData(source);
    work->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, metricName.c_str());
    vtkNew<vtkMeshPartitionFilter> partition;
    partition->SetInputConnection(work->GetOutputPort());
    partition->SetController(this->Controller);
    partition->SetMethodToHilbert();
    partition->SetNumberOfParts(firstParts);
    partition->SetRedistribute(true);
    partition->Update();
    local = vtkUnstructuredGrid::SafeDownCast(partition->GetOutputDataObject(0));
    // A partition that failed (its own message says why) hands on no cells:
    // the job must stop, not finish an empty mesh over the previous output.
    long long cells[2] = { source->GetNumberOfCells(), local ? local->GetNumberOfCells() : 0 };
    long long total[2] = { cells[0], cells[1] };
    if (c)
      c->AllReduce(cells, total, 2, vtkCommunicator::SUM_OP);
    if (total[1] != total[0])
      error = "the level-1 partition failed (see its message above)";
  }
  TetMesh mesh;
  std::vector<int> partOfTet;
  if (local && local->GetNumberOfCells() > 0)
  {
    vtkParaAdaptMeshConverter::Options convert;
    convert.deriveBoundaryTriangles = false;
    std::vector<long long> cellOfTet;
    vtkDataArray* localMetric = local->GetPointData()->GetArray(metricName.c_str());
    if (!vtkParaAdaptMeshConverter::ToTetMesh(local, localMetric, convert, mesh, error, &cellOfTet))
      error = "after partitioning: " + error;
    vtkParaAdaptMeshConverter::GlobalIdsOfTets(local, cellOfTet, mesh);
    vtkDataArray* part = local->GetCellData()->GetArray("partition");
    partOfTet.assign(mesh.TetCapacity(), 0);
    for (std::size_t t = 0; part && t < cellOfTet.size(); ++t)
      partOfTet[t] = static_cast<int>(part->GetComponent(cellOfTet[t], 0));
  }
  mesh.BuildAdjacency();
  if (mesh.pointGlobalIds.size() != static_cast<std::size_t>(mesh.NumberOfPoints()))
  {
    mesh.pointGlobalIds.resize(mesh.NumberOfPoints());
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
      mesh.pointGlobalIds[p] = p;
  }
  MarkRankCuts(mesh, c);
  local = nullptr;
  if (AnyRank(!error.empty(), c))
  {
    vtkErrorMacro(<< (error.empty() ? "another rank failed: see its message" : error));
    if (rank == 0)
      RemoveEmptyDirectory(scratchDir);
    return 0;
  }
  long long topId = -1;
  for (const GlobalId g : mesh.pointGlobalIds)
    topId = std::max<long long>(topId, g);
  if (c)
  {
    long long globalTop = topId;
    c->AllReduce(&topId, &globalTop, 1, vtkCommunicator::MAX_OP);
    topId = globalTop;
  }
  options.firstNewId = topId + 1;

  // ---- the levels ----
  std::vector<std::string> written; // this rank's pieces, relative to the .pvtu
  std::string writeError;
  std::mutex writeMutex;
  const paraadapt::FinishedPieceSink writePiece = [&](TetMesh& finished, int level, int part)
  {
    const std::string name =
      stem + "_" + std::to_string(level) + "_" + std::to_string(part) + ".vtu";
    std::lock_guard<std::mutex> lock(writeMutex); // VTK's writers, one at a time
    std::string failure;
    if (!WritePiece(finished, scratchDir + "/" + name, failure))
    {
      if (writeError.empty())
        writeError = failure;
      return false;
    }
    written.push_back(name);
    return true;
  };

  std::vector<paraadapt::LevelStats> levels;
  double nextEstimate = 0.0; // the next level's estimated tets (rank 0)
  long long totalFinished = 0;
  int parts = firstParts;
  bool failed = false;
  std::vector<TetMesh> myParts;
  std::vector<int> myIds;
  if (mesh.NumberOfTets() > 0)
  {
    if (firstParts == 1)
    {
      myParts.push_back(std::move(mesh));
      myIds.push_back(0);
    }
    else
    {
      // This rank's parts, renumbered 0..n-1 for the extraction.
      std::vector<int> localPart(partOfTet.size());
      std::map<int, int> localIndex;
      for (const int p : partOfTet)
        localIndex.emplace(p, 0);
      for (auto& entry : localIndex)
      {
        entry.second = static_cast<int>(myIds.size());
        myIds.push_back(entry.first);
      }
      for (std::size_t t = 0; t < partOfTet.size(); ++t)
        localPart[t] = localIndex[partOfTet[t]];
      myParts = paraadapt::ExtractParts(mesh, localPart, static_cast<int>(myIds.size()));
    }
  }
  mesh = TetMesh();
  double levelStart = start;
  for (int level = 1;; ++level)
  {
    paraadapt::LevelStats stats;
    stats.level = level;
    stats.parts = parts;
    stats.estimatedTets = level == 1 ? estimatedTets : nextEstimate;
    long long domain = 0;
    for (const TetMesh& m : myParts)
      domain += m.NumberOfTets();
    paraadapt::LevelRun work = paraadapt::RunLevel(myParts, myIds, options, level, writePiece);
    myIds.clear();
    failed = AnyRank(!work.ok, c);
    if (failed)
    {
      if (!work.ok)
        vtkErrorMacro(<< (writeError.empty() ? work.error : writeError));
      else
        vtkErrorMacro("another rank failed at level " << level << ": see its message");
      break;
    }
    // Per-level figures, summed over the ranks.
    double figures[2] = { static_cast<double>(domain), static_cast<double>(work.finishedTets) };
    double slowest = 0.0;
    for (const double t : work.partSeconds)
      slowest = std::max(slowest, t);
    if (c)
    {
      double sums[2];
      c->AllReduce(figures, sums, 2, vtkCommunicator::SUM_OP);
      std::copy(sums, sums + 2, figures);
      double most = slowest;
      c->AllReduce(&slowest, &most, 1, vtkCommunicator::MAX_OP);
      slowest = most;
    }
    stats.domainTets = static_cast<std::int64_t>(figures[0]);
    stats.finishedTets = static_cast<std::int64_t>(figures[1]);
    stats.slowestPartSeconds = slowest;
    stats.cores = std::min(parts, ranks * threads);
    totalFinished += stats.finishedTets;
    stats.totalFinished = totalFinished;

    // The interfaces meet on rank 0.
    TetMesh next = std::move(work.interface);
    work.interface = TetMesh();
    // An interface that does not unpack fails the job at its end (`error`).
    const bool clean = error.empty();
    Exchange::MergeOnRankZero(next, c, error);
    if (clean && !error.empty())
      vtkErrorMacro(<< "interface: " << error);
    int nextParts = 0;
    if (rank == 0)
    {
      stats.interfaceTets = next.NumberOfTets();
      nextEstimate = next.NumberOfTets() > 0 ? paraadapt::EstimatedTets(next) : 0.0;
      // Back to one part per core once the interface allows it under the bound
      // (the level-1 multiple would cut a small interface into many parts).
      const int cap = std::min(parts,
        paraadapt::FirstLevelParts(
          nextEstimate, ranks * threads, this->MaximumTetsPerPart, next.NumberOfTets()));
      nextParts = paraadapt::NextLevelParts(next.NumberOfTets(), nextEstimate,
        stats.finishedTets + stats.interfaceTets, level, cap, options);
      stats.seconds = Now() - levelStart;
      levels.push_back(stats);
      if (this->Verbosity > 0)
      {
        std::printf("level %d: %d parts on %d cores, %lld tets in, %lld "
                    "finished (%lld in all), "
                    "%lld in the interface, %.2f s\n",
          level, stats.parts, stats.cores, static_cast<long long>(stats.domainTets),
          static_cast<long long>(stats.finishedTets), static_cast<long long>(stats.totalFinished),
          static_cast<long long>(stats.interfaceTets), stats.seconds);
        std::fflush(stdout);
      }
    }
    if (c)
      c->Broadcast(&nextParts, 1, 0);
    this->UpdateProgress(std::min(0.95, level / static_cast<double>(options.maxLevels)));
    if (nextParts == 0)
      break;
    levelStart = Now();
    parts = nextParts;

    // Rank 0 partitions the interface and deals the parts out: part p to rank p
    // R / parts.
    if (rank == 0)
    {
      std::vector<TetMesh> pieces;
      if (!paraadapt::CutLevel(next, level + 1, parts, options.workMode, options.interfaceMethod,
            pieces, nullptr, error))
      {
        // Cannot happen with a valid interface; one part is always possible.
        vtkWarningMacro(<< error << "; one part instead");
        parts = 1;
        pieces.push_back(std::move(next));
      }
      next = TetMesh();
      std::vector<int> counts(ranks, 0);
      for (int p = 0; p < parts; ++p)
        ++counts[static_cast<long long>(p) * ranks / parts];
      for (int r = 1; r < ranks; ++r)
        c->Send(&counts[r], 1, r, CountTag);
      for (int p = 0; p < parts; ++p)
      {
        const int to = static_cast<int>(static_cast<long long>(p) * ranks / parts);
        if (to == 0)
        {
          myParts.push_back(std::move(pieces[p]));
          myIds.push_back(p);
        }
        else
        {
          c->Send(&p, 1, to, CountTag);
          Exchange::SendBlob(c, paraadapt::PackMesh(pieces[p]), to);
        }
        pieces[p] = TetMesh();
      }
    }
    else
    {
      int count = 0;
      c->Receive(&count, 1, 0, CountTag);
      for (int k = 0; k < count; ++k)
      {
        int id = 0;
        c->Receive(&id, 1, 0, CountTag);
        const std::vector<char> blob = Exchange::ReceiveBlob(c, 0);
        TetMesh m;
        if (!paraadapt::UnpackMesh(blob.data(), blob.size(), m, error))
          vtkErrorMacro(<< "part " << id << " from rank 0: " << error);
        myParts.push_back(std::move(m));
        myIds.push_back(id);
      }
    }
    if (c)
      c->Broadcast(&parts, 1, 0);
  }

  // ---- the .pvtu, last, naming every piece of every rank ----
  std::vector<std::string> all = written;
  if (!failed && c)
  {
    std::string mine;
    for (const std::string& name : written)
      mine += name + "\n";
    std::vector<char> blob(mine.begin(), mine.end());
    if (rank == 0)
    {
      for (int r = 1; r < ranks; ++r)
      {
        const std::vector<char> theirs = Exchange::ReceiveBlob(c, r);
        std::istringstream lines(std::string(theirs.begin(), theirs.end()));
        for (std::string line; std::getline(lines, line);)
          if (!line.empty())
            all.push_back(line);
      }
    }
    else
      Exchange::SendBlob(c, blob, 0);
  }
  // A rank that failed late (a part it could not unpack) stops the run here,
  // before anything of the user's is touched.
  const bool lateError = AnyRank(!error.empty(), c);
  failed = failed || lateError;
  const std::string singleTemporary = scratchDir + "/" + stem + ".vtu.part";
  const std::string pvtuTemporary = scratchDir + "/" + stem + ".pvtu.part";
  if (!failed && rank == 0)
  {
    std::sort(all.begin(), all.end());
    for (const std::string& name : all)
      if (!vtksys::SystemTools::FileExists(scratchDir + "/" + name))
      {
        error = "piece " + scratchDir + "/" + name + " is missing";
        break;
      }
    // Every file that can fail to be written is written first, beside the
    // pieces: the single file from them, and the .pvtu. Until both are on
    // disk the previous output is as it was.
    if (error.empty() && this->SingleFile)
    {
      std::vector<std::string> scratchPaths;
      for (const std::string& name : all)
        scratchPaths.push_back(scratchDir + "/" + name);
      WriteGathered(scratchPaths, singleTemporary, error);
    }
    if (error.empty())
    {
      std::vector<std::string> sources;
      for (const std::string& name : all)
        sources.push_back(stem + "/" + name);
      WriteSummary(pvtuTemporary, sources, error);
    }
    // Then only renames, in one directory tree: the pieces over the previous
    // output's, the single file, and the .pvtu last.
    if (error.empty() && !vtksys::SystemTools::MakeDirectory(pieceDir))
      error = "cannot create " + pieceDir;
    for (std::size_t i = 0; error.empty() && i < all.size(); ++i)
      if (std::rename((scratchDir + "/" + all[i]).c_str(), (pieceDir + "/" + all[i]).c_str()) != 0)
        error = "cannot move " + all[i] + " to " + pieceDir;
    if (error.empty() && this->SingleFile)
      RenameOver(singleTemporary, singleFile, error);
    if (error.empty() && RenameOver(pvtuTemporary, pvtu, error))
    {
      removeOurPieces(pieceDir, all);
      RemoveEmptyDirectory(scratchDir);
    }
    if (!error.empty())
    {
      vtksys::SystemTools::RemoveFile(singleTemporary); // files only, never a directory
      vtksys::SystemTools::RemoveFile(pvtuTemporary);
    }
  }
  failed = failed || AnyRank(!error.empty(), c);
  if (failed)
  {
    vtkErrorMacro(<< (error.empty() ? std::string("another rank failed: see its message") : error));
    if (rank == 0)
    {
      // This run's pieces, never the user's files.
      removeOurPieces(scratchDir, {});
      RemoveEmptyDirectory(scratchDir);
    }
    return 0;
  }

  // ---- outputs ----
  if (this->OutputMesh && !written.empty())
  {
    vtkNew<vtkAppendFilter> append;
    append->MergePointsOn();
    for (const std::string& name : written)
    {
      vtkNew<vtkXMLUnstructuredGridReader> reader;
      reader->SetFileName((pieceDir + "/" + name).c_str());
      reader->Update();
      vtkNew<vtkUnstructuredGrid> piece;
      piece->ShallowCopy(reader->GetOutput());
      append->AddInputData(piece);
    }
    append->Update();
    output->ShallowCopy(append->GetOutput());
  }
  if (rank == 0)
  {
    const char* names[] = { "level", "percent_done", "parts", "cores", "domain_tets",
      "interface_tets", "finished_tets", "inserted_tets", "seconds", "elements_per_second",
      "elements_per_second_per_core", "slowest_part_seconds", "estimated_tets" };
    std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
    for (const char* name : names)
    {
      columns.push_back(vtkSmartPointer<vtkDoubleArray>::New());
      columns.back()->SetName(name);
      table->AddColumn(columns.back());
    }
    for (const paraadapt::LevelStats& s : levels)
    {
      const double rate = s.finishedTets / std::max(s.seconds, 1e-9);
      const double row[] = { double(s.level),
        100.0 * s.totalFinished / std::max<long long>(totalFinished, 1), double(s.parts),
        double(s.cores), double(s.domainTets), double(s.interfaceTets), double(s.finishedTets),
        double(s.totalFinished), s.seconds, rate, rate / std::max(s.cores, 1),
        s.slowestPartSeconds, s.estimatedTets };
      for (std::size_t k = 0; k < columns.size(); ++k)
        columns[k]->InsertNextValue(row[k]);
    }
  }
  vtkNew<vtkStringArray> summary;
  summary->SetName("parallel adapt report");
  std::ostringstream text;
  text << totalFinished << " tets in " << levels.size() << " levels, " << Now() - start << " s, "
       << ranks << " ranks x " << threads << " threads; written to " << pvtu;
  summary->InsertNextValue(text.str());
  output->GetFieldData()->AddArray(summary);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkParallelAdaptFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n"
     << indent << "Overwrite: " << this->Overwrite << "\n"
     << indent << "ThreadsPerRank: " << this->ThreadsPerRank << "\n"
     << indent << "MinimumTetsPerPart: " << this->MinimumTetsPerPart << "\n"
     << indent << "MaximumTetsPerPart: " << this->MaximumTetsPerPart << "\n"
     << indent << "MaximumNumberOfLevels: " << this->MaximumNumberOfLevels << "\n"
     << indent << "CavityCorrection: " << this->CavityCorrection << "\n"
     << indent << "InterfaceLayers: " << this->InterfaceLayers << "\n"
     << indent << "OutputMesh: " << this->OutputMesh << "\n"
     << indent << "SingleFile: " << this->SingleFile << "\n"
     << indent << "Verbosity: " << this->Verbosity << "\n";
}

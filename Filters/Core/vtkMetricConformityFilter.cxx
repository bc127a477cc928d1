#include "vtkMetricConformityFilter.h"

#include "ConformityReport.h"
#include "Metric.h"
#include "TetMesh.h"
#include "vtkParaAdaptExchange.h"
#include "vtkParaAdaptMeshConverter.h"
#include "vtkParaAdaptSeams.h"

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
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>

#include <cmath>
#include <iostream>
#include <limits>

using paraadapt::ConformityCandidates;
using paraadapt::ConformityReport;
using paraadapt::GlobalId;
using paraadapt::Index;

vtkStandardNewMacro(vtkMetricConformityFilter);
vtkCxxSetObjectMacro(vtkMetricConformityFilter, Controller, vtkMultiProcessController);

namespace
{
using Exchange = vtkParaAdaptExchange;

// Candidate records, flattened: points as 1 value, edges as 3 (a, b, length
// bits), faces as 6 (v0, v1, v2, tets, positive, surface).
constexpr size_t EdgeWidth = 3;
constexpr size_t FaceWidth = 6;

/// Sends each candidate to the rank that owns its key and counts what this rank owns.
ConformityReport CountSharedCandidates(
  const ConformityCandidates& local, vtkMultiProcessController* controller)
{
  const int ranks = controller->GetNumberOfProcesses();
  std::vector<std::vector<long long>> points(ranks), edges(ranks), faces(ranks);
  for (GlobalId p : local.points)
  {
    points[Exchange::OwnerOf(p, ranks)].push_back(p);
  }
  for (const auto& e : local.edges)
  {
    auto& out = edges[Exchange::OwnerOf(Exchange::Combine(e.a, e.b), ranks)];
    out.insert(out.end(), { e.a, e.b, Exchange::FromDouble(e.length) });
  }
  for (const auto& f : local.faces)
  {
    auto& out = faces[Exchange::OwnerOf(
      Exchange::Combine(Exchange::Combine(f.v[0], f.v[1]), f.v[2]), ranks)];
    out.insert(out.end(), { f.v[0], f.v[1], f.v[2], f.tets, f.positive, f.surface });
  }
  ConformityCandidates mine;
  for (long long p : Exchange::AllToAll(points, controller))
  {
    mine.points.push_back(p);
  }
  const std::vector<long long> e = Exchange::AllToAll(edges, controller);
  for (size_t i = 0; i + EdgeWidth <= e.size(); i += EdgeWidth)
  {
    mine.edges.push_back({ e[i], e[i + 1], Exchange::ToDouble(e[i + 2]) });
  }
  const std::vector<long long> f = Exchange::AllToAll(faces, controller);
  for (size_t i = 0; i + FaceWidth <= f.size(); i += FaceWidth)
  {
    mine.faces.push_back({ { f[i], f[i + 1], f[i + 2] }, static_cast<int>(f[i + 3]),
      static_cast<int>(f[i + 4]), static_cast<int>(f[i + 5]) });
  }
  return paraadapt::FinishCandidates(mine);
}

void AllReduceReport(ConformityReport& r, vtkMultiProcessController* controller)
{
  std::vector<long long> counts = { r.vertices, r.edges, r.triangles, r.tets, r.qualityAbove030,
    r.lengthShort, r.lengthUnit, r.lengthLong, r.nonPositiveTets, r.overSharedFaces,
    r.uncoveredFaces, r.overlappingFaces, r.orphanTriangles };
  counts.insert(counts.end(), r.qualityHistogram.begin(), r.qualityHistogram.end());
  counts.insert(counts.end(), r.lengthHistogram.begin(), r.lengthHistogram.end());
  std::vector<long long> sums(counts.size());
  controller->AllReduce(counts.data(), sums.data(), counts.size(), vtkCommunicator::SUM_OP);
  double mins[2] = { r.qualityMin, r.lengthMin }, maxs[2] = { r.qualityMax, r.lengthMax };
  double gmins[2], gmaxs[2];
  controller->AllReduce(mins, gmins, 2, vtkCommunicator::MIN_OP);
  controller->AllReduce(maxs, gmaxs, 2, vtkCommunicator::MAX_OP);
  size_t i = 0;
  for (auto* field : { &r.vertices, &r.edges, &r.triangles, &r.tets, &r.qualityAbove030,
         &r.lengthShort, &r.lengthUnit, &r.lengthLong, &r.nonPositiveTets, &r.overSharedFaces,
         &r.uncoveredFaces, &r.overlappingFaces, &r.orphanTriangles })
  {
    *field = sums[i++];
  }
  for (auto& h : r.qualityHistogram)
  {
    h = sums[i++];
  }
  for (auto& h : r.lengthHistogram)
  {
    h = sums[i++];
  }
  r.qualityMin = gmins[0];
  r.lengthMin = gmins[1];
  r.qualityMax = gmaxs[0];
  r.lengthMax = gmaxs[1];
}

void AddCellFigures(vtkUnstructuredGrid* output, const paraadapt::TetMesh& mesh,
  const std::vector<long long>& cellOfTet)
{
  const vtkIdType nc = output->GetNumberOfCells();
  // Per tet: the mean ratio, the volume, and its shortest and longest edge in
  // the metric (the report's length formula), so that a view coloured by
  // them shows where the edges leave [0.71, 1.41]. NaN on triangles.
  vtkNew<vtkDoubleArray> quality, volume, shortest, longest;
  quality->SetName("quality");
  volume->SetName("volume");
  shortest->SetName("shortest_edge");
  longest->SetName("longest_edge");
  for (vtkDoubleArray* a : { quality.Get(), volume.Get(), shortest.Get(), longest.Get() })
  {
    a->SetNumberOfTuples(nc);
    a->Fill(std::numeric_limits<double>::quiet_NaN());
  }
  static const int edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  vtkSMPTools::For(0, static_cast<vtkIdType>(cellOfTet.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      const Index* v = mesh.Tet(static_cast<Index>(t));
      const double* p[4];
      paraadapt::SymTensor m[4];
      const paraadapt::SymTensor* mp[4];
      for (int i = 0; i < 4; ++i)
      {
        p[i] = mesh.PointPtr(v[i]);
        m[i] = mesh.Metric(v[i]);
        mp[i] = &m[i];
      }
      double low = std::numeric_limits<double>::infinity(), high = 0.0;
      for (const auto& edge : edges)
      {
        const double l =
          paraadapt::EdgeLength(p[edge[0]], p[edge[1]], m[edge[0]], m[edge[1]]);
        low = std::min(low, l);
        high = std::max(high, l);
      }
      const vtkIdType cell = cellOfTet[t];
      quality->SetValue(cell, paraadapt::MeanRatioQuality(p, mp));
      volume->SetValue(cell, paraadapt::TetVolume(p[0], p[1], p[2], p[3]));
      shortest->SetValue(cell, low);
      longest->SetValue(cell, high);
    }
  });
  for (vtkDoubleArray* a : { quality.Get(), volume.Get(), shortest.Get(), longest.Get() })
  {
    output->GetCellData()->AddArray(a);
  }
}

void FillTable(vtkTable* table, const ConformityReport& r)
{
  vtkNew<vtkDoubleArray> qlow, llow;
  vtkNew<vtkTypeInt64Array> qcount, lcount;
  qlow->SetName("quality_bucket_low");
  qcount->SetName("quality_count");
  llow->SetName("length_bucket_low");
  lcount->SetName("length_count");
  for (int i = 0; i < ConformityReport::NumberOfBuckets; ++i)
  {
    qlow->InsertNextValue(0.1 * i);
    qcount->InsertNextValue(r.qualityHistogram[i]);
    llow->InsertNextValue(0.3 * i);
    lcount->InsertNextValue(r.lengthHistogram[i]);
  }
  table->AddColumn(qlow);
  table->AddColumn(qcount);
  table->AddColumn(llow);
  table->AddColumn(lcount);
  const std::pair<const char*, long long> counts[] = { { "vertices", r.vertices },
    { "edges", r.edges }, { "triangles", r.triangles }, { "tets", r.tets },
    { "edges_short", r.lengthShort }, { "edges_unit", r.lengthUnit },
    { "edges_long", r.lengthLong }, { "tets_quality_above_0.30", r.qualityAbove030 },
    { "non_positive_tets", r.nonPositiveTets }, { "over_shared_faces", r.overSharedFaces },
    { "uncovered_faces", r.uncoveredFaces }, { "overlapping_faces", r.overlappingFaces },
    { "orphan_triangles", r.orphanTriangles } };
  for (const auto& c : counts)
  {
    vtkNew<vtkTypeInt64Array> a;
    a->SetName(c.first);
    a->InsertNextValue(c.second);
    table->GetFieldData()->AddArray(a);
  }
  const std::pair<const char*, double> ranges[] = { { "quality_min", r.qualityMin },
    { "quality_max", r.qualityMax }, { "length_min", r.lengthMin },
    { "length_max", r.lengthMax } };
  for (const auto& c : ranges)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(c.first);
    a->InsertNextValue(c.second);
    table->GetFieldData()->AddArray(a);
  }
}
} // namespace

vtkMetricConformityFilter::vtkMetricConformityFilter()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkParaAdaptMeshConverter::MetricArrayName());
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkMetricConformityFilter::~vtkMetricConformityFilter()
{
  this->SetController(nullptr);
}

int vtkMetricConformityFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkMetricConformityFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkMultiProcessController* controller = this->Controller;
  const bool parallel = controller && controller->GetNumberOfProcesses() > 1;
  this->ReportText.clear();
  this->MeshIsValid = false;

  // Pieces are matched by point global ids: make them if some rank lacks them.
  vtkSmartPointer<vtkUnstructuredGrid> source = Exchange::WithGlobalIds(input, false, controller);
  // Pieces appended on this rank are one mesh: their seams are not boundaries.
  std::string error;
  source = vtkParaAdaptSeams::MergeRepeatedPoints(source, error);

  vtkDataArray* metric = this->GetInputArrayToProcess(0, source);
  paraadapt::TetMesh mesh;
  std::vector<long long> cellOfTet;
  vtkParaAdaptMeshConverter::Options options;
  // Triangles are derived only when the whole mesh has none: otherwise a
  // missing surface triangle is a defect to report, not to hide.
  options.deriveBoundaryTriangles = false;
  if (error.empty() && !metric && source->GetNumberOfPoints() > 0)
  {
    error = "no metric point array: set the input array to a 1-, 6- or 9-component point array";
  }
  if (error.empty())
  {
    vtkParaAdaptMeshConverter::ToTetMesh(source, metric, options, mesh, error, &cellOfTet);
  }
  if (Exchange::AnyRank(!error.empty(), controller))
  {
    vtkErrorMacro(<< (error.empty() ? std::string("another rank failed") : error));
    output->Initialize();
    return 0;
  }
  if (!Exchange::AnyRank(mesh.NumberOfTriangles() > 0, controller) && mesh.NumberOfTets() > 0)
  {
    mesh.BuildAdjacency();
    mesh.AddMissingBoundaryTriangles(0);
  }

  ConformityReport report;
  if (!parallel)
  {
    report = paraadapt::EvaluateConformity(mesh, nullptr, nullptr);
  }
  else
  {
    std::vector<char> shared = paraadapt::PieceBoundaryPoints(mesh);
    for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    {
      for (int k = 0; k < 3; ++k)
      {
        shared[mesh.Triangle(s)[k]] = 1;
      }
    }
    ConformityCandidates candidates;
    report = paraadapt::EvaluateConformity(mesh, &shared, &candidates);
    report.Merge(CountSharedCandidates(candidates, controller));
    AllReduceReport(report, controller);
  }
  this->UpdateProgress(0.9);

  this->ReportText = report.Format();
  this->MeshIsValid = report.IsValid();
  if (report.firstNonPositiveTet >= 0)
  {
    vtkWarningMacro("mesh has " << report.nonPositiveTets
                                << " tets of non-positive volume; the first on this rank is cell "
                                << cellOfTet[report.firstNonPositiveTet]);
  }
  if (this->PrintReport && (!controller || controller->GetLocalProcessId() == 0))
  {
    std::cout << this->ReportText << std::flush;
  }

  output->ShallowCopy(source);
  AddCellFigures(output, mesh, cellOfTet);
  FillTable(table, report);
  // The text too, so that a client without the filter object (pvserver) can fetch it.
  vtkNew<vtkStringArray> text;
  text->SetName("report");
  text->InsertNextValue(this->ReportText);
  table->GetFieldData()->AddArray(text);
  return 1;
}

void vtkMetricConformityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PrintReport: " << this->PrintReport << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "MeshIsValid: " << this->MeshIsValid << "\n";
}

// Every bad input gets a clear error naming the problem and the first
// offending id, and no output rather than a wrong one.
#include "FilterTestUtilities.h"

#include "vtkAnalyticMetricFilter.h"
#include "vtkMeditReader.h"
#include "vtkMeditWriter.h"
#include "vtkMetricConformityFilter.h"
#include "vtkMetricWorkFilter.h"
#include "vtkSolutionMetricFilter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

using paraadapt_test::MakeCube;
using paraadapt_test::MakeSeamed;
using paraadapt_test::NumberPoints;
using paraadapt_test::MessageCapture;

namespace
{
/// Runs MetricConformity on `grid` and returns its error text ("" on success).
std::string ConformityErrors(vtkUnstructuredGrid* grid, vtkIdType* outputCells = nullptr)
{
  vtkNew<vtkMetricConformityFilter> filter;
  filter->SetController(nullptr);
  filter->PrintReportOff();
  filter->SetInputData(grid);
  MessageCapture capture(filter);
  filter->Update();
  if (outputCells)
  {
    *outputCells = filter->GetOutput()->GetNumberOfCells();
  }
  return capture.Errors();
}

void SetMetricAt(vtkUnstructuredGrid* grid, vtkIdType point, const double m[6])
{
  vtkDataArray* metric = grid->GetPointData()->GetArray("metric");
  metric->SetTuple(point, m);
}

std::string ReadFileText(const std::string& name)
{
  std::ifstream in(name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
} // namespace

TEST(BadInput, NonTetrahedralCellIsNamed)
{
  auto grid = MakeCube(2);
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < 8; ++i)
  {
    ids->InsertNextId(i);
  }
  const vtkIdType hex = grid->InsertNextCell(VTK_HEXAHEDRON, ids);
  vtkIdType cells = -1;
  const std::string errors = ConformityErrors(grid, &cells);
  EXPECT_NE(errors.find("cell " + std::to_string(hex) + " is a hexahedron"), std::string::npos)
    << errors;
  EXPECT_EQ(cells, 0);
}

// A tet naming a point the grid does not have (a corrupt file): the cell and
// the point are named, and nothing is output. Both cell storages are read.
TEST(BadInput, CellWithAMissingPointIsNamed)
{
  for (const bool storage64 : { true, false })
  {
    auto grid = MakeCube(2);
    if (!storage64)
    {
      vtkNew<vtkCellArray> narrow;
      narrow->DeepCopy(grid->GetCells());
      narrow->ConvertTo32BitStorage();
      vtkSmartPointer<vtkUnsignedCharArray> types = grid->GetCellTypesArray();
      grid->SetCells(types, narrow);
    }
    const vtkIdType points = grid->GetNumberOfPoints();
    const vtkIdType bad[4] = { 0, 1, points + 7, 2 };
    const vtkIdType cell = grid->InsertNextCell(VTK_TETRA, 4, bad);
    ASSERT_EQ(grid->GetCells()->IsStorage64Bit(), storage64);
    vtkIdType cells = -1;
    const std::string errors = ConformityErrors(grid, &cells);
    EXPECT_NE(errors.find("cell " + std::to_string(cell) + " refers to point " +
                std::to_string(points + 7) + ", which does not exist"),
      std::string::npos)
      << errors;
    EXPECT_EQ(cells, 0);
  }
}

TEST(BadInput, MissingMetric)
{
  auto grid = MakeCube(2);
  grid->GetPointData()->RemoveArray("metric");
  vtkIdType cells = -1;
  const std::string errors = ConformityErrors(grid, &cells);
  EXPECT_NE(errors.find("no metric point array"), std::string::npos) << errors;
  EXPECT_EQ(cells, 0);
}

TEST(BadInput, WrongMetricComponentCount)
{
  auto grid = MakeCube(2);
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("metric");
  metric->SetNumberOfComponents(3);
  metric->SetNumberOfTuples(grid->GetNumberOfPoints());
  metric->Fill(1.0);
  grid->GetPointData()->AddArray(metric);
  const std::string errors = ConformityErrors(grid);
  EXPECT_NE(errors.find("has 3 components"), std::string::npos) << errors;
}

TEST(BadInput, NonPositiveDefiniteMetricNamesThePoint)
{
  const double negative[6] = { 1, -2, 1, 0, 0, 0 };
  const double zero[6] = { 1, 1, 0, 0, 0, 0 };
  const double indefinite[6] = { 1, 1, 1, 5, 0, 0 };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double withNan[6] = { 1, 1, nan, 0, 0, 0 };
  const double withInf[6] = { 1, inf, 1, 0, 0, 0 };
  for (const double* bad : { negative, zero, indefinite, withNan, withInf })
  {
    auto grid = MakeCube(2);
    SetMetricAt(grid, 7, bad);
    SetMetricAt(grid, 11, bad);
    vtkIdType cells = -1;
    const std::string errors = ConformityErrors(grid, &cells);
    EXPECT_NE(errors.find("metric at point 7 is not symmetric positive definite"),
      std::string::npos)
      << errors;
    EXPECT_EQ(cells, 0);
  }
}

TEST(BadInput, NonFiniteCoordinateNamesThePoint)
{
  auto grid = MakeCube(2);
  grid->GetPoints()->SetPoint(5, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  const std::string errors = ConformityErrors(grid);
  EXPECT_NE(errors.find("point 5 has a non-finite coordinate"), std::string::npos) << errors;
}

TEST(BadInput, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkUnstructuredGrid> empty;
  vtkNew<vtkPoints> points;
  empty->SetPoints(points);
  vtkIdType cells = -1;
  EXPECT_EQ(ConformityErrors(empty, &cells), "");
  EXPECT_EQ(cells, 0);
}

TEST(BadInput, UnknownAnalyticMetricName)
{
  auto grid = MakeCube(1);
  vtkNew<vtkAnalyticMetricFilter> filter;
  filter->SetInputData(grid);
  filter->SetMetricName("polar-3");
  MessageCapture capture(filter);
  filter->Update();
  EXPECT_NE(capture.Errors().find("unknown metric name 'polar-3'"), std::string::npos);
}

TEST(BadInput, MissingAndCorruptMeditFiles)
{
  const std::string missing = std::string(PARAADAPT_TEMP_DIR) + "/does-not-exist.meshb";
  const std::string corrupt = std::string(PARAADAPT_TEMP_DIR) + "/corrupt.meshb";
  {
    std::string bytes = ReadFileText(std::string(PARAADAPT_DATA_DIR) + "/pragmatic-cube-linear.meshb");
    ASSERT_GT(bytes.size(), 1000u);
    bytes.resize(bytes.size() / 2); // truncated in the middle of the tetrahedra
    std::ofstream(corrupt, std::ios::binary) << bytes;
  }
  for (const std::string& name : { missing, corrupt })
  {
    vtkNew<vtkMeditReader> reader;
    reader->SetFileName(name.c_str());
    MessageCapture capture(reader);
    reader->Update();
    EXPECT_NE(capture.Errors().find("cannot read " + name), std::string::npos)
      << capture.Errors();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
  }
}

TEST(BadInput, UnwritableOutputLeavesNothingBehind)
{
  auto grid = MakeCube(1);
  vtkNew<vtkMeditWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName("/nonexistent-directory/out.meshb");
  MessageCapture capture(writer);
  writer->Write();
  EXPECT_NE(capture.Errors().find("cannot write /nonexistent-directory/out.meshb"),
    std::string::npos)
    << capture.Errors();
}

TEST(BadInput, FailedWriteKeepsTheUsersFile)
{
  const std::string name = std::string(PARAADAPT_TEMP_DIR) + "/keep.mesh";
  std::ofstream(name) << "the user's file\n";
  auto grid = MakeCube(1);
  grid->GetPoints()->SetPoint(0, std::numeric_limits<double>::infinity(), 0, 0);
  vtkNew<vtkMeditWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(name.c_str());
  MessageCapture capture(writer);
  writer->Write();
  EXPECT_NE(capture.Errors().find("point 0 has a non-finite coordinate"), std::string::npos);
  EXPECT_EQ(ReadFileText(name), "the user's file\n");
}

// A mesh saved with its metric, then saved again over it without one: the
// old solution must not stay beside the new mesh, where the reader would
// attach it; the new mesh replaces the old.
TEST(BadInput, RewritingWithoutAMetricLeavesNoStaleSolution)
{
  const std::string name = std::string(PARAADAPT_TEMP_DIR) + "/resaved.mesh";
  const std::string sol = std::string(PARAADAPT_TEMP_DIR) + "/resaved.sol";
  std::remove(sol.c_str());
  auto grid = MakeCube(1);
  {
    vtkNew<vtkMeditWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(name.c_str());
    writer->Write();
  }
  ASSERT_TRUE(std::ifstream(sol).good()) << "the first write made no solution";
  auto bigger = MakeCube(2);
  vtkNew<vtkMeditWriter> writer;
  writer->SetInputData(bigger);
  writer->SetFileName(name.c_str());
  writer->WriteSolutionOff();
  MessageCapture capture(writer);
  writer->Write();
  EXPECT_TRUE(capture.Errors().empty()) << capture.Errors();
  EXPECT_FALSE(std::ifstream(sol).good()) << "the stale solution stayed";
  EXPECT_NE(capture.Warnings().find("removed " + sol), std::string::npos) << capture.Warnings();
  vtkNew<vtkMeditReader> reader;
  reader->SetFileName(name.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), bigger->GetNumberOfPoints());
  EXPECT_EQ(reader->GetOutput()->GetPointData()->GetArray("metric"), nullptr);
  EXPECT_FALSE(std::ifstream(name + ".previous").good());
}

namespace
{
/// Runs SolutionMetric on `grid` with the point array `u` (and `more`); its
/// error text, and in `metricArray` (if given) the output's metric.
std::string SolutionMetricErrors(vtkUnstructuredGrid* grid, bool* metricOut = nullptr,
  const char* more = nullptr, vtkSmartPointer<vtkDataArray>* metricArray = nullptr)
{
  vtkNew<vtkSolutionMetricFilter> filter;
  filter->SetController(nullptr);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  filter->AddSolution(more);
  filter->SetInputData(grid);
  MessageCapture capture(filter);
  filter->Update();
  if (metricOut)
    *metricOut = filter->GetOutput()->GetPointData()->GetArray("metric") != nullptr;
  if (metricArray)
    *metricArray = filter->GetOutput()->GetPointData()->GetArray("metric");
  return capture.Errors();
}

vtkSmartPointer<vtkUnstructuredGrid> CubeWithSolution(int n)
{
  auto grid = MakeCube(n);
  vtkNew<vtkDoubleArray> u;
  u->SetName("u");
  u->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    u->SetValue(p, x[0] * x[0] + x[1] * x[2]);
  }
  grid->GetPointData()->AddArray(u);
  return grid;
}
} // namespace

TEST(BadInput, SolutionMetricNamesANonFiniteValue)
{
  auto grid = CubeWithSolution(2);
  vtkDoubleArray::SafeDownCast(grid->GetPointData()->GetArray("u"))
    ->SetValue(4, std::numeric_limits<double>::quiet_NaN());
  bool metric = true;
  const std::string errors = SolutionMetricErrors(grid, &metric);
  EXPECT_NE(errors.find("the solution at point 4 is not finite"), std::string::npos) << errors;
  EXPECT_FALSE(metric);
}

TEST(BadInput, SolutionMetricNeedsTheSolutionArray)
{
  auto grid = MakeCube(2);
  bool metric = true;
  const std::string errors = SolutionMetricErrors(grid, &metric);
  EXPECT_NE(errors.find("no solution point array"), std::string::npos) << errors;
  EXPECT_FALSE(metric);
}

TEST(BadInput, SolutionMetricGivesAMetricOnGoodInput)
{
  auto grid = CubeWithSolution(3);
  bool metric = false;
  EXPECT_EQ(SolutionMetricErrors(grid, &metric), "");
  EXPECT_TRUE(metric);
}

TEST(BadInput, SolutionMetricOfPiecesAppendedOnOneRankIsTheWholeMeshOne)
{
  // A .pvtu of two pieces read on one rank: the fit must see across the seam,
  // so each point gets the metric it gets in the whole mesh.
  auto grid = CubeWithSolution(4);
  // Not a quadratic, which any patch fits exactly: a patch cut at the seam
  // would give another Hessian.
  vtkDataArray* u = grid->GetPointData()->GetArray("u");
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    u->SetComponent(p, 0, std::sin(3 * x[0]) * std::exp(x[1]) + x[2] * x[2] * x[2]);
  }
  NumberPoints(grid);
  auto seamed = MakeSeamed(grid);
  ASSERT_GT(seamed->GetNumberOfPoints(), grid->GetNumberOfPoints());
  vtkSmartPointer<vtkUnstructuredGrid> outputs[2];
  vtkUnstructuredGrid* inputs[2] = { grid, seamed };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkSolutionMetricFilter> filter;
    filter->SetController(nullptr);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
    filter->SetInputData(inputs[i]);
    MessageCapture capture(filter);
    filter->Update();
    ASSERT_EQ(capture.Errors(), "");
    outputs[i] = filter->GetOutput();
  }
  vtkDataArray* whole = outputs[0]->GetPointData()->GetArray("metric");
  vtkDataArray* pieces = outputs[1]->GetPointData()->GetArray("metric");
  vtkDataArray* ids = outputs[1]->GetPointData()->GetGlobalIds();
  ASSERT_NE(whole, nullptr);
  ASSERT_NE(pieces, nullptr);
  ASSERT_NE(ids, nullptr);
  ASSERT_EQ(pieces->GetNumberOfTuples(), grid->GetNumberOfPoints()); // one point per id
  // Merged points come in first-copy order; the ids are the whole mesh's indices.
  double worst = 0.0;
  for (vtkIdType p = 0; p < pieces->GetNumberOfTuples(); ++p)
  {
    const auto q = static_cast<vtkIdType>(ids->GetComponent(p, 0));
    double scale = 0.0, difference = 0.0; // relative to the tensor's largest entry
    for (int k = 0; k < 6; ++k)
    {
      scale = std::max(scale, std::abs(whole->GetComponent(q, k)));
      difference = std::max(difference, std::abs(pieces->GetComponent(p, k) - whole->GetComponent(q, k)));
    }
    worst = std::max(worst, difference / scale);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(BadInput, SolutionMetricNamesABadSecondSolution)
{
  auto grid = CubeWithSolution(3);
  bool metric = true;
  std::string errors = SolutionMetricErrors(grid, &metric, "v");
  EXPECT_NE(errors.find("no point array 'v' for the solutions"), std::string::npos) << errors;
  EXPECT_FALSE(metric);

  vtkNew<vtkDoubleArray> v;
  v->SetName("v");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(grid->GetNumberOfPoints());
  v->FillValue(1.0);
  grid->GetPointData()->AddArray(v);
  errors = SolutionMetricErrors(grid, &metric, "v");
  EXPECT_NE(errors.find("the solution array 'v' has 3 components, not 1"), std::string::npos)
    << errors;
  EXPECT_FALSE(metric);

  vtkNew<vtkDoubleArray> w;
  w->SetName("w");
  w->SetNumberOfTuples(grid->GetNumberOfPoints());
  w->FillValue(2.0);
  w->SetValue(7, std::numeric_limits<double>::infinity());
  grid->GetPointData()->AddArray(w);
  errors = SolutionMetricErrors(grid, &metric, "w");
  EXPECT_NE(errors.find("'w': the solution at point 7 is not finite"), std::string::npos) << errors;
  EXPECT_FALSE(metric);

  // A constant second field adds nothing: the metric of u alone (to the
  // rounding of the complexity's fixed point).
  w->SetValue(7, 2.0);
  vtkSmartPointer<vtkDataArray> alone, both;
  EXPECT_EQ(SolutionMetricErrors(grid, &metric, nullptr, &alone), "");
  EXPECT_EQ(SolutionMetricErrors(grid, &metric, "w", &both), "");
  ASSERT_TRUE(alone && both);
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
    for (int k = 0; k < 6; ++k)
      ASSERT_NEAR(both->GetComponent(p, k), alone->GetComponent(p, k),
        1e-8 * std::abs(alone->GetComponent(p, 0)) + 1e-12)
        << "point " << p << " component " << k;
}

// Found by a review: a solution on cells, a non-symmetric full metric, a
// complexity that is no number, and an inverted tet under MetricWork were
// all taken without an error.
TEST(BadInput, ArraysAndValuesThatAreNotWhatTheFilterNeeds)
{
  {
    auto grid = MakeCube(2);
    vtkNew<vtkDoubleArray> u;
    u->SetName("u");
    u->SetNumberOfTuples(grid->GetNumberOfCells());
    u->Fill(1.0);
    grid->GetCellData()->AddArray(u);
    vtkNew<vtkSolutionMetricFilter> filter;
    filter->SetController(nullptr);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "u");
    filter->SetInputData(grid);
    MessageCapture capture(filter);
    filter->Update();
    EXPECT_NE(capture.Errors().find("it must be a point array"), std::string::npos)
      << capture.Errors();
    EXPECT_EQ(filter->GetOutput()->GetPointData()->GetArray("metric"), nullptr);
  }
  {
    auto grid = MakeCube(1);
    vtkNew<vtkDoubleArray> full;
    full->SetName("full");
    full->SetNumberOfComponents(9);
    full->SetNumberOfTuples(grid->GetNumberOfPoints());
    const double tensor[9] = { 100, 500, 0, -500, 100, 0, 0, 0, 100 };
    for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
      full->SetTuple(p, tensor);
    grid->GetPointData()->AddArray(full);
    vtkNew<vtkMetricConformityFilter> filter;
    filter->SetController(nullptr);
    filter->PrintReportOff();
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "full");
    filter->SetInputData(grid);
    MessageCapture capture(filter);
    filter->Update();
    EXPECT_NE(capture.Errors().find("metric at point 0 is not symmetric"), std::string::npos)
      << capture.Errors();
  }
  // (A negative Complexity is clamped to 0 by its setter; NaN passes it.)
  for (const double complexity : { std::numeric_limits<double>::quiet_NaN() })
  {
    auto grid = MakeCube(1);
    vtkNew<vtkAnalyticMetricFilter> filter;
    filter->SetInputData(grid);
    filter->SetMetricName("polar-1");
    filter->SetComplexity(complexity);
    MessageCapture capture(filter);
    filter->Update();
    EXPECT_NE(capture.Errors().find("Complexity must be 0"), std::string::npos) << capture.Errors();
  }
  {
    auto grid = MakeCube(1);
    paraadapt_test::InvertCell(grid, 0);
    vtkNew<vtkMetricWorkFilter> filter;
    filter->SetInputData(grid);
    MessageCapture capture(filter);
    filter->Update();
    EXPECT_NE(capture.Errors().find("cell 0 (tetrahedron 0) is inverted"), std::string::npos)
      << capture.Errors();
  }
}

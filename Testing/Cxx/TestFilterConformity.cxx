// MetricConformity on small meshes whose figures are known.
#include "FilterTestUtilities.h"

#include "vtkMeditReader.h"
#include "vtkMeditWriter.h"
#include "vtkMetricConformityFilter.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>

using paraadapt_test::MakeCube;
using paraadapt_test::MessageCapture;

namespace
{
long long Count(vtkTable* table, const char* name)
{
  return static_cast<long long>(table->GetFieldData()->GetArray(name)->GetComponent(0, 0));
}

vtkSmartPointer<vtkMetricConformityFilter> RunConformity(vtkUnstructuredGrid* grid)
{
  auto filter = vtkSmartPointer<vtkMetricConformityFilter>::New();
  filter->SetController(nullptr);
  filter->PrintReportOff();
  filter->SetInputData(grid);
  filter->Update();
  return filter;
}

/// Two unit-metric tets sharing face (0,1,2) with apexes `a` and `b`.
vtkSmartPointer<vtkUnstructuredGrid> TwoTets(const double a[3], const double b[3], bool flipSecond)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(a);
  points->InsertNextPoint(b);
  grid->SetPoints(points);
  const vtkIdType t0[4] = { 0, 1, 2, 3 };
  const vtkIdType t1[4] = { 0, 2, 1, 4 };
  const vtkIdType t1flip[4] = { 0, 1, 2, 4 };
  grid->InsertNextCell(VTK_TETRA, 4, t0);
  grid->InsertNextCell(VTK_TETRA, 4, flipSecond ? t1flip : t1);
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("metric");
  metric->SetNumberOfComponents(1);
  metric->SetNumberOfTuples(5);
  metric->Fill(1.0);
  grid->GetPointData()->AddArray(metric);
  return grid;
}
} // namespace

TEST(Conformity, CubeCountsAreExact)
{
  const int n = 3;
  auto grid = MakeCube(n);
  auto filter = RunConformity(grid);
  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  const long long v = (n + 1) * (n + 1) * (n + 1);
  const long long tets = 6LL * n * n * n;
  EXPECT_EQ(Count(table, "vertices"), v);
  EXPECT_EQ(Count(table, "tets"), tets);
  // Faces: (4 tets + boundary faces) / 2; Euler: V - E + F - T = 1 for a ball.
  const long long boundary = 12LL * n * n;
  const long long faces = (4 * tets + boundary) / 2;
  EXPECT_EQ(Count(table, "triangles"), faces);
  EXPECT_EQ(Count(table, "edges"), v + faces - tets - 1);
  EXPECT_TRUE(filter->GetMeshIsValid()) << filter->GetReportText();
  vtkDataArray* quality = filter->GetOutput()->GetCellData()->GetArray("quality");
  ASSERT_NE(quality, nullptr);
  EXPECT_GT(quality->GetComponent(0, 0), 0.0);
  EXPECT_TRUE(std::isnan(quality->GetComponent(tets, 0))); // first triangle
}

TEST(Conformity, TetsOnlyInputGetsItsBoundaryDerived)
{
  auto grid = MakeCube(2);
  vtkNew<vtkUnstructuredGrid> tetsOnly;
  tetsOnly->SetPoints(grid->GetPoints());
  tetsOnly->GetPointData()->ShallowCopy(grid->GetPointData());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) == VTK_TETRA)
    {
      grid->GetCellPoints(c, ids);
      tetsOnly->InsertNextCell(VTK_TETRA, ids);
    }
  }
  auto filter = RunConformity(tetsOnly);
  EXPECT_TRUE(filter->GetMeshIsValid()) << filter->GetReportText();
}

TEST(Conformity, MissingSurfaceTriangleIsReported)
{
  auto grid = MakeCube(2);
  // Rebuild without the last triangle.
  vtkNew<vtkUnstructuredGrid> cut;
  cut->SetPoints(grid->GetPoints());
  cut->GetPointData()->ShallowCopy(grid->GetPointData());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c + 1 < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    cut->InsertNextCell(grid->GetCellType(c), ids);
  }
  auto filter = RunConformity(cut);
  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  EXPECT_EQ(Count(table, "uncovered_faces"), 1);
  EXPECT_FALSE(filter->GetMeshIsValid());
}

TEST(Conformity, InvertedTetIsReportedWithItsCell)
{
  const double up[3] = { 0, 0, 1 }, down[3] = { 0, 0, -1 };
  auto grid = TwoTets(up, down, false);
  // Swap two vertices of cell 1: it becomes inverted.
  const vtkIdType inverted[4] = { 0, 1, 2, 4 };
  grid->ReplaceCell(1, 4, inverted);
  vtkNew<vtkMetricConformityFilter> filter;
  filter->SetController(nullptr);
  filter->PrintReportOff();
  filter->SetInputData(grid);
  MessageCapture capture(filter);
  filter->Update();
  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  EXPECT_EQ(Count(table, "non_positive_tets"), 1);
  EXPECT_NE(capture.Warnings().find("the first on this rank is cell 1"), std::string::npos)
    << capture.Warnings();
}

TEST(Conformity, OverlappingTetsAreReported)
{
  // Both apexes above the shared face: the two tets overlap although both are positive.
  const double up[3] = { 0, 0, 1 }, higher[3] = { 0.2, 0.2, 2 };
  auto grid = TwoTets(up, higher, true);
  auto filter = RunConformity(grid);
  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  EXPECT_EQ(Count(table, "non_positive_tets"), 0);
  EXPECT_EQ(Count(table, "overlapping_faces"), 1);
  EXPECT_FALSE(filter->GetMeshIsValid());

  const double down[3] = { 0, 0, -1 };
  auto valid = RunConformity(TwoTets(up, down, false));
  EXPECT_TRUE(valid->GetMeshIsValid()) << valid->GetReportText();
}

// The cell arrays of the shortest and longest edge in the metric: a tet
// whose edges are 1 and sqrt 2, and one twice as tall, under a size of 0.5
// (every length doubles); triangles get NaN.
TEST(Conformity, CellArraysGiveEachTetsShortestAndLongestEdge)
{
  const double up[3] = { 0, 0, 1 }, down[3] = { 0, 0, -2 };
  auto grid = TwoTets(up, down, false);
  vtkDataArray* size = grid->GetPointData()->GetArray("metric");
  size->Fill(0.5);
  const vtkIdType triangle[3] = { 0, 1, 2 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, triangle);
  auto filter = RunConformity(grid);
  vtkCellData* cells = filter->GetOutput()->GetCellData();
  vtkDataArray* shortest = cells->GetArray("shortest_edge");
  vtkDataArray* longest = cells->GetArray("longest_edge");
  ASSERT_NE(shortest, nullptr);
  ASSERT_NE(longest, nullptr);
  EXPECT_DOUBLE_EQ(shortest->GetComponent(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(longest->GetComponent(0, 0), 2.0 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(shortest->GetComponent(1, 0), 2.0);
  EXPECT_DOUBLE_EQ(longest->GetComponent(1, 0), 2.0 * std::sqrt(5.0));
  EXPECT_TRUE(std::isnan(shortest->GetComponent(2, 0)));
  EXPECT_TRUE(std::isnan(longest->GetComponent(2, 0)));
}

TEST(Conformity, OneNineAndSixComponentMetricsAgree)
{
  auto grid = MakeCube(2);
  const vtkIdType n = grid->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> size, full, six;
  size->SetNumberOfComponents(1);
  full->SetNumberOfComponents(9);
  six->SetNumberOfComponents(6);
  size->SetNumberOfTuples(n);
  full->SetNumberOfTuples(n);
  six->SetNumberOfTuples(n);
  for (vtkIdType p = 0; p < n; ++p)
  {
    const double h = 0.2 + 0.1 * (p % 3);
    size->SetValue(p, h);
    const double d = 1.0 / (h * h);
    const double f[9] = { d, 0, 0, 0, d, 0, 0, 0, d };
    const double s[6] = { d, d, d, 0, 0, 0 };
    full->SetTuple(p, f);
    six->SetTuple(p, s);
  }
  std::string reports[3];
  int i = 0;
  for (vtkDataArray* a : { static_cast<vtkDataArray*>(size), static_cast<vtkDataArray*>(full),
         static_cast<vtkDataArray*>(six) })
  {
    a->SetName("metric");
    grid->GetPointData()->AddArray(a);
    reports[i++] = RunConformity(grid)->GetReportText();
  }
  EXPECT_EQ(reports[0], reports[1]);
  EXPECT_EQ(reports[0], reports[2]);
}

TEST(Conformity, MeditRoundTripKeepsTheReport)
{
  auto grid = MakeCube(3);
  const std::string before = RunConformity(grid)->GetReportText();
  for (const char* ext : { ".mesh", ".meshb" })
  {
    const std::string name = std::string(PARAADAPT_TEMP_DIR) + "/roundtrip" + ext;
    vtkNew<vtkMeditWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(name.c_str());
    writer->Write();
    vtkNew<vtkMeditReader> reader;
    reader->SetFileName(name.c_str());
    reader->Update();
    ASSERT_NE(reader->GetOutput()->GetPointData()->GetArray("metric"), nullptr);
    EXPECT_EQ(RunConformity(reader->GetOutput())->GetReportText(), before) << ext;
  }
}

// Cavity Remesh as a VTK filter: a valid adapted mesh with the user's point
// arrays carried over, and clear errors (no output) on bad input.
#include "FilterTestUtilities.h"

#include "vtkCavityRemeshFilter.h"
#include "vtkMetricConformityFilter.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using paraadapt_test::MakeCube;
using paraadapt_test::MakeSeamed;
using paraadapt_test::NumberPoints;
using paraadapt_test::MessageCapture;

namespace
{
/// Runs the filter; returns its errors, the output in `out`.
std::string Remesh(vtkUnstructuredGrid* grid, vtkSmartPointer<vtkUnstructuredGrid>& out)
{
  vtkNew<vtkCavityRemeshFilter> filter;
  filter->SetController(nullptr);
  filter->SetInputData(grid);
  MessageCapture capture(filter);
  filter->Update();
  out = filter->GetOutput();
  return capture.Errors();
}

/// Scales the cube-linear metric of MakeCube down (a small, fast case).
void Coarsen(vtkUnstructuredGrid* grid, double factor)
{
  vtkDataArray* m = grid->GetPointData()->GetArray("metric");
  for (vtkIdType i = 0; i < m->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 6; ++c)
      m->SetComponent(i, c, m->GetComponent(i, c) * factor);
}

/// The validity counts of MetricConformity on `out` are all 0.
void ExpectValid(vtkUnstructuredGrid* out)
{
  vtkNew<vtkMetricConformityFilter> conformity;
  conformity->SetController(nullptr);
  conformity->PrintReportOff();
  conformity->SetInputData(out);
  conformity->Update();
  vtkFieldData* fd = vtkTable::SafeDownCast(conformity->GetOutputDataObject(1))->GetFieldData();
  for (const char* name : { "non_positive_tets", "over_shared_faces", "uncovered_faces",
         "overlapping_faces", "orphan_triangles" })
    EXPECT_EQ(fd->GetArray(name)->GetTuple1(0), 0) << name;
}
} // namespace

TEST(CavityRemesh, AdaptsAndCarriesPointArrays)
{
  auto grid = MakeCube(3);
  Coarsen(grid, 0.25);
  vtkNew<vtkDoubleArray> field;
  field->SetName("temperature");
  field->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double x[3];
    grid->GetPoint(i, x);
    field->SetValue(i, 1.0 + 2.0 * x[0] - x[2]); // linear: interpolated exactly
  }
  grid->GetPointData()->AddArray(field);
  vtkSmartPointer<vtkUnstructuredGrid> out;
  const std::string errors = Remesh(grid, out);
  ASSERT_EQ(errors, "");
  EXPECT_GT(out->GetNumberOfCells(), grid->GetNumberOfCells());
  vtkDataArray* t = out->GetPointData()->GetArray("temperature");
  ASSERT_NE(t, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    ASSERT_NEAR(t->GetTuple1(i), 1.0 + 2.0 * x[0] - x[2], 1e-9) << "point " << i;
  }
  ASSERT_NE(out->GetPointData()->GetArray("metric"), nullptr);
  ASSERT_NE(out->GetPointData()->GetGlobalIds(), nullptr);
  auto* report = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("remesh report"));
  ASSERT_NE(report, nullptr);
  EXPECT_GE(report->GetNumberOfValues(), 2);

  ExpectValid(out);
}

TEST(CavityRemesh, MissingMetricIsAnError)
{
  auto grid = MakeCube(2);
  grid->GetPointData()->RemoveArray("metric");
  vtkSmartPointer<vtkUnstructuredGrid> out;
  const std::string errors = Remesh(grid, out);
  EXPECT_NE(errors.find("metric"), std::string::npos) << errors;
  EXPECT_EQ(out->GetNumberOfCells(), 0);
}

TEST(CavityRemesh, NaNMetricNamesThePoint)
{
  auto grid = MakeCube(2);
  const double bad[6] = { std::numeric_limits<double>::quiet_NaN(), 1, 1, 0, 0, 0 };
  grid->GetPointData()->GetArray("metric")->SetTuple(4, bad);
  vtkSmartPointer<vtkUnstructuredGrid> out;
  const std::string errors = Remesh(grid, out);
  EXPECT_NE(errors.find("point 4"), std::string::npos) << errors;
  EXPECT_EQ(out->GetNumberOfCells(), 0);
}

TEST(CavityRemesh, InvertedTetNamesTheCell)
{
  auto grid = MakeCube(2);
  paraadapt_test::InvertCell(grid, 2);
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkSmartPointer<vtkUnstructuredGrid> out;
  const std::string errors = Remesh(grid, out);
  EXPECT_NE(errors.find("cell 2 (tetrahedron 2) is inverted"), std::string::npos) << errors;
  EXPECT_EQ(out->GetNumberOfCells(), 0);

  // The same cells with the triangles first, and global cell ids: the error
  // names the input's cell and its global id, not the tet's rank among tets.
  vtkNew<vtkUnstructuredGrid> reordered;
  reordered->SetPoints(grid->GetPoints());
  reordered->GetPointData()->ShallowCopy(grid->GetPointData());
  vtkIdType triangles = 0;
  for (const int type : { VTK_TRIANGLE, VTK_TETRA })
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      if (grid->GetCellType(c) == type)
      {
        grid->GetCellPoints(c, n, ids);
        reordered->InsertNextCell(type, n, ids);
        triangles += type == VTK_TRIANGLE;
      }
  ASSERT_GT(triangles, 0);
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetNumberOfTuples(reordered->GetNumberOfCells());
  for (vtkIdType c = 0; c < reordered->GetNumberOfCells(); ++c)
    cellIds->SetValue(c, 1000 + c);
  reordered->GetCellData()->SetGlobalIds(cellIds);
  const std::string again = Remesh(reordered, out);
  const std::string cell = std::to_string(triangles + 2);
  EXPECT_NE(again.find("cell " + cell + " (global id " + std::to_string(1000 + triangles + 2) +
              ") (tetrahedron 2) is inverted"),
    std::string::npos)
    << again;
  EXPECT_EQ(out->GetNumberOfCells(), 0);
}

// Another array chosen as the metric while the input also has a point array
// named `metric`: the output's `metric` is the adapted one (the remesher's),
// not the input's array carried over it.
TEST(CavityRemesh, AnInputArrayNamedMetricDoesNotReplaceTheAdaptedOne)
{
  auto grid = MakeCube(2);
  vtkDataArray* original = grid->GetPointData()->GetArray("metric");
  vtkNew<vtkDoubleArray> chosen;
  chosen->DeepCopy(original);
  chosen->SetName("M2");
  for (vtkIdType i = 0; i < chosen->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 6; ++c)
      chosen->SetComponent(i, c, c < 3 ? 25.0 : 0.0); // size 0.2
  grid->GetPointData()->AddArray(chosen);
  for (vtkIdType i = 0; i < original->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 6; ++c)
      original->SetComponent(i, c, c < 3 ? 1.0 : 0.0); // the identity
  vtkNew<vtkCavityRemeshFilter> filter;
  filter->SetController(nullptr);
  filter->SetInputData(grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "M2");
  MessageCapture capture(filter);
  filter->Update();
  ASSERT_TRUE(capture.Errors().empty()) << capture.Errors();
  vtkDataArray* out = filter->GetOutput()->GetPointData()->GetArray("metric");
  ASSERT_NE(out, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfTuples(); ++i)
    ASSERT_NEAR(out->GetComponent(i, 0), 25.0, 1e-9) << "point " << i;
}

namespace
{
/// A partition cell array of the x halves (values 4 and 9) on the cube's cells.
void AddHalves(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkIntArray> part;
  part->SetName("partition");
  part->SetNumberOfTuples(grid->GetNumberOfCells());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    double centre[3] = { 0, 0, 0 }, x[3];
    vtkIdList* ids = grid->GetCell(c)->GetPointIds();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      grid->GetPoint(ids->GetId(k), x);
      centre[0] += x[0] / ids->GetNumberOfIds();
    }
    part->SetValue(c, centre[0] < 0.5 ? 4 : 9);
  }
  grid->GetCellData()->AddArray(part);
}

std::string RemeshEachPart(vtkUnstructuredGrid* grid, vtkSmartPointer<vtkUnstructuredGrid>& out)
{
  vtkNew<vtkCavityRemeshFilter> filter;
  filter->SetController(nullptr);
  filter->SetInputData(grid);
  filter->SetRemeshEachPart(true);
  filter->SetNumberOfThreads(2);
  MessageCapture capture(filter);
  filter->Update();
  out = filter->GetOutput();
  return capture.Errors();
}
} // namespace

TEST(CavityRemesh, EachPartIsRemeshedAndKeepsItsArray)
{
  auto grid = MakeCube(4);
  Coarsen(grid, 0.25);
  AddHalves(grid);
  vtkSmartPointer<vtkUnstructuredGrid> out;
  const std::string errors = RemeshEachPart(grid, out);
  ASSERT_EQ(errors, "");
  EXPECT_GT(out->GetNumberOfCells(), grid->GetNumberOfCells());
  vtkDataArray* part = out->GetCellData()->GetArray("partition");
  ASSERT_NE(part, nullptr);
  ASSERT_EQ(part->GetNumberOfTuples(), out->GetNumberOfCells());
  // Every cell's part is the side of x = 0.5 it lies on (the plane between
  // the parts is kept): the tets', and the surface triangles' (their tet's).
  int triangles = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    double centre = 0, x[3];
    vtkIdList* ids = out->GetCell(c)->GetPointIds();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      out->GetPoint(ids->GetId(k), x);
      centre += x[0] / ids->GetNumberOfIds();
    }
    triangles += out->GetCellType(c) == VTK_TRIANGLE;
    ASSERT_EQ(part->GetTuple1(c), centre < 0.5 ? 4 : 9) << "cell " << c;
  }
  EXPECT_GT(triangles, 0);
  vtkStringArray* report =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("remesh report"));
  ASSERT_NE(report, nullptr);
  // The last part's passes, then the summary.
  EXPECT_EQ(report->GetValue(report->GetNumberOfValues() - 2).rfind("part 9: pass ", 0), 0u);
}

TEST(CavityRemesh, EachPartNeedsAGoodPartitionArray)
{
  auto grid = MakeCube(2);
  vtkSmartPointer<vtkUnstructuredGrid> out;
  std::string errors = RemeshEachPart(grid, out);
  EXPECT_NE(errors.find("no partition cell array 'partition'"), std::string::npos) << errors;
  EXPECT_EQ(out->GetNumberOfCells(), 0);

  AddHalves(grid);
  vtkDataArray* part = grid->GetCellData()->GetArray("partition");
  part->SetTuple1(3, -1);
  errors = RemeshEachPart(grid, out);
  EXPECT_NE(errors.find("cell 3 has no part (partition -1)"), std::string::npos)
    << errors;
  EXPECT_EQ(out->GetNumberOfCells(), 0);

  vtkNew<vtkDoubleArray> real;
  real->SetName("partition");
  real->SetNumberOfTuples(grid->GetNumberOfCells());
  real->FillValue(0.0);
  real->SetValue(5, std::numeric_limits<double>::quiet_NaN());
  grid->GetCellData()->AddArray(real);
  errors = RemeshEachPart(grid, out);
  EXPECT_NE(errors.find("cell 5 has no part (partition nan)"), std::string::npos)
    << errors;
  EXPECT_EQ(out->GetNumberOfCells(), 0);
}

TEST(CavityRemesh, APartitionArrayNamedRefLeavesTheRefsAlone)
{
  // The regions (tet refs 4 and 9, by x halves) as the parts: the output's
  // `ref` keeps the regions and the surface refs, the parts go to `partition`.
  auto grid = MakeCube(3);
  Coarsen(grid, 0.25);
  vtkDataArray* refs = grid->GetCellData()->GetArray("ref");
  ASSERT_NE(refs, nullptr);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
      continue;
    double centre = 0, x[3];
    vtkIdList* ids = grid->GetCell(c)->GetPointIds();
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(ids->GetId(k), x);
      centre += x[0] / 4;
    }
    refs->SetTuple1(c, centre < 0.5 ? 4 : 9);
  }
  vtkNew<vtkCavityRemeshFilter> filter;
  filter->SetController(nullptr);
  filter->SetInputData(grid);
  filter->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "ref");
  filter->SetRemeshEachPart(true);
  MessageCapture capture(filter);
  filter->Update();
  ASSERT_EQ(capture.Errors(), "");
  vtkUnstructuredGrid* out = filter->GetOutput();
  vtkDataArray* outRefs = out->GetCellData()->GetArray("ref");
  vtkDataArray* parts = out->GetCellData()->GetArray("partition");
  ASSERT_NE(outRefs, nullptr);
  ASSERT_NE(parts, nullptr);
  int triangles = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const double ref = outRefs->GetTuple1(c), part = parts->GetTuple1(c);
    EXPECT_TRUE(part == 4 || part == 9) << "cell " << c;
    if (out->GetCellType(c) == VTK_TETRA)
      EXPECT_EQ(ref, part) << "cell " << c;
    else
    {
      ++triangles;
      EXPECT_TRUE(ref >= 1 && ref <= 6) << "triangle " << c << " has ref " << ref;
    }
  }
  EXPECT_GT(triangles, 0);
}

TEST(CavityRemesh, PiecesAppendedOnOneRankAreRemeshedAsOneMesh)
{
  // A .pvtu of two pieces read on one rank: the seam between them is inside
  // the cube, not a surface to keep.
  auto cube = MakeCube(4);
  Coarsen(cube, 0.25);
  NumberPoints(cube);
  auto seamed = MakeSeamed(cube);
  ASSERT_GT(seamed->GetNumberOfPoints(), cube->GetNumberOfPoints());
  vtkSmartPointer<vtkUnstructuredGrid> out;
  ASSERT_EQ(Remesh(seamed, out), "");
  vtkIdType triangles = 0, inside = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (out->GetCellType(c) != VTK_TRIANGLE)
      continue;
    ++triangles;
    vtkNew<vtkIdList> ids;
    out->GetCellPoints(c, ids);
    // On a face of the unit cube, all three points share a coordinate of 0 or 1.
    bool onFace = false;
    for (int k = 0; k < 3; ++k)
    {
      bool all0 = true, all1 = true;
      for (vtkIdType i = 0; i < 3; ++i)
      {
        const double x = out->GetPoint(ids->GetId(i))[k];
        all0 = all0 && x == 0.0;
        all1 = all1 && x == 1.0;
      }
      onFace = onFace || all0 || all1;
    }
    inside += onFace ? 0 : 1;
  }
  EXPECT_GT(triangles, 0);
  EXPECT_EQ(inside, 0) << "triangles left on the seam";
  ExpectValid(out);
}

// Bad input to MetricWork, MeshPartition and InterfaceExtraction: a clear
// error naming the problem and the first offending id, and no output rather
// than a wrong one; degenerate but valid input (empty, no tets, one part,
// disjoint components) gives a sensible result without an error.
#include "FilterTestUtilities.h"

#include "vtkInterfaceExtractionFilter.h"
#include "vtkMeshPartitionFilter.h"
#include "vtkMetricWorkFilter.h"
#include "vtkParaAdaptSeams.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

using paraadapt_test::MakeCube;
using paraadapt_test::MakeSeamed;
using paraadapt_test::NumberPoints;
using paraadapt_test::MessageCapture;

namespace
{
bool Contains(const std::string& text, const std::string& what)
{
  return text.find(what) != std::string::npos;
}

vtkIdType CountCells(vtkUnstructuredGrid* grid, int type)
{
  vtkIdType n = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    n += grid->GetCellType(c) == type ? 1 : 0;
  }
  return n;
}

/// A cell array named `name` with one value per cell of `grid`.
template <class Array>
Array* AddCellArray(vtkUnstructuredGrid* grid, const char* name, double value)
{
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfTuples(grid->GetNumberOfCells());
  a->Fill(value);
  grid->GetCellData()->AddArray(a);
  return a;
}

/// Two copies of MakeCube(n), the second translated by (2, 0, 0): two
/// components that no face, edge or vertex joins. Keeps `ref` and `metric`.
vtkSmartPointer<vtkUnstructuredGrid> MakeTwoDisjointCubes(int n)
{
  auto cube = MakeCube(n);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType np = cube->GetNumberOfPoints();
  vtkDataArray* metric = cube->GetPointData()->GetArray("metric");
  vtkNew<vtkDoubleArray> metric2;
  metric2->SetName("metric");
  metric2->SetNumberOfComponents(6);
  for (int copy = 0; copy < 2; ++copy)
  {
    for (vtkIdType p = 0; p < np; ++p)
    {
      double x[3];
      cube->GetPoint(p, x);
      x[0] += 2.0 * copy;
      points->InsertNextPoint(x);
      metric2->InsertNextTuple(metric->GetTuple(p));
    }
  }
  grid->SetPoints(points);
  grid->GetPointData()->SetTensors(metric2);
  vtkDataArray* refs = cube->GetCellData()->GetArray("ref");
  vtkNew<vtkIntArray> refs2;
  refs2->SetName("ref");
  grid->Allocate(2 * cube->GetNumberOfCells());
  for (int copy = 0; copy < 2; ++copy)
  {
    for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkIdList> ids;
      cube->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        ids->SetId(k, ids->GetId(k) + copy * np);
      }
      grid->InsertNextCell(cube->GetCellType(c), ids);
      refs2->InsertNextValue(static_cast<int>(refs->GetComponent(c, 0)));
    }
  }
  grid->GetCellData()->AddArray(refs2);
  return grid;
}

std::vector<long long> FieldValues(vtkUnstructuredGrid* grid, const char* name)
{
  std::vector<long long> values;
  vtkDataArray* a = grid->GetFieldData()->GetArray(name);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    values.push_back(static_cast<long long>(a->GetComponent(i, 0)));
  }
  return values;
}

/// A serial MeshPartition of `grid`; `work` names the work cell array (nullptr: none set).
struct Partition
{
  vtkNew<vtkMeshPartitionFilter> filter;
  std::string errors, warnings;

  Partition(vtkUnstructuredGrid* grid, int parts, const char* work = "work",
    int method = vtkMeshPartitionFilter::HILBERT)
  {
    this->filter->SetController(nullptr);
    this->filter->SetInputData(grid);
    this->filter->SetNumberOfParts(parts);
    this->filter->SetMethod(method);
    if (work)
    {
      this->filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, work);
    }
    MessageCapture capture(this->filter);
    this->filter->Update();
    this->errors = capture.Errors();
    this->warnings = capture.Warnings();
  }
  vtkUnstructuredGrid* Output() { return this->filter->GetOutput(); }
};

/// A serial InterfaceExtraction of `grid`.
struct Extraction
{
  vtkNew<vtkInterfaceExtractionFilter> filter;
  std::string errors;

  explicit Extraction(vtkUnstructuredGrid* grid)
  {
    this->filter->SetController(nullptr);
    this->filter->SetInputData(grid);
    MessageCapture capture(this->filter);
    this->filter->Update();
    this->errors = capture.Errors();
  }
  vtkUnstructuredGrid* Interface() { return vtkUnstructuredGrid::SafeDownCast(this->filter->GetOutputDataObject(0)); }
  vtkUnstructuredGrid* Completed() { return vtkUnstructuredGrid::SafeDownCast(this->filter->GetOutputDataObject(1)); }
};
} // namespace

// ---------------------------------------------------------------- MetricWork

TEST(PartitionBadInput, MetricWorkMissingMetric)
{
  auto grid = MakeCube(2);
  grid->GetPointData()->RemoveArray("metric");
  vtkNew<vtkMetricWorkFilter> filter;
  filter->SetInputData(grid);
  MessageCapture capture(filter);
  filter->Update();
  EXPECT_TRUE(Contains(capture.Errors(), "no metric point array")) << capture.Errors();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(filter->GetOutput()->GetCellData()->GetArray("work"), nullptr);
}

TEST(PartitionBadInput, MetricWorkNonPositiveDefiniteMetricNamesThePoint)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> bad = { { 1, -2, 1, 0, 0, 0 }, { 1, 1, 0, 0, 0, 0 },
    { 1, 1, 1, 5, 0, 0 }, { 1, 1, nan, 0, 0, 0 }, { 1, inf, 1, 0, 0, 0 } };
  for (const auto& m : bad)
  {
    auto grid = MakeCube(2);
    vtkDataArray* metric = grid->GetPointData()->GetArray("metric");
    metric->SetTuple(9, m.data());
    metric->SetTuple(13, m.data());
    vtkNew<vtkMetricWorkFilter> filter;
    filter->SetInputData(grid);
    MessageCapture capture(filter);
    filter->Update();
    EXPECT_TRUE(
      Contains(capture.Errors(), "metric at point 9 is not symmetric positive definite"))
      << capture.Errors();
    EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  }
}

TEST(PartitionBadInput, MetricWorkNonPositiveSizeNamesThePoint)
{
  auto grid = MakeCube(2);
  vtkNew<vtkDoubleArray> size;
  size->SetName("size");
  size->SetNumberOfTuples(grid->GetNumberOfPoints());
  size->Fill(0.1);
  size->SetValue(4, 0.0);
  grid->GetPointData()->AddArray(size);
  vtkNew<vtkMetricWorkFilter> filter;
  filter->SetInputData(grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "size");
  MessageCapture capture(filter);
  filter->Update();
  EXPECT_TRUE(Contains(capture.Errors(), "metric size at point 4 is not a positive finite number"))
    << capture.Errors();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(PartitionBadInput, MetricWorkEmptyInputGivesEmptyOutput)
{
  for (bool withPoints : { false, true })
  {
    vtkNew<vtkUnstructuredGrid> empty;
    vtkNew<vtkPoints> points;
    if (withPoints)
    {
      points->InsertNextPoint(0, 0, 0);
    }
    empty->SetPoints(points);
    vtkNew<vtkMetricWorkFilter> filter;
    filter->SetInputData(empty);
    MessageCapture capture(filter);
    filter->Update();
    EXPECT_EQ(capture.Errors(), "");
    EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  }
}

// ------------------------------------------------------------- MeshPartition

TEST(PartitionBadInput, NegativeNanOrInfiniteWorkNamesTheCell)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : { -1.0, -1e-300, nan, inf, -inf })
  {
    auto grid = MakeCube(2);
    auto* work = AddCellArray<vtkDoubleArray>(grid, "work", 1.0);
    work->SetValue(3, bad); // cell 3 is a tet: MakeCube lists the tets first
    work->SetValue(5, bad);
    Partition p(grid, 4);
    EXPECT_TRUE(Contains(p.errors, "work of cell 3 is")) << "work " << bad << ": " << p.errors;
    EXPECT_TRUE(Contains(p.errors, "work must be finite and >= 0")) << p.errors;
    EXPECT_EQ(p.Output()->GetNumberOfCells(), 0) << "work " << bad;
  }
}

TEST(PartitionBadInput, BadWorkOnATriangleIsIgnored)
{
  // Only tets carry work for the partition; a triangle's value is not read.
  auto grid = MakeCube(2);
  auto* work = AddCellArray<vtkDoubleArray>(grid, "work", 1.0);
  const vtkIdType triangle = grid->GetNumberOfCells() - 1;
  ASSERT_EQ(grid->GetCellType(triangle), VTK_TRIANGLE);
  work->SetValue(triangle, -1.0);
  Partition p(grid, 4);
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(p.Output()->GetNumberOfCells(), grid->GetNumberOfCells());
}

TEST(PartitionBadInput, ZeroOrNegativePartsAreClampedToOne)
{
  // Documented: SetNumberOfParts clamps to [1, VTK_INT_MAX] (vtkSetClampMacro).
  vtkNew<vtkMeshPartitionFilter> filter;
  filter->SetNumberOfParts(0);
  EXPECT_EQ(filter->GetNumberOfParts(), 1);
  filter->SetNumberOfParts(-5);
  EXPECT_EQ(filter->GetNumberOfParts(), 1);

  auto grid = MakeCube(2);
  Partition p(grid, 0, nullptr);
  EXPECT_EQ(p.errors, "");
  ASSERT_EQ(p.Output()->GetNumberOfCells(), grid->GetNumberOfCells());
  vtkDataArray* partition = p.Output()->GetCellData()->GetArray("partition");
  ASSERT_NE(partition, nullptr);
  for (vtkIdType c = 0; c < partition->GetNumberOfTuples(); ++c)
  {
    ASSERT_EQ(partition->GetComponent(c, 0), 0.0) << "cell " << c;
  }
  EXPECT_EQ(FieldValues(p.Output(), "part_work"), std::vector<long long>{ 48 });
}

TEST(PartitionBadInput, MorePartsThanTets)
{
  auto grid = MakeCube(1); // 6 tets
  ASSERT_EQ(CountCells(grid, VTK_TETRA), 6);
  for (int method : { vtkMeshPartitionFilter::HILBERT, vtkMeshPartitionFilter::BFS,
         vtkMeshPartitionFilter::BFS_RESTART })
  {
    Partition p(grid, 7, nullptr, method);
    EXPECT_TRUE(Contains(p.errors, "more parts (7) than tets (6)")) << p.errors;
    EXPECT_EQ(p.Output()->GetNumberOfCells(), 0);
  }
  // As many parts as tets is fine: one tet each.
  Partition p(grid, 6, nullptr);
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(p.Output()->GetNumberOfCells(), grid->GetNumberOfCells());
}

TEST(PartitionBadInput, TwoDisjointCubes)
{
  auto grid = MakeTwoDisjointCubes(3);
  const vtkIdType tets = CountCells(grid, VTK_TETRA);
  ASSERT_EQ(tets, 2 * 6 * 27);
  for (int method : { vtkMeshPartitionFilter::HILBERT, vtkMeshPartitionFilter::BFS,
         vtkMeshPartitionFilter::BFS_RESTART })
  {
    for (int parts : { 1, 2, 3, 7, 16 })
    {
      SCOPED_TRACE("method " + std::to_string(method) + ", " + std::to_string(parts) + " parts");
      Partition p(grid, parts, nullptr, method);
      EXPECT_EQ(p.errors, "");
      vtkUnstructuredGrid* out = p.Output();
      ASSERT_EQ(out->GetNumberOfCells(), grid->GetNumberOfCells());
      vtkDataArray* partition = out->GetCellData()->GetArray("partition");
      ASSERT_NE(partition, nullptr);
      long long bad = 0;
      for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
      {
        const double q = partition->GetComponent(c, 0);
        // Tets and the triangles of the cube surfaces (each on a tet) all get a part.
        bad += (q < 0 || q >= parts) ? 1 : 0;
      }
      EXPECT_EQ(bad, 0);
      const auto before = FieldValues(out, "components_before");
      const auto after = FieldValues(out, "components_after");
      ASSERT_EQ(before.size(), static_cast<size_t>(parts));
      ASSERT_EQ(after.size(), static_cast<size_t>(parts));
      for (int k = 0; k < parts; ++k)
      {
        EXPECT_LE(after[k], before[k]) << "part " << k;
      }
      long long sum = 0;
      for (long long w : FieldValues(out, "part_work"))
      {
        sum += w;
      }
      EXPECT_EQ(sum, tets);
    }
  }
}

TEST(PartitionBadInput, NoWorkArrayWarnsAndCountsEveryTetOne)
{
  auto grid = MakeCube(3); // 162 tets, no work array
  Partition p(grid, 4);    // asks for "work", which is missing
  EXPECT_EQ(p.errors, "");
  EXPECT_TRUE(Contains(p.warnings, "no work cell array")) << p.warnings;
  ASSERT_EQ(p.Output()->GetNumberOfCells(), grid->GetNumberOfCells());
  const auto partWork = FieldValues(p.Output(), "part_work");
  ASSERT_EQ(partWork.size(), 4u);
  long long sum = 0;
  for (long long w : partWork)
  {
    sum += w;
  }
  EXPECT_EQ(sum, 162); // every tet counts 1

  // Unit work: the same partition as an explicit work of 1 on every cell, without a warning.
  auto withWork = MakeCube(3);
  AddCellArray<vtkDoubleArray>(withWork, "work", 1.0);
  Partition q(withWork, 4);
  EXPECT_EQ(q.errors, "");
  EXPECT_EQ(q.warnings, "");
  EXPECT_EQ(FieldValues(q.Output(), "part_work"), partWork);
  vtkDataArray* a = p.Output()->GetCellData()->GetArray("partition");
  vtkDataArray* b = q.Output()->GetCellData()->GetArray("partition");
  ASSERT_TRUE(a && b);
  vtkIdType differ = 0;
  for (vtkIdType c = 0; c < a->GetNumberOfTuples(); ++c)
  {
    differ += a->GetComponent(c, 0) != b->GetComponent(c, 0) ? 1 : 0;
  }
  EXPECT_EQ(differ, 0);
}

TEST(PartitionBadInput, ZeroWorkEverywhere)
{
  // Zero is valid work (>= 0): every tet still gets a part.
  auto grid = MakeCube(3);
  AddCellArray<vtkDoubleArray>(grid, "work", 0.0);
  Partition p(grid, 4);
  EXPECT_EQ(p.errors, "");
  ASSERT_EQ(p.Output()->GetNumberOfCells(), grid->GetNumberOfCells());
  vtkDataArray* partition = p.Output()->GetCellData()->GetArray("partition");
  ASSERT_NE(partition, nullptr);
  for (vtkIdType c = 0; c < partition->GetNumberOfTuples(); ++c)
  {
    const double q = partition->GetComponent(c, 0);
    ASSERT_TRUE(q >= 0 && q < 4) << "cell " << c << " part " << q;
  }
}

/// Cells of MeshPartition's output on MakeCube(3) whose part differs from the
/// one obtained with work w(c) times 1, when the work is w(c) times
/// 2^exponent; w is 1 (uniform) or 10 on the first 81 tets (half of them) and
/// 1 on the others; -1 on an error or a part out of range.
vtkIdType PartsChangedByScaling(bool uniform, int exponent)
{
  auto partitionWith = [&](double scale) {
    auto grid = MakeCube(3);
    auto* w = AddCellArray<vtkDoubleArray>(grid, "work", 1.0);
    for (vtkIdType c = 0; c < w->GetNumberOfTuples(); ++c)
    {
      w->SetValue(c, (uniform || c >= 81 ? 1.0 : 10.0) * scale);
    }
    Partition p(grid, 4);
    std::vector<int> parts;
    vtkDataArray* a = p.Output()->GetCellData()->GetArray("partition");
    for (vtkIdType c = 0; p.errors.empty() && a && c < a->GetNumberOfTuples(); ++c)
    {
      parts.push_back(static_cast<int>(a->GetComponent(c, 0)));
    }
    return parts;
  };
  const std::vector<int> expected = partitionWith(1.0);
  const std::vector<int> scaled = partitionWith(std::ldexp(1.0, exponent));
  if (expected.empty() || scaled.size() != expected.size())
  {
    return -1;
  }
  vtkIdType differ = 0;
  for (size_t c = 0; c < scaled.size(); ++c)
  {
    if (scaled[c] < 0 || scaled[c] >= 4)
    {
      return -1;
    }
    differ += scaled[c] != expected[c] ? 1 : 0;
  }
  return differ;
}

TEST(PartitionBadInput, ScaledWorkGivesTheSamePartition)
{
  // Work is relative: multiplying it by a power of two (the scaled values are
  // exact) gives the same partition, for uniform and non-uniform work.
  for (bool uniform : { true, false })
  {
    for (int e : { -660, -100, 100, 660, 1000 })
    {
      EXPECT_EQ(PartsChangedByScaling(uniform, e), 0)
        << (uniform ? "uniform" : "non-uniform") << " work times 2^" << e;
    }
  }
}

TEST(PartitionBadInput, TinyWorkKeepsItsProportions)
{
  // Valid work (finite, >= 0) of at most ~1e-292 on this mesh: QuantizeWork's
  // scale 2^floor(log2(2^61 / count / max)) goes past 2^1023 and overflows to
  // +inf, so that every quantised work is the same (the proportions are lost).
  EXPECT_EQ(PartsChangedByScaling(true, -1000), 0) << "uniform work times 2^-1000";
  EXPECT_EQ(PartsChangedByScaling(false, -1000), 0) << "non-uniform work times 2^-1000";
}

TEST(PartitionBadInput, TrianglesOnlyGiveTheInputBack)
{
  auto cube = MakeCube(2);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(cube->GetPoints());
  grid->Allocate(cube->GetNumberOfCells());
  for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
  {
    if (cube->GetCellType(c) == VTK_TRIANGLE)
    {
      vtkNew<vtkIdList> ids;
      cube->GetCellPoints(c, ids);
      grid->InsertNextCell(VTK_TRIANGLE, ids);
    }
  }
  ASSERT_GT(grid->GetNumberOfCells(), 0);
  Partition p(grid, 4);
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(p.Output()->GetNumberOfCells(), grid->GetNumberOfCells());
  EXPECT_EQ(p.Output()->GetNumberOfPoints(), grid->GetNumberOfPoints());

  vtkNew<vtkUnstructuredGrid> empty;
  vtkNew<vtkPoints> points;
  empty->SetPoints(points);
  Partition e(empty, 4);
  EXPECT_EQ(e.errors, "");
  EXPECT_EQ(e.Output()->GetNumberOfCells(), 0);
}

TEST(PartitionBadInput, PartitionNonTetrahedralCellIsNamed)
{
  auto grid = MakeCube(2);
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < 8; ++i)
  {
    ids->InsertNextId(i);
  }
  const vtkIdType hex = grid->InsertNextCell(VTK_HEXAHEDRON, ids);
  Partition p(grid, 4, nullptr);
  EXPECT_TRUE(Contains(p.errors, "cell " + std::to_string(hex) + " is a hexahedron")) << p.errors;
  EXPECT_EQ(p.Output()->GetNumberOfCells(), 0);
}

// ------------------------------------------------------- InterfaceExtraction

TEST(PartitionBadInput, InterfaceMissingPartitionArray)
{
  auto grid = MakeCube(2);
  Extraction x(grid);
  EXPECT_TRUE(Contains(x.errors, "no partition cell array")) << x.errors;
  EXPECT_EQ(x.Interface()->GetNumberOfCells(), 0);
  EXPECT_EQ(x.Completed()->GetNumberOfCells(), 0);
}

TEST(PartitionBadInput, InterfaceNegativePartNamesTheCell)
{
  for (int bad : { -1, -7 })
  {
    auto grid = MakeCube(2);
    auto* partition = AddCellArray<vtkIntArray>(grid, "partition", 0);
    for (vtkIdType c = 0; c < 24; ++c)
    {
      partition->SetValue(c, 1);
    }
    partition->SetValue(3, bad);
    partition->SetValue(30, bad);
    Extraction x(grid);
    EXPECT_TRUE(Contains(x.errors, "cell 3 has no part (partition " + std::to_string(bad) + ")"))
      << x.errors;
    EXPECT_EQ(x.Interface()->GetNumberOfCells(), 0);
    EXPECT_EQ(x.Completed()->GetNumberOfCells(), 0);
  }
}

TEST(PartitionBadInput, InterfaceNonFinitePartNamesTheCell)
{
  // A floating-point partition array with a NaN or infinite part is no part either.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : { nan, -inf, inf, -0.5, 1.5 })
  {
    auto grid = MakeCube(2);
    auto* partition = AddCellArray<vtkDoubleArray>(grid, "partition", 0.0);
    for (vtkIdType c = 0; c < 24; ++c)
    {
      partition->SetValue(c, 1.0);
    }
    partition->SetValue(3, bad);
    Extraction x(grid);
    EXPECT_TRUE(Contains(x.errors, "cell 3 has no part")) << "part " << bad << ": " << x.errors;
    EXPECT_EQ(x.Interface()->GetNumberOfCells(), 0) << "part " << bad;
    EXPECT_EQ(x.Completed()->GetNumberOfCells(), 0) << "part " << bad;
  }
}

TEST(PartitionBadInput, InterfaceOfOnePartIsEmpty)
{
  auto grid = MakeCube(3);
  const vtkIdType tets = CountCells(grid, VTK_TETRA);
  AddCellArray<vtkIntArray>(grid, "partition", 5); // any single part, not only 0
  Extraction x(grid);
  EXPECT_EQ(x.errors, "");
  EXPECT_EQ(CountCells(x.Interface(), VTK_TETRA), 0);
  EXPECT_EQ(x.Interface()->GetNumberOfCells(), 0);
  EXPECT_EQ(CountCells(x.Completed(), VTK_TETRA), tets);
  // The surface triangles stay with their tets; none is constrained (there is no cut).
  EXPECT_EQ(CountCells(x.Completed(), VTK_TRIANGLE), CountCells(grid, VTK_TRIANGLE));
  vtkDataArray* constrained = x.Completed()->GetCellData()->GetArray("constrained");
  ASSERT_NE(constrained, nullptr);
  for (vtkIdType c = 0; c < constrained->GetNumberOfTuples(); ++c)
  {
    ASSERT_EQ(constrained->GetComponent(c, 0), 0.0) << "cell " << c;
  }
}

TEST(PartitionBadInput, InterfaceOfTwoPartsSplitsAllTets)
{
  // The straightforward case next to the bad ones: interface + completed = all tets.
  auto grid = MakeCube(4);
  const vtkIdType tets = CountCells(grid, VTK_TETRA);
  Partition p(grid, 2, nullptr);
  ASSERT_EQ(p.errors, "");
  Extraction x(p.Output());
  EXPECT_EQ(x.errors, "");
  const vtkIdType it = CountCells(x.Interface(), VTK_TETRA);
  const vtkIdType ct = CountCells(x.Completed(), VTK_TETRA);
  EXPECT_GT(it, 0);
  EXPECT_GT(ct, 0);
  EXPECT_EQ(it + ct, tets);
}

TEST(PartitionBadInput, InterfaceEmptyInputGivesEmptyOutputs)
{
  vtkNew<vtkUnstructuredGrid> empty;
  vtkNew<vtkPoints> points;
  empty->SetPoints(points);
  Extraction x(empty);
  EXPECT_EQ(x.errors, "");
  EXPECT_EQ(x.Interface()->GetNumberOfCells(), 0);
  EXPECT_EQ(x.Completed()->GetNumberOfCells(), 0);
}

// ------------------------------------------ an error after a good update

TEST(PartitionBadInput, ErrorAfterASuccessEmptiesTheOutputs)
{
  // In the GUI a filter first runs on good input, then the input or a
  // property changes: the error must not leave the previous result in place.
  auto grid = MakeCube(2);
  vtkNew<vtkMetricWorkFilter> work;
  work->SetInputData(grid);
  work->Update();
  ASSERT_EQ(work->GetOutput()->GetNumberOfCells(), grid->GetNumberOfCells());
  {
    const double bad[6] = { -1, 1, 1, 0, 0, 0 };
    grid->GetPointData()->GetArray("metric")->SetTuple(2, bad);
    grid->Modified();
    MessageCapture capture(work);
    work->Update();
    EXPECT_TRUE(Contains(capture.Errors(), "metric at point 2")) << capture.Errors();
    EXPECT_EQ(work->GetOutput()->GetNumberOfCells(), 0);
  }

  auto cube = MakeCube(2);
  auto* w = AddCellArray<vtkDoubleArray>(cube, "work", 1.0);
  vtkNew<vtkMeshPartitionFilter> partition;
  partition->SetController(nullptr);
  partition->SetInputData(cube);
  partition->SetNumberOfParts(4);
  partition->Update();
  ASSERT_EQ(partition->GetOutput()->GetNumberOfCells(), cube->GetNumberOfCells());
  {
    partition->SetNumberOfParts(1000);
    MessageCapture capture(partition);
    partition->Update();
    EXPECT_TRUE(Contains(capture.Errors(), "more parts (1000) than tets (48)")) << capture.Errors();
    EXPECT_EQ(partition->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(partition->GetOutput()->GetFieldData()->GetArray("part_work"), nullptr);
  }
  partition->SetNumberOfParts(4);
  partition->Update();
  ASSERT_EQ(partition->GetOutput()->GetNumberOfCells(), cube->GetNumberOfCells());
  {
    w->SetValue(7, -2.0);
    w->Modified();
    MessageCapture capture(partition);
    partition->Update();
    EXPECT_TRUE(Contains(capture.Errors(), "work of cell 7 is")) << capture.Errors();
    EXPECT_EQ(partition->GetOutput()->GetNumberOfCells(), 0);
  }

  auto parted = MakeCube(4); // 384 tets, the first half in part 1
  auto* part = AddCellArray<vtkIntArray>(parted, "partition", 0);
  for (vtkIdType c = 0; c < 192; ++c)
  {
    part->SetValue(c, 1);
  }
  vtkNew<vtkInterfaceExtractionFilter> extraction;
  extraction->SetController(nullptr);
  extraction->SetInputData(parted);
  extraction->Update();
  auto cellsOf = [&](int port) {
    return vtkUnstructuredGrid::SafeDownCast(extraction->GetOutputDataObject(port))->GetNumberOfCells();
  };
  ASSERT_GT(cellsOf(0), 0);
  ASSERT_GT(cellsOf(1), 0);
  {
    part->SetValue(40, -3);
    part->Modified();
    MessageCapture capture(extraction);
    extraction->Update();
    EXPECT_TRUE(Contains(capture.Errors(), "cell 40 has no part (partition -3)")) << capture.Errors();
    EXPECT_EQ(cellsOf(0), 0);
    EXPECT_EQ(cellsOf(1), 0);
  }
}

// A work or partition array named but absent is an error naming it (only
// the default `work` falls back to unit work), and one that is not a cell
// array (a point array chosen by mistake) is an error, not a read of
// point values by cell ids.
TEST(PartitionBadInput, NamedArraysMustBeThereAndBeCellArrays)
{
  auto grid = MakeCube(2);
  AddCellArray<vtkDoubleArray>(grid, "work", 1.0);
  Partition missing(grid, 4, "foo");
  EXPECT_TRUE(Contains(missing.errors, "no cell array 'foo' for the work")) << missing.errors;
  EXPECT_EQ(missing.Output()->GetNumberOfCells(), 0);
  // The GUI's choice of no array (the XML's none_string) is unit work.
  Partition none(grid, 4, "None (unit work)");
  EXPECT_EQ(none.errors, "");
  EXPECT_EQ(none.Output()->GetNumberOfCells(), grid->GetNumberOfCells());

  vtkNew<vtkDoubleArray> pointWork;
  pointWork->SetName("pointwork");
  pointWork->SetNumberOfTuples(grid->GetNumberOfPoints());
  pointWork->Fill(1.0);
  grid->GetPointData()->AddArray(pointWork);
  vtkNew<vtkMeshPartitionFilter> onPoints;
  onPoints->SetController(nullptr);
  onPoints->SetInputData(grid);
  onPoints->SetNumberOfParts(4);
  onPoints->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "pointwork");
  MessageCapture capture(onPoints);
  onPoints->Update();
  EXPECT_TRUE(Contains(capture.Errors(), "the work array 'pointwork' has " +
                std::to_string(grid->GetNumberOfPoints()) + " values for " +
                std::to_string(grid->GetNumberOfCells()) + " cells"))
    << capture.Errors();
  EXPECT_EQ(onPoints->GetOutput()->GetNumberOfCells(), 0);

  auto parted = MakeCube(2);
  AddCellArray<vtkIntArray>(parted, "partition", 0);
  vtkNew<vtkIntArray> pointParts;
  pointParts->SetName("pointparts");
  pointParts->SetNumberOfTuples(parted->GetNumberOfPoints());
  pointParts->Fill(0);
  parted->GetPointData()->AddArray(pointParts);
  for (const int association :
    { vtkDataObject::FIELD_ASSOCIATION_CELLS, vtkDataObject::FIELD_ASSOCIATION_POINTS })
  {
    vtkNew<vtkInterfaceExtractionFilter> x;
    x->SetController(nullptr);
    x->SetInputData(parted);
    const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
    x->SetInputArrayToProcess(0, 0, 0, association, cells ? "nosuch" : "pointparts");
    MessageCapture xc(x);
    x->Update();
    EXPECT_TRUE(Contains(xc.Errors(),
      cells ? "no partition cell array 'nosuch'" : "the partition array 'pointparts' has"))
      << xc.Errors();
    EXPECT_EQ(vtkUnstructuredGrid::SafeDownCast(x->GetOutputDataObject(0))->GetNumberOfCells(), 0);
  }
}

// ------------------------------------- pieces appended on one rank (seams)

namespace
{
std::vector<int> CellParts(vtkUnstructuredGrid* grid)
{
  std::vector<int> parts;
  vtkDataArray* a = grid->GetCellData()->GetArray("partition");
  for (vtkIdType c = 0; a && c < a->GetNumberOfTuples(); ++c)
    parts.push_back(static_cast<int>(a->GetComponent(c, 0)));
  return parts;
}
} // namespace

TEST(PartitionBadInput, PiecesAppendedOnOneRankPartitionAsTheWholeMesh)
{
  auto cube = MakeCube(6);
  NumberPoints(cube);
  auto seamed = MakeSeamed(cube);
  ASSERT_GT(seamed->GetNumberOfPoints(), cube->GetNumberOfPoints() + 30); // a seam of copies
  std::string error;
  EXPECT_EQ(vtkParaAdaptSeams::MergeRepeatedPoints(cube, error).Get(), cube.Get());
  EXPECT_EQ(error, "");
  for (int method : { vtkMeshPartitionFilter::HILBERT, vtkMeshPartitionFilter::BFS_RESTART })
  {
    SCOPED_TRACE("method " + std::to_string(method));
    Partition whole(cube, 5, nullptr, method);
    Partition pieces(seamed, 5, nullptr, method);
    ASSERT_EQ(whole.errors, "");
    ASSERT_EQ(pieces.errors, "");
    // One point per id, the same parts cell by cell, the same components.
    EXPECT_EQ(pieces.Output()->GetNumberOfPoints(), cube->GetNumberOfPoints());
    EXPECT_EQ(CellParts(pieces.Output()), CellParts(whole.Output()));
    EXPECT_EQ(FieldValues(pieces.Output(), "components_before"),
      FieldValues(whole.Output(), "components_before"));
    EXPECT_EQ(FieldValues(pieces.Output(), "interface_faces"),
      FieldValues(whole.Output(), "interface_faces"));
    // The seam is not an interface either.
    Extraction x(whole.Output()), y(pieces.Output());
    ASSERT_EQ(y.errors, "");
    EXPECT_EQ(CountCells(y.Interface(), VTK_TETRA), CountCells(x.Interface(), VTK_TETRA));
    EXPECT_EQ(CountCells(y.Completed(), VTK_TETRA), CountCells(x.Completed(), VTK_TETRA));
    EXPECT_EQ(y.Interface()->GetNumberOfPoints(), x.Interface()->GetNumberOfPoints());
  }
}

TEST(PartitionBadInput, CopiesOfAPointThatLieApartAreNamed)
{
  auto cube = MakeCube(3);
  NumberPoints(cube);
  auto seamed = MakeSeamed(cube);
  // The first point whose id an earlier point has: a copy on the seam. Move it.
  vtkDataArray* ids = seamed->GetPointData()->GetGlobalIds();
  std::map<long long, vtkIdType> seen;
  vtkIdType copy = -1;
  for (vtkIdType p = 0; copy < 0 && p < seamed->GetNumberOfPoints(); ++p)
    if (!seen.emplace(static_cast<long long>(ids->GetComponent(p, 0)), p).second)
      copy = p;
  ASSERT_GE(copy, 0);
  double x[3];
  seamed->GetPoint(copy, x);
  x[0] += 1e-9;
  seamed->GetPoints()->SetPoint(copy, x);
  std::string error;
  vtkParaAdaptSeams::MergeRepeatedPoints(seamed, error);
  EXPECT_TRUE(Contains(error, "and " + std::to_string(copy) + " have the same global id")) << error;
  Partition p(seamed, 2, nullptr);
  EXPECT_TRUE(Contains(p.errors, "the pieces of the mesh do not match")) << p.errors;
  EXPECT_EQ(p.Output()->GetNumberOfCells(), 0);
  Extraction e(seamed);
  EXPECT_TRUE(Contains(e.errors, "the pieces of the mesh do not match")) << e.errors;
}

TEST(PartitionBadInput, PiecesWithACellNamingNoPointGetTheConvertersError)
{
  // The merge does not read what it cannot: the grid goes on unmerged, and
  // the conversion names the cell.
  auto cube = MakeCube(3);
  NumberPoints(cube);
  auto seamed = MakeSeamed(cube);
  vtkNew<vtkIdList> ids;
  seamed->GetCellPoints(0, ids);
  ids->SetId(2, seamed->GetNumberOfPoints() + 5);
  seamed->ReplaceCell(0, static_cast<int>(ids->GetNumberOfIds()), ids->GetPointer(0));
  Partition p(seamed, 2, nullptr);
  EXPECT_TRUE(Contains(p.errors, "which does not exist")) << p.errors;
  EXPECT_EQ(p.Output()->GetNumberOfCells(), 0);
}

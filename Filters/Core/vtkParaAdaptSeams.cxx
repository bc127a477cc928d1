#include "vtkParaAdaptSeams.h"

#include "RepeatedIds.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

namespace
{
using paraadapt::GlobalId;
using paraadapt::Index;

/// Whether every point id of the cells is in [0, n).
struct PointsInRange
{
  vtkIdType n;
  bool& inRange;
  template <class CellState>
  void operator()(CellState& state) const
  {
    auto* connectivity = state.GetConnectivity();
    const auto* v = connectivity->GetPointer(0);
    for (vtkIdType i = 0, count = connectivity->GetNumberOfValues(); i < count; ++i)
      this->inRange = this->inRange && v[i] >= 0 && v[i] < this->n;
  }
};

/// Whether the merge can read everything it copies: cells naming existing
/// points, no polyhedron face streams, every point array one tuple a point.
/// A grid that fails is handed on as it is, for the filters' own checks to
/// name the problem.
bool Mergeable(vtkUnstructuredGrid* grid)
{
  const vtkIdType n = grid->GetNumberOfPoints();
  if (grid->GetFaces())
    return false;
  vtkPointData* pd = grid->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    if (pd->GetAbstractArray(a) && pd->GetAbstractArray(a)->GetNumberOfTuples() != n)
      return false;
  bool inRange = true;
  if (vtkCellArray* cells = grid->GetCells())
    cells->Visit(PointsInRange{ n, inRange });
  return inRange;
}

/// The cells' point ids through `to`, in place (a deep copy of the cells).
struct RenumberConnectivity
{
  const std::vector<vtkIdType>& to;
  template <class CellState>
  void operator()(CellState& state) const
  {
    auto* connectivity = state.GetConnectivity();
    auto* v = connectivity->GetPointer(0);
    for (vtkIdType i = 0, n = connectivity->GetNumberOfValues(); i < n; ++i)
      v[i] = static_cast<std::remove_reference_t<decltype(v[i])>>(to[v[i]]);
  }
};
} // namespace

vtkSmartPointer<vtkUnstructuredGrid> vtkParaAdaptSeams::MergeRepeatedPoints(
  vtkUnstructuredGrid* grid, std::string& error)
{
  vtkDataArray* idArray = grid->GetPointData()->GetGlobalIds();
  if (!idArray || idArray->GetNumberOfTuples() != grid->GetNumberOfPoints() ||
    grid->GetNumberOfPoints() > std::numeric_limits<Index>::max())
  {
    return grid;
  }
  const std::vector<GlobalId> ids =
    vtkParaAdaptMeshConverter::ReadGlobalIds(idArray, grid->GetNumberOfPoints());
  const std::vector<Index> first = paraadapt::FirstPointOfEachId(ids);
  if (first.empty() || !Mergeable(grid))
  {
    return grid;
  }
  const vtkIdType n = grid->GetNumberOfPoints();
  std::vector<vtkIdType> to(static_cast<std::size_t>(n));
  vtkIdType kept = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const vtkIdType q = first[p];
    if (q == p)
    {
      to[p] = kept++;
      continue;
    }
    double x[3], y[3];
    grid->GetPoint(p, x);
    grid->GetPoint(q, y);
    if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
    {
      std::ostringstream s;
      s.precision(17);
      s << "points " << q << " and " << p << " have the same global id " << ids[p]
        << " but lie at (" << y[0] << ", " << y[1] << ", " << y[2] << ") and (" << x[0] << ", "
        << x[1] << ", " << x[2] << "): the pieces of the mesh do not match";
      error = s.str();
      return grid;
    }
    to[p] = to[q];
  }
  auto merged = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(grid->GetPoints()->GetDataType());
  points->SetNumberOfPoints(kept);
  vtkPointData* in = grid->GetPointData();
  vtkPointData* out = merged->GetPointData();
  out->CopyAllOn(); // global and pedigree ids too, which CopyAllocate skips by default
  out->CopyAllocate(in, kept);
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (first[p] == p)
    {
      points->SetPoint(to[p], grid->GetPoint(p));
      out->CopyData(in, p, to[p]);
    }
  }
  merged->SetPoints(points);
  if (grid->GetCells())
  {
    vtkNew<vtkCellArray> cells;
    cells->DeepCopy(grid->GetCells());
    cells->Visit(RenumberConnectivity{ to });
    merged->SetCells(grid->GetCellTypesArray(), cells);
  }
  merged->GetCellData()->ShallowCopy(grid->GetCellData());
  merged->GetFieldData()->ShallowCopy(grid->GetFieldData());
  return merged;
}

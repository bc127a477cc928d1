#include "vtkParaAdaptMeshConverter.h"
#include "HugePages.h"

#include "Metric.h"
#include "Predicates.h"
#include "TetMesh.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

using paraadapt::Index;
using paraadapt::SymTensor;
using paraadapt::TetMesh;

namespace
{
/// Global ids read from an id array: 64-bit integer arrays as integers (through
/// a double, the ids of late levels, above 2^53, would collide), others
/// through the generic accessor.
class GlobalIdReader
{
public:
  explicit GlobalIdReader(vtkDataArray* ids)
    : Ids(ids)
    , LongLong(vtkAOSDataArrayTemplate<long long>::SafeDownCast(ids))
    , Long(vtkAOSDataArrayTemplate<long>::SafeDownCast(ids))
  {
  }
  long long operator()(vtkIdType i) const
  {
    return this->LongLong ? static_cast<long long>(this->LongLong->GetValue(i))
      : this->Long        ? static_cast<long long>(this->Long->GetValue(i))
                          : static_cast<long long>(this->Ids->GetComponent(i, 0));
  }

private:
  vtkDataArray* Ids;
  vtkAOSDataArrayTemplate<long long>* LongLong;
  vtkAOSDataArrayTemplate<long>* Long;
};

/// "point p" or "cell c" (`what` and `i`), with its global id when the input
/// has them (`ids`): under MPI `i` is the index in this rank's piece, which the
/// user cannot find.
std::string NameWithGlobalId(const char* what, vtkDataArray* ids, vtkIdType i)
{
  std::string name = std::string(what) + " " + std::to_string(i);
  if (ids && i < ids->GetNumberOfTuples())
    name += " (global id " + std::to_string(GlobalIdReader(ids)(i)) + ")";
  return name;
}

std::string PointName(vtkUnstructuredGrid* input, vtkIdType p)
{
  return NameWithGlobalId("point", input->GetPointData()->GetGlobalIds(), p);
}

std::string CellName(vtkUnstructuredGrid* input, vtkIdType c)
{
  return NameWithGlobalId("cell", input->GetCellData()->GetGlobalIds(), c);
}

bool ReadPoints(vtkUnstructuredGrid* input, TetMesh& mesh, std::string& error)
{
  const vtkIdType n = input->GetNumberOfPoints();
  if (mesh.coords.empty())
  {
    paraadapt::ReserveHuge(mesh.coords, 3 * static_cast<size_t>(n));
  }
  mesh.coords.resize(3 * static_cast<size_t>(n));
  if (n == 0)
  {
    return true;
  }
  const auto range = vtk::DataArrayValueRange<3>(input->GetPoints()->GetData());
  std::copy(range.begin(), range.end(), mesh.coords.begin());
  for (vtkIdType p = 0; p < n; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(mesh.coords[3 * p + k]))
      {
        error = PointName(input, p) + " has a non-finite coordinate";
        return false;
      }
    }
  }
  if (vtkDataArray* ids = input->GetPointData()->GetGlobalIds())
  {
    mesh.pointGlobalIds = vtkParaAdaptMeshConverter::ReadGlobalIds(ids, n);
  }
  return true;
}

const char* CellTypeName(int type)
{
  switch (type)
  {
    case VTK_VERTEX:
      return "vertex";
    case VTK_LINE:
      return "line";
    case VTK_QUAD:
      return "quad";
    case VTK_HEXAHEDRON:
      return "hexahedron";
    case VTK_WEDGE:
      return "wedge";
    case VTK_PYRAMID:
      return "pyramid";
    case VTK_POLYGON:
      return "polygon";
    case VTK_QUADRATIC_TETRA:
      return "quadratic tetrahedron";
    default:
      return "non-linear or other";
  }
}

/// The cells, read straight from the grid's arrays (types, offsets and
/// connectivity of 32- or 64-bit storage, an int `ref` array if there is one):
/// through vtkUnstructuredGrid's per-cell calls the conversion cost as much
/// as the partition it fed. Errors: the first cell of another type (or of a
/// size its type does not have), then the first naming a point that does not
/// exist. The cell ids are appended to `cellOfTet` and `cellOfTriangle`.
template <typename Id>
bool CopyCells(vtkUnstructuredGrid* input, const Id* offsets, const Id* connectivity,
  const unsigned char* types, vtkIdType cellCount, vtkIdType numberOfPoints, vtkDataArray* refs,
  TetMesh& mesh, std::string& error, std::vector<long long>* cellOfTet,
  std::vector<long long>* cellOfTriangle)
{
  size_t tets = 0;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    const int type = types[c];
    if (type != VTK_TETRA && type != VTK_TRIANGLE)
    {
      std::ostringstream s;
      s << CellName(input, c) << " is a " << CellTypeName(type) << " (VTK type " << type
        << "): only tetrahedra (VTK_TETRA) and triangles (VTK_TRIANGLE) are accepted";
      error = s.str();
      return false;
    }
    const Id size = offsets[c + 1] - offsets[c];
    if (size != (type == VTK_TETRA ? 4 : 3))
    {
      error = CellName(input, c) + " has " + std::to_string(size) +
        " points, not as many as its type";
      return false;
    }
    tets += type == VTK_TETRA;
  }
  for (Id i = offsets[0]; i < offsets[cellCount]; ++i)
  {
    if (connectivity[i] < 0 || connectivity[i] >= numberOfPoints)
    {
      const vtkIdType c = std::upper_bound(offsets, offsets + cellCount + 1, i) - offsets - 1;
      error = CellName(input, c) + " refers to point " +
        std::to_string(connectivity[i]) + ", which does not exist";
      return false;
    }
  }
  auto* intRefs = vtkAOSDataArrayTemplate<int>::SafeDownCast(refs);
  const int* refValues =
    intRefs && intRefs->GetNumberOfComponents() == 1 ? intRefs->GetPointer(0) : nullptr;
  const auto refOf = [&](vtkIdType c) {
    return refValues ? refValues[c] : refs ? static_cast<int>(refs->GetComponent(c, 0)) : 0;
  };
  const size_t triangles = static_cast<size_t>(cellCount) - tets;
  size_t t = mesh.tetRefs.size(), s = mesh.triRefs.size();
  if (t == 0)
  {
    paraadapt::ReserveHuge(mesh.tetVertices, 4 * tets);
  }
  mesh.tetVertices.resize(4 * (t + tets));
  mesh.tetRefs.resize(t + tets);
  mesh.triVertices.resize(3 * (s + triangles));
  mesh.triRefs.resize(s + triangles);
  const size_t tetBase = cellOfTet ? cellOfTet->size() - t : 0;
  const size_t triangleBase = cellOfTriangle ? cellOfTriangle->size() - s : 0;
  if (cellOfTet)
  {
    cellOfTet->resize(cellOfTet->size() + tets);
  }
  if (cellOfTriangle)
  {
    cellOfTriangle->resize(cellOfTriangle->size() + triangles);
  }
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    const Id* v = connectivity + offsets[c];
    if (types[c] == VTK_TETRA)
    {
      for (int k = 0; k < 4; ++k)
      {
        mesh.tetVertices[4 * t + k] = static_cast<Index>(v[k]);
      }
      mesh.tetRefs[t] = refOf(c);
      if (cellOfTet)
      {
        (*cellOfTet)[tetBase + t] = c;
      }
      ++t;
    }
    else
    {
      for (int k = 0; k < 3; ++k)
      {
        mesh.triVertices[3 * s + k] = static_cast<Index>(v[k]);
      }
      mesh.triRefs[s] = refOf(c);
      if (cellOfTriangle)
      {
        (*cellOfTriangle)[triangleBase + s] = c;
      }
      ++s;
    }
  }
  return true;
}

bool ReadCells(vtkUnstructuredGrid* input, TetMesh& mesh, std::string& error,
  std::vector<long long>* cellOfTet, std::vector<long long>* cellOfTriangle)
{
  vtkDataArray* refs = input->GetCellData()->GetArray(vtkParaAdaptMeshConverter::RefArrayName());
  const vtkIdType cellCount = input->GetNumberOfCells();
  vtkCellArray* cells = input->GetCells();
  vtkUnsignedCharArray* types = input->GetCellTypesArray();
  if (cellCount == 0 || !cells || !types)
  {
    return true;
  }
  if (cells->IsStorage64Bit())
  {
    return CopyCells(input, cells->GetOffsetsArray64()->GetPointer(0),
      cells->GetConnectivityArray64()->GetPointer(0), types->GetPointer(0), cellCount,
      input->GetNumberOfPoints(), refs, mesh, error, cellOfTet, cellOfTriangle);
  }
  return CopyCells(input, cells->GetOffsetsArray32()->GetPointer(0),
    cells->GetConnectivityArray32()->GetPointer(0), types->GetPointer(0), cellCount,
    input->GetNumberOfPoints(), refs, mesh, error, cellOfTet, cellOfTriangle);
}

bool CheckPositiveTets(vtkUnstructuredGrid* input, const TetMesh& mesh, std::string& error)
{
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Index* v = mesh.Tet(t);
    if (paraadapt::Orient3d(mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]),
          mesh.PointPtr(v[3])) <= 0)
    {
      // The input's cell id: triangles may come before and between the tets.
      vtkIdType cell = -1;
      for (Index seen = -1; seen < t;)
      {
        ++cell;
        seen += input->GetCellType(cell) == VTK_TETRA;
      }
      error = CellName(input, cell) + " (tetrahedron " + std::to_string(t) +
        ") is inverted or flat (non-positive volume)";
      return false;
    }
  }
  return true;
}
} // namespace

bool vtkParaAdaptMeshConverter::ConvertMetric(vtkDataArray* metric, std::vector<double>& out,
  std::string& error, vtkUnstructuredGrid* namingInput)
{
  const auto pointName = [namingInput](vtkIdType p) {
    return namingInput ? PointName(namingInput, p) : "point " + std::to_string(p);
  };
  const int nc = metric->GetNumberOfComponents();
  if (nc != 1 && nc != 6 && nc != 9)
  {
    error = std::string("metric array '") + (metric->GetName() ? metric->GetName() : "") +
      "' has " + std::to_string(nc) +
      " components; expected 6 (XX, YY, ZZ, XY, YZ, XZ), 9 (full tensor) or 1 (size)";
    return false;
  }
  const vtkIdType n = metric->GetNumberOfTuples();
  out.resize(6 * static_cast<size_t>(n));
  double tuple[9];
  for (vtkIdType p = 0; p < n; ++p)
  {
    metric->GetTuple(p, tuple);
    SymTensor m;
    if (nc == 1)
    {
      if (!(tuple[0] > 0) || !std::isfinite(tuple[0]))
      {
        error = "metric size at " + pointName(p) + " is not a positive finite number";
        return false;
      }
      m = paraadapt::IsotropicMetric(tuple[0]);
    }
    else if (nc == 6)
    {
      std::copy(tuple, tuple + 6, m.begin());
    }
    else
    {
      // A full tensor must be symmetric (to rounding): symmetrising a
      // non-symmetric one would remesh to a metric the user did not give.
      double scale = 0.0;
      for (int k = 0; k < 9; ++k)
        scale = std::max(scale, std::fabs(tuple[k]));
      const int pairs[3][2] = { { 1, 3 }, { 2, 6 }, { 5, 7 } };
      for (const auto& pair : pairs)
        if (std::fabs(tuple[pair[0]] - tuple[pair[1]]) > 1e-9 * scale)
        {
          error = "metric at " + pointName(p) + " is not symmetric (" + std::to_string(tuple[pair[0]]) +
            " against " + std::to_string(tuple[pair[1]]) + ")";
          return false;
        }
      m = paraadapt::FromFullMatrix(tuple);
    }
    if (!paraadapt::IsSymmetricPositiveDefinite(m))
    {
      error = "metric at " + pointName(p) +
        " is not symmetric positive definite (a zero, negative, NaN or infinite eigenvalue)";
      return false;
    }
    std::copy(m.begin(), m.end(), out.begin() + 6 * p);
  }
  return true;
}

bool vtkParaAdaptMeshConverter::ToTetMesh(vtkUnstructuredGrid* input, vtkDataArray* metric,
  const Options& options, TetMesh& mesh, std::string& error, std::vector<long long>* cellOfTet,
  std::vector<long long>* cellOfTriangle)
{
  mesh.Clear();
  if (!ReadPoints(input, mesh, error) ||
    !ReadCells(input, mesh, error, cellOfTet, cellOfTriangle))
  {
    return false;
  }
  if (metric)
  {
    if (metric->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      error = "metric array has " + std::to_string(metric->GetNumberOfTuples()) +
        " tuples for " + std::to_string(input->GetNumberOfPoints()) + " points";
      return false;
    }
    if (!ConvertMetric(metric, mesh.metric, error, input))
    {
      return false;
    }
  }
  if (options.requirePositiveTets && !CheckPositiveTets(input, mesh, error))
  {
    return false;
  }
  if (options.deriveBoundaryTriangles && mesh.NumberOfTriangles() == 0 && mesh.NumberOfTets() > 0)
  {
    mesh.BuildAdjacency();
    const Index added = mesh.AddMissingBoundaryTriangles(0);
    if (cellOfTriangle)
    {
      cellOfTriangle->resize(cellOfTriangle->size() + added, -1);
    }
  }
  return true;
}

std::vector<long long> vtkParaAdaptMeshConverter::GlobalIdsOfTets(
  vtkUnstructuredGrid* input, const std::vector<long long>& cellOfTet, TetMesh& mesh)
{
  if (mesh.pointGlobalIds.empty())
  {
    mesh.pointGlobalIds.resize(mesh.NumberOfPoints());
    std::iota(mesh.pointGlobalIds.begin(), mesh.pointGlobalIds.end(), 0);
  }
  std::vector<long long> tetIds(cellOfTet.begin(), cellOfTet.end()); // the cell ids if no array
  if (vtkDataArray* cellIds = input->GetCellData()->GetGlobalIds())
  {
    const GlobalIdReader id(cellIds);
    for (long long& tetId : tetIds)
    {
      tetId = id(tetId);
    }
  }
  return tetIds;
}

std::vector<std::int64_t> vtkParaAdaptMeshConverter::ReadGlobalIds(
  vtkDataArray* ids, vtkIdType count)
{
  std::vector<std::int64_t> out(static_cast<std::size_t>(count));
  const GlobalIdReader id(ids);
  for (vtkIdType i = 0; i < count; ++i)
  {
    out[i] = id(i);
  }
  return out;
}

void vtkParaAdaptMeshConverter::SizeForFilling(vtkDataArray* array, vtkIdType tuples)
{
  array->SetNumberOfTuples(tuples);
  if (tuples > 0)
  {
    paraadapt::AdviseHugePages(array->GetVoidPointer(0),
      static_cast<size_t>(tuples) * array->GetNumberOfComponents() * array->GetDataTypeSize());
  }
}

void vtkParaAdaptMeshConverter::FromTetMesh(const TetMesh& mesh, vtkUnstructuredGrid* output)
{
  output->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  SizeForFilling(coords, mesh.NumberOfPoints());
  std::copy(mesh.coords.begin(), mesh.coords.end(), coords->GetPointer(0));
  points->SetData(coords);
  output->SetPoints(points);

  const vtkIdType nt = mesh.NumberOfTets();
  const vtkIdType ns = mesh.NumberOfTriangles();
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkUnsignedCharArray> types;
  vtkNew<vtkIntArray> refs;
  refs->SetName(RefArrayName());
  SizeForFilling(offsets, nt + ns + 1);
  SizeForFilling(connectivity, 4 * nt + 3 * ns);
  SizeForFilling(types, nt + ns);
  SizeForFilling(refs, nt + ns);
  vtkIdType cell = 0;
  vtkIdType at = 0;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
    {
      continue;
    }
    offsets->SetValue(cell, at);
    for (int k = 0; k < 4; ++k)
    {
      connectivity->SetValue(at++, mesh.Tet(t)[k]);
    }
    types->SetValue(cell, VTK_TETRA);
    refs->SetValue(cell++, mesh.tetRefs[t]);
  }
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s))
    {
      continue;
    }
    offsets->SetValue(cell, at);
    for (int k = 0; k < 3; ++k)
    {
      connectivity->SetValue(at++, mesh.Triangle(s)[k]);
    }
    types->SetValue(cell, VTK_TRIANGLE);
    refs->SetValue(cell++, mesh.triRefs[s]);
  }
  offsets->SetValue(cell, at);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetCells(types, cells);
  output->GetCellData()->AddArray(refs);

  if (mesh.HasMetric())
  {
    vtkNew<vtkDoubleArray> metric;
    metric->SetName(MetricArrayName());
    metric->SetNumberOfComponents(6);
    SizeForFilling(metric, mesh.NumberOfPoints());
    std::copy(mesh.metric.begin(), mesh.metric.end(), metric->GetPointer(0));
    output->GetPointData()->SetTensors(metric);
  }
  if (!mesh.pointGlobalIds.empty())
  {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName("GlobalPointIds");
    SizeForFilling(ids, mesh.NumberOfPoints());
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      ids->SetValue(p, mesh.pointGlobalIds[p]);
    }
    output->GetPointData()->SetGlobalIds(ids);
  }
}

std::string vtkParaAdaptMeshConverter::CellName(vtkUnstructuredGrid* input, vtkIdType c)
{
  return ::CellName(input, c);
}

std::string vtkParaAdaptMeshConverter::SelectedArrayName(vtkAlgorithm* algorithm, int index)
{
  vtkInformation* selection = algorithm->GetInputArrayInformation(index);
  return selection && selection->Has(vtkDataObject::FIELD_NAME())
    ? selection->Get(vtkDataObject::FIELD_NAME())
    : "";
}

std::string vtkParaAdaptMeshConverter::ArraySizeError(
  vtkDataArray* array, const char* role, vtkIdType expected, const char* entity)
{
  if (array->GetNumberOfTuples() == expected)
    return "";
  return std::string("the ") + role + " array '" + (array->GetName() ? array->GetName() : "") +
    "' has " + std::to_string(array->GetNumberOfTuples()) + " values for " +
    std::to_string(expected) + " " + entity + "s: it must be a " + entity + " array";
}

bool vtkParaAdaptMeshConverter::TetParts(vtkUnstructuredGrid* input, vtkDataArray* partition,
  const std::vector<long long>& cellOfTet, std::vector<int>& part, std::string& error)
{
  error = ArraySizeError(partition, "partition", input->GetNumberOfCells(), "cell");
  if (!error.empty())
    return false;
  part.assign(cellOfTet.size(), -1);
  // MeshPartition's array is one int per cell: read it directly (a virtual
  // GetComponent per cell cost about 30 ms on 4 M tets); other arrays are
  // checked value by value.
  auto* ints = vtkAOSDataArrayTemplate<int>::SafeDownCast(partition);
  const int* values = ints && ints->GetNumberOfComponents() == 1 ? ints->GetPointer(0) : nullptr;
  for (std::size_t t = 0; t < cellOfTet.size(); ++t)
  {
    const double value =
      values ? values[cellOfTet[t]] : partition->GetComponent(cellOfTet[t], 0);
    if (!(value >= 0 && value <= VTK_INT_MAX && value == std::floor(value)))
    {
      std::ostringstream message;
      message << CellName(input, cellOfTet[t]) << " has no part (partition " << value
              << "): parts are integers >= 0";
      error = message.str();
      return false;
    }
    part[t] = static_cast<int>(value);
  }
  return true;
}

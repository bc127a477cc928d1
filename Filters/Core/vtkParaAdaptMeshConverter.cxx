#include "vtkParaAdaptMeshConverter.h"

#include "Metric.h"
#include "Predicates.h"
#include "TetMesh.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <numeric>
#include <sstream>

using paraadapt::Index;
using paraadapt::SymTensor;
using paraadapt::TetMesh;

namespace
{
bool ReadPoints(vtkUnstructuredGrid* input, TetMesh& mesh, std::string& error)
{
  const vtkIdType n = input->GetNumberOfPoints();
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
        error = "point " + std::to_string(p) + " has a non-finite coordinate";
        return false;
      }
    }
  }
  if (vtkDataArray* ids = input->GetPointData()->GetGlobalIds())
  {
    mesh.pointGlobalIds.resize(static_cast<size_t>(n));
    // 64-bit integer ids are read as integers: through a double, the ids of
    // late levels (above 2^53) would collide.
    auto* ll = vtkAOSDataArrayTemplate<long long>::SafeDownCast(ids);
    auto* l = vtkAOSDataArrayTemplate<long>::SafeDownCast(ids);
    for (vtkIdType p = 0; p < n; ++p)
    {
      mesh.pointGlobalIds[p] = ll ? static_cast<paraadapt::GlobalId>(ll->GetValue(p))
        : l                       ? static_cast<paraadapt::GlobalId>(l->GetValue(p))
                                  : static_cast<paraadapt::GlobalId>(ids->GetComponent(p, 0));
    }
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

bool ReadCells(vtkUnstructuredGrid* input, TetMesh& mesh, std::string& error,
  std::vector<long long>* cellOfTet, std::vector<long long>* cellOfTriangle)
{
  vtkDataArray* refs = input->GetCellData()->GetArray(vtkParaAdaptMeshConverter::RefArrayName());
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  // Reserved once: growing these arrays tet by tet copies them again and again.
  const size_t cellCount = static_cast<size_t>(input->GetNumberOfCells());
  mesh.tetVertices.reserve(4 * cellCount);
  mesh.tetRefs.reserve(cellCount);
  if (cellOfTet)
  {
    cellOfTet->reserve(cellCount);
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkCellArray* cells = input->GetCells();
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    if (type != VTK_TETRA && type != VTK_TRIANGLE)
    {
      std::ostringstream s;
      s << "cell " << c << " is a " << CellTypeName(type) << " (VTK type " << type
        << "): only tetrahedra (VTK_TETRA) and triangles (VTK_TRIANGLE) are accepted";
      error = s.str();
      return false;
    }
    cells->GetCellAtId(c, npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      if (pts[k] < 0 || pts[k] >= numberOfPoints)
      {
        error = "cell " + std::to_string(c) + " refers to point " + std::to_string(pts[k]) +
          ", which does not exist";
        return false;
      }
    }
    const int ref = refs ? static_cast<int>(refs->GetComponent(c, 0)) : 0;
    if (type == VTK_TETRA)
    {
      mesh.AddTet(static_cast<Index>(pts[0]), static_cast<Index>(pts[1]),
        static_cast<Index>(pts[2]), static_cast<Index>(pts[3]), ref);
      if (cellOfTet)
      {
        cellOfTet->push_back(c);
      }
    }
    else
    {
      mesh.AddTriangle(
        static_cast<Index>(pts[0]), static_cast<Index>(pts[1]), static_cast<Index>(pts[2]), ref);
      if (cellOfTriangle)
      {
        cellOfTriangle->push_back(c);
      }
    }
  }
  return true;
}

bool CheckPositiveTets(const TetMesh& mesh, std::string& error)
{
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Index* v = mesh.Tet(t);
    if (paraadapt::Orient3d(mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]),
          mesh.PointPtr(v[3])) <= 0)
    {
      error = "tetrahedron " + std::to_string(t) + " is inverted or flat (non-positive volume)";
      return false;
    }
  }
  return true;
}
} // namespace

bool vtkParaAdaptMeshConverter::ConvertMetric(
  vtkDataArray* metric, std::vector<double>& out, std::string& error)
{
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
        error = "metric size at point " + std::to_string(p) + " is not a positive finite number";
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
      m = paraadapt::FromFullMatrix(tuple);
    }
    if (!paraadapt::IsSymmetricPositiveDefinite(m))
    {
      error = "metric at point " + std::to_string(p) +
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
    if (!ConvertMetric(metric, mesh.metric, error))
    {
      return false;
    }
  }
  if (options.requirePositiveTets && !CheckPositiveTets(mesh, error))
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
  std::vector<long long> tetIds;
  tetIds.reserve(cellOfTet.size());
  vtkDataArray* cellIds = input->GetCellData()->GetGlobalIds();
  for (long long cell : cellOfTet)
  {
    tetIds.push_back(cellIds ? static_cast<long long>(cellIds->GetComponent(cell, 0)) : cell);
  }
  return tetIds;
}

void vtkParaAdaptMeshConverter::FromTetMesh(const TetMesh& mesh, vtkUnstructuredGrid* output)
{
  output->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(mesh.NumberOfPoints());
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
  offsets->SetNumberOfTuples(nt + ns + 1);
  connectivity->SetNumberOfTuples(4 * nt + 3 * ns);
  types->SetNumberOfTuples(nt + ns);
  refs->SetNumberOfTuples(nt + ns);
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
    metric->SetNumberOfTuples(mesh.NumberOfPoints());
    std::copy(mesh.metric.begin(), mesh.metric.end(), metric->GetPointer(0));
    output->GetPointData()->SetTensors(metric);
  }
  if (!mesh.pointGlobalIds.empty())
  {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName("GlobalPointIds");
    ids->SetNumberOfTuples(mesh.NumberOfPoints());
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      ids->SetValue(p, mesh.pointGlobalIds[p]);
    }
    output->GetPointData()->SetGlobalIds(ids);
  }
}

#include "FilterTestUtilities.h"

#include "AnalyticMetric.h"
#include "MeshFixtures.h"
#include "TetMesh.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <vector>

namespace paraadapt_test
{
vtkSmartPointer<vtkUnstructuredGrid> MakeCube(int n)
{
  paraadapt::TetMesh mesh = paraadapt::MakeCubeMesh(n);
  mesh.metric.resize(2 * mesh.coords.size());
  for (paraadapt::Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const paraadapt::SymTensor m =
      paraadapt::EvaluateAnalyticMetric(paraadapt::AnalyticMetricKind::CubeLinear, mesh.PointPtr(p));
    std::copy(m.begin(), m.end(), mesh.metric.begin() + 6 * p);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkParaAdaptMeshConverter::FromTetMesh(mesh, grid);
  return grid;
}

struct MessageCapture::Impl
{
  vtkAlgorithm* Algorithm;
  vtkNew<vtkCallbackCommand> Callback;
  std::string Errors, Warnings;
  unsigned long ErrorTag = 0, WarningTag = 0, ExecutiveTag = 0;
};

MessageCapture::MessageCapture(vtkAlgorithm* algorithm)
  : P(new Impl)
{
  this->P->Algorithm = algorithm;
  this->P->Callback->SetClientData(this->P);
  this->P->Callback->SetCallback([](vtkObject*, unsigned long event, void* clientData, void* callData) {
    auto* impl = static_cast<Impl*>(clientData);
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    (event == vtkCommand::WarningEvent ? impl->Warnings : impl->Errors) += text + "\n";
  });
  this->P->ErrorTag = algorithm->AddObserver(vtkCommand::ErrorEvent, this->P->Callback);
  this->P->WarningTag = algorithm->AddObserver(vtkCommand::WarningEvent, this->P->Callback);
  // The executive reports the failed request; keep it quiet too.
  this->P->ExecutiveTag =
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->P->Callback);
}

MessageCapture::~MessageCapture()
{
  this->P->Algorithm->RemoveObserver(this->P->ErrorTag);
  this->P->Algorithm->RemoveObserver(this->P->WarningTag);
  this->P->Algorithm->GetExecutive()->RemoveObserver(this->P->ExecutiveTag);
  delete this->P;
}

const std::string& MessageCapture::Errors() const
{
  return this->P->Errors;
}

const std::string& MessageCapture::Warnings() const
{
  return this->P->Warnings;
}
void InvertCell(vtkUnstructuredGrid* grid, vtkIdType c)
{
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  grid->GetCellPoints(c, n, ids);
  const vtkIdType swapped[4] = { ids[1], ids[0], ids[2], ids[3] };
  grid->ReplaceCell(c, 4, swapped);
}
void NumberPoints(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalPointIds");
  ids->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
    ids->SetValue(p, p);
  grid->GetPointData()->SetGlobalIds(ids);
}

vtkSmartPointer<vtkUnstructuredGrid> MakeSeamed(vtkUnstructuredGrid* cube)
{
  const vtkIdType np = cube->GetNumberOfPoints(), nc = cube->GetNumberOfCells();
  vtkIdType tets = 0;
  for (vtkIdType c = 0; c < nc; ++c)
    tets += cube->GetCellType(c) == VTK_TETRA;
  std::vector<vtkIdType> local[2] = { std::vector<vtkIdType>(np, -1),
    std::vector<vtkIdType>(np, -1) };
  std::vector<vtkIdType> original; // per seamed point
  std::vector<int> pieceOf(nc, -1);
  vtkIdType seenTets = 0;
  for (int pass = 0; pass < 2; ++pass) // tets first, then the triangles
  {
    for (vtkIdType c = 0; c < nc; ++c)
    {
      const bool tet = cube->GetCellType(c) == VTK_TETRA;
      if (tet != (pass == 0))
        continue;
      vtkNew<vtkIdList> ids;
      cube->GetCellPoints(c, ids);
      int piece = tet ? (seenTets++ < tets / 2 ? 0 : 1) : 0;
      if (!tet)
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
          piece = local[0][ids->GetId(k)] < 0 ? 1 : piece;
      pieceOf[c] = piece;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        if (local[piece][ids->GetId(k)] < 0)
        {
          local[piece][ids->GetId(k)] = static_cast<vtkIdType>(original.size());
          original.push_back(ids->GetId(k));
        }
    }
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  grid->GetPointData()->CopyAllOn(); // the global ids too
  grid->GetPointData()->CopyAllocate(cube->GetPointData(), original.size());
  for (std::size_t p = 0; p < original.size(); ++p)
  {
    points->InsertNextPoint(cube->GetPoint(original[p]));
    grid->GetPointData()->CopyData(cube->GetPointData(), original[p], p);
  }
  grid->SetPoints(points);
  grid->Allocate(nc);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    vtkNew<vtkIdList> ids;
    cube->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      ids->SetId(k, local[pieceOf[c]][ids->GetId(k)]);
    grid->InsertNextCell(cube->GetCellType(c), ids);
  }
  grid->GetCellData()->ShallowCopy(cube->GetCellData());
  return grid;
}
} // namespace paraadapt_test

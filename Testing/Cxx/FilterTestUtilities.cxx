#include "FilterTestUtilities.h"

#include "AnalyticMetric.h"
#include "MeshFixtures.h"
#include "TetMesh.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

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
} // namespace paraadapt_test

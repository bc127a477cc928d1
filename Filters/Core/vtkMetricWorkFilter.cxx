#include "vtkMetricWorkFilter.h"

#include "TetMesh.h"
#include "Work.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSMPTools.h>
#include <vtkUnstructuredGrid.h>

#include <vector>

vtkStandardNewMacro(vtkMetricWorkFilter);

vtkMetricWorkFilter::vtkMetricWorkFilter()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkParaAdaptMeshConverter::MetricArrayName());
}

int vtkMetricWorkFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (input->GetNumberOfCells() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  vtkDataArray* metric = this->GetInputArrayToProcess(0, inputVector);
  if (!metric)
  {
    vtkErrorMacro("no metric point array: set the input array to a 1-, 6- or 9-component point array");
    return 0;
  }
  paraadapt::TetMesh mesh;
  std::string error;
  std::vector<long long> cellOfTet, cellOfTriangle;
  vtkParaAdaptMeshConverter::Options options;
  options.deriveBoundaryTriangles = false; // work goes to the cells the user has
  options.requirePositiveTets = true;      // an inverted tet has no meaningful work
  if (!vtkParaAdaptMeshConverter::ToTetMesh(
        input, metric, options, mesh, error, &cellOfTet, &cellOfTriangle))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const auto mode = static_cast<paraadapt::WorkMode>(this->Mode);
  std::vector<double> tetWork(cellOfTet.size()), triangleWork(cellOfTriangle.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(tetWork.size()), [&](vtkIdType b, vtkIdType e) {
    paraadapt::ComputeTetWork(mesh, mode, static_cast<paraadapt::Index>(b),
      static_cast<paraadapt::Index>(e), tetWork.data());
  });
  this->UpdateProgress(0.8);
  vtkSMPTools::For(0, static_cast<vtkIdType>(triangleWork.size()), [&](vtkIdType b, vtkIdType e) {
    paraadapt::ComputeTriangleWork(mesh, mode, static_cast<paraadapt::Index>(b),
      static_cast<paraadapt::Index>(e), triangleWork.data());
  });

  vtkNew<vtkDoubleArray> work;
  work->SetName("work");
  work->SetNumberOfTuples(input->GetNumberOfCells());
  for (size_t t = 0; t < cellOfTet.size(); ++t)
  {
    work->SetValue(cellOfTet[t], tetWork[t]);
  }
  for (size_t s = 0; s < cellOfTriangle.size(); ++s)
  {
    work->SetValue(cellOfTriangle[s], triangleWork[s]);
  }
  output->ShallowCopy(input);
  output->GetCellData()->AddArray(work);
  // Active scalars: MeshPartition's picker defaults to it.
  output->GetCellData()->SetActiveScalars("work");
  return 1;
}

void vtkMetricWorkFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << paraadapt::WorkModeName(static_cast<paraadapt::WorkMode>(this->Mode))
     << "\n";
}

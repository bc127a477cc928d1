#include "vtkMeditWriter.h"

#include "MeditIO.h"
#include "TetMesh.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkAppendFilter.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>
#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <string>

vtkStandardNewMacro(vtkMeditWriter);

namespace
{
bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Temporary name in the same directory, so that the final rename is atomic.
std::string Partial(const std::string& name)
{
  const size_t dot = name.rfind('.');
  return name.substr(0, dot) + ".partial" + name.substr(dot);
}
} // namespace

vtkMeditWriter::vtkMeditWriter()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkParaAdaptMeshConverter::MetricArrayName());
}

vtkMeditWriter::~vtkMeditWriter()
{
  this->SetFileName(nullptr);
}

int vtkMeditWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

void vtkMeditWriter::WriteData()
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::SafeDownCast(this->GetInput());
  const std::string name = this->FileName ? this->FileName : "";
  const bool binary = EndsWith(name, ".meshb");
  if (!input || (!binary && !EndsWith(name, ".mesh")))
  {
    vtkErrorMacro("file name '" << name << "' does not end in .mesh or .meshb");
    return;
  }
  // Pieces gathered from several ranks repeat their shared points: merge them
  // by global id, or the file would describe a mesh cut along the pieces.
  vtkSmartPointer<vtkUnstructuredGrid> merged = input;
  if (input->GetPointData()->GetGlobalIds())
  {
    vtkNew<vtkAppendFilter> append;
    append->MergePointsOn();
    append->AddInputData(input);
    append->Update();
    merged = append->GetOutput();
  }
  input = merged;
  vtkDataArray* metric = this->WriteSolution ? this->GetInputArrayToProcess(0, input) : nullptr;
  paraadapt::TetMesh mesh;
  std::string error;
  vtkParaAdaptMeshConverter::Options options;
  options.deriveBoundaryTriangles = false;
  if (!vtkParaAdaptMeshConverter::ToTetMesh(input, metric, options, mesh, error))
  {
    vtkErrorMacro("cannot write " << name << ": " << error);
    return;
  }
  const std::string solName = name.substr(0, name.rfind('.')) + (binary ? ".solb" : ".sol");
  const std::string meshPart = Partial(name), solPart = Partial(solName);
  bool ok = paraadapt::WriteMeditMesh(meshPart, mesh, error);
  if (ok && mesh.HasMetric())
  {
    std::vector<paraadapt::MeditSolution> fields(1);
    fields[0].numberOfComponents = 6;
    fields[0].values = mesh.metric;
    ok = paraadapt::WriteMeditSolution(solPart, fields, mesh.NumberOfPoints(), error);
  }
  // The pair replaces the previous one whole or not at all: the previous
  // mesh waits aside until the new solution is in place too.
  const std::string previous = name + ".previous";
  const bool hadMesh = ok && vtksys::SystemTools::FileExists(name, true);
  if (hadMesh && std::rename(name.c_str(), previous.c_str()) != 0)
  {
    ok = false;
    error = "cannot move the previous " + name + " aside";
  }
  if (ok && std::rename(meshPart.c_str(), name.c_str()) != 0)
  {
    ok = false;
    error = "cannot rename the temporary mesh into place";
    if (hadMesh)
      std::rename(previous.c_str(), name.c_str());
  }
  if (ok && mesh.HasMetric() && std::rename(solPart.c_str(), solName.c_str()) != 0)
  {
    ok = false;
    error = "cannot rename the temporary solution into place";
    std::remove(name.c_str());
    if (hadMesh)
      std::rename(previous.c_str(), name.c_str());
  }
  if (!ok)
  {
    vtksys::SystemTools::RemoveFile(meshPart);
    vtksys::SystemTools::RemoveFile(solPart);
    vtkErrorMacro("cannot write " << name << ": " << error);
    return;
  }
  if (hadMesh)
    vtksys::SystemTools::RemoveFile(previous);
  // Written without a metric over a mesh that had one: the reader would
  // attach the old solution to the new mesh.
  if (hadMesh && !mesh.HasMetric() && vtksys::SystemTools::FileExists(solName, true))
  {
    vtksys::SystemTools::RemoveFile(solName);
    vtkWarningMacro("removed " << solName << ", the solution of the mesh " << name
                               << " replaced (this one is written without a metric)");
  }
}

void vtkMeditWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "WriteSolution: " << this->WriteSolution << "\n";
}

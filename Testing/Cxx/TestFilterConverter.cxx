// vtkParaAdaptMeshConverter: what a round trip through VTK keeps exactly.
#include "MeshFixtures.h"
#include "TetMesh.h"
#include "vtkParaAdaptMeshConverter.h"

#include <vtkDoubleArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cstdint>

TEST(Converter, GlobalIdsAboveTwoToThe53SurviveExactly)
{
  // The ids the parallel loop gives new points of late levels: neighbours
  // above 2^53 differ by 1, which a double cannot hold.
  paraadapt::TetMesh mesh = paraadapt::MakeCubeMesh(1);
  const std::int64_t base = (std::int64_t(1) << 60) + 1;
  mesh.pointGlobalIds.resize(mesh.NumberOfPoints());
  for (paraadapt::Index p = 0; p < mesh.NumberOfPoints(); ++p)
    mesh.pointGlobalIds[p] = base + p;
  vtkNew<vtkUnstructuredGrid> grid;
  vtkParaAdaptMeshConverter::FromTetMesh(mesh, grid);
  paraadapt::TetMesh back;
  std::string error;
  ASSERT_TRUE(vtkParaAdaptMeshConverter::ToTetMesh(
    grid, nullptr, vtkParaAdaptMeshConverter::Options(), back, error))
    << error;
  ASSERT_EQ(back.pointGlobalIds.size(), mesh.pointGlobalIds.size());
  for (std::size_t p = 0; p < mesh.pointGlobalIds.size(); ++p)
    EXPECT_EQ(back.pointGlobalIds[p], mesh.pointGlobalIds[p]) << "point " << p;

  // The same from a user's vtkLongLongArray.
  vtkNew<vtkLongLongArray> ids;
  ids->SetName("ids");
  ids->SetNumberOfTuples(mesh.NumberOfPoints());
  for (paraadapt::Index p = 0; p < mesh.NumberOfPoints(); ++p)
    ids->SetValue(p, base + 2 * p);
  grid->GetPointData()->SetGlobalIds(ids);
  ASSERT_TRUE(vtkParaAdaptMeshConverter::ToTetMesh(
    grid, nullptr, vtkParaAdaptMeshConverter::Options(), back, error))
    << error;
  for (paraadapt::Index p = 0; p < mesh.NumberOfPoints(); ++p)
    EXPECT_EQ(back.pointGlobalIds[p], base + 2 * p) << "point " << p;
}

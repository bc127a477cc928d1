// Fixtures and error capture for the VTK filter tests.
#ifndef FilterTestUtilities_h
#define FilterTestUtilities_h

#include <vtkSmartPointer.h>

#include <string>

class vtkAlgorithm;
class vtkUnstructuredGrid;

namespace paraadapt_test
{
/// The unit cube cut into 6 n^3 tets with boundary triangles, and the
/// cube-linear metric as the point array `metric`.
vtkSmartPointer<vtkUnstructuredGrid> MakeCube(int n);

/// Global point ids 0..n-1 on `grid` (vtkIdTypeArray GlobalPointIds).
void NumberPoints(vtkUnstructuredGrid* grid);

/// `cube` (with global point ids) as two pieces appended without merging, as
/// ParaView's reader gives a two-piece .pvtu on one rank: the first half of
/// the tets and the rest, each with its own copy of the points it uses (same
/// ids), the triangles with a piece holding their points. Cells keep their
/// order; the seam between the pieces is a plane of the cube's grid.
vtkSmartPointer<vtkUnstructuredGrid> MakeSeamed(vtkUnstructuredGrid* cube);

/// Swaps the first two points of cell `c` (a tet): it becomes inverted.
void InvertCell(vtkUnstructuredGrid* grid, vtkIdType c);

/// Collects the error and warning messages of one algorithm instead of printing them.
class MessageCapture
{
public:
  explicit MessageCapture(vtkAlgorithm* algorithm);
  ~MessageCapture();
  const std::string& Errors() const;
  const std::string& Warnings() const;

private:
  struct Impl;
  Impl* P;
};
} // namespace paraadapt_test

#endif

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

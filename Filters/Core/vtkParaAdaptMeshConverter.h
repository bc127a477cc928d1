/**
 * @class vtkParaAdaptMeshConverter
 * @brief Converts between vtkUnstructuredGrid and the kernel's TetMesh.
 *
 * The conventions of every ParaAdapt filter live here:
 * - volume cells are VTK_TETRA, surface cells VTK_TRIANGLE; any other cell
 *   type is an error naming the first offending cell;
 * - an integer cell array `ref` holds the region (tets) or surface (triangles)
 *   reference; missing, it is 0;
 * - a tets-only input gets its boundary triangles derived (ref 0);
 * - the metric is a point array of 6 components (XX, YY, ZZ, XY, YZ, XZ),
 *   9 components (a full symmetric matrix) or 1 component (a size h, M = h^-2 I),
 *   and must be symmetric positive definite at every point;
 * - point global ids (vtkPointData::GetGlobalIds) are carried over.
 */
#ifndef vtkParaAdaptMeshConverter_h
#define vtkParaAdaptMeshConverter_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro
#include "vtkType.h"                    // for vtkIdType

#include <cstdint>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkUnstructuredGrid;

namespace paraadapt
{
class TetMesh;
}

class PARAADAPTFILTERSCORE_EXPORT vtkParaAdaptMeshConverter
{
public:
  /// The name of the reference cell array.
  static const char* RefArrayName() { return "ref"; }
  /// The default name of the metric point array.
  static const char* MetricArrayName() { return "metric"; }

  struct Options
  {
    bool deriveBoundaryTriangles = true;
    bool requirePositiveTets = false;
  };

  /**
   * Fills `mesh` from `input` and, when `metric` is not null, its metric.
   * `cellOfTet` and `cellOfTriangle`, when given, receive the input cell id of
   * each kernel tet and triangle (derived triangles get -1).
   * Returns false with `error` naming the problem and the first offending id.
   */
  static bool ToTetMesh(vtkUnstructuredGrid* input, vtkDataArray* metric, const Options& options,
    paraadapt::TetMesh& mesh, std::string& error, std::vector<long long>* cellOfTet = nullptr,
    std::vector<long long>* cellOfTriangle = nullptr);

  /// "cell c" of `input` in an error message, with its global cell id when
  /// the input has them (under MPI c is the index in this rank's piece).
  static std::string CellName(vtkUnstructuredGrid* input, vtkIdType c);

  /// The array name that input array `index` of `algorithm` selects ("" if
  /// none), whether the input has it or not: the same on every rank.
  static std::string SelectedArrayName(vtkAlgorithm* algorithm, int index);

  /// "" if `array` has `expected` tuples, else an error naming it: the `role`
  /// array must be a point or cell array (`entity` "point" or "cell").
  static std::string ArraySizeError(
    vtkDataArray* array, const char* role, vtkIdType expected, const char* entity);

  /**
   * The part of each kernel tet (its cell's value in `partition`, a cell
   * array of `input`, as MeshPartition writes it), in `part` per tet slot.
   * False with `error` naming the array's size or the first cell whose value
   * is not an integer >= 0.
   */
  static bool TetParts(vtkUnstructuredGrid* input, vtkDataArray* partition,
    const std::vector<long long>& cellOfTet, std::vector<int>& part, std::string& error);

  /**
   * Global ids for the parallel filters: the mesh's point global ids (its
   * local ids when the input had none, which is right on one rank) and, per
   * kernel tet, the cell global id of `input` (or the cell id) of its cell.
   */
  static std::vector<long long> GlobalIdsOfTets(vtkUnstructuredGrid* input,
    const std::vector<long long>& cellOfTet, paraadapt::TetMesh& mesh);

  /// The first `count` values of a global id array, exactly: 64-bit integer
  /// arrays are read as integers, not through doubles.
  static std::vector<std::int64_t> ReadGlobalIds(vtkDataArray* ids, vtkIdType count);

  /// Reads a metric array (1, 6 or 9 components) into 6 doubles per point.
  static bool ConvertMetric(vtkDataArray* metric, std::vector<double>& out, std::string& error,
    vtkUnstructuredGrid* namingInput = nullptr);

  /**
   * Builds `output` from `mesh`: points, tets then triangles (live ones only),
   * the `ref` cell array, the metric as a 6-component point array named
   * `metric` when the mesh has one, and point global ids when it has them.
   */
  static void FromTetMesh(const paraadapt::TetMesh& mesh, vtkUnstructuredGrid* output);

  /// Sizes `array` to `tuples` and asks for huge pages on its memory before
  /// anything is written to it (Filters/Kernel/HugePages.h): a large output
  /// array is otherwise faulted in 4 KB at a time as it is filled.
  static void SizeForFilling(vtkDataArray* array, vtkIdType tuples);
};

#endif

/**
 * @class vtkParaAdaptSeams
 * @brief Merges the points that one global id names more than once on a rank.
 *
 * ParaView's reader appends the pieces of a `.pvtu` that one rank reads
 * without merging them, and each piece holds its own copy of the points it
 * shares with others, under one global id (ParaAdapt's own output is written
 * so). Left apart, the copies turn every seam between pieces into a
 * boundary: parts fall into hundreds of components, the seams join the
 * interface, and a remesh freezes them as surfaces. The filters take the
 * points as one, as the same filters on as many ranks as pieces would.
 */
#ifndef vtkParaAdaptSeams_h
#define vtkParaAdaptSeams_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro

#include <vtkSmartPointer.h> // for the returned grid

#include <string>

class vtkUnstructuredGrid;

class PARAADAPTFILTERSCORE_EXPORT vtkParaAdaptSeams
{
public:
  /**
   * `grid` itself when no point global id repeats on this rank (or it has
   * none); else a copy in which each id keeps its first point, the cells
   * refer to it, and the point arrays are those of the first copy. Cells,
   * cell arrays and field data are unchanged. Copies that do not lie at the
   * same place are an error naming both points (and `grid` is returned).
   * Not collective: a rank's own copies only.
   */
  static vtkSmartPointer<vtkUnstructuredGrid> MergeRepeatedPoints(
    vtkUnstructuredGrid* grid, std::string& error);
};

#endif

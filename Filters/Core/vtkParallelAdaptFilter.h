/**
 * @class vtkParallelAdaptFilter
 * @brief The seed paper's parallel adaptation loop, streaming finished parts to
 * a .pvtu.
 *
 * Level 1: the input (distributed over the ranks) is partitioned by Hilbert
 * order into ranks x ThreadsPerRank parts (or a multiple of it, so that no
 * part makes more than MaximumTetsPerPart tets) of equal metric work and
 * redistributed (MeshWork + MeshPartition), every rank remeshes its parts in
 * threads with the faces between parts (and between ranks) frozen, writes
 * the tets no cut touches as `.vtu` pieces at once (their memory is
 * released), and keeps the interface: the balls of the cut's vertices,
 * enlarged by the cavity correction of §3.4. Level k >= 2: rank 0 gathers
 * the interfaces, partitions them with BFSRestartHilbert into fewer parts
 * (at least MinimumTetsPerPart output tets each, down to one), sends the
 * parts out, and the ranks remesh them the same way, until no interface is
 * left (the last level, MaximumNumberOfLevels, is one part; so is a level
 * whose interface stops shrinking).
 *
 * Output files: `FileName` (a .pvtu) and its pieces in the directory of the
 * same stem beside it, `<stem>/<stem>_<level>_<part>.vtu`, inline binary with
 * zlib. The .pvtu is written last, by rank 0, once every piece is on disk;
 * the pieces share points by the `GlobalIds` point array (and bit-identical
 * coordinates), so their union is one conforming mesh. An existing .pvtu or
 * piece directory is an error unless Overwrite is on; on any failure no .pvtu
 * is written and the pieces of the run are removed. SingleFile also writes
 * `<stem>.vtu`, the pieces gathered on rank 0 into one mesh.
 *
 * Output port 0: the adapted mesh, read back from this rank's pieces when
 * OutputMesh is on (off for meshes too large to hold), else an empty grid;
 * port 1: one row per level (the columns of the paper's Tables 3 to 8), on
 * rank 0.
 */
#ifndef vtkParallelAdaptFilter_h
#define vtkParallelAdaptFilter_h

#include "ParaAdaptFiltersCoreModule.h" // for export macro

#include <vtkUnstructuredGridAlgorithm.h>

#include <string> // for the piece names
#include <vector> // for the piece names

class vtkMultiProcessController;
class vtkTable;

class PARAADAPTFILTERSCORE_EXPORT vtkParallelAdaptFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkParallelAdaptFilter* New();
  vtkTypeMacro(vtkParallelAdaptFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The output .pvtu (required).
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Replace an existing .pvtu and the pieces of its directory. Off by default.
  vtkSetMacro(Overwrite, bool);
  vtkGetMacro(Overwrite, bool);
  vtkBooleanMacro(Overwrite, bool);
  ///@}

  ///@{
  /// Parts remeshed at once on each rank, in threads. Default 1.
  vtkSetClampMacro(ThreadsPerRank, int, 1, 1024);
  vtkGetMacro(ThreadsPerRank, int);
  ///@}

  ///@{
  /// Fewest output tets (estimated from the metric) per part at levels >= 2.
  /// Default 100000, the paper's figure.
  vtkSetClampMacro(MinimumTetsPerPart, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumTetsPerPart, double);
  ///@}

  ///@{
  /// Most output tets per part at level 1, on average (estimated from the
  /// metric): with a bound, level 1 has a multiple of ranks x ThreadsPerRank
  /// parts, and each core remeshes its parts one after another, each leaving
  /// memory once written, so the part a rank holds follows the bound, not the
  /// output (paraadapt::FirstLevelParts; later levels are capped the same
  /// way). Default 0: no bound, one part per core.
  vtkSetClampMacro(MaximumTetsPerPart, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumTetsPerPart, double);
  ///@}

  ///@{
  /// Most levels; the last is remeshed as one part. Default 8.
  vtkSetClampMacro(MaximumNumberOfLevels, int, 1, 127);
  vtkGetMacro(MaximumNumberOfLevels, int);
  ///@}

  ///@{
  /// Enlarge the interfaces by the cavities of the next level's operations
  /// (§3.4). On.
  vtkSetMacro(CavityCorrection, bool);
  vtkGetMacro(CavityCorrection, bool);
  vtkBooleanMacro(CavityCorrection, bool);
  ///@}

  ///@{
  /// Layers of tets in each next interface: 1 is the paper's, the balls of
  /// the cut's vertices; each more adds the tets sharing a point with it.
  /// Default 2: more room for the next level beside the frozen faces, more
  /// tets remeshed again (LevelAdaptOptions::interfaceLayers).
  vtkSetClampMacro(InterfaceLayers, int, 1, 4);
  vtkGetMacro(InterfaceLayers, int);
  ///@}

  ///@{
  /// Read the pieces back as the output mesh. On; turn off for huge outputs.
  vtkSetMacro(OutputMesh, bool);
  vtkGetMacro(OutputMesh, bool);
  vtkBooleanMacro(OutputMesh, bool);
  ///@}

  ///@{
  /// Also gather the pieces into one .vtu beside the .pvtu (same stem), its
  /// points merged by global id. Rank 0 then holds the whole mesh (twice, at
  /// the merge): for outputs that fit one node. Off.
  vtkSetMacro(SingleFile, bool);
  vtkGetMacro(SingleFile, bool);
  vtkBooleanMacro(SingleFile, bool);
  ///@}

  ///@{
  /// The remesher's options (see vtkCavityRemeshFilter).
  vtkSetClampMacro(Hmin, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Hmin, double);
  vtkSetClampMacro(Hmax, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Hmax, double);
  vtkSetClampMacro(Gradation, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Gradation, double);
  vtkSetClampMacro(RidgeAngle, double, 0.0, 180.0);
  vtkGetMacro(RidgeAngle, double);
  vtkSetClampMacro(NumberOfPasses, int, 1, 1000);
  vtkGetMacro(NumberOfPasses, int);
  ///@}

  ///@{
  /// 0: quiet; 1: the per-level table on standard output (rank 0) as it goes.
  vtkSetClampMacro(Verbosity, int, 0, 3);
  vtkGetMacro(Verbosity, int);
  ///@}

  ///@{
  /// The controller (the global one by default).
  void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// The per-level table (output port 1).
  vtkTable* GetLevelTable();

protected:
  vtkParallelAdaptFilter();
  ~vtkParallelAdaptFilter() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkParallelAdaptFilter(const vtkParallelAdaptFilter&) = delete;
  void operator=(const vtkParallelAdaptFilter&) = delete;

  std::string FileName;
  bool Overwrite = false;
  int ThreadsPerRank = 1;
  double MinimumTetsPerPart = 100000.0;
  double MaximumTetsPerPart = 0.0;
  int MaximumNumberOfLevels = 8;
  bool CavityCorrection = true;
  int InterfaceLayers = 2;
  bool OutputMesh = true;
  bool SingleFile = false;
  double Hmin = 0.0;
  double Hmax = 0.0;
  double Gradation = 0.0;
  double RidgeAngle = 45.0;
  int NumberOfPasses = 12;
  int Verbosity = 0;
  vtkMultiProcessController* Controller = nullptr;
};

#endif

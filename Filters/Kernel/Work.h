// Metric-based estimate of the remeshing work per element (section 2.1 of the
// seed paper), the weights the partitioner balances. Plain C++17, no VTK.
#ifndef paraadapt_Work_h
#define paraadapt_Work_h

#include "TetMesh.h"
#include "Types.h"

#include <string>
#include <vector>

namespace paraadapt
{
/**
 * How the work of an element K is estimated. With the metric density
 * d_X = |K| sqrt(det X) (the number of unit elements of X that fit in K):
 *
 * - Anisotropic: formula (1) of the paper, 3 (d_M + d_MK) - 2 d_MI, with M the
 *   metric on K (see ElementMetric), M_K the natural metric of K and M_I the
 *   common part of M and M_K by simultaneous reduction: in the basis that
 *   reduces both, the smaller of their two values on each axis (see TetWork).
 * - Isotropic: max(h_MK / h_M, h_M / h_MK)^n - 1 with the isotropic sizes of
 *   equal density h = det(.)^(-1/(2n)), i.e. max(d_M / d_MK, d_MK / d_M) - 1.
 *   Blind to directions: M and M_K of equal density cost 0.
 * - Density: d_M, the final element count (the baseline of the paper's Table 1).
 */
enum class WorkMode
{
  Anisotropic,
  Isotropic,
  Density
};

/// "Anisotropic", "Isotropic", "Density".
const char* WorkModeName(WorkMode mode);
/// The inverse of WorkModeName (exact, case-sensitive). Returns false and
/// leaves `mode` alone for any other name.
bool ParseWorkMode(const std::string& name, WorkMode& mode);

/// The metric "on K" used by the work: the log-Euclidean mean of the n vertex
/// metrics with equal weights, exp(sum log m_i / n). Its determinant is the
/// geometric mean of the vertex determinants, so d_M needs no eigen solve.
/// The vertex metrics must be SPD (the filters check them).
SymTensor ElementMetric(const SymTensor* const m[], int n);

/**
 * Work of the tet p0..p3 whose vertex metrics are m0..m3 (SPD), orientation-free.
 *
 * Closed forms: d_MK is 1 / (6 sqrt 2) for every non-flat tet (K is the regular
 * unit tet of M_K). If M = M_K: anisotropic 4 d_M, isotropic 0. If M = 4 M_K
 * (sizes halved): anisotropic 25 d_MK, isotropic 7; if M = M_K / 4: 3.125 d_MK.
 *
 * Why the smaller metric for M_I, although the paper writes M ∩ M_K: with the
 * larger one (the usual metric intersection) formula (1) goes negative when M
 * and M_K disagree in direction (M_K = diag(4, 1/4, 1) against M = diag(1/4, 4, 1)
 * gives -2 d_M), and the paper's own reading of (1) — the insertions
 * d_M - d_MI plus the collapses d_MK - d_MI, plus 2 d_M for the final optimisation
 * and 2 d_MK for the removed elements — holds only when d_MI <= d_M, d_MK. With
 * it the work is always >= d_M + d_MK, and grows with the disagreement in
 * direction (5.5 d_M in that example), which is the point of the formula.
 *
 * A flat tet (NaturalMetric returns zero: relative height below ~1e-7) has
 * no natural metric: it is treated as holding no current mesh, d_MK = d_MI = 0,
 * so its anisotropic work is 3 d_M (about 0, as |K| is), its isotropic work 0
 * and its density d_M. Never NaN for SPD vertex metrics.
 */
double TetWork(const double* p[4], const SymTensor* m[4], WorkMode mode);

/// TetWork from the logs of the vertex metrics (MetricLog), which a mesh
/// traversal can compute once per point instead of once per tet and vertex
/// (a point is in ~24 tets): BenchWork measures the anisotropic work 1.1-1.4x
/// and the density 2-2.5x faster this way. The anisotropic work is bitwise
/// equal to TetWork's, the others equal up to rounding.
double TetWorkFromLogs(const double* p[4], const SymTensor* logs[4], WorkMode mode);

/**
 * Work of the surface triangle p0..p2 with vertex metrics m0..m2: the same
 * formulas in 2D, in the triangle's plane.
 *
 * The metric on T is ElementMetric of the three vertex metrics restricted to
 * the plane: the 2x2 tensor [u v]^T M [u v] for an orthonormal basis (u, v) of
 * the plane (the work does not depend on the choice of basis, nor on the
 * triangle's position and orientation in space). M_T is the 2D natural metric
 * (unit lengths on the 3 edges), M_I their 2D common part by simultaneous
 * reduction (as for tets), and d_X = |T| sqrt(det X). Closed forms: d_MT = sqrt(3) / 4; if
 * M = M_T: anisotropic 4 d_M, isotropic 0; if M = 4 M_T: anisotropic 13 d_MT,
 * isotropic 3 (2^2 - 1). Flat triangles (sine of the largest angle below
 * ~1e-7) get d_MT = d_MI = 0, as for tets.
 */
double TriangleWork(const double* p[3], const SymTensor* m[3], WorkMode mode);

// ---- mesh traversals: pure functions of disjoint index ranges, so callers
// ---- may run them on several threads at once.

/// logs[p] = MetricLog(metric of p) for the points p in [begin, end).
/// Needs mesh.HasMetric() (throws std::invalid_argument otherwise).
void ComputeLogMetrics(const TetMesh& mesh, Index begin, Index end, SymTensor* logs);

/// work[t] = TetWork of tet slot t for t in [begin, end); holes get 0. `work`
/// is indexed by slot (it holds TetCapacity() values), not by t - begin.
/// Needs mesh.HasMetric() (throws std::invalid_argument otherwise).
void ComputeTetWork(const TetMesh& mesh, WorkMode mode, Index begin, Index end, double* work);
/// The same with TetWorkFromLogs; `logs` holds ComputeLogMetrics of every point.
void ComputeTetWorkFromLogs(const TetMesh& mesh, const SymTensor* logs, WorkMode mode,
  Index begin, Index end, double* work);
/// work[s] = TriangleWork of triangle slot s for s in [begin, end); holes get 0.
void ComputeTriangleWork(const TetMesh& mesh, WorkMode mode, Index begin, Index end, double* work);

/// Every tet slot's work, single-threaded (through the point logs when the
/// mode needs them).
std::vector<double> ComputeTetWork(const TetMesh& mesh, WorkMode mode);

/// 6 sqrt(2) x the metric density of the live tets (a unit regular tet has
/// density 1 / (6 sqrt 2)): about the number of tets once adapted (the
/// remesher makes 4.5 to 6 per unit of complexity: an upper estimate).
double EstimatedTets(const TetMesh& mesh);

/// Every triangle slot's work, single-threaded.
std::vector<double> ComputeTriangleWork(const TetMesh& mesh, WorkMode mode);
} // namespace paraadapt

#endif

// Random remesher cases for the kernel tests: boxes (or L-shapes, or one
// layer of cells) stretched, turned and with their points shaken (sometimes their face points too, across the
// face: a folded boundary); one or two regions, with nothing, plain or
// constrained triangles between them; constrained boundary patches; a smooth
// random anisotropic metric (sizes and axes varying in space, aspect up to
// about 50, sometimes far coarser than the mesh); random hmin, hmax,
// gradation, passes, operators and ridge angle; the topology checked after
// every pass. One seed is one case for a given standard library (the real
// distributions' algorithms are the library's), which is what a replay needs.
#ifndef RandomCases_h
#define RandomCases_h

#include "Interface.h"
#include "KernelTestUtilities.h"
#include "MeshFixtures.h"
#include "Metric.h"
#include "Predicates.h"
#include "Remesher.h"
#include "TetMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace paraadapt_test
{
using namespace paraadapt;

/// PARAADAPT_RANDOM_CASES / PARAADAPT_RANDOM_FIRST: how many seeds a random
/// test runs and the first one (a long run by hand, or one seed replayed).
inline int EnvCount(const char* name, int fallback)
{
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : fallback;
}

/// The seeds of a random test: `cases` of them from 0 unless the variables
/// above say otherwise.
inline std::vector<unsigned> RandomSeeds(int cases)
{
  const int first = EnvCount("PARAADAPT_RANDOM_FIRST", 0);
  const int count = EnvCount("PARAADAPT_RANDOM_CASES", cases);
  std::vector<unsigned> seeds;
  for (int k = first; k < first + count; ++k)
    seeds.push_back(static_cast<unsigned>(k));
  return seeds;
}

/// The triangles (all, or those of ConstrainedFaceRef) as sorted coordinate
/// triples.
inline std::set<std::array<double, 9>> Triangles(const TetMesh& mesh, bool constrainedOnly)
{
  std::set<std::array<double, 9>> out;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s) || (constrainedOnly && mesh.triRefs[s] != ConstrainedFaceRef))
      continue;
    std::array<Point3, 3> v;
    for (int k = 0; k < 3; ++k)
      v[k] = mesh.Point(mesh.Triangle(s)[k]);
    std::sort(v.begin(), v.end());
    out.insert({ v[0][0], v[0][1], v[0][2], v[1][0], v[1][1], v[1][2], v[2][0], v[2][1], v[2][2] });
  }
  return out;
}

/// The volume of the live tets of each value of `key` (one per tet slot).
inline std::map<int, double> VolumesBy(const TetMesh& mesh, const std::vector<int>& key)
{
  std::map<int, double> volume;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
    {
      const Index* v = mesh.Tet(t);
      volume[key[t]] += TetVolume(
        mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]), mesh.PointPtr(v[3]));
    }
  return volume;
}

/// The volume of the live tets of each tet reference.
inline std::map<int, double> RegionVolumes(const TetMesh& mesh)
{
  return VolumesBy(mesh, mesh.tetRefs);
}

/// Whether `after` has the keys of `before`, each volume within
/// `relative` |volume| of it (and `absolute`).
inline ::testing::AssertionResult SameVolumes(const std::map<int, double>& before,
  const std::map<int, double>& after, double relative, double absolute = 0.0)
{
  if (after.size() != before.size())
    return ::testing::AssertionFailure()
      << after.size() << " volumes after for " << before.size() << " before";
  for (const auto& [key, volume] : before)
  {
    const auto found = after.find(key);
    if (found == after.end())
      return ::testing::AssertionFailure() << "no volume after for " << key;
    if (!(std::fabs(found->second - volume) <= relative * std::fabs(volume) + absolute))
      return ::testing::AssertionFailure()
        << "the volume of " << key << " went from " << volume << " to " << found->second;
  }
  return ::testing::AssertionSuccess();
}

constexpr double Pi = 3.14159265358979323846;

/// A random case: the mesh, its metric and the options, and a line saying
/// what was drawn (printed when the case fails).
struct RandomCase
{
  TetMesh mesh;
  RemeshOptions options;
  std::string what;
};

inline double LogUniform(std::mt19937& rng, double lo, double hi)
{
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

inline bool Chance(std::mt19937& rng, double p)
{
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
}

/// Shakes the points off the boundary by up to `amount` of the cell size,
/// halving the shake until every tet is positive. With `faces`, the points
/// inside a face of the cube (not on its edges) move too, across the face:
/// the boundary is then folded, not planar.
inline void ShakePoints(TetMesh& mesh, int n, double amount, bool faces, std::mt19937& rng)
{
  const std::vector<double> original = mesh.coords;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> shake(original.size());
  for (double& d : shake)
    d = u(rng) / n;
  for (int attempt = 0; attempt < 20; ++attempt, amount *= 0.5)
  {
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      int onFaces = 0;
      for (int c = 0; c < 3; ++c)
        onFaces += original[3 * p + c] == 0.0 || original[3 * p + c] == 1.0;
      for (int c = 0; c < 3; ++c)
      {
        const bool across = original[3 * p + c] == 0.0 || original[3 * p + c] == 1.0;
        const bool moves = onFaces == 0 || (faces && onFaces == 1 && across);
        mesh.coords[3 * p + c] = original[3 * p + c] + (moves ? amount * shake[3 * p + c] : 0.0);
      }
    }
    bool positive = true;
    for (Index t = 0; t < mesh.TetCapacity() && positive; ++t)
    {
      const Index* v = mesh.Tet(t);
      positive = Orient3d(mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]),
                   mesh.PointPtr(v[3])) > 0;
    }
    if (positive)
      return;
  }
  mesh.coords = original;
}

/// The metric at a point u of the unit cube: three sizes that vary by up to
/// e^spread along a random wave, on axes that turn along another. On the box
/// x = Q S u (S the stretch, Q the frame) it is M_box = Q S^-1 M_u S^-1 Q^T,
/// the same metric carried over, so a case's work does not depend on its box.
struct RandomMetricField
{
  std::array<double, 3> size, spread, phase;
  std::array<double, 3> wave, turnWave; // wave vectors (cycles over the cube)
  double turn = 0.0;                    // largest turn of the axes, radians
  paraadapt_test::Mat3 axes, frame;
  std::array<double, 3> stretch;

  SymTensor At(const double* u) const
  {
    double h[3];
    for (int k = 0; k < 3; ++k)
    {
      const double s = wave[0] * u[0] + wave[1] * u[1] + wave[2] * u[2];
      h[k] = size[k] * std::exp(this->spread[k] * std::sin(2 * Pi * s + this->phase[k]));
    }
    const double angle = this->turn *
      std::sin(2 * Pi * (turnWave[0] * u[0] + turnWave[1] * u[1] + turnWave[2] * u[2]));
    const double c = std::cos(angle), s = std::sin(angle);
    paraadapt_test::Mat3 turned = this->axes; // turned by `angle` about the first axis
    for (int i = 0; i < 3; ++i)
    {
      const double a1 = this->axes[i][1], a2 = this->axes[i][2];
      turned[i][1] = c * a1 - s * a2;
      turned[i][2] = s * a1 + c * a2;
    }
    const SymTensor mu =
      paraadapt_test::Rotated(turned, 1 / (h[0] * h[0]), 1 / (h[1] * h[1]), 1 / (h[2] * h[2]));
    double m[9], g[3][3], out[9];
    ToFullMatrix(mu, m);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        g[i][j] = this->frame[i][j] / this->stretch[j]; // Q S^-1
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
      {
        double sum = 0.0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            sum += g[i][a] * m[3 * a + b] * g[j][b];
        out[3 * i + j] = sum;
      }
    return FromFullMatrix(out);
  }
};

/// The case of `seed`; `constrainedPatches` false leaves the boundary unconstrained
/// (the loop's stitching of pieces keeps only the non-negative triangles).
inline RandomCase MakeRandomCase(unsigned seed, bool constrainedPatches = true)
{
  std::mt19937 rng(seed);
  RandomCase out;
  std::ostringstream what;
  const int n = std::uniform_int_distribution<int>(1, 4)(rng);
  out.mesh = MakeCubeMesh(n);
  TetMesh& mesh = out.mesh;
  what << "seed " << seed << ": cube n=" << n;
  if (n > 1 && Chance(rng, 0.6))
  {
    const double amount = std::uniform_real_distribution<double>(0.1, 0.45)(rng);
    const bool faces = Chance(rng, 0.4);
    ShakePoints(mesh, n, amount, faces, rng);
    what << ", shaken " << amount << (faces ? " with the faces" : "");
  }
  // Regions: x < 0.5 and beyond (cell centroids), with nothing, a plain
  // surface or a constrained one between them.
  const int regions = n % 2 == 0 && Chance(rng, 0.4) ? 2 : 1;
  int between = 0; // 0 nothing, 1 plain triangles (ref 7), 2 constrained
  if (regions == 2)
  {
    between = std::uniform_int_distribution<int>(0, 2)(rng);
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      mesh.tetRefs[t] = paraadapt_test::Centroid(mesh, t)[0] < 0.5 ? 1 : 2;
    if (between > 0)
    {
      mesh.BuildAdjacency();
      for (Index t = 0; t < mesh.TetCapacity(); ++t)
        for (int f = 0; f < 4; ++f)
        {
          const Index u = mesh.NeighborTet(t, f);
          if (u == InvalidIndex || mesh.tetRefs[t] != 1 || mesh.tetRefs[u] != 2)
            continue;
          const Index* v = mesh.Tet(t);
          mesh.AddTriangle(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
            v[TetMesh::FaceVertex(f, 2)], between == 1 ? 7 : ConstrainedFaceRef);
        }
    }
    what << ", 2 regions, between "
         << (between == 0      ? "nothing"
                : between == 1 ? "plain"
                               : "constrained");
  }
  // Constrained boundary patches: the triangles of one or two faces.
  if (Chance(rng, 0.25) && constrainedPatches)
  {
    const int face = std::uniform_int_distribution<int>(1, 6)(rng);
    const int other = Chance(rng, 0.5) ? std::uniform_int_distribution<int>(1, 6)(rng) : face;
    for (int& ref : mesh.triRefs)
      if (ref == face || ref == other)
        ref = ConstrainedFaceRef;
    what << ", constrained faces " << face << " " << other;
  }
  // The domain: the cube, an L (the cells beyond x, y, z = 0.5 removed: a
  // reentrant corner and reentrant ridges) or one layer of cells (z < 1/n:
  // every tet on the boundary).
  // Drawn from its own generator, so that the cases of cubes stay as they
  // were before there were other shapes.
  std::mt19937 shapeRng(seed * 2654435761u + 1u);
  const int shape = n >= 2 ? std::discrete_distribution<int>({ 6.0, 2.5, 1.5 })(shapeRng) : 0;
  if (shape > 0)
  {
    const auto removed = [&](const Point3& c)
    { return shape == 1 ? c[0] > 0.5 && c[1] > 0.5 && c[2] > 0.5 : c[2] > 1.0 / n; };
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      if (mesh.IsTetAlive(t) && removed(Centroid(mesh, t)))
        mesh.RemoveTet(t);
    for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    {
      if (!mesh.IsTriangleAlive(s))
        continue;
      Point3 c{ 0, 0, 0 };
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d)
          c[d] += mesh.PointPtr(mesh.Triangle(s)[k])[d] / 3.0;
      if (removed(c))
        mesh.RemoveTriangle(s);
    }
    // The new boundary gets triangles of ref 0, as Remesh would give it, so
    // that a frozen surface can be compared with the input's triangles.
    mesh.BuildAdjacency();
    mesh.AddMissingBoundaryTriangles(0);
    what << (shape == 1 ? ", L-shaped" : ", one layer");
  }
  // The box: stretched, then turned.
  RandomMetricField field;
  for (double& s : field.stretch)
    s = LogUniform(rng, 0.2, 5.0);
  field.frame = Chance(rng, 0.5)
    ? paraadapt_test::RandomRotation(rng)
    : paraadapt_test::Mat3{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
  what << ", stretch " << field.stretch[0] << " " << field.stretch[1] << " " << field.stretch[2];
  // Sizes relative to the unit cube: their product bounds the work (about
  // 6 / (h0 h1 h2) tets at the sizes' centre), kept to a few thousand tets.
  const bool coarse = Chance(rng, 0.1);
  for (double& h : field.size)
    h = coarse ? LogUniform(rng, 0.8, 3.0) : LogUniform(rng, 0.04, 0.5);
  const double product = field.size[0] * field.size[1] * field.size[2];
  const double least = 6.0 / 4000.0;
  if (product < least)
    for (double& h : field.size)
      h *= std::cbrt(least / product);
  for (int k = 0; k < 3; ++k)
  {
    field.spread[k] = std::uniform_real_distribution<double>(0.0, 0.8)(rng);
    field.phase[k] = std::uniform_real_distribution<double>(0.0, 2 * Pi)(rng);
    field.wave[k] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
    field.turnWave[k] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  }
  field.turn = std::uniform_real_distribution<double>(0.0, 1.2)(rng);
  field.axes = paraadapt_test::RandomRotation(rng);
  what << ", sizes " << field.size[0] << " " << field.size[1] << " " << field.size[2]
       << (coarse ? " (coarse)" : "");
  mesh.metric.resize(6 * std::size_t(mesh.NumberOfPoints()));
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const SymTensor m = field.At(mesh.PointPtr(p));
    std::copy(m.begin(), m.end(), mesh.metric.begin() + 6 * std::size_t(p));
  }
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    double x[3];
    for (int i = 0; i < 3; ++i)
      x[i] = field.stretch[i] * mesh.coords[3 * p + i];
    for (int i = 0; i < 3; ++i)
      mesh.coords[3 * p + i] =
        field.frame[i][0] * x[0] + field.frame[i][1] * x[1] + field.frame[i][2] * x[2];
  }
  // Options, each drawn around its default.
  RemeshOptions& o = out.options;
  o.checkEachPass = true;
  o.passes = std::uniform_int_distribution<int>(2, 12)(rng);
  o.insert = !Chance(rng, 0.1);
  o.collapse = !Chance(rng, 0.1);
  o.swap = !Chance(rng, 0.1);
  o.swapSurface = !Chance(rng, 0.1);
  o.smooth = !Chance(rng, 0.1);
  o.freezeSurface = Chance(rng, 0.1);
  o.ridgeAngle = std::uniform_real_distribution<double>(20.0, 70.0)(rng);
  const double hmean =
    std::cbrt(product * field.stretch[0] * field.stretch[1] * field.stretch[2]); // on the box
  if (Chance(rng, 0.3))
    o.hmin = hmean * LogUniform(rng, 0.2, 0.8);
  if (Chance(rng, 0.3))
    o.hmax = hmean * LogUniform(rng, 1.2, 4.0);
  if (Chance(rng, 0.3))
    o.gradation = std::uniform_real_distribution<double>(1.2, 3.0)(rng);
  what << "; passes " << o.passes << (o.insert ? "" : ", no insert")
       << (o.collapse ? "" : ", no collapse") << (o.swap ? "" : ", no swap")
       << (o.swapSurface ? "" : ", no surface swap") << (o.smooth ? "" : ", no smoothing")
       << (o.freezeSurface ? ", frozen surface" : "") << ", ridge " << o.ridgeAngle << ", hmin "
       << o.hmin << ", hmax " << o.hmax << ", gradation " << o.gradation;
  out.what = what.str();
  return out;
}

} // namespace paraadapt_test

#endif

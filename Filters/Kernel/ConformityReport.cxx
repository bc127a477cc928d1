#include "ConformityReport.h"

#include "Metric.h"
#include "Predicates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace paraadapt
{
namespace
{
// The unit range [1/sqrt 2, sqrt 2], printed [0.71,1.41]: the published reports
// count with the exact bounds (checked against pragmatic-cube-linear).
constexpr double UnitLow = 0.70710678118654752440;
constexpr double UnitHigh = 1.41421356237309504880;

int Bucket(double value, double width)
{
  if (!(value > 0))
  {
    return 0;
  }
  const int b = static_cast<int>(value / width);
  return std::min(b, ConformityReport::NumberOfBuckets - 1);
}

/// CSR offsets of records bucketed by their smallest local vertex.
std::vector<std::int64_t> BucketOffsets(const std::vector<Index>& keys, Index numberOfPoints)
{
  std::vector<std::int64_t> offsets(static_cast<size_t>(numberOfPoints) + 1, 0);
  for (Index k : keys)
  {
    ++offsets[k + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  return offsets;
}

struct FaceRecord
{
  Index mid, high;
  Index owner; // 4*tet+face for a tet face, -1-s for surface triangle s
};

struct FaceGroupCounts
{
  int tets = 0;
  int positive = 0;
  int surface = 0;
};

void CheckFace(const FaceGroupCounts& c, ConformityReport& report)
{
  if (c.tets > 0)
  {
    ++report.triangles;
  }
  if (c.tets > 2)
  {
    ++report.overSharedFaces;
  }
  else if (c.tets == 1 && c.surface == 0)
  {
    ++report.uncoveredFaces;
  }
  else if (c.tets == 2 && c.positive != 1)
  {
    ++report.overlappingFaces;
  }
  else if (c.tets == 0 && c.surface > 0)
  {
    ++report.orphanTriangles;
  }
}

class PieceEvaluator
{
public:
  PieceEvaluator(const TetMesh& mesh, const std::vector<char>* shared, ConformityCandidates* out)
    : Mesh(mesh)
    , Shared(shared)
    , Out(out)
  {
  }

  GlobalId Key(Index p) const
  {
    return this->Mesh.pointGlobalIds.empty() ? p : this->Mesh.pointGlobalIds[p];
  }
  bool IsShared(Index p) const { return this->Shared && (*this->Shared)[p]; }

  void Points(ConformityReport& report)
  {
    for (Index p = 0; p < this->Mesh.NumberOfPoints(); ++p)
    {
      if (this->IsShared(p))
      {
        this->Out->points.push_back(this->Key(p));
      }
      else
      {
        ++report.vertices;
      }
    }
  }

  void Tets(ConformityReport& report)
  {
    for (Index t = 0; t < this->Mesh.TetCapacity(); ++t)
    {
      if (!this->Mesh.IsTetAlive(t))
      {
        continue;
      }
      const Index* v = this->Mesh.Tet(t);
      const double* p[4];
      SymTensor m[4];
      const SymTensor* mp[4];
      for (int i = 0; i < 4; ++i)
      {
        p[i] = this->Mesh.PointPtr(v[i]);
        m[i] = this->Mesh.Metric(v[i]);
        mp[i] = &m[i];
      }
      ++report.tets;
      if (Orient3d(p[0], p[1], p[2], p[3]) <= 0)
      {
        if (report.nonPositiveTets++ == 0)
        {
          report.firstNonPositiveTet = t;
        }
      }
      report.AddQuality(MeanRatioQuality(p, mp));
    }
  }

  void Edges(ConformityReport& report)
  {
    static const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
    std::vector<Index> lows;
    lows.reserve(6 * static_cast<size_t>(this->Mesh.NumberOfTets()));
    this->ForEachLiveTet([&](const Index* v) {
      for (const auto& e : pairs)
      {
        lows.push_back(std::min(v[e[0]], v[e[1]]));
      }
    });
    std::vector<std::int64_t> offsets = BucketOffsets(lows, this->Mesh.NumberOfPoints());
    std::vector<Index> highs(lows.size());
    std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
    this->ForEachLiveTet([&](const Index* v) {
      for (const auto& e : pairs)
      {
        const Index lo = std::min(v[e[0]], v[e[1]]);
        highs[fill[lo]++] = std::max(v[e[0]], v[e[1]]);
      }
    });
    lows.clear();
    lows.shrink_to_fit();
    for (Index a = 0; a < this->Mesh.NumberOfPoints(); ++a)
    {
      auto first = highs.begin() + offsets[a];
      auto last = highs.begin() + offsets[a + 1];
      std::sort(first, last);
      last = std::unique(first, last);
      for (auto it = first; it != last; ++it)
      {
        this->Edge(a, *it, report);
      }
    }
  }

  void Faces(ConformityReport& report)
  {
    std::vector<Index> lows;
    lows.reserve(4 * static_cast<size_t>(this->Mesh.NumberOfTets()) +
      static_cast<size_t>(this->Mesh.NumberOfTriangles()));
    this->ForEachFace([&](Index lo, Index, Index, Index) { lows.push_back(lo); });
    std::vector<std::int64_t> offsets = BucketOffsets(lows, this->Mesh.NumberOfPoints());
    lows.clear();
    lows.shrink_to_fit();
    std::vector<FaceRecord> records(static_cast<size_t>(offsets.back()));
    std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
    this->ForEachFace([&](Index lo, Index mid, Index high, Index owner) {
      records[fill[lo]++] = { mid, high, owner };
    });
    for (Index a = 0; a < this->Mesh.NumberOfPoints(); ++a)
    {
      auto first = records.begin() + offsets[a];
      auto last = records.begin() + offsets[a + 1];
      std::sort(first, last, [](const FaceRecord& x, const FaceRecord& y) {
        return std::tie(x.mid, x.high) < std::tie(y.mid, y.high);
      });
      for (auto run = first; run != last;)
      {
        auto end = run;
        while (end != last && end->mid == run->mid && end->high == run->high)
        {
          ++end;
        }
        this->FaceGroup(a, run, end, report);
        run = end;
      }
    }
  }

private:
  template <class F>
  void ForEachLiveTet(F&& f) const
  {
    for (Index t = 0; t < this->Mesh.TetCapacity(); ++t)
    {
      if (this->Mesh.IsTetAlive(t))
      {
        f(this->Mesh.Tet(t));
      }
    }
  }

  /// Calls f(lo, mid, high, owner) for every tet face and surface triangle,
  /// with the local vertex ids sorted.
  template <class F>
  void ForEachFace(F&& f) const
  {
    for (Index t = 0; t < this->Mesh.TetCapacity(); ++t)
    {
      if (!this->Mesh.IsTetAlive(t))
      {
        continue;
      }
      const Index* v = this->Mesh.Tet(t);
      for (int face = 0; face < 4; ++face)
      {
        Index w[3] = { v[TetMesh::FaceVertex(face, 0)], v[TetMesh::FaceVertex(face, 1)],
          v[TetMesh::FaceVertex(face, 2)] };
        std::sort(w, w + 3);
        f(w[0], w[1], w[2], 4 * t + face);
      }
    }
    for (Index s = 0; s < this->Mesh.TriangleCapacity(); ++s)
    {
      if (!this->Mesh.IsTriangleAlive(s))
      {
        continue;
      }
      Index w[3] = { this->Mesh.Triangle(s)[0], this->Mesh.Triangle(s)[1],
        this->Mesh.Triangle(s)[2] };
      std::sort(w, w + 3);
      f(w[0], w[1], w[2], -1 - s);
    }
  }

  void Edge(Index a, Index b, ConformityReport& report)
  {
    // Ordered by key so that every piece computes the same floating-point value.
    if (this->Key(b) < this->Key(a))
    {
      std::swap(a, b);
    }
    const double length = EdgeLength(
      this->Mesh.PointPtr(a), this->Mesh.PointPtr(b), this->Mesh.Metric(a), this->Mesh.Metric(b));
    if (this->IsShared(a) && this->IsShared(b))
    {
      this->Out->edges.push_back({ this->Key(a), this->Key(b), length });
    }
    else
    {
      ++report.edges;
      report.AddLength(length);
    }
  }

  template <class It>
  void FaceGroup(Index a, It first, It last, ConformityReport& report)
  {
    Index v[3] = { a, first->mid, first->high };
    std::sort(v, v + 3, [this](Index x, Index y) { return this->Key(x) < this->Key(y); });
    FaceGroupCounts counts;
    for (It r = first; r != last; ++r)
    {
      if (r->owner < 0)
      {
        ++counts.surface;
        continue;
      }
      ++counts.tets;
      const Index* tet = this->Mesh.Tet(r->owner / 4);
      const Index opposite = tet[r->owner % 4];
      if (Orient3d(this->Mesh.PointPtr(v[0]), this->Mesh.PointPtr(v[1]),
            this->Mesh.PointPtr(v[2]), this->Mesh.PointPtr(opposite)) > 0)
      {
        ++counts.positive;
      }
    }
    if (this->IsShared(v[0]) && this->IsShared(v[1]) && this->IsShared(v[2]))
    {
      this->Out->faces.push_back({ { this->Key(v[0]), this->Key(v[1]), this->Key(v[2]) },
        counts.tets, counts.positive, counts.surface });
    }
    else
    {
      CheckFace(counts, report);
    }
  }

  const TetMesh& Mesh;
  const std::vector<char>* Shared;
  ConformityCandidates* Out;
};
} // namespace

void ConformityReport::AddQuality(double q)
{
  this->qualityMin = std::min(this->qualityMin, q);
  this->qualityMax = std::max(this->qualityMax, q);
  this->qualityAbove030 += q > 0.3 ? 1 : 0;
  ++this->qualityHistogram[Bucket(q, 0.1)];
}

void ConformityReport::AddLength(double l)
{
  this->lengthMin = std::min(this->lengthMin, l);
  this->lengthMax = std::max(this->lengthMax, l);
  if (l < UnitLow)
  {
    ++this->lengthShort;
  }
  else if (l > UnitHigh)
  {
    ++this->lengthLong;
  }
  else
  {
    ++this->lengthUnit;
  }
  ++this->lengthHistogram[Bucket(l, 0.3)];
}

void ConformityReport::Merge(const ConformityReport& o)
{
  this->qualityMin = std::min(this->qualityMin, o.qualityMin);
  this->qualityMax = std::max(this->qualityMax, o.qualityMax);
  this->lengthMin = std::min(this->lengthMin, o.lengthMin);
  this->lengthMax = std::max(this->lengthMax, o.lengthMax);
  for (int i = 0; i < NumberOfBuckets; ++i)
  {
    this->qualityHistogram[i] += o.qualityHistogram[i];
    this->lengthHistogram[i] += o.lengthHistogram[i];
  }
  this->vertices += o.vertices;
  this->edges += o.edges;
  this->triangles += o.triangles;
  this->tets += o.tets;
  this->qualityAbove030 += o.qualityAbove030;
  this->lengthShort += o.lengthShort;
  this->lengthUnit += o.lengthUnit;
  this->lengthLong += o.lengthLong;
  if (this->firstNonPositiveTet < 0)
  {
    this->firstNonPositiveTet = o.firstNonPositiveTet;
  }
  this->nonPositiveTets += o.nonPositiveTets;
  this->overSharedFaces += o.overSharedFaces;
  this->uncoveredFaces += o.uncoveredFaces;
  this->overlappingFaces += o.overlappingFaces;
  this->orphanTriangles += o.orphanTriangles;
}

std::string ConformityReport::Format() const
{
  auto shown = [](double v) { return std::isfinite(v) ? v : 0.0; };
  std::string s;
  char line[256];
  auto add = [&](const char* fmt, auto... args) {
    std::snprintf(line, sizeof(line), fmt, args...);
    s += line;
  };
  add("mesh has %lld vertices\n", static_cast<long long>(this->vertices));
  add("mesh has %lld edges\n", static_cast<long long>(this->edges));
  add("mesh has %lld triangles\n", static_cast<long long>(this->triangles));
  add("mesh has %lld tets\n", static_cast<long long>(this->tets));
  add("%lld tets, quality [%.2f,%.2f], %lld >0.30\n", static_cast<long long>(this->tets),
    shown(this->qualityMin), shown(this->qualityMax), static_cast<long long>(this->qualityAbove030));
  add("%lld edges, length [%.2f,%.2f], %lld <0.71, %lld in [0.71,1.41], %lld >1.41\n",
    static_cast<long long>(this->edges), shown(this->lengthMin), shown(this->lengthMax),
    static_cast<long long>(this->lengthShort), static_cast<long long>(this->lengthUnit),
    static_cast<long long>(this->lengthLong));
  s += "quality histogram:\n";
  for (int i = 0; i < NumberOfBuckets; ++i)
  {
    add("%.2f-%.2f: %lld\n", 0.1 * i, 0.1 * (i + 1),
      static_cast<long long>(this->qualityHistogram[i]));
  }
  s += "length histogram:\n";
  for (int i = 0; i < NumberOfBuckets; ++i)
  {
    add("%.2f-%.2f: %lld\n", 0.3 * i, 0.3 * (i + 1),
      static_cast<long long>(this->lengthHistogram[i]));
  }
  add("validity: %lld non-positive tets, %lld faces of more than two tets, %lld uncovered "
      "boundary faces, %lld overlapping face pairs, %lld orphan surface triangles\n",
    static_cast<long long>(this->nonPositiveTets), static_cast<long long>(this->overSharedFaces),
    static_cast<long long>(this->uncoveredFaces), static_cast<long long>(this->overlappingFaces),
    static_cast<long long>(this->orphanTriangles));
  return s;
}

void ConformityCandidates::Append(const ConformityCandidates& o)
{
  this->points.insert(this->points.end(), o.points.begin(), o.points.end());
  this->edges.insert(this->edges.end(), o.edges.begin(), o.edges.end());
  this->faces.insert(this->faces.end(), o.faces.begin(), o.faces.end());
}

ConformityReport EvaluateConformity(
  const TetMesh& mesh, const std::vector<char>* mayBeShared, ConformityCandidates* candidates)
{
  if (mesh.NumberOfPoints() > 0 && !mesh.HasMetric())
    throw std::invalid_argument("EvaluateConformity: the mesh has no metric");
  ConformityCandidates unused;
  PieceEvaluator piece(mesh, mayBeShared, candidates ? candidates : &unused);
  ConformityReport report;
  piece.Points(report);
  piece.Tets(report);
  piece.Edges(report);
  piece.Faces(report);
  return report;
}

ConformityReport FinishCandidates(ConformityCandidates& c)
{
  ConformityReport report;
  std::sort(c.points.begin(), c.points.end());
  report.vertices = std::unique(c.points.begin(), c.points.end()) - c.points.begin();

  std::sort(c.edges.begin(), c.edges.end(), [](const auto& x, const auto& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  for (size_t i = 0; i < c.edges.size(); ++i)
  {
    if (i == 0 || c.edges[i].a != c.edges[i - 1].a || c.edges[i].b != c.edges[i - 1].b)
    {
      ++report.edges;
      report.AddLength(c.edges[i].length);
    }
  }

  std::sort(c.faces.begin(), c.faces.end(), [](const auto& x, const auto& y) {
    return std::tie(x.v[0], x.v[1], x.v[2]) < std::tie(y.v[0], y.v[1], y.v[2]);
  });
  for (size_t i = 0; i < c.faces.size();)
  {
    FaceGroupCounts counts;
    size_t j = i;
    for (; j < c.faces.size() && c.faces[j].v[0] == c.faces[i].v[0] &&
         c.faces[j].v[1] == c.faces[i].v[1] && c.faces[j].v[2] == c.faces[i].v[2];
         ++j)
    {
      counts.tets += c.faces[j].tets;
      counts.positive += c.faces[j].positive;
      counts.surface += c.faces[j].surface;
    }
    CheckFace(counts, report);
    i = j;
  }
  return report;
}

std::vector<char> PieceBoundaryPoints(const TetMesh& mesh)
{
  // A face of a single tet in the piece: a face without neighbour.
  const TetMesh* adjacent = &mesh;
  TetMesh tetsOnly;
  if (mesh.tetNeighbors.size() != mesh.tetVertices.size())
  {
    tetsOnly.coords.resize(mesh.coords.size());
    tetsOnly.tetVertices = mesh.tetVertices;
    tetsOnly.tetRefs = mesh.tetRefs;
    tetsOnly.BuildAdjacency();
    adjacent = &tetsOnly;
  }
  std::vector<char> onBoundary(static_cast<size_t>(mesh.NumberOfPoints()), 0);
  for (Index t = 0; t < adjacent->TetCapacity(); ++t)
  {
    if (!adjacent->IsTetAlive(t))
    {
      continue;
    }
    for (int f = 0; f < 4; ++f)
    {
      if (adjacent->tetNeighbors[4 * t + f] == InvalidIndex)
      {
        for (int k = 0; k < 3; ++k)
        {
          onBoundary[adjacent->Tet(t)[TetMesh::FaceVertex(f, k)]] = 1;
        }
      }
    }
  }
  return onBoundary;
}
} // namespace paraadapt

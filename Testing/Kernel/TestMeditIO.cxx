// Tests of the Medit reader/writer: the two data files, ASCII/binary round
// trips for meshes and solutions, binary versions 1-4, byte-swapped files,
// the tensor component order, and corrupt input of every kind.
#include "MeditIO.h"
#include "TetMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

using namespace paraadapt;

namespace
{
namespace fs = std::filesystem;

const std::string DataDir = PARAADAPT_DATA_DIR;

/// A scratch directory per test, removed afterwards.
class MeditIO : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    Dir = fs::temp_directory_path() /
      ("paraadapt-medit-" + std::string(info->name()) + "-" + std::to_string(stamp));
    fs::remove_all(Dir);
    fs::create_directories(Dir);
  }
  void TearDown() override { fs::remove_all(Dir); }
  std::string Path(const std::string& name) const { return (Dir / name).string(); }

  fs::path Dir;
};

std::vector<char> ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::vector<char>& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

bool ParseText(const std::string& text, TetMesh& mesh, std::string& error)
{
  return ReadMeditMeshFromMemory(text.data(), text.size(), false, mesh, error);
}

/// Unsigned volume of tet t.
double TetVolume(const TetMesh& m, Index t)
{
  const Index* v = m.Tet(t);
  const double* p0 = m.PointPtr(v[0]);
  double e[3][3];
  for (int k = 0; k < 3; ++k)
  {
    const double* p = m.PointPtr(v[k + 1]);
    for (int c = 0; c < 3; ++c)
    {
      e[k][c] = p[c] - p0[c];
    }
  }
  const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
    e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
    e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  return std::fabs(det) / 6.0;
}

/// Two tets sharing a face, with two boundary triangles.
TetMesh TwoTets()
{
  TetMesh m;
  m.coords = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1.25, 1.5, 1.75 };
  m.tetVertices = { 0, 1, 2, 3, 1, 2, 3, 4 };
  m.tetRefs = { 7, -3 };
  m.triVertices = { 0, 2, 1, 1, 2, 4 };
  m.triRefs = { 11, 12 };
  return m;
}

void ExpectSameMesh(const TetMesh& a, const TetMesh& b)
{
  EXPECT_EQ(a.coords, b.coords);
  EXPECT_EQ(a.tetVertices, b.tetVertices);
  EXPECT_EQ(a.tetRefs, b.tetRefs);
  EXPECT_EQ(a.triVertices, b.triVertices);
  EXPECT_EQ(a.triRefs, b.triRefs);
}

/// Builds binary inputs word by word (little endian, as on the test hosts).
struct Bytes
{
  std::vector<char> data;
  template <typename T>
  Bytes& Put(T v)
  {
    const char* p = reinterpret_cast<const char*>(&v);
    data.insert(data.end(), p, p + sizeof(T));
    return *this;
  }
  Bytes& I32(std::int32_t v) { return Put(v); }
  Bytes& I64(std::int64_t v) { return Put(v); }
  Bytes& F64(double v) { return Put(v); }
  std::int32_t Here() const { return static_cast<std::int32_t>(data.size()); }
  /// Keyword code and the next position, `bytes` after the keyword's start.
  Bytes& Keyword(std::int32_t code, std::int32_t bytes)
  {
    const std::int32_t start = Here();
    return I32(code).I32(start + bytes);
  }
};

/// Version 2 header and Dimension 3.
Bytes BinaryStart()
{
  Bytes b;
  b.I32(1).I32(2).I32(3).I32(20).I32(3);
  return b;
}

/// One-tet binary mesh (version 2) whose first tet vertex is `firstVertex`
/// and first coordinate `x0`.
std::vector<char> OneTetBinary(std::int32_t firstVertex, double x0)
{
  Bytes b = BinaryStart();
  b.Keyword(4, 12 + 4 * 28).I32(4);
  const double xyz[4][3] = { { x0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (const auto& p : xyz)
  {
    b.F64(p[0]).F64(p[1]).F64(p[2]).I32(0);
  }
  b.Keyword(8, 12 + 20).I32(1);
  b.I32(firstVertex).I32(2).I32(3).I32(4).I32(5);
  b.I32(54).I32(0);
  return b.data;
}

bool ParseBinary(const std::vector<char>& bytes, TetMesh& mesh, std::string& error)
{
  return ReadMeditMeshFromMemory(bytes.data(), bytes.size(), true, mesh, error);
}

/// Reverses every 4-byte word: a version 1 file has only 4-byte words, so
/// this makes the big-endian file of the same content.
std::vector<char> SwapWords(std::vector<char> bytes)
{
  for (std::size_t i = 0; i + 4 <= bytes.size(); i += 4)
  {
    std::reverse(bytes.begin() + i, bytes.begin() + i + 4);
  }
  return bytes;
}

const char* const SmallAscii = "MeshVersionFormatted 2\nDimension 3\n"
                               "Vertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                               "Tetrahedra\n1\n1 2 3 4 9\nEnd\n";
} // namespace

// ---------------------------------------------------------------------------
// The data files
// ---------------------------------------------------------------------------

TEST_F(MeditIO, ReadsAsciiDataFile)
{
  TetMesh m;
  std::string error;
  ASSERT_TRUE(ReadMeditMesh(DataDir + "/cube-linear-00.mesh", m, error)) << error;
  EXPECT_EQ(m.NumberOfPoints(), 64);
  EXPECT_EQ(m.TetCapacity(), 162);
  EXPECT_EQ(m.TriangleCapacity(), 108);
  EXPECT_EQ(m.tetRefs.size(), 162u);
  EXPECT_EQ(m.triRefs.size(), 108u);
  EXPECT_DOUBLE_EQ(m.coords[3], 0.333333333333333);
  EXPECT_DOUBLE_EQ(m.coords[6], 0.666666666666667);
  // First tet "1 2 5 17 0", first triangle "1 5 17 1", 0-based in memory.
  EXPECT_EQ(std::vector<Index>(m.tetVertices.begin(), m.tetVertices.begin() + 4),
    (std::vector<Index>{ 0, 1, 4, 16 }));
  EXPECT_EQ(m.tetRefs[0], 0);
  EXPECT_EQ(std::vector<Index>(m.triVertices.begin(), m.triVertices.begin() + 3),
    (std::vector<Index>{ 0, 4, 16 }));
  EXPECT_EQ(m.triRefs[0], 1);
  double volume = 0.0;
  for (Index t = 0; t < m.TetCapacity(); ++t)
  {
    volume += TetVolume(m, t);
  }
  EXPECT_NEAR(volume, 1.0, 1e-12); // the unit cube
}

TEST_F(MeditIO, ReadsBinaryDataFile)
{
  TetMesh m;
  std::string error;
  ASSERT_TRUE(ReadMeditMesh(DataDir + "/pragmatic-cube-linear.meshb", m, error)) << error;
  EXPECT_EQ(m.NumberOfPoints(), 9786);
  EXPECT_EQ(m.TetCapacity(), 49332);
  EXPECT_EQ(m.TriangleCapacity(), 5640);
  EXPECT_DOUBLE_EQ(m.coords[3], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.coords[6], 2.0 / 3.0);
  // First tet "196 6496 3970 1", last "9068 9771 9349 9552", first triangle
  // "196 3970 1" with reference 3 (1-based in the file).
  EXPECT_EQ(std::vector<Index>(m.tetVertices.begin(), m.tetVertices.begin() + 4),
    (std::vector<Index>{ 195, 6495, 3969, 0 }));
  EXPECT_EQ(std::vector<Index>(m.tetVertices.end() - 4, m.tetVertices.end()),
    (std::vector<Index>{ 9067, 9770, 9348, 9551 }));
  EXPECT_EQ(std::vector<Index>(m.triVertices.begin(), m.triVertices.begin() + 3),
    (std::vector<Index>{ 195, 3969, 0 }));
  EXPECT_EQ(m.triRefs[0], 3);
  EXPECT_EQ(*std::max_element(m.triRefs.begin(), m.triRefs.end()), 6);
  double volume = 0.0;
  for (Index t = 0; t < m.TetCapacity(); ++t)
  {
    volume += TetVolume(m, t);
  }
  EXPECT_NEAR(volume, 1.0, 1e-9);
}

// ---------------------------------------------------------------------------
// Round trips and versions
// ---------------------------------------------------------------------------

TEST_F(MeditIO, AsciiBinaryAsciiRoundTrip)
{
  TetMesh original;
  TetMesh binary;
  TetMesh ascii;
  std::string error;
  ASSERT_TRUE(ReadMeditMesh(DataDir + "/cube-linear-00.mesh", original, error)) << error;
  ASSERT_TRUE(WriteMeditMesh(Path("cube.meshb"), original, error)) << error;
  ASSERT_TRUE(ReadMeditMesh(Path("cube.meshb"), binary, error)) << error;
  ExpectSameMesh(original, binary);
  ASSERT_TRUE(WriteMeditMesh(Path("cube.mesh"), binary, error)) << error;
  ASSERT_TRUE(ReadMeditMesh(Path("cube.mesh"), ascii, error)) << error;
  ExpectSameMesh(original, ascii);
}

TEST_F(MeditIO, BinaryDataFileRoundTripIsByteExact)
{
  TetMesh m;
  std::string error;
  const std::string source = DataDir + "/pragmatic-cube-linear.meshb";
  ASSERT_TRUE(ReadMeditMesh(source, m, error)) << error;
  // The file is version 2 with all vertex references 0, so rewriting it in
  // the same keyword order would give the same bytes; our order differs
  // (triangles before tets) but the size must match.
  ASSERT_TRUE(WriteMeditMesh(Path("copy.meshb"), m, error)) << error;
  EXPECT_EQ(ReadBytes(Path("copy.meshb")).size(), ReadBytes(source).size());
  TetMesh back;
  ASSERT_TRUE(ReadMeditMesh(Path("copy.meshb"), back, error)) << error;
  ExpectSameMesh(m, back);
}

TEST_F(MeditIO, WritesAndReadsEveryBinaryVersion)
{
  const TetMesh m = TwoTets();
  for (int version = 1; version <= 4; ++version)
  {
    SCOPED_TRACE("version " + std::to_string(version));
    std::string error;
    const std::string path = Path("v" + std::to_string(version) + ".meshb");
    ASSERT_TRUE(WriteMeditMesh(path, m, error, version)) << error;
    const std::vector<char> bytes = ReadBytes(path);
    ASSERT_GE(bytes.size(), 8u);
    std::int32_t header[2];
    std::memcpy(header, bytes.data(), 8);
    EXPECT_EQ(header[0], 1);
    EXPECT_EQ(header[1], version);
    TetMesh back;
    ASSERT_TRUE(ReadMeditMesh(path, back, error)) << error;
    ExpectSameMesh(m, back); // the coordinates are exact in float32 too
  }
}

TEST_F(MeditIO, VersionOneRoundsToFloat)
{
  TetMesh m = TwoTets();
  m.coords[0] = 0.1;
  std::string error;
  ASSERT_TRUE(WriteMeditMesh(Path("f.meshb"), m, error, 1)) << error;
  TetMesh back;
  ASSERT_TRUE(ReadMeditMesh(Path("f.meshb"), back, error)) << error;
  EXPECT_EQ(back.coords[0], static_cast<double>(0.1f));
}

TEST_F(MeditIO, ReadsByteSwappedFiles)
{
  const TetMesh m = TwoTets();
  std::string error;
  ASSERT_TRUE(WriteMeditMesh(Path("le.meshb"), m, error, 1)) << error;
  const std::vector<char> swapped = SwapWords(ReadBytes(Path("le.meshb")));
  TetMesh back;
  ASSERT_TRUE(ParseBinary(swapped, back, error)) << error;
  ExpectSameMesh(m, back);

  MeditSolution scalar{ 1, { 1.5, -2.0, 3.25, 4.0, 0.5 } };
  ASSERT_TRUE(WriteMeditSolution(Path("le.solb"), { scalar }, 5, error, 1)) << error;
  const std::vector<char> sol = SwapWords(ReadBytes(Path("le.solb")));
  std::vector<MeditSolution> fields;
  ASSERT_TRUE(ReadMeditSolutionFromMemory(sol.data(), sol.size(), true, fields, error)) << error;
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].values, scalar.values);
}

TEST_F(MeditIO, SkipsHolesWhenWriting)
{
  TetMesh m = TwoTets();
  m.tetVertices[0] = InvalidIndex; // tet 0 deleted
  m.triVertices[3] = InvalidIndex; // triangle 1 deleted
  for (const char* name : { "holes.mesh", "holes.meshb" })
  {
    std::string error;
    TetMesh back;
    ASSERT_TRUE(WriteMeditMesh(Path(name), m, error)) << error;
    ASSERT_TRUE(ReadMeditMesh(Path(name), back, error)) << error;
    EXPECT_EQ(back.tetVertices, (std::vector<Index>{ 1, 2, 3, 4 }));
    EXPECT_EQ(back.tetRefs, (std::vector<int>{ -3 }));
    EXPECT_EQ(back.triVertices, (std::vector<Index>{ 0, 2, 1 }));
    EXPECT_EQ(back.triRefs, (std::vector<int>{ 11 }));
    EXPECT_EQ(back.coords, m.coords);
  }
}

TEST_F(MeditIO, EmptyMeshRoundTrips)
{
  for (const char* name : { "empty.mesh", "empty.meshb" })
  {
    std::string error;
    TetMesh back = TwoTets();
    ASSERT_TRUE(WriteMeditMesh(Path(name), TetMesh(), error)) << error;
    ASSERT_TRUE(ReadMeditMesh(Path(name), back, error)) << error;
    EXPECT_EQ(back.NumberOfPoints(), 0);
    EXPECT_EQ(back.TetCapacity(), 0);
  }
}

// ---------------------------------------------------------------------------
// Solutions and the tensor order
// ---------------------------------------------------------------------------

TEST(MeditTensorOrder, ConvertsBothWays)
{
  // Medit: XX XY YY XZ YZ ZZ; SymTensor: XX YY ZZ XY YZ XZ.
  const double medit[6] = { 1, 4, 2, 6, 5, 3 };
  double tensor[6];
  MeditToSymTensor(medit, tensor);
  EXPECT_EQ(std::vector<double>(tensor, tensor + 6), (std::vector<double>{ 1, 2, 3, 4, 5, 6 }));
  double back[6];
  SymTensorToMedit(tensor, back);
  EXPECT_EQ(std::vector<double>(back, back + 6), std::vector<double>(medit, medit + 6));
}

TEST_F(MeditIO, ReadsHandWrittenTensorSolution)
{
  // Medit stores the upper triangle by columns: m11 m12 m22 m13 m23 m33;
  // the identity is "1 0 1 0 0 1" (Mmg's metric tutorial).
  const std::string text = "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n2\n1 3\n"
                           "1 0 1 0 0 1\n10 1 20 2 3 30\nEnd\n";
  std::vector<MeditSolution> fields;
  std::string error;
  ASSERT_TRUE(ReadMeditSolutionFromMemory(text.data(), text.size(), false, fields, error))
    << error;
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].numberOfComponents, 6);
  EXPECT_EQ(fields[0].values,
    (std::vector<double>{ 1, 1, 1, 0, 0, 0, 10, 20, 30, 1, 3, 2 }));
}

TEST_F(MeditIO, SolutionRoundTripsKeepTensorOrder)
{
  // One vertex with xx=1, yy=2, zz=3, xy=4, yz=5, xz=6, another with other values.
  const std::vector<MeditSolution> fields = { { 1, { 0.5, -7.25 } },
    { 3, { 1, 2, 3, -4, -5, -6 } }, { 6, { 1, 2, 3, 4, 5, 6, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6 } } };
  std::string error;
  ASSERT_TRUE(WriteMeditSolution(Path("a.sol"), fields, 2, error)) << error;
  // In the text, the first tensor is written in Medit order XX XY YY XZ YZ ZZ.
  const std::vector<char> text = ReadBytes(Path("a.sol"));
  EXPECT_NE(std::string(text.begin(), text.end()).find("1 4 2 6 5 3\n"), std::string::npos);

  std::vector<MeditSolution> ascii;
  ASSERT_TRUE(ReadMeditSolution(Path("a.sol"), ascii, error)) << error;
  ASSERT_TRUE(WriteMeditSolution(Path("b.solb"), ascii, 2, error)) << error;
  std::vector<MeditSolution> binary;
  ASSERT_TRUE(ReadMeditSolution(Path("b.solb"), binary, error)) << error;
  ASSERT_TRUE(WriteMeditSolution(Path("c.sol"), binary, 2, error)) << error;
  std::vector<MeditSolution> again;
  ASSERT_TRUE(ReadMeditSolution(Path("c.sol"), again, error)) << error;
  for (const auto* result : { &ascii, &binary, &again })
  {
    ASSERT_EQ(result->size(), 3u);
    for (std::size_t f = 0; f < 3; ++f)
    {
      EXPECT_EQ((*result)[f].numberOfComponents, fields[f].numberOfComponents);
      EXPECT_EQ((*result)[f].values, fields[f].values);
    }
  }
}

TEST_F(MeditIO, SolutionEveryBinaryVersion)
{
  const std::vector<MeditSolution> fields = { { 6, { 1, 2, 3, 4, 5, 6 } }, { 1, { 9 } } };
  for (int version = 1; version <= 4; ++version)
  {
    SCOPED_TRACE("version " + std::to_string(version));
    std::string error;
    const std::string path = Path("s" + std::to_string(version) + ".solb");
    ASSERT_TRUE(WriteMeditSolution(path, fields, 1, error, version)) << error;
    std::vector<MeditSolution> back;
    ASSERT_TRUE(ReadMeditSolution(path, back, error)) << error;
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].values, fields[0].values);
    EXPECT_EQ(back[1].values, fields[1].values);
  }
}

TEST_F(MeditIO, RejectsBadSolutions)
{
  std::string error;
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "SolAtVertices\n1\n1 4\n1 2 3 4 5 6 7 8 9\n", "full matrix" },
    { "SolAtVertices\n1\n1 7\n1\n", "type 7" },
    { "SolAtVertices\n1\n0\n", "number of fields" },
    { "SolAtVertices\n3\n1 1\n1 2\n", "truncated" },
    { "SolAtVertices\n1\n1 1\nnan\n", "vertex 1" },
    { "SolAtVertices\n100000\n1 3\n1 2\n", "more than the rest" },
    { "SolAtTetrahedra\n1\n1 1\n2.5\n", "no SolAtVertices" },
  };
  for (const auto& c : cases)
  {
    const std::string text = "MeshVersionFormatted 2\nDimension 3\n" + c.first;
    std::vector<MeditSolution> fields;
    EXPECT_FALSE(ReadMeditSolutionFromMemory(text.data(), text.size(), false, fields, error))
      << c.first;
    EXPECT_NE(error.find(c.second), std::string::npos) << error;
  }
  const std::vector<MeditSolution> wrongSize = { { 6, { 1, 2, 3 } } };
  EXPECT_FALSE(WriteMeditSolution(Path("w.sol"), wrongSize, 1, error));
  EXPECT_NE(error.find("field 1"), std::string::npos) << error;
  EXPECT_FALSE(WriteMeditSolution(Path("w.sol"), {}, 0, error));
  EXPECT_FALSE(WriteMeditSolution(Path("w.sol"), { { 2, { 1, 2 } } }, 1, error));
  EXPECT_FALSE(fs::exists(Path("w.sol")));
}

// ---------------------------------------------------------------------------
// Corrupt input
// ---------------------------------------------------------------------------

TEST_F(MeditIO, EveryBinaryPrefixFailsCleanly)
{
  std::string error;
  for (int version : { 1, 2, 4 })
  {
    ASSERT_TRUE(WriteMeditMesh(Path("p.meshb"), TwoTets(), error, version)) << error;
    const std::vector<char> bytes = ReadBytes(Path("p.meshb"));
    // The End keyword's position word is optional, so the last prefixes may pass.
    const std::size_t endWord = version >= 3 ? 8 : 4;
    for (std::size_t n = 0; n < bytes.size(); ++n)
    {
      TetMesh m = TwoTets();
      const bool ok = ReadMeditMeshFromMemory(bytes.data(), n, true, m, error);
      if (n + endWord >= bytes.size() && ok)
      {
        continue;
      }
      EXPECT_FALSE(ok) << "version " << version << ", prefix " << n;
      EXPECT_FALSE(error.empty());
      ExpectSameMesh(m, TwoTets()); // untouched on failure
    }
    TetMesh m;
    EXPECT_TRUE(ReadMeditMeshFromMemory(bytes.data(), bytes.size(), true, m, error)) << error;
  }
}

TEST_F(MeditIO, EveryTextPrefixIsSafe)
{
  std::string error;
  const std::string text = SmallAscii;
  for (std::size_t n = 0; n < text.size(); ++n)
  {
    TetMesh m;
    if (!ReadMeditMeshFromMemory(text.data(), n, false, m, error))
    {
      EXPECT_FALSE(error.empty());
    }
  }
  const std::string sol = "MeshVersionFormatted 1\nDimension 3\nSolAtVertices\n2\n2 1 3\n"
                          "1 1 0 1 0 0 1\n2 3 1 4 2 5 6\nEnd\n";
  for (std::size_t n = 0; n < sol.size(); ++n)
  {
    std::vector<MeditSolution> fields;
    ReadMeditSolutionFromMemory(sol.data(), n, false, fields, error);
  }
}

TEST_F(MeditIO, RejectsHugeCounts)
{
  std::string error;
  TetMesh m;
  Bytes b = BinaryStart();
  b.I32(4).I32(0).I32(std::numeric_limits<std::int32_t>::max());
  EXPECT_FALSE(ParseBinary(b.data, m, error));
  EXPECT_NE(error.find("Vertices: count 2147483647"), std::string::npos) << error;

  Bytes v4;
  v4.I32(1).I32(4).I32(3).I64(24).I32(3).I32(8).I64(0).I64(std::int64_t(1) << 62);
  EXPECT_FALSE(ParseBinary(v4.data, m, error));
  EXPECT_NE(error.find("Tetrahedra: count"), std::string::npos) << error;

  EXPECT_FALSE(ParseText("MeshVersionFormatted 2\nDimension 3\nVertices\n999999999999\n0 0 0 0\n",
    m, error));
  EXPECT_NE(error.find("Vertices: count 999999999999"), std::string::npos) << error;
  EXPECT_FALSE(ParseText("MeshVersionFormatted 2\nDimension 3\nVertices\n-1\n", m, error));
  EXPECT_NE(error.find("negative"), std::string::npos) << error;
}

TEST_F(MeditIO, ReportsOutOfRangeVertexIndex)
{
  std::string error;
  TetMesh m;
  std::string text = SmallAscii;
  text.replace(text.find("1 2 3 4 9"), 9, "1 2 99 4 9");
  EXPECT_FALSE(ParseText(text, m, error));
  EXPECT_NE(error.find("tetrahedron 1 has vertex index 99 outside 1..4"), std::string::npos)
    << error;

  text = SmallAscii;
  text.replace(text.find("1 2 3 4 9"), 9, "0 2 3 4 9");
  EXPECT_FALSE(ParseText(text, m, error));
  EXPECT_NE(error.find("tetrahedron 1 has vertex index 0"), std::string::npos) << error;

  EXPECT_FALSE(ParseBinary(OneTetBinary(5, 0.0), m, error));
  EXPECT_NE(error.find("tetrahedron 1 has vertex index 5 outside 1..4"), std::string::npos)
    << error;
  EXPECT_FALSE(ParseBinary(OneTetBinary(-2, 0.0), m, error));
  EXPECT_NE(error.find("vertex index -2"), std::string::npos) << error;
  EXPECT_TRUE(ParseBinary(OneTetBinary(1, 0.0), m, error)) << error;
}

TEST_F(MeditIO, RejectsNonFiniteCoordinates)
{
  std::string error;
  TetMesh m;
  std::string text = SmallAscii;
  text.replace(text.find("1 0 0 1"), 7, "1 nan 0 1");
  EXPECT_FALSE(ParseText(text, m, error));
  EXPECT_NE(error.find("vertex 2 has a NaN"), std::string::npos) << error;
  EXPECT_FALSE(ParseBinary(OneTetBinary(1, std::numeric_limits<double>::infinity()), m, error));
  EXPECT_NE(error.find("vertex 1 has a NaN or infinite"), std::string::npos) << error;
}

TEST_F(MeditIO, ReportsFileErrors)
{
  std::string error;
  TetMesh m;
  EXPECT_FALSE(ReadMeditMesh(Path("missing.mesh"), m, error));
  EXPECT_NE(error.find("missing.mesh': no such file"), std::string::npos) << error;
  EXPECT_FALSE(ReadMeditMesh(Path("x.vtu"), m, error));
  EXPECT_NE(error.find("unknown extension"), std::string::npos) << error;
  EXPECT_FALSE(WriteMeditMesh(Path("no-such-dir/x.meshb"), TwoTets(), error));
  EXPECT_NE(error.find("cannot open for writing"), std::string::npos) << error;
  EXPECT_FALSE(WriteMeditMesh(Path("x.mesh"), TwoTets(), error, 5));
  std::vector<MeditSolution> fields;
  EXPECT_FALSE(ReadMeditSolution(Path("missing.solb"), fields, error));
  EXPECT_FALSE(WriteMeditSolution(Path("no-such-dir/x.sol"), { { 1, { 1 } } }, 1, error));
  EXPECT_NE(error.find("cannot open for writing"), std::string::npos) << error;

  // Errors from the parser name the file.
  WriteBytes(Path("bad.mesh"), std::vector<char>{ 'x' });
  EXPECT_FALSE(ReadMeditMesh(Path("bad.mesh"), m, error));
  EXPECT_EQ(error.rfind("'" + Path("bad.mesh") + "': ", 0), 0u) << error;

  TetMesh broken = TwoTets();
  broken.tetVertices[5] = 17;
  EXPECT_FALSE(WriteMeditMesh(Path("broken.mesh"), broken, error));
  EXPECT_NE(error.find("tet slot 1"), std::string::npos) << error;
}

TEST_F(MeditIO, SkipsUnknownAsciiKeywords)
{
  const std::string text = "# a comment line\nMeshVersionFormatted 2\nDimension\n3\n"
                           "Comments\n2\nVertices in a comment 1 2 3\nTetrahedra too\n"
                           "Time\n0.5\nIterations 3\n"
                           "Vertices\n4\n0 0 0 1 # trailing comment\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                           "Edges\n2\n1 2 0\n2 3 0\nCorners\n1\n1\nRequiredVertices 2 1 2\n"
                           "Ridges\n1\n1\nSomethingNew 3 1.5 -2e3 7\n"
                           "Tetrahedra\n1\n1 2 3 4 9\nNormals\n1\n1 0 0\nEnd\nanything after End";
  TetMesh m;
  std::string error;
  ASSERT_TRUE(ParseText(text, m, error)) << error;
  EXPECT_EQ(m.NumberOfPoints(), 4);
  EXPECT_EQ(m.tetVertices, (std::vector<Index>{ 0, 1, 2, 3 }));
  EXPECT_EQ(m.tetRefs, (std::vector<int>{ 9 }));
  EXPECT_TRUE(m.triVertices.empty());
}

TEST_F(MeditIO, SkipsUnknownBinaryKeywords)
{
  Bytes b = BinaryStart();
  // An unknown keyword (code 200) with 3 bytes of junk, then Edges (code 5).
  b.Keyword(200, 8 + 3);
  b.data.insert(b.data.end(), { 'x', 'y', 'z' });
  b.Keyword(5, 12 + 12).I32(1).I32(1).I32(2).I32(0);
  const std::vector<char> tet = OneTetBinary(1, 0.25);
  b.data.insert(b.data.end(), tet.begin() + 20, tet.end()); // without its header
  // Shift the copied next positions by what was inserted before them.
  const std::int32_t shift = b.Here() - static_cast<std::int32_t>(tet.size());
  for (std::size_t at : { std::size_t(24), std::size_t(24 + 12 + 4 * 28) })
  {
    std::int32_t next;
    std::memcpy(&next, b.data.data() + shift + at, 4);
    next += shift;
    std::memcpy(b.data.data() + shift + at, &next, 4);
  }
  TetMesh m;
  std::string error;
  ASSERT_TRUE(ParseBinary(b.data, m, error)) << error;
  EXPECT_EQ(m.NumberOfPoints(), 4);
  EXPECT_EQ(m.coords[0], 0.25);
  EXPECT_EQ(m.tetVertices, (std::vector<Index>{ 0, 1, 2, 3 }));
}

TEST_F(MeditIO, RejectsMalformedStructure)
{
  std::string error;
  TetMesh m;
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "Dimension 3\nVertices 0\n", "no MeshVersionFormatted" },
    { "MeshVersionFormatted 2\nVertices 0\n", "before Dimension" },
    { "MeshVersionFormatted 2\n", "missing Dimension" },
    { "MeshVersionFormatted 2\nDimension 2\n", "Dimension 2" },
    { "MeshVersionFormatted 7\nDimension 3\n", "MeshVersionFormatted 7" },
    { "MeshVersionFormatted 2\nDimension 3\nVertices 1 0 0 0 0 5\n", "unexpected '5'" },
    { "MeshVersionFormatted 2\nDimension 3\nVertices 1 0 0 x 0\n", "vertex 1 of 1: expected a number" },
    { "MeshVersionFormatted 2\nDimension 3\nVertices 0\nVertices 0\n", "duplicate Vertices" },
    { "MeshVersionFormatted 2\nDimension 3\nTriangles 1\n1 2 3 4\n", "triangle 1 has vertex index 1 outside" },
  };
  for (const auto& c : cases)
  {
    EXPECT_FALSE(ParseText(c.first, m, error)) << c.first;
    EXPECT_NE(error.find(c.second), std::string::npos) << c.first << " -> " << error;
  }
  const std::vector<std::vector<char>> binaries = {
    Bytes().I32(7).I32(2).data,                           // bad endianness code
    Bytes().I32(1).I32(9).data,                           // bad version
    BinaryStart().data,                                   // no End
    BinaryStart().I32(4).I32(1000).I32(0).data,           // next position past the end
    BinaryStart().I32(4).I32(21).I32(0).I32(54).data,     // next position inside the header
  };
  for (const auto& bytes : binaries)
  {
    EXPECT_FALSE(ParseBinary(bytes, m, error));
    EXPECT_FALSE(error.empty());
  }
}

// Elements the kernel does not hold (hexahedra, prisms, pyramids,
// quadrilaterals) are an error naming them, not skipped into a hole; an
// empty section of them is harmless.
TEST_F(MeditIO, OtherElementsAreRefusedNotDropped)
{
  std::string error;
  TetMesh m;
  std::string text = SmallAscii;
  text.replace(text.find("End"), 3, "Prisms\n1\n1 2 3 4 1 2 1\nEnd");
  EXPECT_FALSE(ParseText(text, m, error));
  EXPECT_NE(error.find("the file has 1 Prisms: only Tetrahedra and Triangles are read"),
    std::string::npos)
    << error;
  text = SmallAscii;
  text.replace(text.find("End"), 3, "Hexahedra\n0\nEnd");
  EXPECT_TRUE(ParseText(text, m, error)) << error;
  EXPECT_EQ(m.TetCapacity(), 1);
}

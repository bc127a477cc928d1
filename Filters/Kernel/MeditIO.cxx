// Medit (.mesh/.meshb/.sol/.solb) reader and writer; see MeditIO.h for the
// format notes. Inputs are parsed from memory with every count checked
// against the bytes left, so corrupt files fail cleanly instead of allocating.
// Keyword readers and writers are templates over a binary or a text
// source/sink, so both encodings share one implementation of each keyword.
#include "MeditIO.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string_view>
#include <system_error>

namespace paraadapt
{
namespace
{
// GMF keyword codes (libMeshb numbering).
constexpr std::int32_t KwDimension = 3;
constexpr std::int32_t KwVertices = 4;
constexpr std::int32_t KwTriangles = 6;
constexpr std::int32_t KwTetrahedra = 8;
// Elements the kernel has no room for: a file with some is refused rather
// than read without them (a hole where they were).
constexpr std::int32_t KwQuadrilaterals = 7;
constexpr std::int32_t KwPrisms = 9;
constexpr std::int32_t KwHexahedra = 10;
constexpr std::int32_t KwPyramids = 49;
constexpr std::int32_t KwEnd = 54;
constexpr std::int32_t KwSolAtVertices = 62;

// Sanity bound on the number of fields of one solution keyword.
constexpr std::int64_t MaxSolutionFields = 1000;
constexpr std::int64_t MaxInt32 = std::numeric_limits<std::int32_t>::max();

bool Fail(std::string& error, std::string message)
{
  error = std::move(message);
  return false;
}

template <typename T>
std::string Num(T v)
{
  return std::to_string(static_cast<long long>(v));
}

/// What is being read, for error messages: "Vertices: vertex 5 of 64".
struct Section
{
  const char* keyword;
  const char* entity;
  std::int64_t count; // 0 for a single header value
};

std::string Describe(const Section& s, std::int64_t i)
{
  std::string d = std::string(s.keyword) + ": " + s.entity;
  return s.count > 0 ? d + " " + Num(i) + " of " + Num(s.count) : d;
}

/// Word sizes of one binary version.
struct BinaryLayout
{
  int version = 2;
  std::size_t realBytes = 8;
  std::size_t intBytes = 4;
  std::size_t posBytes = 4;

  explicit BinaryLayout(int v)
    : version(v)
    , realBytes(v == 1 ? 4 : 8)
    , intBytes(v == 4 ? 8 : 4)
    , posBytes(v >= 3 ? 8 : 4)
  {
  }

  /// Bytes of a keyword block: code, next position, count, `int32s` extra
  /// header words (solution types), then `count` lines.
  std::uint64_t SectionBytes(
    std::int64_t count, std::size_t ints, std::size_t reals, std::size_t int32s = 0) const
  {
    return 4 + posBytes + intBytes + 4 * int32s +
      static_cast<std::uint64_t>(count) * (ints * intBytes + reals * realBytes);
  }
};

// ---------------------------------------------------------------------------
// Sources: where keyword readers get their values from
// ---------------------------------------------------------------------------

/// Binary input. Reads never pass the end of the current keyword (its
/// next-keyword position) or of the input.
class BinarySource
{
public:
  BinarySource(const char* data, std::size_t size)
    : Data(reinterpret_cast<const unsigned char*>(data))
    , Size(size)
    , Limit(size)
  {
  }

  bool Header(std::string& error)
  {
    std::int32_t code = 0;
    std::int32_t version = 0;
    if (!Word(&code, 4))
    {
      return Fail(error, "binary file too short for its header");
    }
    // A byte-swapped 1: written with the other endianness, swap every word.
    Swap = code == 0x01000000;
    if (code != 1 && !Swap)
    {
      return Fail(error, "not a binary Medit file (endianness code " + Num(code) + ", expected 1)");
    }
    if (!Word(&version, 4))
    {
      return Fail(error, "binary file too short for its version");
    }
    if (version < 1 || version > 4)
    {
      return Fail(error, "unsupported binary version " + Num(version) + " (expected 1 to 4)");
    }
    Layout = BinaryLayout(version);
    return true;
  }

  /// Reads a keyword code and its next-keyword position. The position must
  /// move forward and stay inside the input, so the keyword loop terminates.
  bool Keyword(std::int32_t& code, std::string& error)
  {
    Limit = Size;
    const std::size_t start = Pos;
    std::int64_t next = 0;
    if (!Word(&code, 4))
    {
      return Fail(error, "truncated binary file: no End keyword (input ends at byte " +
          Num(start) + ")");
    }
    if (code == KwEnd)
    {
      return true; // its position word is not needed
    }
    if (!Integer(Layout.posBytes, next))
    {
      return Fail(error, "truncated binary file in the header of keyword " + Num(code));
    }
    if (next != 0 && (next < static_cast<std::int64_t>(Pos) || static_cast<std::uint64_t>(next) > Size))
    {
      return Fail(error, "keyword " + Num(code) + " at byte " + Num(start) +
          ": next-keyword position " + Num(next) +
          (static_cast<std::uint64_t>(next) > Size ? " is past the end of the file (truncated?)"
                                                   : " lies inside its own header"));
    }
    Next = static_cast<std::size_t>(next);
    Limit = Next != 0 ? Next : Size;
    return true;
  }

  /// Moves to the next keyword; false after the last one (next position 0).
  bool Advance()
  {
    Pos = Next;
    return Next != 0;
  }

  bool Int(std::int64_t& v, const Section& s, std::int64_t i, std::string& error)
  {
    return Integer(Layout.intBytes, v) || Truncated(s, i, error);
  }
  /// Dimension, number of solution fields and their types: int32 in every version.
  bool Int32(std::int64_t& v, const Section& s, std::int64_t i, std::string& error)
  {
    return Integer(4, v) || Truncated(s, i, error);
  }
  bool Real(double& v, const Section& s, std::int64_t i, std::string& error)
  {
    float f = 0.0f;
    if (Layout.realBytes == 8 ? Word(&v, 8) : Word(&f, 4))
    {
      v = Layout.realBytes == 8 ? v : f;
      return true;
    }
    return Truncated(s, i, error);
  }

  /// Whether `count` lines of `ints` integers and `reals` reals fit in the keyword.
  bool Fits(std::int64_t count, std::size_t ints, std::size_t reals) const
  {
    const std::size_t line = ints * Layout.intBytes + reals * Layout.realBytes;
    return line == 0 || static_cast<std::uint64_t>(count) <= (Limit - Pos) / line;
  }

  std::string Where() const { return "byte " + Num(Pos) + ": "; }

private:
  bool Truncated(const Section& s, std::int64_t i, std::string& error) const
  {
    return Fail(error, Where() + Describe(s, i) + ": data ends early (truncated)");
  }

  bool Integer(std::size_t bytes, std::int64_t& v)
  {
    std::int32_t i = 0;
    if (bytes == 8 ? !Word(&v, 8) : !Word(&i, 4))
    {
      return false;
    }
    v = bytes == 8 ? v : i;
    return true;
  }

  bool Word(void* out, std::size_t n)
  {
    if (Pos > Limit || Limit - Pos < n)
    {
      return false;
    }
    unsigned char tmp[8];
    std::memcpy(tmp, Data + Pos, n);
    if (Swap)
    {
      std::reverse(tmp, tmp + n);
    }
    std::memcpy(out, tmp, n);
    Pos += n;
    return true;
  }

  const unsigned char* Data;
  std::size_t Size;
  std::size_t Limit;
  std::size_t Pos = 0;
  std::size_t Next = 0;
  bool Swap = false;
  BinaryLayout Layout{ 2 };
};

bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

bool IsLetter(char c)
{
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// Strips one leading '+', which from_chars does not accept.
bool StripPlus(std::string_view& t)
{
  if (!t.empty() && t.front() == '+')
  {
    t.remove_prefix(1);
    if (!t.empty() && (t.front() == '+' || t.front() == '-'))
    {
      return false;
    }
  }
  return !t.empty();
}

bool ParseInteger(std::string_view t, std::int64_t& v)
{
  if (!StripPlus(t))
  {
    return false;
  }
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

// Locale independent; also takes the Fortran exponent letter D.
bool ParseReal(std::string_view t, double& v)
{
  char buffer[64];
  if (!StripPlus(t))
  {
    return false;
  }
  if (t.size() < sizeof(buffer) && t.find_first_of("dD") != std::string_view::npos)
  {
    std::transform(
      t.begin(), t.end(), buffer, [](char c) { return c == 'd' || c == 'D' ? 'e' : c; });
    t = std::string_view(buffer, t.size());
  }
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

/// ASCII input: whitespace-separated tokens, `#` comments, line numbers.
class TextSource
{
public:
  TextSource(const char* data, std::size_t size)
    : Cur(data)
    , End(data + size)
  {
  }

  bool Next(std::string_view& token)
  {
    SkipBlanks();
    const char* begin = Cur;
    while (Cur < End && !IsBlank(*Cur))
    {
      ++Cur;
    }
    token = std::string_view(begin, static_cast<std::size_t>(Cur - begin));
    return !token.empty();
  }

  bool Int(std::int64_t& v, const Section& s, std::int64_t i, std::string& error)
  {
    std::string_view t;
    return (Next(t) && ParseInteger(t, v)) || BadToken(t, s, i, "an integer", error);
  }
  bool Int32(std::int64_t& v, const Section& s, std::int64_t i, std::string& error)
  {
    return Int(v, s, i, error);
  }
  bool Real(double& v, const Section& s, std::int64_t i, std::string& error)
  {
    std::string_view t;
    return (Next(t) && ParseReal(t, v)) || BadToken(t, s, i, "a number", error);
  }

  /// Whether `count` lines of numbers can fit in the rest of the text: each
  /// number takes at least one character and one separator.
  bool Fits(std::int64_t count, std::size_t ints, std::size_t reals) const
  {
    const std::size_t numbers = ints + reals;
    return numbers == 0 || static_cast<std::uint64_t>(count) <= (Remaining() + 1) / (2 * numbers);
  }

  /// Skips a keyword the reader does not use: Comments line by line, any
  /// other keyword's numeric data up to the next keyword.
  void SkipKeyword(bool comments)
  {
    std::string_view token;
    std::int64_t count = 0;
    if (comments && Next(token) && ParseInteger(token, count))
    {
      for (std::int64_t i = 0; i <= count && Cur < End; ++i)
      {
        SkipLine(); // the rest of the count's line, then one line per comment
      }
      return;
    }
    while (!AtKeywordOrEnd())
    {
      Next(token);
    }
  }

  std::string Where() const { return "line " + Num(LineNumber) + ": "; }

private:
  std::size_t Remaining() const { return static_cast<std::size_t>(End - Cur); }

  bool AtKeywordOrEnd()
  {
    SkipBlanks();
    return Cur == End || IsLetter(*Cur);
  }

  void SkipLine()
  {
    while (Cur < End && *Cur != '\n')
    {
      ++Cur;
    }
    if (Cur < End)
    {
      ++Cur;
      ++LineNumber;
    }
  }

  void SkipBlanks()
  {
    while (Cur < End && (IsBlank(*Cur) || *Cur == '#'))
    {
      if (*Cur == '#')
      {
        while (Cur < End && *Cur != '\n')
        {
          ++Cur;
        }
        continue;
      }
      LineNumber += *Cur == '\n';
      ++Cur;
    }
  }

  bool BadToken(std::string_view token, const Section& s, std::int64_t i, const char* expected,
    std::string& error) const
  {
    if (token.empty())
    {
      return Fail(error, Where() + Describe(s, i) + ": file ends early (truncated)");
    }
    return Fail(error, Where() + Describe(s, i) + ": expected " + expected + ", got '" +
        std::string(token.substr(0, 40)) + "'");
  }

  const char* Cur;
  const char* End;
  std::size_t LineNumber = 1;
};

// ---------------------------------------------------------------------------
// Keyword readers, shared by both sources
// ---------------------------------------------------------------------------

std::string NonFinite(const char* keyword, std::int64_t vertex)
{
  return std::string(keyword) + ": vertex " + Num(vertex) + " has a NaN or infinite value";
}

// Reads a line count and checks that the lines can fit in the input.
template <typename Source>
bool ReadCount(Source& in, const char* keyword, std::size_t ints, std::size_t reals,
  std::int64_t& count, std::string& error)
{
  if (!in.Int(count, Section{ keyword, "count", 0 }, 0, error))
  {
    return false;
  }
  if (count < 0 || !in.Fits(count, ints, reals))
  {
    return Fail(error, in.Where() + keyword + ": count " + Num(count) +
        (count < 0 ? " is negative" : " is more than the rest of the file can hold (truncated?)"));
  }
  return true;
}

template <typename Source>
bool ReadDimension(Source& in, int& dimension, std::string& error)
{
  std::int64_t dim = 0;
  if (!in.Int32(dim, Section{ "Dimension", "value", 0 }, 0, error))
  {
    return false;
  }
  if (dim != 3)
  {
    return Fail(error, in.Where() + "Dimension " + Num(dim) + " is not supported (only 3D)");
  }
  dimension = 3;
  return true;
}

template <typename Source>
bool ReadVertices(Source& in, TetMesh& mesh, std::string& error)
{
  std::int64_t count = 0;
  if (!ReadCount(in, "Vertices", 1, 3, count, error))
  {
    return false;
  }
  if (count > MaxInt32)
  {
    return Fail(error, "Vertices: " + Num(count) + " vertices do not fit 32-bit indices");
  }
  const Section s{ "Vertices", "vertex", count };
  mesh.coords.reserve(static_cast<std::size_t>(3 * count));
  for (std::int64_t v = 1; v <= count; ++v)
  {
    double x[3];
    std::int64_t ref = 0;
    if (!in.Real(x[0], s, v, error) || !in.Real(x[1], s, v, error) ||
      !in.Real(x[2], s, v, error) || !in.Int(ref, s, v, error))
    {
      return false;
    }
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      return Fail(error, in.Where() + NonFinite("Vertices", v));
    }
    mesh.coords.insert(mesh.coords.end(), x, x + 3);
  }
  return true;
}

/// Triangles (3 nodes) or tetrahedra (4 nodes), each followed by a reference.
/// Indices are checked here against 1..2^31-1 and against the vertex count
/// once the whole file is read (keywords may come in any order).
template <typename Source>
bool ReadElements(Source& in, const char* keyword, const char* entity, int nodes,
  std::vector<Index>& vertices, std::vector<int>& refs, std::string& error)
{
  std::int64_t count = 0;
  if (!ReadCount(in, keyword, static_cast<std::size_t>(nodes + 1), 0, count, error))
  {
    return false;
  }
  if (count > MaxInt32 / 4)
  {
    return Fail(error, std::string(keyword) + ": " + Num(count) + " elements do not fit 32-bit ids");
  }
  const Section s{ keyword, entity, count };
  vertices.reserve(static_cast<std::size_t>(nodes * count));
  refs.reserve(static_cast<std::size_t>(count));
  for (std::int64_t e = 1; e <= count; ++e)
  {
    std::int64_t v = 0;
    for (int k = 0; k < nodes; ++k)
    {
      if (!in.Int(v, s, e, error))
      {
        return false;
      }
      if (v < 1 || v > MaxInt32)
      {
        return Fail(error, in.Where() + keyword + ": " + entity + " " + Num(e) +
            " has vertex index " + Num(v) + " (indices are 1-based)");
      }
      vertices.push_back(static_cast<Index>(v - 1));
    }
    if (!in.Int(v, s, e, error))
    {
      return false;
    }
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    {
      return Fail(error, in.Where() + keyword + ": " + entity + " " + Num(e) + " has reference " +
          Num(v) + ", outside the int range");
    }
    refs.push_back(static_cast<int>(v));
  }
  return true;
}

/// Field types (1 scalar, 2 vector, 3 symmetric matrix) to component counts.
bool FieldComponents(const std::vector<std::int64_t>& types, std::vector<int>& components,
  std::size_t& lineSize, std::string& error)
{
  lineSize = 0;
  for (std::size_t f = 0; f < types.size(); ++f)
  {
    const std::int64_t t = types[f];
    if (t < 1 || t > 3)
    {
      return Fail(error, "SolAtVertices: field " + Num(f + 1) + " has type " + Num(t) +
          (t == 4 ? " (full matrix), which is not supported" : ", expected 1, 2 or 3"));
    }
    components.push_back(t == 1 ? 1 : t == 2 ? 3 : 6);
    lineSize += static_cast<std::size_t>(components.back());
  }
  return true;
}

/// Appends one vertex's values, converting tensors to SymTensor order.
bool StoreSolutionLine(const std::vector<double>& line, std::int64_t vertex,
  std::vector<MeditSolution>& fields, std::string& error)
{
  std::size_t offset = 0;
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    const int nc = fields[f].numberOfComponents;
    double tensor[6];
    const double* values = line.data() + offset;
    for (int c = 0; c < nc; ++c)
    {
      if (!std::isfinite(values[c]))
      {
        return Fail(error, NonFinite("SolAtVertices", vertex) + " in field " + Num(f + 1));
      }
    }
    if (nc == 6)
    {
      MeditToSymTensor(values, tensor);
      values = tensor;
    }
    fields[f].values.insert(fields[f].values.end(), values, values + nc);
    offset += static_cast<std::size_t>(nc);
  }
  return true;
}

template <typename Source>
bool ReadSolAtVertices(Source& in, std::vector<MeditSolution>& fields, std::string& error)
{
  std::int64_t count = 0;
  std::int64_t numberOfFields = 0;
  if (!ReadCount(in, "SolAtVertices", 0, 0, count, error) ||
    !in.Int32(numberOfFields, Section{ "SolAtVertices", "number of fields", 0 }, 0, error))
  {
    return false;
  }
  if (numberOfFields < 1 || numberOfFields > MaxSolutionFields)
  {
    return Fail(error, in.Where() + "SolAtVertices: invalid number of fields " + Num(numberOfFields));
  }
  std::vector<std::int64_t> types(static_cast<std::size_t>(numberOfFields));
  const Section typeSection{ "SolAtVertices", "field type", numberOfFields };
  for (std::size_t f = 0; f < types.size(); ++f)
  {
    if (!in.Int32(types[f], typeSection, static_cast<std::int64_t>(f + 1), error))
    {
      return false;
    }
  }
  std::vector<int> components;
  std::size_t lineSize = 0;
  if (!FieldComponents(types, components, lineSize, error))
  {
    return false;
  }
  if (!in.Fits(count, 0, lineSize))
  {
    return Fail(error, in.Where() + "SolAtVertices: count " + Num(count) +
        " is more than the rest of the file can hold (truncated?)");
  }
  fields.assign(components.size(), MeditSolution());
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    fields[f].numberOfComponents = components[f];
    fields[f].values.reserve(static_cast<std::size_t>(count) * components[f]);
  }
  const Section s{ "SolAtVertices", "vertex", count };
  std::vector<double> line(lineSize);
  for (std::int64_t v = 1; v <= count; ++v)
  {
    for (double& x : line)
    {
      if (!in.Real(x, s, v, error))
      {
        return false;
      }
    }
    if (!StoreSolutionLine(line, v, fields, error))
    {
      return false;
    }
  }
  return true;
}

/// Records that a keyword was read; a second occurrence is an error.
bool FirstTime(unsigned& seen, std::int32_t code, const char* keyword, std::string& error)
{
  const unsigned bit = 1u << (code % 32);
  if (seen & bit)
  {
    return Fail(error, std::string("duplicate ") + keyword + " keyword");
  }
  seen |= bit;
  return true;
}

struct MeshState
{
  TetMesh mesh;
  int dimension = 0;
  unsigned seen = 0;
};

struct SolutionState
{
  std::vector<MeditSolution> fields;
  int dimension = 0;
  unsigned seen = 0;
};

/// Data keywords need Dimension first (as libMeshb writes it) and only once.
bool StartDataKeyword(
  int dimension, unsigned& seen, std::int32_t code, const char* keyword, std::string& error)
{
  if (dimension != 3)
  {
    return Fail(error, std::string(keyword) + " comes before Dimension");
  }
  return FirstTime(seen, code, keyword, error);
}

/// Reads one mesh keyword. Returns 1 if read, 0 if not a mesh keyword (the
/// caller skips it), -1 on error.
template <typename Source>
int ReadMeshKeyword(Source& in, std::int32_t code, MeshState& st, std::string& error)
{
  TetMesh& m = st.mesh;
  bool ok = true;
  switch (code)
  {
    case KwDimension:
      ok = ReadDimension(in, st.dimension, error);
      break;
    case KwVertices:
      ok = StartDataKeyword(st.dimension, st.seen, code, "Vertices", error) &&
        ReadVertices(in, m, error);
      break;
    case KwTriangles:
      ok = StartDataKeyword(st.dimension, st.seen, code, "Triangles", error) &&
        ReadElements(in, "Triangles", "triangle", 3, m.triVertices, m.triRefs, error);
      break;
    case KwTetrahedra:
      ok = StartDataKeyword(st.dimension, st.seen, code, "Tetrahedra", error) &&
        ReadElements(in, "Tetrahedra", "tetrahedron", 4, m.tetVertices, m.tetRefs, error);
      break;
    case KwQuadrilaterals:
    case KwPrisms:
    case KwHexahedra:
    case KwPyramids:
    {
      const char* name = code == KwQuadrilaterals ? "Quadrilaterals"
        : code == KwPrisms                         ? "Prisms"
        : code == KwHexahedra                      ? "Hexahedra"
                                                   : "Pyramids";
      const int nodes = code == KwQuadrilaterals ? 4 : code == KwPrisms ? 6 : code == KwHexahedra ? 8 : 5;
      std::int64_t count = 0;
      ok = ReadCount(in, name, static_cast<std::size_t>(nodes + 1), 0, count, error);
      if (ok && count > 0)
        ok = Fail(error, std::string("the file has ") + Num(count) + " " + name +
            ": only Tetrahedra and Triangles are read (split the mesh into tetrahedra first)");
      break;
    }
    default:
      return 0;
  }
  return ok ? 1 : -1;
}

template <typename Source>
int ReadSolutionKeyword(Source& in, std::int32_t code, SolutionState& st, std::string& error)
{
  bool ok = true;
  if (code == KwDimension)
  {
    ok = ReadDimension(in, st.dimension, error);
  }
  else if (code == KwSolAtVertices)
  {
    ok = StartDataKeyword(st.dimension, st.seen, code, "SolAtVertices", error) &&
      ReadSolAtVertices(in, st.fields, error);
  }
  else
  {
    return 0;
  }
  return ok ? 1 : -1;
}

// ---------------------------------------------------------------------------
// Keyword loops
// ---------------------------------------------------------------------------

/// Binary: keywords are chained by their next positions; unknown ones are
/// skipped through them. `read(source, code)` returns -1 on error.
template <typename Read>
bool ParseBinary(const char* data, std::size_t size, Read read, std::string& error)
{
  BinarySource in(data, size);
  if (!in.Header(error))
  {
    return false;
  }
  for (;;)
  {
    std::int32_t code = 0;
    if (!in.Keyword(code, error))
    {
      return false;
    }
    if (code == KwEnd)
    {
      return true;
    }
    if (read(in, code) < 0)
    {
      return false;
    }
    if (!in.Advance())
    {
      return true; // a zero next position marks the last keyword
    }
  }
}

std::int32_t KeywordCode(std::string_view name)
{
  static const std::pair<const char*, std::int32_t> codes[] = { { "Dimension", KwDimension },
    { "Vertices", KwVertices }, { "Triangles", KwTriangles }, { "Tetrahedra", KwTetrahedra },
    { "Quadrilaterals", KwQuadrilaterals }, { "Prisms", KwPrisms }, { "Hexahedra", KwHexahedra },
    { "Hexaedra", KwHexahedra }, { "Pyramids", KwPyramids }, { "SolAtVertices", KwSolAtVertices } };
  for (const auto& c : codes)
  {
    if (name == c.first)
    {
      return c.second;
    }
  }
  return 0;
}

/// ASCII: keywords are the tokens starting with a letter. After a keyword
/// the reader did not take, its data is skipped up to the next keyword.
template <typename Read>
bool ParseText(const char* data, std::size_t size, Read read, std::string& error)
{
  TextSource in(data, size);
  bool versioned = false;
  std::string_view token;
  while (in.Next(token))
  {
    if (!IsLetter(token.front()))
    {
      return Fail(error, in.Where() + "unexpected '" + std::string(token.substr(0, 40)) +
          "' where a keyword was expected (wrong count?)");
    }
    if (token == "End")
    {
      break;
    }
    if (token == "MeshVersionFormatted")
    {
      std::int64_t version = 0;
      if (!in.Int(version, Section{ "MeshVersionFormatted", "value", 0 }, 0, error))
      {
        return false;
      }
      if (version < 1 || version > 4)
      {
        return Fail(error, in.Where() + "MeshVersionFormatted " + Num(version) + " is not 1 to 4");
      }
      versioned = true;
      continue;
    }
    const int result = read(in, KeywordCode(token));
    if (result < 0)
    {
      return false;
    }
    if (result == 0)
    {
      in.SkipKeyword(token == "Comments");
    }
  }
  return versioned || Fail(error, "not a Medit file: no MeshVersionFormatted keyword");
}

/// Element vertices against the final vertex count.
bool CheckElementVertices(const std::vector<Index>& vertices, int nodes, Index numberOfPoints,
  const char* keyword, const char* entity, std::string& error)
{
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    if (vertices[i] >= numberOfPoints)
    {
      return Fail(error, std::string(keyword) + ": " + entity + " " + Num(i / nodes + 1) +
          " has vertex index " + Num(vertices[i] + 1LL) + " outside 1.." + Num(numberOfPoints));
    }
  }
  return true;
}

bool FinishMesh(MeshState& st, TetMesh& mesh, std::string& error)
{
  const Index np = st.mesh.NumberOfPoints();
  if (st.dimension != 3)
  {
    return Fail(error, "missing Dimension keyword");
  }
  if (!CheckElementVertices(st.mesh.tetVertices, 4, np, "Tetrahedra", "tetrahedron", error) ||
    !CheckElementVertices(st.mesh.triVertices, 3, np, "Triangles", "triangle", error))
  {
    return false;
  }
  mesh = std::move(st.mesh);
  return true;
}

// ---------------------------------------------------------------------------
// Sinks: binary and text writers with one interface
// ---------------------------------------------------------------------------

/// Buffered file output; the file is removed if writing fails.
class FileSink
{
public:
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;
  explicit FileSink(int version)
    : Layout(version)
  {
  }
  ~FileSink()
  {
    if (File)
    {
      std::fclose(File);
      std::remove(Path.c_str());
    }
  }

  bool Open(const std::string& path, std::string& error)
  {
    Path = path;
    File = std::fopen(path.c_str(), "wb");
    Buffer.reserve(BufferSize + 64);
    return File || Fail(error, "'" + path + "': cannot open for writing: " + std::strerror(errno));
  }

  bool Close(std::string& error)
  {
    Flush();
    const bool closed = std::fclose(File) == 0;
    File = nullptr;
    if (Failed || !closed)
    {
      std::remove(Path.c_str());
      return Fail(error, "'" + Path + "': write error: " + std::strerror(errno));
    }
    return true;
  }

protected:
  void Bytes(const void* p, std::size_t n)
  {
    const char* c = static_cast<const char*>(p);
    Buffer.insert(Buffer.end(), c, c + n);
    if (Buffer.size() >= BufferSize)
    {
      Flush();
    }
  }

  BinaryLayout Layout;

private:
  void Flush()
  {
    if (!Failed && !Buffer.empty() &&
      std::fwrite(Buffer.data(), 1, Buffer.size(), File) != Buffer.size())
    {
      Failed = true;
    }
    Buffer.clear();
  }

  static constexpr std::size_t BufferSize = 1 << 20;
  std::FILE* File = nullptr;
  std::string Path;
  std::vector<char> Buffer;
  bool Failed = false;
};

class BinarySink : public FileSink
{
public:
  using FileSink::FileSink;

  void Begin()
  {
    Word32(1);
    Word32(Layout.version);
    Offset = 8 + 4 + Layout.posBytes + 4;
    Keyword(KwDimension, Offset);
    Word32(3);
  }
  /// A keyword block; the arguments size it to find the next position.
  void Section(std::int32_t code, const char*, std::int64_t count, std::size_t ints,
    std::size_t reals, std::size_t int32s = 0)
  {
    Offset += Layout.SectionBytes(count, ints, reals, int32s);
    Keyword(code, Offset);
    Integer(Layout.intBytes, count);
  }
  void End() { Keyword(KwEnd, 0); }
  void Int(std::int64_t v, bool) { Integer(Layout.intBytes, v); }
  void Int32(std::int64_t v, bool) { Word32(static_cast<std::int32_t>(v)); }
  void Real(double v, bool)
  {
    const float f = static_cast<float>(v);
    Layout.realBytes == 8 ? Bytes(&v, 8) : Bytes(&f, 4);
  }

private:
  void Word32(std::int32_t v) { Bytes(&v, 4); }
  void Integer(std::size_t bytes, std::int64_t v)
  {
    const std::int32_t i = static_cast<std::int32_t>(v);
    bytes == 8 ? Bytes(&v, 8) : Bytes(&i, 4);
  }
  void Keyword(std::int32_t code, std::uint64_t next)
  {
    Word32(code);
    Integer(Layout.posBytes, static_cast<std::int64_t>(next));
  }

  std::uint64_t Offset = 0;
};

class TextSink : public FileSink
{
public:
  using FileSink::FileSink;

  void Begin()
  {
    Text("MeshVersionFormatted ");
    Int(Layout.version, true);
    Text("\nDimension 3\n");
  }
  void Section(std::int32_t, const char* name, std::int64_t count, std::size_t, std::size_t,
    std::size_t = 0)
  {
    Text("\n");
    Text(name);
    Text("\n");
    Int(count, true);
  }
  void End() { Text("\nEnd\n"); }
  void Int(std::int64_t v, bool last) { Number(v, last); }
  void Int32(std::int64_t v, bool last) { Number(v, last); }
  void Real(double v, bool last) { Number(v, last); }

private:
  void Text(std::string_view s) { Bytes(s.data(), s.size()); }
  // to_chars gives the shortest text that reads back to the same double.
  template <typename T>
  void Number(T v, bool last)
  {
    char buffer[40];
    char* end = std::to_chars(buffer, buffer + sizeof(buffer) - 1, v).ptr;
    *end++ = last ? '\n' : ' ';
    Bytes(buffer, static_cast<std::size_t>(end - buffer));
  }
};

// ---------------------------------------------------------------------------
// Writers, shared by both sinks
// ---------------------------------------------------------------------------

struct LiveCounts
{
  std::int64_t vertices = 0;
  std::int64_t triangles = 0;
  std::int64_t tets = 0;
};

/// Counts live elements (holes skipped) and checks their vertex indices.
bool CountLive(const std::vector<Index>& vertices, int nodes, Index np, const char* entity,
  std::int64_t& live, std::string& error)
{
  live = 0;
  for (std::size_t s = 0; s + nodes <= vertices.size(); s += nodes)
  {
    if (vertices[s] == InvalidIndex)
    {
      continue;
    }
    ++live;
    for (int k = 0; k < nodes; ++k)
    {
      if (vertices[s + k] < 0 || vertices[s + k] >= np)
      {
        return Fail(error, std::string(entity) + " slot " + Num(s / nodes) + " has vertex index " +
            Num(vertices[s + k]) + " outside 0.." + Num(np - 1LL));
      }
    }
  }
  return true;
}

template <typename Sink>
void WriteElements(Sink& out, std::int32_t code, const char* name, std::int64_t live,
  const std::vector<Index>& vertices, const std::vector<int>& refs, int nodes)
{
  if (live == 0)
  {
    return;
  }
  out.Section(code, name, live, static_cast<std::size_t>(nodes + 1), 0);
  for (std::size_t s = 0; s + nodes <= vertices.size(); s += nodes)
  {
    if (vertices[s] == InvalidIndex)
    {
      continue;
    }
    for (int k = 0; k < nodes; ++k)
    {
      out.Int(vertices[s + k] + 1LL, false);
    }
    const std::size_t e = s / nodes;
    out.Int(e < refs.size() ? refs[e] : 0, true);
  }
}

template <typename Sink>
void WriteMesh(Sink& out, const TetMesh& mesh, const LiveCounts& c)
{
  out.Begin();
  if (c.vertices > 0)
  {
    out.Section(KwVertices, "Vertices", c.vertices, 1, 3);
    for (std::size_t i = 0; i + 3 <= mesh.coords.size(); i += 3)
    {
      out.Real(mesh.coords[i], false);
      out.Real(mesh.coords[i + 1], false);
      out.Real(mesh.coords[i + 2], false);
      out.Int(0, true);
    }
  }
  WriteElements(out, KwTriangles, "Triangles", c.triangles, mesh.triVertices, mesh.triRefs, 3);
  WriteElements(out, KwTetrahedra, "Tetrahedra", c.tets, mesh.tetVertices, mesh.tetRefs, 4);
  out.End();
}

template <typename Sink>
void WriteSolution(Sink& out, const std::vector<MeditSolution>& fields, std::size_t nv,
  std::size_t lineSize)
{
  out.Begin();
  out.Section(KwSolAtVertices, "SolAtVertices", static_cast<std::int64_t>(nv), 0, lineSize,
    1 + fields.size());
  out.Int32(static_cast<std::int64_t>(fields.size()), false);
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    const int nc = fields[f].numberOfComponents;
    out.Int32(nc == 1 ? 1 : nc == 3 ? 2 : 3, f + 1 == fields.size());
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    for (std::size_t f = 0; f < fields.size(); ++f)
    {
      const int nc = fields[f].numberOfComponents;
      const double* values = fields[f].values.data() + v * nc;
      double medit[6];
      if (nc == 6)
      {
        SymTensorToMedit(values, medit);
        values = medit;
      }
      for (int c = 0; c < nc; ++c)
      {
        out.Real(values[c], f + 1 == fields.size() && c + 1 == nc);
      }
    }
  }
  out.End();
}

bool CheckSolutionForWriting(const std::vector<MeditSolution>& fields, std::size_t nv,
  std::size_t& lineSize, std::string& error)
{
  if (fields.empty() || fields.size() > static_cast<std::size_t>(MaxSolutionFields))
  {
    return Fail(error, "invalid number of solution fields " + Num(fields.size()));
  }
  lineSize = 0;
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    const int nc = fields[f].numberOfComponents;
    const std::vector<double>& values = fields[f].values;
    const std::string id = "field " + Num(f + 1);
    if (nc != 1 && nc != 3 && nc != 6)
    {
      return Fail(error, id + " has " + Num(nc) + " components (expected 1, 3 or 6)");
    }
    if (values.size() % nc != 0 || values.size() / nc != nv)
    {
      return Fail(error, id + " holds " + Num(values.size()) + " values, expected " + Num(nc) +
          " per vertex for " + Num(nv) + " vertices");
    }
    const auto bad = std::find_if(values.begin(), values.end(), [](double x) { return !std::isfinite(x); });
    if (bad != values.end())
    {
      return Fail(error, id + ": vertex " + Num((bad - values.begin()) / nc + 1) +
          " has a NaN or infinite value");
    }
    lineSize += static_cast<std::size_t>(nc);
  }
  return true;
}

/// Raises the version when the data does not fit the requested layout:
/// 4 for counts past int32, 3 for version 1-2 files past 2 GB.
template <typename FileBytes>
int ChooseVersion(int requested, std::int64_t largestCount, FileBytes fileBytes)
{
  if (largestCount > MaxInt32)
  {
    return 4;
  }
  const BinaryLayout l(requested);
  const std::uint64_t header = 8 + (4 + l.posBytes + 4) + (4 + l.posBytes);
  return requested < 3 && header + fileBytes(l) > static_cast<std::uint64_t>(MaxInt32) ? 3
                                                                                     : requested;
}

// ---------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------

bool HasExtension(const std::string& path, const char* extension)
{
  const std::size_t n = std::strlen(extension);
  if (path.size() < n)
  {
    return false;
  }
  return std::equal(path.end() - static_cast<std::ptrdiff_t>(n), path.end(), extension,
    [](char a, char b) { return (a >= 'A' && a <= 'Z' ? a - 'A' + 'a' : a) == b; });
}

/// Picks binary or ASCII from the extension; false for any other extension.
bool Encoding(const std::string& path, const char* ascii, const char* binaryExt, bool& binary,
  std::string& error)
{
  binary = HasExtension(path, binaryExt);
  return binary || HasExtension(path, ascii) ||
    Fail(error, "'" + path + "': unknown extension (expected " + ascii + " or " + binaryExt + ")");
}

bool ReadWholeFile(const std::string& path, std::vector<char>& bytes, std::string& error)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    return Fail(error, "'" + path + "': no such file");
  }
  if (std::filesystem::is_directory(path, ec))
  {
    return Fail(error, "'" + path + "': is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return Fail(error, "'" + path + "': cannot open for reading: " + std::strerror(errno));
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0)
  {
    return Fail(error, "'" + path + "': cannot determine the file size");
  }
  bytes.resize(static_cast<std::size_t>(size));
  return size == 0 || in.read(bytes.data(), size) || Fail(error, "'" + path + "': read error");
}

bool CheckVersion(const std::string& path, int version, std::string& error)
{
  return (version >= 1 && version <= 4) ||
    Fail(error, "'" + path + "': invalid Medit version " + Num(version) + " (expected 1 to 4)");
}

bool PrefixPath(const std::string& path, std::string& error)
{
  error = "'" + path + "': " + error;
  return false;
}
} // namespace

// ---------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------

void MeditToSymTensor(const double medit[6], double tensor[6])
{
  const double m[6] = { medit[0], medit[1], medit[2], medit[3], medit[4], medit[5] };
  tensor[XX] = m[0];
  tensor[XY] = m[1];
  tensor[YY] = m[2];
  tensor[XZ] = m[3];
  tensor[YZ] = m[4];
  tensor[ZZ] = m[5];
}

void SymTensorToMedit(const double tensor[6], double medit[6])
{
  const double t[6] = { tensor[0], tensor[1], tensor[2], tensor[3], tensor[4], tensor[5] };
  medit[0] = t[XX];
  medit[1] = t[XY];
  medit[2] = t[YY];
  medit[3] = t[XZ];
  medit[4] = t[YZ];
  medit[5] = t[ZZ];
}

bool ReadMeditMeshFromMemory(
  const char* data, std::size_t size, bool binary, TetMesh& mesh, std::string& error)
{
  if (!data && size > 0)
  {
    return Fail(error, "null input buffer");
  }
  data = data ? data : "";
  MeshState st;
  auto read = [&](auto& in, std::int32_t code) { return ReadMeshKeyword(in, code, st, error); };
  const bool parsed =
    binary ? ParseBinary(data, size, read, error) : ParseText(data, size, read, error);
  return parsed && FinishMesh(st, mesh, error);
}

bool ReadMeditMesh(const std::string& path, TetMesh& mesh, std::string& error)
{
  bool binary = false;
  std::vector<char> bytes;
  if (!Encoding(path, ".mesh", ".meshb", binary, error) || !ReadWholeFile(path, bytes, error))
  {
    return false;
  }
  return ReadMeditMeshFromMemory(bytes.data(), bytes.size(), binary, mesh, error) ||
    PrefixPath(path, error);
}

bool WriteMeditMesh(const std::string& path, const TetMesh& mesh, std::string& error, int version)
{
  bool binary = false;
  LiveCounts c;
  const Index np = mesh.NumberOfPoints();
  if (!Encoding(path, ".mesh", ".meshb", binary, error) || !CheckVersion(path, version, error))
  {
    return false;
  }
  if (mesh.coords.size() % 3 != 0)
  {
    return Fail(error, "'" + path + "': the coordinate array size is not a multiple of 3");
  }
  if (!CountLive(mesh.tetVertices, 4, np, "tet", c.tets, error) ||
    !CountLive(mesh.triVertices, 3, np, "triangle", c.triangles, error))
  {
    return PrefixPath(path, error);
  }
  c.vertices = np;
  if (!binary)
  {
    TextSink out(version);
    if (!out.Open(path, error))
    {
      return false;
    }
    WriteMesh(out, mesh, c);
    return out.Close(error);
  }
  const std::int64_t largest = std::max({ c.vertices, c.triangles, c.tets });
  BinarySink out(ChooseVersion(version, largest, [&](const BinaryLayout& l) {
    return l.SectionBytes(c.vertices, 1, 3) + l.SectionBytes(c.triangles, 4, 0) +
      l.SectionBytes(c.tets, 5, 0);
  }));
  if (!out.Open(path, error))
  {
    return false;
  }
  WriteMesh(out, mesh, c);
  return out.Close(error);
}

bool ReadMeditSolutionFromMemory(const char* data, std::size_t size, bool binary,
  std::vector<MeditSolution>& fields, std::string& error)
{
  if (!data && size > 0)
  {
    return Fail(error, "null input buffer");
  }
  data = data ? data : "";
  SolutionState st;
  auto read = [&](auto& in, std::int32_t code) { return ReadSolutionKeyword(in, code, st, error); };
  if (!(binary ? ParseBinary(data, size, read, error) : ParseText(data, size, read, error)))
  {
    return false;
  }
  if (st.dimension != 3)
  {
    return Fail(error, "missing Dimension keyword");
  }
  if (st.seen == 0)
  {
    return Fail(error, "no SolAtVertices keyword (the only solution kind read)");
  }
  fields = std::move(st.fields);
  return true;
}

bool ReadMeditSolution(
  const std::string& path, std::vector<MeditSolution>& fields, std::string& error)
{
  bool binary = false;
  std::vector<char> bytes;
  if (!Encoding(path, ".sol", ".solb", binary, error) || !ReadWholeFile(path, bytes, error))
  {
    return false;
  }
  return ReadMeditSolutionFromMemory(bytes.data(), bytes.size(), binary, fields, error) ||
    PrefixPath(path, error);
}

bool WriteMeditSolution(const std::string& path, const std::vector<MeditSolution>& fields,
  std::size_t numberOfVertices, std::string& error, int version)
{
  bool binary = false;
  std::size_t lineSize = 0;
  if (!Encoding(path, ".sol", ".solb", binary, error) || !CheckVersion(path, version, error))
  {
    return false;
  }
  if (!CheckSolutionForWriting(fields, numberOfVertices, lineSize, error))
  {
    return PrefixPath(path, error);
  }
  const std::int64_t nv = static_cast<std::int64_t>(numberOfVertices);
  if (!binary)
  {
    TextSink out(version);
    if (!out.Open(path, error))
    {
      return false;
    }
    WriteSolution(out, fields, numberOfVertices, lineSize);
    return out.Close(error);
  }
  BinarySink out(ChooseVersion(version, nv, [&](const BinaryLayout& l) {
    return l.SectionBytes(nv, 0, lineSize, 1 + fields.size());
  }));
  if (!out.Open(path, error))
  {
    return false;
  }
  WriteSolution(out, fields, numberOfVertices, lineSize);
  return out.Close(error);
}
} // namespace paraadapt

#include "vtkfxMeshValidation.h"

#include "vtkfxRenderOptions.h" // UsageError

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace vtkfx
{
namespace
{
constexpr long long MaximumCount = 2147483647LL; // VTK 9.1's readers count in int

std::streamoff FileSize(std::ifstream& in)
{
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  return size;
}

bool ParseCount(const std::string& text, long long& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

/// Whether the whole token is a number (strtod reads it to its end).
bool IsNumber(const std::string& text)
{
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

/// `size` (up to 8) bytes as an integer, big- or little-endian, sign-extended
/// when `isSigned`.
long long DecodeInteger(const unsigned char* bytes, int size, bool big, bool isSigned)
{
  long long v = 0;
  for (int b = 0; b < size; ++b)
  {
    v = (v << 8) | bytes[big ? b : size - 1 - b];
  }
  if (isSigned && size < 8 && (v >> (8 * size - 1)))
  {
    v -= 1LL << (8 * size);
  }
  return v;
}

std::vector<std::string> Tokens(const std::string& line)
{
  std::istringstream in(line);
  std::vector<std::string> tokens;
  std::string token;
  while (in >> token)
  {
    tokens.push_back(token);
  }
  return tokens;
}

// ---- PLY: counts against the file's size, ASCII lists against their lines --
int PlyTypeSize(const std::string& type)
{
  static const std::map<std::string, int> sizes = { { "char", 1 }, { "uchar", 1 }, { "int8", 1 },
    { "uint8", 1 }, { "short", 2 }, { "ushort", 2 }, { "int16", 2 }, { "uint16", 2 }, { "int", 4 },
    { "uint", 4 }, { "float", 4 }, { "int32", 4 }, { "uint32", 4 }, { "float32", 4 },
    { "double", 8 }, { "float64", 8 } };
  auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

struct PlyProperty
{
  std::string Name;
  int Size = 0;      // a value's bytes; a list's items'
  int CountSize = 0; // a list: its count's bytes (0: not a list)
  bool CountSigned = false;
  bool IdsSigned = false; // a list's items' type
};

struct PlyElement
{
  std::string Name;
  long long Count = 0;
  std::vector<PlyProperty> Properties;
  bool SingleList() const { return this->Properties.size() == 1 && this->Properties[0].CountSize; }
  long long MinimumBytes() const // binary: the fixed sizes, and each list's count
  {
    long long bytes = 0;
    for (const PlyProperty& p : this->Properties)
    {
      bytes += p.CountSize ? p.CountSize : p.Size;
    }
    return bytes;
  }
};

// The face lists VTK 9.1's reader takes point ids from (it builds cells with
// them before any check: ids past the vertices crashed it, mesh-ply fuzz target).
bool IsFaceIds(const PlyElement& e, const PlyProperty& p)
{
  return e.Name == "face" && p.CountSize &&
    (p.Name == "vertex_indices" || p.Name == "vertex_index");
}

// VTK 9.1's PLY reader trusts its header's grammar: a property before any
// element dereferences a null element, so the header is checked line by line.
std::vector<PlyElement> ReadPlyHeader(
  std::ifstream& in, std::string& format, std::streamoff& header, const std::string& what)
{
  std::string line;
  std::vector<PlyElement> elements;
  long long number = 0;
  auto refuse = [&](const std::string& why) {
    throw UsageError(what + ": PLY header line " + std::to_string(number) + ": " + why);
  };
  while (std::getline(in, line) && in.tellg() < 65536)
  {
    header = in.tellg();
    ++number;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    // VTK's reader splits header words at spaces and tabs only: a form feed
    // made "\fchar" a type name to it and "char" to us (mesh-ply fuzz target)
    for (const char c : line)
    {
      if (static_cast<unsigned char>(c) < 32 && c != '\t')
      {
        refuse("a control character (" + std::to_string(static_cast<int>(c)) + ")");
      }
    }
    const std::vector<std::string> t = Tokens(line);
    if (number == 1)
    {
      if (t.size() != 1 || t[0] != "ply")
      {
        throw UsageError(what + ": not a PLY file (the first line is not 'ply')");
      }
      continue;
    }
    if (t.empty())
    {
      // VTK 9.1's reader ends the header at a line with no words and reads
      // the rest as data, past the words its lines have (mesh-ply fuzz target)
      refuse("a blank line (VTK's reader would end the header there)");
    }
    if (t[0] == "comment" || t[0] == "obj_info")
    {
      continue;
    }
    if (t[0] == "end_header")
    {
      if (t.size() != 1)
      {
        refuse("'end_header' followed by more on its line");
      }
      if (format.empty())
      {
        refuse("end_header before a format line");
      }
      // VTK 9.1's reader needs vertex x, y and z and reads through null
      // pointers without them (found by the mesh-ply fuzz target)
      const PlyElement* vertex = nullptr;
      for (const PlyElement& e : elements)
      {
        vertex = e.Name == "vertex" ? &e : vertex;
      }
      // and a face element's ids as a list named vertex_indices or vertex_index:
      // without, it freed a pointer it never set (mesh-ply fuzz target)
      for (const PlyElement& e : elements)
      {
        bool ids = false;
        for (const PlyProperty& p : e.Properties)
        {
          ids = ids || IsFaceIds(e, p);
        }
        if (e.Name == "face" && !ids)
        {
          throw UsageError(what +
            ": the PLY face element has no list named vertex_indices or "
            "vertex_index (VTK's reader needs one)");
        }
      }
      for (const char* axis : { "x", "y", "z" })
      {
        bool found = false;
        for (const PlyProperty& p : vertex ? vertex->Properties : std::vector<PlyProperty>())
        {
          found = found || (p.Name == axis && !p.CountSize);
        }
        if (!found)
        {
          throw UsageError(what +
            ": the PLY header has no vertex element with properties x, y "
            "and z (VTK's reader needs them)");
        }
      }
      return elements;
    }
    if (t[0] == "format")
    {
      if (t.size() != 3 ||
        (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
      {
        refuse("'" + line + "' (valid: format ascii|binary_little_endian|binary_big_endian 1.0)");
      }
      if (!format.empty())
      {
        refuse("a second format line");
      }
      format = t[1];
    }
    else if (t[0] == "element")
    {
      if (t.size() != 3)
      {
        refuse("'" + line + "' (valid: element NAME COUNT)");
      }
      for (const PlyElement& other : elements)
      {
        if (other.Name == t[1]) // VTK's reader finds the first by name only
        {
          refuse("a second element named " + t[1]);
        }
      }
      PlyElement e;
      e.Name = t[1];
      if (!ParseCount(t[2], e.Count) || e.Count < 0 || e.Count > MaximumCount)
      {
        throw UsageError(
          what + ": element " + t[1] + " has count " + t[2] + " (valid: 0 to 2147483647)");
      }
      elements.push_back(e);
    }
    else if (t[0] == "property")
    {
      if (elements.empty())
      {
        refuse("a property before any element");
      }
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list" && elements.back().Name == "vertex")
      {
        // VTK's reader walks a vertex's values as fixed (mesh-ply fuzz target)
        refuse("a list property in the vertex element");
      }
      if (t.size() == 5 && t[1] == "list")
      {
        const bool integer = t[2].find("float") == std::string::npos && t[2] != "double";
        if (!PlyTypeSize(t[2]) || !PlyTypeSize(t[3]) || !integer)
        {
          refuse("unknown PLY list type in '" + line + "' (the count an integer type)");
        }
        p.CountSize = PlyTypeSize(t[2]);
        p.CountSigned = t[2][0] != 'u';
        p.Size = PlyTypeSize(t[3]);
        p.IdsSigned = t[3][0] != 'u';
        p.Name = t[4];
      }
      else if (t.size() == 3 && t[1] != "list")
      {
        if (!PlyTypeSize(t[1]))
        {
          throw UsageError(what + ": unknown PLY property type '" + t[1] + "'");
        }
        p.Size = PlyTypeSize(t[1]);
        p.Name = t[2];
      }
      else
      {
        refuse("'" + line + "' (valid: property TYPE NAME, property list TYPE TYPE NAME)");
      }
      elements.back().Properties.push_back(p);
    }
    else
    {
      refuse("unknown keyword '" + t[0] + "'");
    }
  }
  throw UsageError(what + ": no end_header in the first 64 KiB (not a PLY file?)");
}

long long PlyVertexCount(const std::vector<PlyElement>& elements)
{
  for (const PlyElement& e : elements)
  {
    if (e.Name == "vertex")
    {
      return e.Count;
    }
  }
  return 0;
}

[[noreturn]] void RefusePlyId(
  const std::string& what, long long face, long long id, long long vertices)
{
  throw UsageError(what + ": face " + std::to_string(face) + " refers to vertex " +
    std::to_string(id) + ", but the file has " + std::to_string(vertices) + " (valid: 0 to " +
    std::to_string(vertices - 1) + ")");
}

// Binary: every list's count read and checked against the bytes left, face ids
// against the vertices.
void CheckPlyBinary(std::ifstream& in, const std::vector<PlyElement>& elements, bool big,
  std::streamoff body, const std::string& what)
{
  long long left = body;
  const long long vertices = PlyVertexCount(elements);
  auto integer = [&](int size, bool isSigned) {
    unsigned char bytes[8];
    in.read(reinterpret_cast<char*>(bytes), size);
    return DecodeInteger(bytes, size, big, isSigned);
  };
  for (const PlyElement& e : elements)
  {
    for (long long i = 0; i < e.Count; ++i)
    {
      for (const PlyProperty& p : e.Properties)
      {
        const int first = p.CountSize ? p.CountSize : p.Size;
        if (left < first)
        {
          throw UsageError(what + ": the file ends inside element " + e.Name + " (" +
            std::to_string(i) + " of " + std::to_string(e.Count) + ")");
        }
        if (!p.CountSize)
        {
          in.seekg(first, std::ios::cur);
          left -= first;
          continue;
        }
        const long long n = integer(first, p.CountSigned);
        left -= first;
        if (n < 0)
        {
          throw UsageError(what + ": " + e.Name + " " + std::to_string(i) +
            " lists a negative "
            "number of values");
        }
        if (n * p.Size > left)
        {
          throw UsageError(what + ": " + e.Name + " " + std::to_string(i) + " lists " +
            std::to_string(n) + " values but only " + std::to_string(left) + " bytes follow");
        }
        if (IsFaceIds(e, p))
        {
          for (long long k = 0; k < n; ++k)
          {
            const long long id = integer(p.Size, p.IdsSigned);
            if (id < 0 || id >= vertices)
            {
              RefusePlyId(what, i, id, vertices);
            }
          }
        }
        else
        {
          in.seekg(n * p.Size, std::ios::cur);
        }
        left -= n * p.Size;
      }
    }
  }
}

void CheckPly(std::ifstream& in, std::streamoff size, const std::string& what)
{
  std::string format;
  std::streamoff header = 0;
  const std::vector<PlyElement> elements = ReadPlyHeader(in, format, header, what);
  const bool ascii = format == "ascii";
  const std::streamoff body = size - header;
  // Every value takes at least one byte in binary, two (a digit and a
  // separator) in ASCII.
  long double needed = 0;
  for (const PlyElement& e : elements)
  {
    needed +=
      static_cast<long double>(e.Count) * (ascii ? 2.0L * e.Properties.size() : e.MinimumBytes());
  }
  if (needed > body)
  {
    std::ostringstream why;
    why << what << ": the header's counts need at least " << static_cast<long long>(needed)
        << " bytes, but " << body << " follow it (a truncated file or a false header)";
    throw UsageError(why.str());
  }
  if (!ascii)
  {
    CheckPlyBinary(in, elements, format == "binary_big_endian", body, what);
    return;
  }
  // ASCII: one element a line; a list's count must match what its line holds,
  // face ids must name vertices.
  std::string line;
  const long long vertices = PlyVertexCount(elements);
  for (const PlyElement& e : elements)
  {
    for (long long i = 0; i < e.Count; ++i)
    {
      if (!std::getline(in, line))
      {
        throw UsageError(what + ": the file ends inside element " + e.Name + " (" +
          std::to_string(i) + " of " + std::to_string(e.Count) + ")");
      }
      // VTK's reader splits the line at a NUL byte and then reads values
      // that are not there (strtol on a null pointer; mesh-ply fuzz target)
      if (line.find('\0') != std::string::npos)
      {
        throw UsageError(what + ": " + e.Name + " " + std::to_string(i) +
          ": a NUL byte in an "
          "ASCII PLY line");
      }
      // every property its values: one each, a list its count and that many
      const std::vector<std::string> t = Tokens(line);
      size_t at = 0;
      for (const PlyProperty& p : e.Properties)
      {
        long long n = 1;
        // a list: its count (read, then skipped), then that many values on the line
        const bool counted = p.CountSize && at < t.size() && ParseCount(t[at], n);
        at += p.CountSize && at < t.size() ? 1 : 0;
        if (p.CountSize && (!counted || n < 0 || n > static_cast<long long>(t.size() - at)))
        {
          throw UsageError(what + ": " + e.Name + " " + std::to_string(i) + " lists " +
            (at <= t.size() && at > 0 ? t[at - 1] : std::string("nothing")) +
            " values but its line holds " + std::to_string(t.size() - std::min(at, t.size())));
        }
        if (!p.CountSize && at >= t.size())
        {
          throw UsageError(what + ": " + e.Name + " " + std::to_string(i) + " holds " +
            std::to_string(t.size()) + " values, fewer than its " +
            std::to_string(e.Properties.size()) + " properties");
        }
        for (long long k = 0; k < n; ++k, ++at)
        {
          long long id = 0;
          if (IsFaceIds(e, p) && (!ParseCount(t[at], id) || id < 0 || id >= vertices))
          {
            RefusePlyId(what, i, id, vertices);
          }
          // values are numbers (VTK's reader went astray on a word; mesh-ply fuzz target)
          if (!IsNumber(t[at]))
          {
            throw UsageError(what + ": " + e.Name + " " + std::to_string(i) + ": '" +
              t[at].substr(0, 24) + "' is not a number");
          }
        }
      }
    }
  }
}

// ---- OBJ: face, line and point indices -----------------------------------
void CheckObj(std::ifstream& in, const std::string& what)
{
  long long vertices = 0, textures = 0, normals = 0, number = 0;
  std::string line;
  while (std::getline(in, line))
  {
    ++number;
    const std::vector<std::string> t = Tokens(line);
    if (t.empty())
    {
      continue;
    }
    if (t[0] == "v")
    {
      ++vertices;
    }
    else if (t[0] == "vt")
    {
      ++textures;
    }
    else if (t[0] == "vn")
    {
      ++normals;
    }
    else if (t[0] == "f" || t[0] == "l" || t[0] == "p")
    {
      for (size_t k = 1; k < t.size(); ++k)
      {
        // v, v/vt, v//vn or v/vt/vn: VTK 9.1's reader dereferences a null
        // pointer for a trailing slash ("2/", found by the mesh-obj fuzz target)
        const size_t slashes = std::count(t[k].begin(), t[k].end(), '/');
        if (t[k].back() == '/' || slashes > 2 || t[k].front() == '/')
        {
          throw UsageError(what + ": line " + std::to_string(number) + ": '" + t[k] +
            "' is no face vertex (valid: v, v/vt, v//vn, v/vt/vn)");
        }
        std::istringstream parts(t[k]);
        std::string part;
        const long long counts[3] = { vertices, textures, normals };
        for (int slot = 0; slot < 3 && std::getline(parts, part, '/'); ++slot)
        {
          if (part.empty() && slot > 0)
          {
            continue; // v//vn
          }
          long long index = 0;
          if (!ParseCount(part, index) || index < 1 || index > counts[slot])
          {
            std::ostringstream why;
            why << what << ": line " << number << ": index " << part << " in '" << t[k] << "' ";
            if (ParseCount(part, index) && index < 1)
            {
              why << "(zero and relative (negative) indices are not supported by VTK 9.1's reader)";
            }
            else
            {
              why << "(valid: 1 to " << counts[slot] << ", the "
                  << (slot == 0      ? "vertices"
                         : slot == 1 ? "texture coordinates"
                                     : "normals")
                  << " defined before it)";
            }
            throw UsageError(why.str());
          }
        }
      }
    }
  }
}

// ---- binary STL: the triangle count against the file's size ---------------
void CheckStl(std::ifstream& in, std::streamoff size, const std::string& what)
{
  // VTK 9.1's reader takes a file for binary when its first 256 bytes hold
  // a byte that is not text, "solid" or not (a "solid" file with such a byte
  // claimed 1.9 billion triangles: found by the mesh-stl fuzz target)
  char start[256] = { 0 };
  in.read(start, sizeof(start));
  const std::streamsize got = in.gcount();
  in.clear();
  bool text = got >= 5 && std::strncmp(start, "solid", 5) == 0;
  for (std::streamsize i = 0; i < got && text; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(start[i]);
    text = c >= 32 ? c < 127 : (c == '\n' || c == '\r' || c == '\t');
  }
  if (text)
  {
    return; // ASCII: VTK's reader parses the text
  }
  if (size < 84)
  {
    throw UsageError(
      what + ": " + std::to_string(size) + " bytes: too short for a binary STL (84 at least)");
  }
  unsigned char count[4];
  in.seekg(80);
  in.read(reinterpret_cast<char*>(count), 4);
  const std::uint64_t triangles =
    count[0] | (count[1] << 8) | (count[2] << 16) | (static_cast<std::uint64_t>(count[3]) << 24);
  if (84 + 50 * triangles > static_cast<std::uint64_t>(size))
  {
    throw UsageError(what + ": the header claims " + std::to_string(triangles) + " triangles (" +
      std::to_string(84 + 50 * triangles) + " bytes) but the file has " + std::to_string(size));
  }
}
}

namespace
{
// ---- VTK XML: array shapes VTK 9.1's reader would spend minutes on ---------
void CheckXml(std::ifstream& in, const std::string& what)
{
  // a DataArray with billions of components makes the reader loop over them
  // before it reads a byte (found by the mesh-vtp fuzz target)
  const std::string key = "NumberOfComponents=\"";
  std::string line;
  long long number = 0;
  // a piece's counts against the file's size: a point takes 3 values, a cell
  // at least one, a value at least a byte, or 1/1032 of one compressed (zlib's
  // best); a header claiming 2^31 points made VTK allocate 24 GiB
  std::vector<std::pair<std::string, long long>> counts;
  bool compressed = false;
  const std::streamoff size = FileSize(in);
  while (std::getline(in, line))
  {
    ++number;
    compressed = compressed || line.find("compressor=\"") != std::string::npos;
    for (const char* name : { "NumberOfPoints", "NumberOfCells", "NumberOfVerts", "NumberOfLines",
           "NumberOfStrips", "NumberOfPolys" })
    {
      const std::string attribute = std::string(name) + "=\"";
      size_t at = line.find(attribute);
      for (; at != std::string::npos; at = line.find(attribute, at + 1))
      {
        const size_t start = at + attribute.size();
        const std::string value = line.substr(start, line.find('"', start) - start);
        long long n = 0;
        if (!ParseCount(value, n) || n < 0)
        {
          throw UsageError(what + ": line " + std::to_string(number) + ": " + name + "=\"" +
            value.substr(0, 24) + "\" (valid: a count)");
        }
        counts.emplace_back(name, n);
      }
    }
    for (size_t at = line.find(key); at != std::string::npos; at = line.find(key, at + 1))
    {
      const size_t start = at + key.size();
      const std::string value = line.substr(start, line.find('"', start) - start);
      long long n = 0;
      if (!ParseCount(value, n) || n < 1 || n > 4096)
      {
        throw UsageError(what + ": line " + std::to_string(number) + ": NumberOfComponents=\"" +
          value.substr(0, 24) + "\" (valid: 1 to 4096)");
      }
    }
  }
  const long double room = static_cast<long double>(size) * (compressed ? 1032.0L : 1.0L);
  for (const auto& count : counts)
  {
    const long double needed = static_cast<long double>(count.second) *
      (count.first == std::string("NumberOfPoints") ? 3 : 1);
    if (needed > room)
    {
      throw UsageError(what + ": " + count.first + "=" + std::to_string(count.second) +
        " needs more data than the file's " + std::to_string(size) + " bytes can hold" +
        (compressed ? " compressed" : ""));
    }
  }
}

// ---- legacy VTK: cell sections against their counts ------------------------
// VTK 9.1's legacy reader walks a cell section by the counts it holds and
// reads past its end when they lie (found by the mesh-vtk fuzz target).
class LegacyReader
{
public:
  LegacyReader(std::ifstream& in, bool binary, std::streamoff size, const std::string& what)
    : In(in)
    , Binary(binary)
    , Size(size)
    , What(what)
  {
  }

  /// The next line's words, the first in upper case (VTK's reader takes
  /// keywords in any case).
  bool Line(std::vector<std::string>& tokens)
  {
    std::string line;
    while (std::getline(this->In, line))
    {
      tokens = Tokens(line);
      if (!tokens.empty())
      {
        for (char& c : tokens[0])
        {
          c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        }
        return true;
      }
    }
    return false;
  }

  /// n integers of `size` bytes (binary, big-endian) or as text.
  std::vector<long long> Integers(long long n, int size, const std::string& section)
  {
    std::vector<long long> values;
    values.reserve(static_cast<size_t>(std::min<long long>(n, 1 << 20)));
    for (long long i = 0; i < n; ++i)
    {
      long long v = 0;
      if (this->Binary)
      {
        unsigned char bytes[8];
        if (!this->In.read(reinterpret_cast<char*>(bytes), size))
        {
          this->Short(section, i, n);
        }
        v = DecodeInteger(bytes, size, true, true); // legacy binary: big-endian
      }
      else if (!(this->In >> v))
      {
        this->Short(section, i, n);
      }
      values.push_back(v);
    }
    return values;
  }

  void Skip(long long n, int size, const std::string& section)
  {
    if (this->Binary)
    {
      const std::streamoff at = this->In.tellg();
      if (at < 0 || at + n * size > this->Size)
      {
        this->Short(section, (this->Size - at) / std::max(size, 1), n);
      }
      this->In.seekg(n * size, std::ios::cur);
      return;
    }
    std::string token;
    for (long long i = 0; i < n; ++i)
    {
      if (!(this->In >> token))
      {
        this->Short(section, i, n);
      }
      // a keyword where a value belongs: the section holds fewer values than it
      // claims (VTK's reader then read from a null stream; mesh-vtk fuzz target)
      if (!IsNumber(token))
      {
        throw UsageError(this->What + ": " + section + " holds " + std::to_string(i) + " of its " +
          std::to_string(n) + " values ('" + token.substr(0, 24) + "' follows)");
      }
    }
  }

  [[noreturn]] void Short(const std::string& section, long long i, long long n)
  {
    throw UsageError(this->What + ": the file ends inside " + section + " (value " +
      std::to_string(i) + " of " + std::to_string(n) + ")");
  }

  std::ifstream& In;
  bool Binary;
  std::streamoff Size;
  const std::string& What;
};

int LegacyTypeSize(const std::string& type)
{
  static const std::map<std::string, int> sizes = { { "bit", 0 }, { "char", 1 },
    { "unsigned_char", 1 }, { "short", 2 }, { "unsigned_short", 2 }, { "int", 4 },
    { "unsigned_int", 4 }, { "long", 8 }, { "unsigned_long", 8 }, { "float", 4 }, { "double", 8 },
    { "vtkIdType", 8 }, { "vtktypeint64", 8 }, { "vtktypeint32", 4 } };
  auto it = sizes.find(type);
  return it == sizes.end() ? -1 : it->second;
}

void CheckLegacyVtk(std::ifstream& in, std::streamoff size, const std::string& what)
{
  std::string version, title, format;
  std::getline(in, version);
  std::getline(in, title);
  std::getline(in, format);
  const std::vector<std::string> f = Tokens(format);
  if (version.rfind("# vtk DataFile Version", 0) != 0 || f.size() != 1 ||
    (f[0] != "ASCII" && f[0] != "BINARY"))
  {
    throw UsageError(what +
      ": not a legacy VTK file (its first lines: '# vtk DataFile "
      "Version X.Y', a title, ASCII or BINARY)");
  }
  if (f[0] == "ASCII")
  {
    // VTK's ASCII reader reads C strings: a NUL byte ends a token early and
    // derails it (a null read in vtkDataReader::ReadString, found by the
    // mesh-vtk fuzz target)
    const std::streampos start = in.tellg();
    char chunk[65536];
    std::streamoff offset = start;
    while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0)
    {
      const std::streamsize n = in.gcount();
      const char* nul = static_cast<const char*>(std::memchr(chunk, '\0', static_cast<size_t>(n)));
      if (nul)
      {
        throw UsageError(what + ": a NUL byte at offset " + std::to_string(offset + (nul - chunk)) +
          " (an ASCII legacy VTK file holds text)");
      }
      offset += n;
    }
    in.clear();
    in.seekg(start);
  }
  LegacyReader reader(in, f[0] == "BINARY", size, what);
  std::vector<std::string> t;
  if (!reader.Line(t) || t[0] == "FIELD")
  {
    return; // field data only: VTK's reader decides
  }
  // VTK's reader goes on after a garbled DATASET line (found by the mesh-vtk fuzz target)
  if (t.size() == 2)
  {
    for (char& c : t[1])
    {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
  }
  if (t.size() != 2 || t[0] != "DATASET" ||
    (t[1] != "POLYDATA" && t[1] != "UNSTRUCTURED_GRID" && t[1] != "STRUCTURED_POINTS" &&
      t[1] != "STRUCTURED_GRID" && t[1] != "RECTILINEAR_GRID"))
  {
    throw UsageError(what +
      ": line 4 is not 'DATASET POLYDATA|UNSTRUCTURED_GRID|"
      "STRUCTURED_POINTS|STRUCTURED_GRID|RECTILINEAR_GRID'");
  }
  if (t[1] != "POLYDATA" && t[1] != "UNSTRUCTURED_GRID")
  {
    return; // structured data sets hold no cell lists
  }
  long long points = -1;
  while (reader.Line(t))
  {
    const std::string& key = t[0];
    auto count = [&](const std::string& text, long long& value) {
      if (!ParseCount(text, value) || value < 0 || value > MaximumCount ||
        (reader.Binary && value > size))
      {
        throw UsageError(what + ": " + key + " has count " + text.substr(0, 24) +
          " (valid: 0 to the file's size)");
      }
    };
    if (key == "POINTS" && t.size() == 3)
    {
      count(t[1], points);
      const int bytes = LegacyTypeSize(t[2]);
      if (bytes <= 0)
      {
        throw UsageError(what + ": POINTS of type '" + t[2] + "'");
      }
      reader.Skip(3 * points, bytes, "POINTS");
    }
    else if ((key == "VERTICES" || key == "LINES" || key == "POLYGONS" ||
               key == "TRIANGLE_STRIPS" || key == "CELLS") &&
      t.size() == 3)
    {
      long long cells = 0, values = 0;
      count(t[1], cells);
      count(t[2], values);
      std::vector<std::string> next;
      const std::streampos mark = in.tellg();
      if (reader.Line(next) && next.size() == 2 && next[0] == "OFFSETS")
      {
        // the 5.1 layout: "KEY offsets connectivity", two arrays
        const int bytes = LegacyTypeSize(next[1]);
        const std::vector<long long> offsets = reader.Integers(cells, bytes < 4 ? 8 : bytes, key);
        for (size_t i = 0; i < offsets.size(); ++i)
        {
          if (offsets[i] < (i ? offsets[i - 1] : 0) || offsets[i] > values ||
            (i == 0 && offsets[0] != 0) || (i + 1 == offsets.size() && offsets[i] != values))
          {
            throw UsageError(what + ": " + key + " offset " + std::to_string(i) + " is " +
              std::to_string(offsets[i]) + " (offsets run from 0 up to " + std::to_string(values) +
              ")");
          }
        }
        if (!reader.Line(next) || next.size() != 2 || next[0] != "CONNECTIVITY")
        {
          throw UsageError(what + ": " + key + ": OFFSETS without CONNECTIVITY");
        }
        const std::vector<long long> ids =
          reader.Integers(values, LegacyTypeSize(next[1]) < 4 ? 8 : LegacyTypeSize(next[1]), key);
        for (long long id : ids)
        {
          if (id < 0 || id >= points)
          {
            throw UsageError(what + ": " + key + " refers to point " + std::to_string(id) +
              ", but the file has " + std::to_string(std::max(points, 0LL)) + " points");
          }
        }
        continue;
      }
      in.clear();
      in.seekg(mark);
      // the older layout: per cell its count, then its point ids
      const std::vector<long long> list = reader.Integers(values, 4, key);
      long long at = 0;
      for (long long c = 0; c < cells; ++c)
      {
        if (at >= values || list[at] < 0 || list[at] > values - at - 1)
        {
          throw UsageError(what + ": " + key + " cell " + std::to_string(c) + " claims " +
            (at < values ? std::to_string(list[at]) : std::string("more")) +
            " points, more than the section's " + std::to_string(values) + " values hold");
        }
        for (long long k = 1; k <= list[at]; ++k)
        {
          if (list[at + k] < 0 || list[at + k] >= points)
          {
            throw UsageError(what + ": " + key + " cell " + std::to_string(c) +
              " refers to point " + std::to_string(list[at + k]) + ", but the file has " +
              std::to_string(std::max(points, 0LL)) + " points");
          }
        }
        at += 1 + list[at];
      }
      if (at != values)
      {
        throw UsageError(what + ": " + key + " holds " + std::to_string(values) +
          " values but its " + std::to_string(cells) + " cells use " + std::to_string(at));
      }
    }
    else if (key == "CELL_TYPES" && t.size() == 2)
    {
      long long n = 0;
      count(t[1], n);
      reader.Skip(n, 4, "CELL_TYPES"); // the cells themselves: CheckCells after reading
    }
    else if (key == "POINT_DATA" || key == "CELL_DATA" || key == "FIELD" || key == "METADATA")
    {
      return; // the attributes: VTK's reader from here
    }
    else
    {
      // a known section with the wrong number of words, or an unknown one:
      // VTK's reader would go on reading the next section's bytes as cells
      throw UsageError(what + ": '" + key + "' with " + std::to_string(t.size() - 1) +
        " words after it: not a section of a legacy " +
        std::string(
          "file (valid: POINTS n "
          "type, VERTICES|LINES|POLYGONS|TRIANGLE_STRIPS|CELLS n size, CELL_TYPES n, POINT_DATA, "
          "CELL_DATA, FIELD, METADATA)"));
    }
  }
}
}

//------------------------------------------------------------------------------
void CheckCells(vtkDataSet* data, const std::string& what)
{
  auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
  if (!grid || !grid->GetCells())
  {
    return;
  }
  // vtkDataSetSurfaceFilter trusts every id and every cell's size (found by
  // the mesh-vtu fuzz target: a tetra on a mesh of no points)
  const vtkIdType points = grid->GetNumberOfPoints();
  vtkCellArray* cells = grid->GetCells();
  if (cells->GetNumberOfConnectivityIds() > 0)
  {
    double range[2];
    cells->GetConnectivityArray()->GetRange(range, 0);
    if (range[0] < 0 || range[1] >= static_cast<double>(points))
    {
      std::ostringstream why;
      why << what << ": a cell refers to point "
          << static_cast<long long>(range[0] < 0 ? range[0] : range[1]) << ", but the mesh has "
          << points << " points";
      throw UsageError(why.str());
    }
  }
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < grid->GetNumberOfCells(); ++i)
  {
    const int type = grid->GetCellType(i);
    const vtkIdType n = cells->GetCellSize(i);
    if (type == VTK_POLYHEDRON)
    {
      throw UsageError(what + ": cell " + std::to_string(i) + " is a polyhedron (not supported)");
    }
    cell->SetCellType(type);
    if (type < 0 || type >= VTK_NUMBER_OF_CELL_TYPES || type == VTK_EMPTY_CELL ||
      cell->GetCellType() != type)
    {
      throw UsageError(
        what + ": cell " + std::to_string(i) + " has the unknown type " + std::to_string(type));
    }
    // fixed-size cells come with their points; polygons, lines and strips with none
    const vtkIdType expected = cell->GetNumberOfPoints();
    if ((expected > 0 && n != expected) || (expected == 0 && n < 1))
    {
      throw UsageError(what + ": cell " + std::to_string(i) + " (" +
        cell->GetRepresentativeCell()->GetClassName() + ") has " + std::to_string(n) + " points" +
        (expected ? " instead of " + std::to_string(expected) : std::string()));
    }
  }
}

//------------------------------------------------------------------------------
void CheckMeshFile(const std::string& path, const std::string& extension, const std::string& what)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw UsageError(what + ": cannot be read");
  }
  const std::streamoff size = FileSize(in);
  if (extension == ".ply")
  {
    CheckPly(in, size, what);
  }
  else if (extension == ".obj")
  {
    CheckObj(in, what);
  }
  else if (extension == ".stl")
  {
    CheckStl(in, size, what);
  }
  else if (extension == ".vtp" || extension == ".vtu")
  {
    CheckXml(in, what);
  }
  else if (extension == ".vtk")
  {
    CheckLegacyVtk(in, size, what);
  }
}

//------------------------------------------------------------------------------
void CheckMesh(vtkPolyData* mesh, const std::string& what)
{
  const vtkIdType points = mesh->GetNumberOfPoints();
  if (vtkPoints* p = mesh->GetPoints())
  {
    vtkIdType bad = 0;
    double x[3];
    for (vtkIdType i = 0; i < points; ++i)
    {
      p->GetPoint(i, x);
      bad += std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]) ? 0 : 1;
    }
    if (bad > 0)
    {
      throw UsageError(what + ": " + std::to_string(bad) + " of " + std::to_string(points) +
        " points have NaN or infinite coordinates");
    }
  }
  const struct
  {
    vtkCellArray* Cells;
    const char* Name;
  } kinds[] = { { mesh->GetVerts(), "vertex" }, { mesh->GetLines(), "line" },
    { mesh->GetPolys(), "polygon" }, { mesh->GetStrips(), "strip" } };
  for (const auto& kind : kinds)
  {
    if (!kind.Cells || kind.Cells->GetNumberOfConnectivityIds() == 0)
    {
      continue;
    }
    double range[2];
    kind.Cells->GetConnectivityArray()->GetRange(range, 0);
    if (range[0] < 0 || range[1] >= static_cast<double>(points))
    {
      std::ostringstream why;
      why << what << ": a " << kind.Name << " refers to point "
          << static_cast<long long>(range[0] < 0 ? range[0] : range[1]) << ", but the mesh has "
          << points << " points (valid: 0 to " << points - 1 << ")";
      throw UsageError(why.str());
    }
  }
}
}

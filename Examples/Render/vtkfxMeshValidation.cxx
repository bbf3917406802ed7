#include "vtkfxMeshValidation.h"

#include "vtkfxRenderOptions.h" // UsageError

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdint>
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
    { "uint8", 1 }, { "short", 2 }, { "ushort", 2 }, { "int16", 2 }, { "uint16", 2 },
    { "int", 4 }, { "uint", 4 }, { "float", 4 }, { "int32", 4 }, { "uint32", 4 },
    { "float32", 4 }, { "double", 8 }, { "float64", 8 } };
  auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

struct PlyProperty
{
  int Size = 0;      // a value's bytes; a list's items'
  int CountSize = 0; // a list: its count's bytes (0: not a list)
  bool CountSigned = false;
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
    const std::vector<std::string> t = Tokens(line);
    if (number == 1)
    {
      if (t.size() != 1 || t[0] != "ply")
      {
        throw UsageError(what + ": not a PLY file (the first line is not 'ply')");
      }
      continue;
    }
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info")
    {
      continue;
    }
    if (t[0] == "end_header")
    {
      if (format.empty())
      {
        refuse("end_header before a format line");
      }
      return elements;
    }
    if (t[0] == "format")
    {
      if (t.size() != 3 || (t[1] != "ascii" && t[1] != "binary_little_endian" &&
                             t[1] != "binary_big_endian"))
      {
        refuse("'" + line + "' (valid: format ascii|binary_little_endian|binary_big_endian 1.0)");
      }
      format = t[1];
    }
    else if (t[0] == "element")
    {
      if (t.size() != 3)
      {
        refuse("'" + line + "' (valid: element NAME COUNT)");
      }
      PlyElement e;
      e.Name = t[1];
      if (!ParseCount(t[2], e.Count) || e.Count < 0 || e.Count > MaximumCount)
      {
        throw UsageError(what + ": element " + t[1] + " has count " + t[2] +
          " (valid: 0 to 2147483647)");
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
      }
      else if (t.size() == 3 && t[1] != "list")
      {
        if (!PlyTypeSize(t[1]))
        {
          throw UsageError(what + ": unknown PLY property type '" + t[1] + "'");
        }
        p.Size = PlyTypeSize(t[1]);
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

// Binary: every list's count read and checked against the bytes left.
void CheckPlyBinary(std::ifstream& in, const std::vector<PlyElement>& elements, bool big,
  std::streamoff body, const std::string& what)
{
  std::vector<char> value(8);
  long long left = body;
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
        in.read(value.data(), first);
        left -= first;
        long long n = 0;
        for (int b = 0; b < first; ++b)
        {
          const int k = big ? b : first - 1 - b;
          n = (n << 8) | static_cast<unsigned char>(value[k]);
        }
        if (p.CountSigned && (n >> (8 * first - 1)))
        {
          throw UsageError(what + ": " + e.Name + " " + std::to_string(i) + " lists a negative "
            "number of values");
        }
        if (n * p.Size > left)
        {
          throw UsageError(what + ": " + e.Name + " " + std::to_string(i) + " lists " +
            std::to_string(n) + " values but only " + std::to_string(left) + " bytes follow");
        }
        in.seekg(n * p.Size, std::ios::cur);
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
    needed += static_cast<long double>(e.Count) *
      (ascii ? 2.0L * e.Properties.size() : e.MinimumBytes());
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
  // ASCII: one element a line; a list's count must match what its line holds.
  std::string line;
  for (const PlyElement& e : elements)
  {
    for (long long i = 0; i < e.Count; ++i)
    {
      if (!std::getline(in, line))
      {
        throw UsageError(what + ": the file ends inside element " + e.Name + " (" +
          std::to_string(i) + " of " + std::to_string(e.Count) + ")");
      }
      if (!e.SingleList())
      {
        continue;
      }
      const std::vector<std::string> t = Tokens(line);
      long long n = -1;
      if (t.empty() || !ParseCount(t[0], n) || n < 0 ||
        n != static_cast<long long>(t.size()) - 1)
      {
        throw UsageError(what + ": " + e.Name + " " + std::to_string(i) + " lists " +
          (t.empty() ? "nothing" : t[0]) + " values but its line holds " +
          std::to_string(t.empty() ? 0 : t.size() - 1));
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
                  << (slot == 0 ? "vertices" : slot == 1 ? "texture coordinates" : "normals")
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
  char start[6] = { 0 };
  in.read(start, 5);
  if (std::strncmp(start, "solid", 5) == 0)
  {
    return; // ASCII: VTK's reader parses the text
  }
  if (size < 84)
  {
    throw UsageError(what + ": " + std::to_string(size) +
      " bytes: too short for a binary STL (84 at least)");
  }
  unsigned char count[4];
  in.seekg(80);
  in.read(reinterpret_cast<char*>(count), 4);
  const std::uint64_t triangles = count[0] | (count[1] << 8) | (count[2] << 16) |
    (static_cast<std::uint64_t>(count[3]) << 24);
  if (84 + 50 * triangles > static_cast<std::uint64_t>(size))
  {
    throw UsageError(what + ": the header claims " + std::to_string(triangles) +
      " triangles (" + std::to_string(84 + 50 * triangles) + " bytes) but the file has " +
      std::to_string(size));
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

// Hostile mesh files: vtkfx::ReadMesh refuses each with one message naming
// the file and the problem, before VTK's readers or the camera could crash
// (each of these crashed vtkfx-render with a signal, or looped, before).
#include "vtkfxMeshValidation.h"
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

namespace
{
std::string Write(const std::string& name, const std::string& bytes)
{
  std::string path = std::string(VTKFX_TEST_OUTPUT_DIR) + "/hostile-" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The message ReadMesh gives, after "--input <path>: ".
std::string Refusal(const std::string& name, const std::string& bytes)
{
  const std::string path = Write(name, bytes);
  vtkNew<vtkPolyData> mesh;
  try
  {
    vtkfx::ReadMesh(path, mesh);
  }
  catch (const vtkfx::UsageError& error)
  {
    const std::string message = error.what();
    const std::string prefix = "--input " + path + ": ";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
    return message.substr(std::min(message.size(), prefix.size()));
  }
  return "(read without complaint)";
}

const char* const PlyHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                              "property float y\nproperty float z\nelement face 1\n"
                              "property list uchar int vertex_indices\nend_header\n"
                              "0 0 0\n1 0 0\n0 1 0\n";
const char* const Triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
}

TEST(MeshValidation, ObjIndicesZeroNegativeOrPastTheEnd)
{
  EXPECT_EQ(Refusal("zero.obj", std::string(Triangle) + "f 0 1 2\n"),
    "line 4: index 0 in '0' (zero and relative (negative) indices are not supported by VTK "
    "9.1's reader)");
  EXPECT_EQ(Refusal("negative.obj", std::string(Triangle) + "f -1 -2 -3\n"),
    "line 4: index -1 in '-1' (zero and relative (negative) indices are not supported by VTK "
    "9.1's reader)");
  EXPECT_EQ(Refusal("range.obj", std::string(Triangle) + "f 1 2 5\n"),
    "line 4: index 5 in '5' (valid: 1 to 3, the vertices defined before it)");
  EXPECT_EQ(Refusal("normal.obj", std::string(Triangle) + "vn 0 0 1\nf 1//1 2//2 3//1\n"),
    "line 5: index 2 in '2//2' (valid: 1 to 1, the normals defined before it)");
  EXPECT_EQ(Refusal("good.obj", std::string(Triangle) + "vn 0 0 1\nf 1//1 2//1 3//1\n"),
    "(read without complaint)");
}

TEST(MeshValidation, PlyCountsListsAndIndices)
{
  std::string huge = PlyHeader;
  huge.replace(huge.find("vertex 3"), 8, "vertex 268435456");
  EXPECT_EQ(
    Refusal("huge.ply", huge).rfind("the header's counts need at least 1610612738 bytes", 0), 0u);
  std::string negative = PlyHeader;
  negative.replace(negative.find("vertex 3"), 8, "vertex -5");
  EXPECT_EQ(
    Refusal("negative.ply", negative), "element vertex has count -5 (valid: 0 to 2147483647)");
  EXPECT_EQ(Refusal("count255.ply", std::string(PlyHeader) + "255 0 1 2\n"),
    "face 0 lists 255 values but its line holds 3");
  // before VTK's reader, which builds cells with the ids (mesh-ply fuzz target)
  EXPECT_EQ(Refusal("range.ply", std::string(PlyHeader) + "3 0 1 7\n"),
    "face 0 refers to vertex 7, but the file has 3 (valid: 0 to 2)");
  const std::string header(PlyHeader, std::string(PlyHeader).find("0 0 0\n"));
  EXPECT_EQ(Refusal("truncated.ply", header + "0 0 0\n1 0 0\n"),
    "the header's counts need at least 20 bytes, but 12 follow it (a truncated file or a false "
    "header)");
  // long enough, but a vertex short: one element a line in ASCII PLY
  EXPECT_EQ(Refusal("short.ply",
              header +
                "0.0000000000 0.0000000000 0.0000000000\n"
                "1.0000000000 0.0000000000 0.0000000000\n"),
    "the file ends inside element vertex (2 of 3)");
  EXPECT_EQ(Refusal("noheader.ply", "ply\nformat ascii 1.0\n"),
    "no end_header in the first 64 KiB (not a PLY file?)");
  EXPECT_EQ(Refusal("good.ply", std::string(PlyHeader) + "3 0 1 2\n"), "(read without complaint)");
}

TEST(MeshValidation, PlyHeaderGrammar)
{
  // found by the mesh-ply fuzz target: VTK 9.1's reader dereferences a null
  // element for a property that comes before any
  EXPECT_EQ(Refusal("property-first.ply",
              "ply\nformat ascii 1.0\nproperty float y\nelement vertex 1\nend_header\n0\n"),
    "PLY header line 3: a property before any element");
  EXPECT_EQ(Refusal("format.ply", "ply\nformat ebcdic 1.0\nend_header\n"),
    "PLY header line 2: 'format ebcdic 1.0' (valid: format ascii|binary_little_endian|"
    "binary_big_endian 1.0)");
  EXPECT_EQ(Refusal("keyword.ply", "ply\nformat ascii 1.0\nelemnt vertex 1\nend_header\n"),
    "PLY header line 3: unknown keyword 'elemnt'");
  EXPECT_EQ(Refusal("float-count.ply",
              "ply\nformat ascii 1.0\nelement face 1\nproperty list float int v\nend_header\n"
              "1 0\n"),
    "PLY header line 4: unknown PLY list type in 'property list float int v' (the count an "
    "integer type)");
  EXPECT_EQ(Refusal("not.ply", "solid\n"), "not a PLY file (the first line is not 'ply')");
  EXPECT_EQ(Refusal("two-vertex.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float w\n"
              "element vertex 1\nend_header\n"),
    "PLY header line 5: a second element named vertex");
  EXPECT_EQ(Refusal("vertex-list.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\n"
              "property list uchar int v\nend_header\n0\n"),
    "PLY header line 4: a list property in the vertex element");
  EXPECT_EQ(Refusal("form-feed.ply",
              "ply\nformat ascii 1.0\nelement face 1\n"
              "property list \fchar int vertex_indices\nend_header\n"),
    "PLY header line 4: a control character (12)");
  EXPECT_EQ(Refusal("blank-line.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n\n"
              "property float y\nproperty float z\nend_header\n0 0 0\n"),
    "PLY header line 5: a blank line (VTK's reader would end the header there)");
  EXPECT_EQ(Refusal("two-formats.ply", "ply\nformat ascii 1.0\nformat ascii 1.0\nend_header\n"),
    "PLY header line 3: a second format line");
  EXPECT_EQ(Refusal("end-more.ply", "ply\nformat ascii 1.0\nend_header\t0 0 0\n"),
    "PLY header line 3: 'end_header' followed by more on its line");
  EXPECT_EQ(Refusal("no-ids.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
              "property float y\nproperty float z\nelement face 1\n"
              "property list uchar int vmrtex_indices\nend_header\n0 0 0\n1 0\n"),
    "the PLY face element has no list named vertex_indices or vertex_index (VTK's reader needs "
    "one)");
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n";
  EXPECT_EQ(Refusal("nul.ply", head + "0 0 0\n1 " + std::string(1, '\0') + "5 0\n"),
    "vertex 1: a NUL byte in an ASCII PLY line");
  EXPECT_EQ(Refusal("word.ply", head + "0 0 lis\n1 0 0\n"), "vertex 0: 'lis' is not a number");
  EXPECT_EQ(Refusal("few.ply", head + "0 0 0\n1      0\n"),
    "vertex 1 holds 2 values, fewer than its 3 properties");
  EXPECT_EQ(Refusal("no-x.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float ex\n"
              "end_header\n0\n"),
    "the PLY header has no vertex element with properties x, y and z (VTK's reader needs them)");
}

TEST(MeshValidation, BinaryPlyListCounts)
{
  // a triangle, then a face whose uchar/int count is checked against the bytes left
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                           "property float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list CT int vertex_indices\nend_header\n";
  std::string vertices(36, '\0');
  const std::string indices("\0\0\0\0\1\0\0\0\2\0\0\0", 12);
  auto ply = [&](const std::string& countType, const std::string& count) {
    std::string h = head;
    h.replace(h.find("CT"), 2, countType);
    return h + vertices + count + indices;
  };
  EXPECT_EQ(Refusal("bin-good.ply", ply("uchar", "\3")), "(read without complaint)");
  EXPECT_EQ(Refusal("bin-255.ply", ply("uchar", "\xff")),
    "face 0 lists 255 values but only 12 bytes follow");
  EXPECT_EQ(
    Refusal("bin-negative.ply", ply("char", "\xff")), "face 0 lists a negative number of values");
  EXPECT_EQ(Refusal("bin-huge.ply", ply("uint", std::string("\xff\xff\xff\x7f", 4))),
    "face 0 lists 2147483647 values but only 12 bytes follow");
  std::string range = ply("uchar", "\3");
  range.replace(range.size() - 4, 4, std::string("\7\0\0\0", 4));
  EXPECT_EQ(Refusal("bin-range.ply", range),
    "face 0 refers to vertex 7, but the file has 3 (valid: 0 to 2)");
  // big-endian counts read the other way round
  std::string big = ply("ushort", std::string("\0\3", 2));
  big.replace(big.find("binary_little_endian"), 20, "binary_big_endian");
  std::string bigVertices = big; // indices as big-endian ints
  bigVertices.replace(bigVertices.size() - 12, 12, std::string("\0\0\0\0\0\0\0\1\0\0\0\2", 12));
  EXPECT_EQ(Refusal("bin-be.ply", bigVertices), "(read without complaint)");
}

TEST(MeshValidation, WhatTheFuzzTargetsFound)
{
  // each crashed, hung or exhausted memory in VTK 9.1's readers or its surface
  // filter (Testing/Fuzz/regressions holds the inputs as found)
  EXPECT_EQ(Refusal("slash.obj", std::string(Triangle) + "f 1 2/ 3\n"),
    "line 4: '2/' is no face vertex (valid: v, v/vt, v//vn, v/vt/vn)");
  std::string stl = "solid" + std::string(75, ' ') + "loop" + std::string(16, '\xff');
  EXPECT_EQ(Refusal("solid-binary.stl", stl),
    "the header claims 1886351212 triangles (94317560684 bytes) but the file has 100");
  EXPECT_EQ(Refusal("components.vtp",
              "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"1\"><Points>"
              "<DataArray type=\"Float32\" NumberOfComponents=\"99999999999999\"/></Points>"
              "</Piece></PolyData></VTKFile>\n"),
    "line 1: NumberOfComponents=\"99999999999999\" (valid: 1 to 4096)");
  EXPECT_EQ(Refusal("no-points.vtu",
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">"
              "<UnstructuredGrid><Piece NumberOfPoints=\"1\" NumberOfCells=\"1\"><Points>"
              "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0"
              "</DataArray></Points><Cells><DataArray type=\"Int64\" Name=\"connectivity\" "
              "format=\"ascii\">0 7 2 3</DataArray><DataArray type=\"Int64\" Name=\"offsets\" "
              "format=\"ascii\">4</DataArray><DataArray type=\"UInt8\" Name=\"types\" "
              "format=\"ascii\">10</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>\n"),
    "a cell refers to point 7, but the mesh has 1 points");
  EXPECT_EQ(Refusal("short-tetra.vtk",
              "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
              "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n"),
    "cell 0 (vtkTetra) has 3 points instead of 4");
  const std::string legacy = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"
                             "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  EXPECT_EQ(Refusal("count.vtk", legacy + "POLYGONS 1 4\n100 0 1 2\n"),
    "POLYGONS cell 0 claims 100 points, more than the section's 4 values hold");
  EXPECT_EQ(Refusal("range.vtk", legacy + "POLYGONS 1 4\n3 0 1 9\n"),
    "POLYGONS cell 0 refers to point 9, but the file has 3 points");
  EXPECT_EQ(Refusal("short.vtk", legacy + "POLYGONS 1 4\n3 0 1\n"),
    "the file ends inside POLYGONS (value 3 of 4)");
  EXPECT_EQ(Refusal("dataset.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET D0at POLYDATA\n"),
    "line 4 is not 'DATASET POLYDATA|UNSTRUCTURED_GRID|STRUCTURED_POINTS|STRUCTURED_GRID|"
    "RECTILINEAR_GRID'");
  EXPECT_EQ(Refusal("section.vtk", legacy + "POINTS 3 float 1\nPOLYGONS 1 4\n3 0 1 2\n"),
    "'POINTS' with 3 words after it: not a section of a legacy file (valid: POINTS n type, "
    "VERTICES|LINES|POLYGONS|TRIANGLE_STRIPS|CELLS n size, CELL_TYPES n, POINT_DATA, CELL_DATA, "
    "FIELD, METADATA)");
  EXPECT_EQ(Refusal("few-points.vtk",
              "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"
              "POINTS 1 float\n0 0\nLINES 1 4\n"),
    "POINTS holds 2 of its 3 values ('LINES' follows)");
  EXPECT_EQ(Refusal("lower.vtk",
              "# vtk DataFile Version 3.0\nt\nASCII\ndataset polydata\n"
              "points 3 float\n0 0 0 1 0 0 0 1 0\npolygons 1 4\n3 0 1 2\n"),
    "(read without complaint)"); // VTK's reader takes keywords in any case
  EXPECT_EQ(Refusal("offsets.vtk",
              "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n"
              "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 2 3\n"
              "OFFSETS vtktypeint64\n0 5\nCONNECTIVITY vtktypeint64\n0 1 2\n"),
    "POLYGONS offset 1 is 5 (offsets run from 0 up to 3)");
  EXPECT_EQ(Refusal("good51.vtk",
              "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n"
              "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 2 3\n"
              "OFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2\n"),
    "(read without complaint)");
}

TEST(MeshValidation, TheSeedCorpusIsRead)
{
  // the fuzz targets' seeds are well-formed files of each type: refusing one
  // would mean the checks refuse what VTK reads (slashes.obj holds a relative
  // index on purpose)
  const std::string corpus = std::string(VTKFX_DATA_DIR) + "/../Testing/Fuzz/corpus/";
  for (const char* file : { "mesh-ply/ascii.ply", "mesh-ply/binary-le.ply",
         "mesh-ply/binary-be.ply", "mesh-obj/tetra.obj", "mesh-stl/ascii.stl",
         "mesh-stl/binary.stl", "mesh-vtp/ascii.vtp", "mesh-vtp/strips.vtp", "mesh-vtu/tetra.vtu",
         "mesh-vtk/polydata.vtk", "mesh-vtk/unstructured.vtk", "mesh-vtk/binary.vtk" })
  {
    vtkNew<vtkPolyData> mesh;
    EXPECT_NO_THROW(vtkfx::ReadMesh(corpus + file, mesh)) << file;
    EXPECT_GE(mesh->GetNumberOfCells(), 1) << file;
  }
}

TEST(MeshValidation, BinaryStlCountsAndAbsurdXmlHeaders)
{
  std::string stl(80, '\0');
  stl += std::string("\xff\xff\xff\x7f", 4) + std::string(100, '\x5a');
  EXPECT_EQ(Refusal("garbage.stl", stl),
    "the header claims 2147483647 triangles (107374182434 bytes) but the file has 184");
  EXPECT_EQ(Refusal("short.stl", std::string(20, 'x')),
    "20 bytes: too short for a binary STL (84 at least)");
  const std::string vtp = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">"
                          "<PolyData><Piece NumberOfPoints=\"2147483647\" NumberOfPolys=\"1\">"
                          "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
                          "format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys>"
                          "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 "
                          "2</DataArray><DataArray type=\"Int64\" Name=\"offsets\" "
                          "format=\"ascii\">3</DataArray></Polys></Piece></PolyData></VTKFile>\n";
  // refused before the reader allocates (VTK 9.1 asked for 24 GiB, then threw
  // std::bad_alloc, which ReadMesh still turns into "cannot be read")
  EXPECT_EQ(Refusal("hugepoints.vtp", vtp),
    "NumberOfPoints=2147483647 needs more data than the file's " + std::to_string(vtp.size()) +
      " bytes can hold");
  std::string compressed = vtp;
  compressed.replace(
    compressed.find("version=\"0.1\""), 13, "version=\"0.1\" compressor=\"vtkZLibDataCompressor\"");
  EXPECT_EQ(Refusal("hugepoints-z.vtp", compressed),
    "NumberOfPoints=2147483647 needs more data than the file's " +
      std::to_string(compressed.size()) + " bytes can hold compressed");
  std::string range = vtp;
  range.replace(range.find("2147483647"), 10, "3");
  range.replace(range.find("0 1 2<"), 5, "0 1 9");
  EXPECT_EQ(Refusal("range.vtp", range),
    "a polygon refers to point 9, but the mesh has 3 points (valid: 0 to 2)");
}

TEST(MeshValidation, NonFiniteCoordinatesAreRefused)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(std::nan(""), 0, 0);
  points->InsertNextPoint(0, INFINITY, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, ids);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  try
  {
    vtkfx::CheckMesh(mesh, "--input m.vtp");
    ADD_FAILURE() << "NaN and Inf were accepted";
  }
  catch (const vtkfx::UsageError& error)
  {
    EXPECT_STREQ(error.what(), "--input m.vtp: 2 of 3 points have NaN or infinite coordinates");
  }
}

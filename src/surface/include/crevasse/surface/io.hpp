// Reading and writing triangle meshes, chosen by file extension (case-insensitive):
//
//   .off  Object File Format, ASCII. Geometry only (no fields, no line cells). Reads the
//         OFF/COFF/NOFF/STOFF... variants (one vertex or face per line; extra values on a
//         line such as colours are ignored); polygons are fan-triangulated.
//   .obj  Wavefront OBJ. Geometry and line cells ("l"); no fields. Faces may use v, v/vt,
//         v/vt/vn, v//vn and negative (relative) indices; polygons are fan-triangulated;
//         vt, vn, groups, materials and other known statements are ignored.
//   .stl  STL, ASCII or binary; reading detects which (binary when the file size equals
//         84 + 50 x triangle count, else ASCII when it starts with "solid"). Geometry only.
//         STL stores separate triangles: reading welds corners with bit-identical
//         coordinates (first appearance order). Binary STL stores floats (single precision).
//   .ply  PLY, reading ascii, binary_little_endian and binary_big_endian; writing binary
//         little endian (default) or ascii. Fields become properties named by field with
//         suffixes: scalar "name", vector "name_x name_y name_z", symmetric tensor
//         "name_xx name_xy name_xz name_yy name_yz name_zz", stored as double. Elements:
//         vertex (x y z + pointData), face (list vertex_indices + triangleData), edge
//         (vertex1 vertex2 + lineData) for line cells. On reading, properties of any
//         numeric type are accepted; a run of properties with those suffixes becomes one
//         vector/tensor field, any other property a scalar field; unknown elements and
//         other list properties are skipped.
//   .vtp  VTK XML PolyData through VTK. Triangles as polys, line cells as lines, fields
//         as vtkDoubleArrays with 1, 3 or 6 components. Symmetric tensors are converted to
//         ParaView's 6-component order XX YY ZZ XY YZ XZ on writing and back to ours
//         (xx xy xz yy yz zz, OpenFOAM order) on reading. Cell data holds the lines first,
//         then the triangles (VTK's cell order); a field that exists only on one of the
//         two is padded with NaN on the other, and on reading a part that is all NaN is
//         dropped. Reading also accepts polygons (fan-triangulated), triangle strips (their
//         degenerate turning triangles skipped),
//         polylines (split into segments), any numeric array type and 9-component tensors
//         (stored as their symmetric part); vertex cells and arrays of other sizes are ignored.
//         (VTK 9.1 crashes on a bad cell data array in a piece without PointData; such
//         pieces get an empty PointData element before VTK parses them.)
//
// Errors throw MeshIOError with a message "<file>: line N: <what>" (text formats) or
// "<file>: byte offset N: <what>" (binary), for missing files and folders (with the
// system's reason), unknown extensions, truncated files, bad numbers, NaN or infinite
// coordinates and field values, counts larger than the file can hold (checked before
// anything is allocated, for .vtp before VTK parses the file), out-of-range indices and
// faces or line cells that repeat a point. (The one exception: a .vtp cell field that is
// NaN on all lines or on all triangles is the padding described above and is dropped.)
// Writing goes through writeFileAtomically (crevasse/surface/fileIO.hpp): a failed or
// interrupted write leaves the target as it was.
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <stdexcept>
#include <string>

namespace crevasse {

struct MeshIOError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class MeshFormat { off, obj, stl, ply, vtp };

// Format from the extension of path; MeshIOError for an unknown extension.
MeshFormat meshFormatOf(const std::string& path);

struct MeshWriteOptions {
    // STL and PLY: binary (little endian) when true, ASCII when false.
    // VTP: inline binary data arrays (base64, zlib-compressed) when true, ASCII when false.
    // OFF and OBJ are always ASCII.
    bool binary = true;
};

TriangleMesh readMesh(const std::string& path);
void writeMesh(const TriangleMesh& mesh, const std::string& path, const MeshWriteOptions& options = {});

// The same on bytes in memory; name is used in error messages only.
TriangleMesh readMeshFromBuffer(const std::string& bytes, MeshFormat format, const std::string& name);
std::string writeMeshToBuffer(const TriangleMesh& mesh, MeshFormat format, const MeshWriteOptions& options = {},
                              const std::string& name = "<buffer>");

}  // namespace crevasse

#pragma once
// Checks of OFF and PLY files before OpenMesh reads them. OpenMesh trusts headers: an OFF face size of -1
// makes it allocate without end, a declared count far above what the file holds makes it loop or
// allocate gigabytes, a PLY `format ascii 11e308` hangs it and a `property` before any `element`
// crashes it. These checks bound every count by the file's size and validate what OpenMesh would
// misread, with the line of the problem. Private to io/ (used by mesh_reader.cpp).
#include <cstdint>
#include <istream>
#include <string>

namespace ab::mesh_check {

struct OffShape {
  long vertices = -1, faces = -1;
  bool binary = false;
};

// ASCII OFF (comments already stripped by the caller, `line numbers` are those of `in`): header, counts
// bounded by the file size, every vertex three finite numbers, every face a size >= 3 and that many
// indices in range. A BINARY header returns with `binary` set: the caller then runs checkOffBinary on the
// raw bytes. Throws InputError(file, line, ...).
OffShape checkOff(std::istream& in, const std::string& file, std::uintmax_t fileSize);

// BINARY OFF as OpenMesh reads it (`[ST][C][N]OFF BINARY` line, then little-endian int32 vertex, face and
// edge counts, float32 vertex records, per face an int32 size and that many int32 indices): counts
// bounded by the file size, every coordinate finite, every face a size 3..V with indices in range and all
// of it inside the file. With vertex colours (C) only the counts are checked (the colour layout is
// OpenMesh's). `raw` is the unmodified file opened in binary mode. Throws InputError(file, 0, ...).
OffShape checkOffBinary(std::istream& raw, const std::string& file, std::uintmax_t fileSize);

struct PlyShape {
  long vertices = -1, faces = -1;
  long vertexProperties = 0;  // of the vertex element, x, y, z included
  bool tristrips = false;     // an element "tristrips" (OpenMesh reads no strips)
};

// A whole PLY file, header and body. Header: `format` one of ascii/binary_little_endian/binary_big_endian
// 1.0, `property` only after an `element`, known property types, element counts whose smallest encoding
// fits in the file. Body, walked as the header declares it: ASCII one item per line, every scalar a number
// of its type (integers in the type's range, floating values finite), every list a count in range and that
// many items; binary every list count non-negative and inside the file, the file long enough for every
// item. Face index lists (`vertex_indices`, `vertex_index`) have at least 3 indices, each a vertex of the
// file. OpenMesh trusts all of it (a face index past INT_MAX in an ASCII file made it allocate gigabytes).
// `in` is the file opened in binary mode at its start. Throws InputError(file, line, ...).
PlyShape checkPly(std::istream& in, const std::string& file, std::uintmax_t fileSize);

// ASCII STL (the caller has seen `solid`): every `vertex` line three finite numbers that fit a float
// (OpenMesh reads floats and clamps a larger value to the largest float without a word). Throws
// InputError(file, line, ...).
void checkStlAscii(std::istream& in, const std::string& file);

// Binary STL (the caller has matched the file size to the triangle count and read the 84-byte header): every
// vertex coordinate finite (OpenMesh takes NaN: the mesh got a NaN vertex, or its vertex merging refused a face
// for the wrong reason, or a one-facet file came out "no faces").
// The facet normals are not checked (the mesh does not use them). Throws InputError(file, 0, ...).
void checkStlBinary(std::istream& in, const std::string& file, std::uint32_t triangles);

}  // namespace ab::mesh_check

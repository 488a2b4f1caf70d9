#pragma once
// The byte format in which the isolated CAD reader's child process hands its converted model back to the
// parent (io/isolated_call.h, io/cad_reader.cpp). Private to io/.
//
// Layout (native byte order and doubles: writer and reader are the same executable):
//   "ABCADMDL" | u32 version | u32 section count | sections
//   section  = char tag[4] | u64 payload size | payload
// Sections (each at most once, any order; a reader skips tags it does not know, so new per-model data
// such as shared edges goes into a new section without touching the others; a change to an existing
// section's payload bumps kCadModelVersion):
//   "META"  length unit, properties (key/value strings), warnings
//   "FACE"  faces: name, domain, surface (none | NURBS | NURBS through half-angle maps | offset of either:
//           distance, then the basis), trim loops
//   "EDGE"  B-rep edges (version 2): per edge degenerate flag, t, points, uses (face, uv); per face its
//           boundary loops (edge, use, reversed). Absent: no topology (the faces keep empty boundaries).
//   "FAIL"  the reader refused the file: message (then no other section is needed)
// Strings are u32 length + bytes; counts are u32; a surface is u8 kind + its data.
#include "geometry/model/surface_model.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ab::cad {

inline constexpr std::uint32_t kCadModelVersion = 3;  // 2: "EDGE" section, 3: offset surfaces

// What the child process sends: a model (its warnings included), or the reader's refusal.
struct CadTransfer {
  SurfaceModel model;
  std::optional<std::string> failure;  // message of the InputError the reader threw (file not included)
};

std::string encodeCadTransfer(const CadTransfer& transfer);
// Throws std::runtime_error when the bytes are not a complete transfer of this version.
CadTransfer decodeCadTransfer(std::string_view bytes);

}  // namespace ab::cad

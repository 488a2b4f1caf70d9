#include "io/mesh_reader.h"

#include "base/file_checks.h"
#include "base/input_error.h"
#include "io/mesh_header_check.h"
#include "io/quiet_openmesh.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

namespace ab {
namespace {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// What the light pre-scan learnt about the file; -1 where the format does not say.
struct FileFacts {
  long vertices = -1;
  long faces = -1;
  bool binary = false;                  // OFF only: a BINARY header
  std::vector<glm::dvec3> exactPoints;  // OBJ only: the `v` lines at full precision
  std::vector<int> faceLines;           // OBJ only: line of each `f`
  std::vector<ObjTagLine> tagLines;     // OBJ only: `t` lines (subdivision tags)
  std::vector<int> faceSizes;           // OBJ only: corners of each `f`
  std::vector<int> faceVertices;        // OBJ only: their 0-based vertex indices, in file order
};

// OBJ: check what OpenMesh would skip or misread silently. Physical lines, like OpenMesh's reader.
FileFacts scanObj(std::istream& in, const std::string& file) {
  struct FaceRef {
    int line;
    long index;  // as written (1-based or negative)
    long verticesBefore;
  };
  FileFacts facts;
  std::vector<FaceRef> refs;
  std::string line;
  // Whitespace-separated tokens as istream >> string splits them, without a stream per line (a million-face
  // file's lines took a second through istringstream).
  auto isSpace = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const char* at = line.data();
    const char* const end = line.data() + line.size();
    auto next = [&]() -> std::string_view {
      while (at < end && isSpace(*at)) ++at;
      const char* begin = at;
      while (at < end && !isSpace(*at)) ++at;
      return {begin, static_cast<size_t>(at - begin)};
    };
    const std::string_view kw = next();
    if (kw.empty()) continue;
    if (kw == "v") {
      glm::dvec3 p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view tok = next();
        const char* b = tok.data() + (!tok.empty() && tok[0] == '+');
        auto [stop, ec] = std::from_chars(b, tok.data() + tok.size(), p[k]);
        if (tok.empty() || ec != std::errc() || stop != tok.data() + tok.size())
          throw InputError(file, lineNo, "'v' needs three numbers x y z, found '" + std::string(tok) + "'");
        if (!std::isfinite(p[k]))
          throw InputError(file, lineNo, "vertex coordinate '" + std::string(tok) + "' is not finite");
      }
      facts.exactPoints.push_back(p);
    } else if (kw == "f") {
      int corners = 0;
      for (std::string_view tok = next(); !tok.empty(); tok = next(), ++corners) {
        const std::string_view idx = tok.substr(0, tok.find('/'));
        long i = 0;
        auto [stop, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), i);
        if (idx.empty() || ec != std::errc() || stop != idx.data() + idx.size())
          throw InputError(file, lineNo, "face vertex '" + std::string(tok) + "' is not an index");
        if (i == 0) throw InputError(file, lineNo, "face vertex index 0 (OBJ indices start at 1)");
        refs.push_back({lineNo, i, static_cast<long>(facts.exactPoints.size())});
      }
      facts.faceSizes.push_back(corners);
      if (corners < 3) throw InputError(file, lineNo, "face has " + std::to_string(corners) + " vertices, needs 3");
      facts.faceLines.push_back(lineNo);
    } else if (kw == "t") {
      facts.tagLines.push_back({lineNo, line});
    } else if (kw == "surf" || kw == "curv" || kw == "curv2") {
      throw InputError(file, lineNo, "free-form '" + std::string(kw) + "' in a polygon mesh");
    }
  }
  facts.vertices = static_cast<long>(facts.exactPoints.size());
  facts.faces = static_cast<long>(facts.faceLines.size());
  for (const FaceRef& r : refs) {
    const long zeroBased = r.index > 0 ? r.index - 1 : r.verticesBefore + r.index;
    if (zeroBased < 0 || zeroBased >= facts.vertices)
      throw InputError(file, r.line,
                       "face vertex index " + std::to_string(r.index) + " out of range (" +
                           std::to_string(facts.vertices) + " vertices" +
                           (r.index < 0 ? ", " + std::to_string(r.verticesBefore) + " before this line)" : ")"));
    facts.faceVertices.push_back(static_cast<int>(zeroBased));
  }
  return facts;
}

// STL: binary when the size matches the triangle count in the header, else ASCII starting with `solid`.
FileFacts scanStl(std::istream& in, const std::string& file, std::uintmax_t size) {
  char head[84] = {};
  in.read(head, sizeof head);
  if (in.gcount() == 84) {
    std::uint32_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(head[80 + k]);
    if (size == 84 + 50ull * n) {
      mesh_check::checkStlBinary(in, file, n);
      return {};
    }
  }
  std::string text(head, static_cast<size_t>(in.gcount()));
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || text.compare(start, 5, "solid") != 0)
    throw InputError(file, 0,
                     "cannot parse as STL: neither binary (size does not match the triangle count) nor "
                     "ASCII (no 'solid')");
  in.clear();
  in.seekg(0);
  mesh_check::checkStlAscii(in, file);
  return {};
}

// A file in the temporary directory holding `content`, removed when this goes out of scope.
class TempFile {
 public:
  TempFile(const std::string& content, const std::string& extension) {
    static std::atomic<int> counter{0};
    path_ = (std::filesystem::temp_directory_path() /
             ("attrblocks_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + extension))
                .string();
    std::ofstream out(path_, std::ios::binary);
    out << content;
    if (!out) throw InputError(path_, 0, "cannot write a temporary file");
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// OpenMesh cannot represent a face that makes an edge non-manifold or disagrees in orientation with its
// neighbour; its importer then gives that face fresh copies of its vertices (appended at the end), which
// tears the control mesh apart. Returns the first such face, or -1.
int firstDetachedFace(const PolyMesh& mesh, long expectedVertices, bool positionsAreUnique) {
  std::vector<bool> duplicate(mesh.n_vertices(), false);
  if (expectedVertices >= 0) {
    for (size_t v = static_cast<size_t>(expectedVertices); v < mesh.n_vertices(); ++v) duplicate[v] = true;
  } else if (positionsAreUnique) {
    std::map<std::array<double, 3>, int> seen;
    for (auto vh : mesh.vertices()) {
      const auto& p = mesh.point(vh);
      if (!seen.emplace(std::array<double, 3>{p[0], p[1], p[2]}, vh.idx()).second) duplicate[vh.idx()] = true;
    }
  }
  for (auto fh : mesh.faces())
    for (auto vh : mesh.fv_range(fh))
      if (duplicate[vh.idx()]) return fh.idx();
  return -1;
}

// The size of the mesh file at `path` (extension `ext`, lower case): refused unless a polygon mesh that
// exists and is not empty.
std::uintmax_t meshFileSize(const std::string& path, const std::string& ext) {
  if (!isPolygonMeshExtension(ext))
    throw InputError(path, 0, "not a polygon mesh file (expected .obj, .off, .ply or .stl)");
  std::error_code ec;
  checkInputFile(path, "not a polygon mesh file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, 0, "cannot read (" + ec.message() + ")");
  if (size == 0) throw InputError(path, 0, "empty file");
  return size;
}

// OFF: the ASCII checks, or the binary ones on the raw file after a BINARY header. `offText` gets the text
// without comments, as OpenMesh gets it.
FileFacts scanOff(std::istream& in, const std::string& path, std::uintmax_t size, std::stringstream& offText) {
  // OpenMesh's OFF reader stops at a comment line; '#' comments are common in OFF files, so strip them
  // (blank lines kept for the check, so that its line numbers are the file's).
  std::stringstream numbered;
  for (std::string line; std::getline(in, line);) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    numbered << line << '\n';
    if (line.find_first_not_of(" \t\r") != std::string::npos) offText << line << '\n';
  }
  mesh_check::OffShape off = mesh_check::checkOff(numbered, path, size);
  if (off.binary) {
    in.clear();
    in.seekg(0);
    off = mesh_check::checkOffBinary(in, path, size);
  }
  FileFacts facts;
  facts.vertices = off.vertices;
  facts.faces = off.faces;
  facts.binary = off.binary;
  return facts;
}

// The pre-scan of each format (see FileFacts), then the counts it found refused where they are zero.
FileFacts scanMeshFile(std::ifstream& in, const std::string& path, const std::string& ext, std::uintmax_t size,
                       std::stringstream& offText) {
  FileFacts facts;
  if (ext == ".off") {
    facts = scanOff(in, path, size, offText);
  } else if (ext == ".ply") {
    const mesh_check::PlyShape ply = mesh_check::checkPly(in, path, size);
    facts.vertices = ply.vertices;
    facts.faces = ply.faces;
    if (ply.faces <= 0 && ply.tristrips)
      throw InputError(path, 0,
                       "triangle strips (element tristrips) are not supported: write the faces as 'element face'");
  } else {
    facts = ext == ".obj" ? scanObj(in, path) : scanStl(in, path, size);
  }
  in.close();
  if (facts.vertices == 0) throw InputError(path, 0, "no vertices");
  if (facts.faces == 0) throw InputError(path, 0, "no faces (a control mesh needs polygons)");
  return facts;
}

// Whether OpenMesh would connect every face of these polygons as given: no face repeats a vertex, no directed
// edge is used twice (an edge of more than two faces, or two faces oriented against each other), and the faces
// around every vertex form one fan (closed, or open with one gap), so no vertex is pinched. Then OpenMesh's
// connectivity adds nothing to the check, and the mesh is the scanned faces themselves: the reader skips
// OpenMesh's halfedge build (1.7 s of a million-face OBJ). Anything else takes OpenMesh's read and its
// messages, as before.
bool orientedManifold(const std::vector<int>& sizes, const std::vector<int>& corners, size_t vertices) {
  // Per corner its face's next and previous vertex; corners grouped by vertex (CSR).
  std::vector<int> next(corners.size()), prev(corners.size());
  std::vector<size_t> first(vertices + 1, 0);
  for (size_t f = 0, at = 0; f < sizes.size(); at += static_cast<size_t>(sizes[f++])) {
    const int n = sizes[f];
    for (int k = 0; k < n; ++k) {
      const size_t c = at + static_cast<size_t>(k);
      next[c] = corners[at + static_cast<size_t>((k + 1) % n)];
      prev[c] = corners[at + static_cast<size_t>((k + n - 1) % n)];
      for (int j = 0; j < k; ++j)
        if (corners[at + static_cast<size_t>(j)] == corners[c]) return false;
      ++first[static_cast<size_t>(corners[c]) + 1];
    }
  }
  for (size_t v = 0; v < vertices; ++v) first[v + 1] += first[v];
  std::vector<size_t> around(corners.size()), fill(first.begin(), first.end() - 1);
  for (size_t c = 0; c < corners.size(); ++c) around[fill[static_cast<size_t>(corners[c])]++] = c;
  constexpr size_t kMaxFan = 1000, npos = static_cast<size_t>(-1);
  for (size_t v = 0; v < vertices; ++v) {
    const size_t* fan = around.data() + first[v];
    const size_t count = first[v + 1] - first[v];
    if (count > kMaxFan) return false;  // OpenMesh's read decides (and the subdivision refuses such valences)
    // The corner of the fan at v whose previous vertex is `w` (its face has the edge w -> v), or npos.
    auto afterEdgeFrom = [&](int w) {
      for (size_t i = 0; i < count; ++i)
        if (prev[fan[i]] == w) return fan[i];
      return npos;
    };
    size_t start = count > 0 ? fan[0] : npos, gaps = 0;
    for (size_t i = 0; i < count; ++i) {
      for (size_t j = 0; j < i; ++j)
        if (next[fan[j]] == next[fan[i]]) return false;  // the edge v -> next used by two faces
      bool twin = false;  // the edge v -> prev used by a face: this corner's face has a neighbour before it
      for (size_t j = 0; j < count && !twin; ++j) twin = next[fan[j]] == prev[fan[i]];
      if (!twin) ++gaps, start = fan[i];
    }
    if (gaps > 1) return false;
    // Across the faces sharing edges, from the open fan's first corner (or any corner of a closed one).
    size_t visited = count > 0 ? 1 : 0;
    for (size_t c = start; c != npos;) {
      const size_t after = afterEdgeFrom(next[c]);
      if (after == npos || after == start) break;
      if (++visited > count) return false;
      c = after;
    }
    if (visited != count) return false;  // two fans pinched at v
  }
  return true;
}

// OpenMesh's read of the file, quietly; false where it refuses it.
bool readWithOpenMesh(PolyMesh& mesh, const std::string& path, const std::string& ext, const FileFacts& facts,
                      const std::stringstream& offText) {
  OpenMesh::IO::Options options;
  QuietOpenMesh quiet;
  if (ext == ".off" && !facts.binary) {
    // Through a file, not OpenMesh's stream API: its OFF reader is a singleton whose header flags
    // (BINARY, colours, normals) are set only when it opens a file, so a stream read after a binary or
    // COFF file reused them (a binary OFF, then an ASCII one: bad_alloc).
    const TempFile stripped(offText.str(), ".off");
    return OpenMesh::IO::read_mesh(mesh, stripped.path(), options);
  }
  return OpenMesh::IO::read_mesh(mesh, path, options);
}

// What OpenMesh read against what the pre-scan found: every vertex, finite, every face, none detached.
void checkReadMesh(const PolyMesh& mesh, const FileFacts& facts, const std::string& path, const std::string& format) {
  if (facts.vertices > 0 && static_cast<long>(mesh.n_vertices()) < facts.vertices)
    throw InputError(path, 0,
                     "cannot parse as " + format + ": read " + std::to_string(mesh.n_vertices()) + " of " +
                         std::to_string(facts.vertices) + " vertices");
  if (mesh.n_vertices() == 0) throw InputError(path, 0, "no vertices");
  for (auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(path, 0, "vertex " + std::to_string(vh.idx()) + " has a coordinate that is not finite");
  }
  if (mesh.n_faces() == 0 && facts.faces < 0) throw InputError(path, 0, "no faces (a control mesh needs polygons)");

  auto faceWhere = [&](int f) { return static_cast<size_t>(f) < facts.faceLines.size() ? facts.faceLines[f] : 0; };
  const int detached = firstDetachedFace(mesh, facts.vertices, format == "STL");
  if (detached >= 0)
    throw InputError(path, faceWhere(detached),
                     "face " + std::to_string(detached) +
                         " makes an edge non-manifold or is oriented against its neighbour (OpenMesh cannot "
                         "connect it)");
  if (facts.faces >= 0 && static_cast<long>(mesh.n_faces()) != facts.faces)
    throw InputError(path, 0,
                     "cannot parse as " + format + ": read " + std::to_string(mesh.n_faces()) + " of " +
                         std::to_string(facts.faces) + " faces (degenerate or invalid faces are dropped)");
}

// The control mesh of what OpenMesh read. The scanned doubles are used only where they are provably the
// same vertices OpenMesh read (as floats).
ControlMesh toControlMesh(const PolyMesh& mesh, const FileFacts& facts) {
  ControlMesh out;
  bool exact = facts.exactPoints.size() == mesh.n_vertices();
  for (size_t v = 0; exact && v < facts.exactPoints.size(); ++v) {
    const auto& p = mesh.point(PolyMesh::VertexHandle(static_cast<int>(v)));
    for (int k = 0; k < 3; ++k)
      exact = exact && std::abs(facts.exactPoints[v][k] - p[k]) <= 1e-6 * std::max(1.0, std::abs(p[k]));
  }
  out.points.reserve(mesh.n_vertices());
  for (auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    out.points.push_back(exact ? facts.exactPoints[vh.idx()] : glm::dvec3(p[0], p[1], p[2]));
  }
  out.faceSizes.reserve(mesh.n_faces());
  for (auto fh : mesh.faces()) {
    int n = 0;
    for (auto vh : mesh.fv_range(fh)) {
      out.faceVertices.push_back(vh.idx());
      ++n;
    }
    out.faceSizes.push_back(n);
  }
  return out;
}

}  // namespace

bool isPolygonMeshExtension(const std::string& extension) {
  const std::string e = lower(extension);
  return e == ".obj" || e == ".off" || e == ".ply" || e == ".stl";
}

ControlMesh readControlMesh(const std::string& path, ObjTagReport* tags) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  const std::uintmax_t size = meshFileSize(path, ext);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open for reading");

  const std::string format = ext == ".obj" ? "OBJ" : ext == ".off" ? "OFF" : ext == ".ply" ? "PLY" : "STL";
  std::stringstream offText;  // ASCII OFF without comments, as OpenMesh gets it
  const FileFacts facts = scanMeshFile(in, path, ext, size, offText);
  ControlMesh out;
  if (ext == ".obj" && orientedManifold(facts.faceSizes, facts.faceVertices, facts.exactPoints.size())) {
    out.points = facts.exactPoints;
    out.faceSizes = facts.faceSizes;
    out.faceVertices = facts.faceVertices;
  } else {
    PolyMesh mesh;
    if (!readWithOpenMesh(mesh, path, ext, facts, offText)) throw InputError(path, 0, "cannot parse as " + format);
    checkReadMesh(mesh, facts, path, format);
    out = toControlMesh(mesh, facts);
  }
  const ObjTagReport report = applyObjSubdivTags(facts.tagLines, path, out);
  if (tags) *tags = report;
  return out;
}

}  // namespace ab

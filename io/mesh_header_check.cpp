#include "io/mesh_header_check.h"

#include "base/input_error.h"
#include "io/mesh_check_common.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace ab::mesh_check {
namespace {

// Token reader over the whole OFF text that knows the line of each token.
class Tokens {
 public:
  explicit Tokens(std::istream& in) : in_(in) {}
  // Next whitespace-separated token, or empty at the end.
  std::string next() {
    std::string tok;
    for (;;) {
      const int c = in_.get();
      if (c == EOF) return tok;
      if (c == '\n') {
        if (!tok.empty()) {
          in_.unget();
          return tok;
        }
        ++line_;
        continue;
      }
      if (std::isspace(c)) {
        if (!tok.empty()) return tok;
        continue;
      }
      tok.push_back(static_cast<char>(c));
      tokenLine_ = line_;
    }
  }
  int line() const { return tokenLine_; }  // line of the last token returned

 private:
  std::istream& in_;
  int line_ = 1, tokenLine_ = 1;
};

// A little-endian 32-bit word of a binary file (binary OFF and STL), and the float it holds.
std::uint32_t littleEndian32(const unsigned char* b) {
  return b[0] | (b[1] << 8) | (std::uint32_t{b[2]} << 16) | (std::uint32_t{b[3]} << 24);
}
float floatOf(std::uint32_t word) {
  float x = 0.0f;
  std::memcpy(&x, &word, sizeof x);
  return x;
}

// An OFF face's size (ASCII and binary): refused outside 3 .. the vertex count.
void checkOffFaceSize(const std::string& file, int line, long face, long size, long vertices) {
  if (size < 3 || size > vertices)
    throw InputError(file, line,
                     "face " + std::to_string(face) + " has " + std::to_string(size) +
                         " vertices (needs 3 to the vertex count " + std::to_string(vertices) + ")");
}

// What an OFF header word ("OFF", "COFF", "NOFF", "STOFF", "4OFF", ...) declares, ASCII and binary alike.
struct OffHeader {
  bool colours = false, normals = false, texture = false, fourD = false, nDimensional = false;
  int perVertex() const { return (fourD ? 4 : 3) + (normals ? 3 : 0) + (texture ? 2 : 0); }  // numbers a vertex
};

bool isOffHeader(const std::string& header) {
  return header.size() >= 3 && header.compare(header.size() - 3, 3, "OFF") == 0;
}

OffHeader offHeader(const std::string& header) {
  OffHeader h;
  h.colours = header.find('C') != std::string::npos;
  h.normals = header.find('N') != std::string::npos;
  h.texture = header.find("ST") != std::string::npos;
  h.fourD = header.find('4') != std::string::npos;
  h.nDimensional = header.find('n') != std::string::npos;
  return h;
}

// ASCII OFF after its header, token by token: the counts, every vertex, every face with its colour.
class OffTextCheck {
 public:
  OffTextCheck(std::istream& in, Tokens& t, const std::string& file) : in_(in), t_(t), file_(file) {}

  // The vertex and face counts from `tok` and the tokens after it (the edge count is read and ignored),
  // alone on their line and bounded by the file size.
  std::pair<long, long> counts(std::string tok, std::uintmax_t fileSize) {
    long values[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      if (k > 0) tok = t_.next();
      if (!parseLong(tok, values[k]) || values[k] < 0)
        throw InputError(file_, t_.line(),
                         "cannot parse as OFF: '" + tok + "' where the vertex, face and edge counts belong");
    }
    lineEndsHere("the vertex, face and edge counts");
    const long nv = values[0], nf = values[1];
    // Smallest text per vertex "0 0 0\n" (6 bytes) and per face "3 0 0 0\n" (8 bytes).
    if (static_cast<std::uintmax_t>(nv) > fileSize / 6)
      throw InputError(file_, t_.line(), tooLarge(nv, "vertices", fileSize));
    if (static_cast<std::uintmax_t>(nf) > fileSize / 8)
      throw InputError(file_, t_.line(), tooLarge(nf, "faces", fileSize));
    return {nv, nf};
  }

  // Every vertex, each alone on its line; false where the header declares vertex colours: then only
  // vertex 0 is checked (colours are 1 to 4 numbers up to the end of the line; the line structure is lost
  // in the token stream, so colour OFF files are left to OpenMesh after the counts check).
  bool vertices(const OffHeader& header, long nv) {
    for (long v = 0; v < nv; ++v) {
      vertex(v, nv, header.perVertex());
      if (header.colours) return false;
      lineEndsHere("vertex " + std::to_string(v) + "'s coordinates");
    }
    return true;
  }

  void faces(long nv, long nf) {
    for (long f = 0; f < nf; ++f) face(f, nv, nf);
  }

 private:
  // The rest of the current line, its newline left in the stream.
  std::string restOfLine() {
    std::string rest;
    while (in_.peek() != '\n' && in_.peek() != EOF) rest.push_back(static_cast<char>(in_.get()));
    return rest;
  }

  // OpenMesh reads the counts and each vertex by lines: refuse what it would read otherwise than we do.
  void lineEndsHere(const std::string& what) {
    if (restOfLine().find_first_not_of(" \t\r") != std::string::npos)
      throw InputError(file_, t_.line(), "cannot parse as OFF: extra values after " + what);
  }

  void vertex(long v, long nv, int perVertex) {
    int vertexLine = 0;
    for (int k = 0; k < perVertex; ++k) {
      const std::string tok = t_.next();
      if (k == 0) vertexLine = t_.line();
      if (!tok.empty() && t_.line() != vertexLine)
        throw InputError(file_, vertexLine,
                         "vertex " + std::to_string(v) + " has fewer than its " + std::to_string(perVertex) +
                             " coordinates on its line");
      if (tok.empty())
        throw InputError(
            file_, t_.line(),
            "cannot parse as OFF: the file ends in vertex " + std::to_string(v) + " of " + std::to_string(nv));
      coordinate(v, tok);
    }
  }

  // One number of vertex `v`: finite, and inside a float.
  void coordinate(long v, const std::string& tok) {
    double x = 0.0;
    if (!parseDouble(tok, x))
      throw InputError(file_, t_.line(), "vertex " + std::to_string(v) + ": '" + tok + "' is not a number");
    if (!std::isfinite(x))
      throw InputError(file_, t_.line(), "vertex " + std::to_string(v) + ": coordinate '" + tok + "' is not finite");
    if (!fitsFloat(x))
      throw InputError(file_, t_.line(),
                       "vertex " + std::to_string(v) + ": coordinate '" + tok + "' does not fit a float");
  }

  // Face `f`: its size, that many indices on the size's line, then its colour.
  void face(long f, long nv, long nf) {
    const std::string tok = t_.next();
    long n = 0;
    if (tok.empty())
      throw InputError(
          file_, t_.line(),
          "cannot parse as OFF: the file ends before face " + std::to_string(f) + " of " + std::to_string(nf));
    if (!parseLong(tok, n))
      throw InputError(file_, t_.line(), "face " + std::to_string(f) + ": size '" + tok + "' is not an integer");
    checkOffFaceSize(file_, t_.line(), f, n, nv);
    const int line = t_.line();
    for (long k = 0; k < n; ++k) {
      const std::string index = t_.next();
      long i = 0;
      if (t_.line() != line || !parseLong(index, i))
        throw InputError(
            file_, line,
            "face " + std::to_string(f) + " lists fewer than its " + std::to_string(n) + " vertex indices");
      checkVertexIndex(file_, line, "face", f, i, nv);
    }
    faceColour(f, line);
  }

  // The rest of face `f`'s line is a face colour for OpenMesh: at most 4 components, each an integer 0-255
  // or a fraction 0-1 (a negative value sends OpenMesh's ASCII reader into an endless loop that grows
  // without bound, and so does one past INT_MAX: fuzz findings).
  void faceColour(long f, int line) {
    std::istringstream colour(restOfLine());
    int values = 0;
    for (std::string c; colour >> c; ++values) {
      double x = 0.0;
      long integer = 0;
      const bool component =
          parseDouble(c, x) && ((x >= 0.0 && x <= 1.0) || (parseLong(c, integer) && integer >= 0 && integer <= 255));
      if (!component || values == 4)
        throw InputError(file_, line,
                         "face " + std::to_string(f) + ": '" + c +
                             "' after the vertex indices is no colour value (up to 4 components, each an integer "
                             "0-255 or a fraction 0-1)");
    }
  }

  std::istream& in_;
  Tokens& t_;
  const std::string& file_;
};

}  // namespace

OffShape checkOff(std::istream& in, const std::string& file, std::uintmax_t fileSize) {
  OffShape shape;
  Tokens t(in);
  const std::string headerWord = t.next();
  if (!isOffHeader(headerWord))
    throw InputError(file, t.line(), "cannot parse as OFF: the file does not start with an OFF header");
  const OffHeader header = offHeader(headerWord);
  if (header.nDimensional)
    throw InputError(file, t.line(), "cannot parse as OFF: nOFF (dimension other than 3) is not supported");
  const std::string tok = t.next();
  if (tok == "BINARY") {
    shape.binary = true;
    return shape;  // counts follow as binary integers: checkOffBinary on the raw file
  }
  OffTextCheck check(in, t, file);
  std::tie(shape.vertices, shape.faces) = check.counts(tok, fileSize);
  if (check.vertices(header, shape.vertices)) check.faces(shape.vertices, shape.faces);
  return shape;
}

OffShape checkOffBinary(std::istream& raw, const std::string& file, std::uintmax_t fileSize) {
  std::string headerLine;
  std::getline(raw, headerLine);
  std::istringstream words(headerLine);
  std::string header, binary;
  words >> header >> binary;
  if (!isOffHeader(header) || binary != "BINARY")
    throw InputError(file, 1, "cannot parse as OFF: expected an `OFF BINARY` header line");
  const OffHeader flags = offHeader(header);
  if (flags.nDimensional || flags.fourD)
    throw InputError(file, 1, "cannot parse as OFF: nOFF and 4OFF (dimension other than 3) are not supported");
  const std::uintmax_t start = headerLine.size() + 1;
  std::uintmax_t at = start;
  // Little-endian 32-bit words, as OpenMesh reads them on this machine; at the end of the file: InputError.
  // `where` names what is read, `item`/`of` which one ("in vertex 3 of 8"; `of` < 0: no number).
  auto word = [&](const char* where, long item = 0, long of = -1) {
    unsigned char b[4];
    if (!raw.read(reinterpret_cast<char*>(b), 4))
      throw InputError(file, 0,
                       std::string("cannot parse as OFF: the binary file ends ") + where +
                           (of < 0 ? "" : " " + std::to_string(item) + " of " + std::to_string(of)));
    at += 4;
    return littleEndian32(b);
  };
  auto readInt = [&](const char* where, long item = 0, long of = -1) {
    return long{static_cast<std::int32_t>(word(where, item, of))};
  };
  long counts[3] = {0, 0, 0};
  for (long& c : counts) c = readInt("inside its counts");
  const long nv = counts[0], nf = counts[1];
  if (nv < 0 || nf < 0)
    throw InputError(file, 0,
                     "cannot parse as OFF: negative binary vertex or face count (" + std::to_string(nv) + ", " +
                         std::to_string(nf) + ")");
  const int perVertex = flags.perVertex();  // 3 + normals + texture: 4OFF is refused above
  const std::uintmax_t body = fileSize > at ? fileSize - at : 0;
  // Smallest binary vertex: its floats; smallest face: a size and three indices.
  if (static_cast<std::uintmax_t>(nv) > body / (4u * perVertex))
    throw InputError(file, 0, tooLarge(nv, "vertices", fileSize));
  if (static_cast<std::uintmax_t>(nf) > body / 16) throw InputError(file, 0, tooLarge(nf, "faces", fileSize));
  OffShape shape;
  shape.binary = true;
  shape.vertices = nv;
  shape.faces = nf;
  if (flags.colours) return shape;
  for (long v = 0; v < nv; ++v)
    for (int k = 0; k < perVertex; ++k) {
      if (!std::isfinite(floatOf(word("in vertex", v, nv))))
        throw InputError(file, 0, "vertex " + std::to_string(v) + " has a value that is not finite");
    }
  for (long f = 0; f < nf; ++f) {
    const long n = readInt("before face", f, nf);
    checkOffFaceSize(file, 0, f, n, nv);
    for (long k = 0; k < n; ++k) checkVertexIndex(file, 0, "face", f, readInt("in face", f, nf), nv);
  }
  return shape;
}

void checkStlAscii(std::istream& in, const std::string& file) {
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    std::istringstream words(line);
    std::string key, tok;
    if (!(words >> key) || key != "vertex") continue;
    int k = 0;
    for (; words >> tok; ++k) {
      double x = 0.0;
      if (k == 3 || !parseDouble(tok, x) || !std::isfinite(x) || !fitsFloat(x))
        throw InputError(
            file, lineNo,
            "cannot parse as STL: vertex '" + tok + "' is not one of three finite numbers that fit a float");
    }
    if (k < 3) throw InputError(file, lineNo, "cannot parse as STL: a vertex line with fewer than three numbers");
  }
}

void checkStlBinary(std::istream& in, const std::string& file, std::uint32_t triangles) {
  unsigned char record[50];  // normal, three corners (floats), attribute count
  for (std::uint32_t t = 0; t < triangles; ++t) {
    if (!in.read(reinterpret_cast<char*>(record), sizeof record))
      throw InputError(file, 0, "cannot parse as STL: the file ends inside triangle " + std::to_string(t));
    for (int k = 0; k < 9; ++k)
      if (!std::isfinite(floatOf(littleEndian32(record + 12 + 4 * k))))
        throw InputError(file, 0,
                         "cannot parse as STL: triangle " + std::to_string(t) + " vertex " + std::to_string(k / 3) +
                             " has a coordinate that is not finite");
  }
}

}  // namespace ab::mesh_check

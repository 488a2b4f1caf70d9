#include "io/mesh_header_check.h"

#include "base/input_error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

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

bool parseLong(const std::string& t, long& x) {
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
  return ec == std::errc() && end == t.data() + t.size();
}

bool parseDouble(const std::string& t, double& x) {
  const char* b = t.data() + (!t.empty() && t[0] == '+');
  auto [end, ec] = std::from_chars(b, t.data() + t.size(), x);
  return !t.empty() && ec == std::errc() && end == t.data() + t.size();
}

// OpenMesh reads coordinates as floats: a larger value fails its streams (OFF, PLY) or is clamped (STL).
bool fitsFloat(double x) { return std::abs(x) <= std::numeric_limits<float>::max(); }

// A little-endian 32-bit word of a binary file (binary OFF and STL), and the float it holds.
std::uint32_t littleEndian32(const unsigned char* b) {
  return b[0] | (b[1] << 8) | (std::uint32_t{b[2]} << 16) | (std::uint32_t{b[3]} << 24);
}
float floatOf(std::uint32_t word) {
  float x = 0.0f;
  std::memcpy(&x, &word, sizeof x);
  return x;
}

std::string tooLarge(long count, const char* what, std::uintmax_t fileSize) {
  return "declares " + std::to_string(count) + " " + what + ", more than a file of " + std::to_string(fileSize) +
         " bytes can hold";
}

}  // namespace

OffShape checkOff(std::istream& in, const std::string& file, std::uintmax_t fileSize) {
  OffShape shape;
  Tokens t(in);
  const std::string header = t.next();
  if (header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0)
    throw InputError(file, t.line(), "cannot parse as OFF: the file does not start with an OFF header");
  const bool colours = header.find('C') != std::string::npos, normals = header.find('N') != std::string::npos;
  const bool texture = header.find("ST") != std::string::npos, fourD = header.find('4') != std::string::npos;
  if (header.find('n') != std::string::npos)
    throw InputError(file, t.line(), "cannot parse as OFF: nOFF (dimension other than 3) is not supported");
  std::string tok = t.next();
  if (tok == "BINARY") {
    shape.binary = true;
    return shape;  // counts follow as binary integers: checkOffBinary on the raw file
  }
  long counts[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    if (k > 0) tok = t.next();
    if (!parseLong(tok, counts[k]) || counts[k] < 0)
      throw InputError(file, t.line(),
                       "cannot parse as OFF: '" + tok + "' where the vertex, face and edge counts belong");
  }
  // OpenMesh reads the counts and each vertex by lines: refuse what it would read otherwise than we do.
  auto lineEndsHere = [&](const std::string& what) {
    std::string rest;
    while (in.peek() != '\n' && in.peek() != EOF) rest.push_back(static_cast<char>(in.get()));
    if (rest.find_first_not_of(" \t\r") != std::string::npos)
      throw InputError(file, t.line(), "cannot parse as OFF: extra values after " + what);
  };
  lineEndsHere("the vertex, face and edge counts");
  const long nv = counts[0], nf = counts[1];
  // Smallest text per vertex "0 0 0\n" (6 bytes) and per face "3 0 0 0\n" (8 bytes).
  if (static_cast<std::uintmax_t>(nv) > fileSize / 6)
    throw InputError(file, t.line(), tooLarge(nv, "vertices", fileSize));
  if (static_cast<std::uintmax_t>(nf) > fileSize / 8) throw InputError(file, t.line(), tooLarge(nf, "faces", fileSize));
  shape.vertices = nv;
  shape.faces = nf;
  const int perVertex = (fourD ? 4 : 3) + (normals ? 3 : 0) + (texture ? 2 : 0);
  for (long v = 0; v < nv; ++v) {
    int vertexLine = 0;
    for (int k = 0; k < perVertex; ++k) {
      tok = t.next();
      if (k == 0) vertexLine = t.line();
      if (!tok.empty() && t.line() != vertexLine)
        throw InputError(file, vertexLine,
                         "vertex " + std::to_string(v) + " has fewer than its " + std::to_string(perVertex) +
                             " coordinates on its line");
      double x = 0.0;
      if (tok.empty())
        throw InputError(
            file, t.line(),
            "cannot parse as OFF: the file ends in vertex " + std::to_string(v) + " of " + std::to_string(nv));
      if (!parseDouble(tok, x))
        throw InputError(file, t.line(), "vertex " + std::to_string(v) + ": '" + tok + "' is not a number");
      if (!std::isfinite(x))
        throw InputError(file, t.line(), "vertex " + std::to_string(v) + ": coordinate '" + tok + "' is not finite");
      if (!fitsFloat(x))
        throw InputError(file, t.line(),
                         "vertex " + std::to_string(v) + ": coordinate '" + tok + "' does not fit a float");
    }
    // Vertex colours (C) are 1 to 4 numbers up to the end of the line; the line structure is lost in
    // the token stream, so colour OFF files are left to OpenMesh after the counts check.
    if (colours) return shape;
    lineEndsHere("vertex " + std::to_string(v) + "'s coordinates");
  }
  for (long f = 0; f < nf; ++f) {
    tok = t.next();
    long n = 0;
    if (tok.empty())
      throw InputError(
          file, t.line(),
          "cannot parse as OFF: the file ends before face " + std::to_string(f) + " of " + std::to_string(nf));
    if (!parseLong(tok, n))
      throw InputError(file, t.line(), "face " + std::to_string(f) + ": size '" + tok + "' is not an integer");
    if (n < 3 || n > nv)
      throw InputError(file, t.line(),
                       "face " + std::to_string(f) + " has " + std::to_string(n) +
                           " vertices (needs 3 to the vertex count " + std::to_string(nv) + ")");
    const int line = t.line();
    for (long k = 0; k < n; ++k) {
      tok = t.next();
      long i = 0;
      if (t.line() != line || !parseLong(tok, i))
        throw InputError(
            file, line, "face " + std::to_string(f) + " lists fewer than its " + std::to_string(n) + " vertex indices");
      if (i < 0 || i >= nv)
        throw InputError(file, line,
                         "face " + std::to_string(f) + ": vertex index " + std::to_string(i) + " out of range (" +
                             std::to_string(nv) + " vertices)");
    }
    // The rest of the line is a face colour for OpenMesh: at most 4 components, each an integer 0-255 or a
    // fraction 0-1 (a negative value sends OpenMesh's ASCII reader into an endless loop that grows without
    // bound, and so does one past INT_MAX: fuzz findings).
    std::string rest;
    while (in.peek() != '\n' && in.peek() != EOF) rest.push_back(static_cast<char>(in.get()));
    std::istringstream colour(rest);
    int values = 0;
    for (std::string c; colour >> c; ++values) {
      double x = 0.0;
      long integer = 0;
      const bool component =
          parseDouble(c, x) && ((x >= 0.0 && x <= 1.0) || (parseLong(c, integer) && integer >= 0 && integer <= 255));
      if (!component || values == 4)
        throw InputError(file, line,
                         "face " + std::to_string(f) + ": '" + c +
                             "' after the vertex indices is no colour value (up to 4 components, each an integer "
                             "0-255 or a fraction 0-1)");
    }
  }
  return shape;
}

OffShape checkOffBinary(std::istream& raw, const std::string& file, std::uintmax_t fileSize) {
  std::string headerLine;
  std::getline(raw, headerLine);
  std::istringstream words(headerLine);
  std::string header, binary;
  words >> header >> binary;
  if (header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0 || binary != "BINARY")
    throw InputError(file, 1, "cannot parse as OFF: expected an `OFF BINARY` header line");
  const bool colours = header.find('C') != std::string::npos, normals = header.find('N') != std::string::npos;
  const bool texture = header.find("ST") != std::string::npos;
  if (header.find('n') != std::string::npos || header.find('4') != std::string::npos)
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
  const int perVertex = 3 + (normals ? 3 : 0) + (texture ? 2 : 0);
  const std::uintmax_t body = fileSize > at ? fileSize - at : 0;
  // Smallest binary vertex: its floats; smallest face: a size and three indices.
  if (static_cast<std::uintmax_t>(nv) > body / (4u * perVertex))
    throw InputError(file, 0, tooLarge(nv, "vertices", fileSize));
  if (static_cast<std::uintmax_t>(nf) > body / 16) throw InputError(file, 0, tooLarge(nf, "faces", fileSize));
  OffShape shape;
  shape.binary = true;
  shape.vertices = nv;
  shape.faces = nf;
  if (colours) return shape;
  for (long v = 0; v < nv; ++v)
    for (int k = 0; k < perVertex; ++k) {
      if (!std::isfinite(floatOf(word("in vertex", v, nv))))
        throw InputError(file, 0, "vertex " + std::to_string(v) + " has a value that is not finite");
    }
  for (long f = 0; f < nf; ++f) {
    const long n = readInt("before face", f, nf);
    if (n < 3 || n > nv)
      throw InputError(file, 0,
                       "face " + std::to_string(f) + " has " + std::to_string(n) +
                           " vertices (needs 3 to the vertex count " + std::to_string(nv) + ")");
    for (long k = 0; k < n; ++k) {
      const long i = readInt("in face", f, nf);
      if (i < 0 || i >= nv)
        throw InputError(file, 0,
                         "face " + std::to_string(f) + ": vertex index " + std::to_string(i) + " out of range (" +
                             std::to_string(nv) + " vertices)");
    }
  }
  return shape;
}

namespace {

// A PLY number type: its size in a binary file, integer or floating, signed or not.
struct PlyType {
  int bytes = 0;
  bool integer = true, isSigned = true;
};

struct PlyProperty {
  std::string name;
  PlyType type;  // the value, or a list's items
  bool list = false;
  PlyType countType;  // a list's length
  bool faceIndices = false;
};

struct PlyElement {
  std::string name;
  long count;
  int line;
  std::vector<PlyProperty> properties;
  long minBytes() const {  // smallest binary encoding of one item
    long b = 0;
    for (const PlyProperty& p : properties) b += p.list ? p.countType.bytes : p.type.bytes;
    return b;
  }
};

std::string typeName(const PlyType& t) {
  if (!t.integer) return t.bytes == 4 ? "float" : "double";
  static const char* kSigned[] = {"", "char", "short", "", "int"};
  static const char* kUnsigned[] = {"", "uchar", "ushort", "", "uint"};
  return t.isSigned ? kSigned[t.bytes] : kUnsigned[t.bytes];
}

// The smallest and largest value of an integer type.
std::pair<long, long> integerRange(const PlyType& t) {
  const int bits = 8 * t.bytes;
  if (t.isSigned) return {-(1L << (bits - 1)), (1L << (bits - 1)) - 1};
  return {0L, (1L << bits) - 1};
}

// "face 7: ..." for item 7 of element `face`.
std::string itemWhere(const PlyElement& e, long item) { return e.name + " " + std::to_string(item) + ": "; }

// The ASCII body: one item per line (blank lines skipped), each value a number of its type.
void checkPlyAsciiBody(std::istream& in, const std::string& file, int lineNo, const std::vector<PlyElement>& elements,
                       long vertices) {
  std::string line;
  for (const PlyElement& e : elements)
    for (long item = 0; item < e.count; ++item) {
      do {
        ++lineNo;
        if (!std::getline(in, line))
          throw InputError(file, lineNo,
                           "cannot parse as PLY: the file ends before " + e.name + " " + std::to_string(item) + " of " +
                               std::to_string(e.count));
        if (!line.empty() && line.back() == '\r') line.pop_back();
      } while (line.find_first_not_of(" \t") == std::string::npos);
      std::istringstream words(line);
      std::string tok;
      // The next value, of type `t`, named `what` in messages; integers come back in `integer`.
      auto value = [&](const PlyType& t, const std::string& what, long& integer) {
        if (!(words >> tok))
          throw InputError(file, lineNo, "cannot parse as PLY: " + itemWhere(e, item) + "the line ends before " + what);
        if (t.integer) {
          const auto [lo, hi] = integerRange(t);
          const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), integer);
          if (ec == std::errc::result_out_of_range && end == tok.data() + tok.size())
            integer = tok[0] == '-' ? std::numeric_limits<long>::min() : std::numeric_limits<long>::max();
          else if (ec != std::errc() || end != tok.data() + tok.size())
            throw InputError(file, lineNo,
                             "cannot parse as PLY: " + itemWhere(e, item) + "'" + tok + "' is not an integer (" + what +
                                 " is " + typeName(t) + ")");
          if (integer < lo || integer > hi)
            throw InputError(file, lineNo,
                             "cannot parse as PLY: " + itemWhere(e, item) + tok + " does not fit the " + typeName(t) +
                                 " of " + what);
        } else {
          double x = 0.0;
          if (!parseDouble(tok, x) || !std::isfinite(x))
            throw InputError(file, lineNo, itemWhere(e, item) + "not a finite number: '" + tok + "'");
          if (t.bytes == 4 && !fitsFloat(x))
            throw InputError(file, lineNo,
                             "cannot parse as PLY: " + itemWhere(e, item) + tok + " does not fit the float of " + what);
        }
      };
      long integer = 0;
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          value(p.type, p.name, integer);
          continue;
        }
        long n = 0;
        value(p.countType, "the length of " + p.name, n);
        if (p.faceIndices && n < 3)
          throw InputError(file, lineNo,
                           e.name + " " + std::to_string(item) + " has " + std::to_string(n) +
                               " vertices (a face needs at least 3)");
        for (long k = 0; k < n; ++k) {
          value(p.type, p.name, integer);
          if (p.faceIndices && (integer < 0 || integer >= vertices))
            throw InputError(file, lineNo,
                             itemWhere(e, item) + "vertex index " + std::to_string(integer) + " out of range (" +
                                 std::to_string(vertices) + " vertices)");
        }
      }
      if (words >> tok)
        throw InputError(
            file, lineNo,
            "cannot parse as PLY: " + itemWhere(e, item) + "'" + tok + "' after the values the header declares");
    }
}

// The binary body: every list inside the file, face indices in range.
void checkPlyBinaryBody(std::istream& in, const std::string& file, bool bigEndian,
                        const std::vector<PlyElement>& elements, long vertices) {
  unsigned char b[8];
  for (const PlyElement& e : elements) {
    const bool fixedSize =
        std::none_of(e.properties.begin(), e.properties.end(), [](const PlyProperty& p) { return p.list; });
    if (fixedSize) {  // nothing to check inside: skip it whole
      const std::streamsize bytes = static_cast<std::streamsize>(e.count) * e.minBytes();
      in.ignore(bytes);
      if (in.gcount() != bytes)
        throw InputError(file, 0,
                         "cannot parse as PLY: the binary file ends in " + e.name + " " +
                             std::to_string(e.minBytes() > 0 ? in.gcount() / e.minBytes() : 0) + " of " +
                             std::to_string(e.count));
      continue;
    }
    for (long item = 0; item < e.count; ++item) {
      auto read = [&](const PlyType& t) {
        if (!in.read(reinterpret_cast<char*>(b), t.bytes))
          throw InputError(file, 0,
                           "cannot parse as PLY: the binary file ends in " + e.name + " " + std::to_string(item) +
                               " of " + std::to_string(e.count));
        std::uint64_t u = 0;
        for (int k = 0; k < t.bytes; ++k) u |= std::uint64_t{b[bigEndian ? t.bytes - 1 - k : k]} << (8 * k);
        if (!t.integer) return 0L;
        if (t.isSigned && t.bytes < 8 && (u >> (8 * t.bytes - 1)))
          return static_cast<long>(u) - (1L << (8 * t.bytes));  // sign extension
        return static_cast<long>(u);
      };
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          read(p.type);
          continue;
        }
        const long n = read(p.countType);
        if (n < 0 || (p.faceIndices && n < 3))
          throw InputError(file, 0,
                           e.name + " " + std::to_string(item) + " has a list of " + std::to_string(n) + " " + p.name +
                               (p.faceIndices ? " (a face needs at least 3 vertices)" : ""));
        for (long k = 0; k < n; ++k) {
          const long index = read(p.type);
          if (p.faceIndices && (index < 0 || index >= vertices))
            throw InputError(file, 0,
                             itemWhere(e, item) + "vertex index " + std::to_string(index) + " out of range (" +
                                 std::to_string(vertices) + " vertices)");
        }
      }
    }
  }
}

}  // namespace

PlyShape checkPly(std::istream& in, const std::string& file, std::uintmax_t fileSize) {
  static const std::map<std::string, PlyType> kTypes = {
      {"char", {1, true, true}},    {"uchar", {1, true, false}},   {"int8", {1, true, true}},
      {"uint8", {1, true, false}},  {"short", {2, true, true}},    {"ushort", {2, true, false}},
      {"int16", {2, true, true}},   {"uint16", {2, true, false}},  {"int", {4, true, true}},
      {"uint", {4, true, false}},   {"int32", {4, true, true}},    {"uint32", {4, true, false}},
      {"float", {4, false, true}},  {"float32", {4, false, true}}, {"double", {8, false, true}},
      {"float64", {8, false, true}}};
  PlyShape shape;
  std::vector<PlyElement> elements;
  bool ascii = false, bigEndian = false, formatSeen = false;
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw InputError(file, 1, "cannot parse as PLY: the file does not start with 'ply'");
  auto type = [&](const std::string& name, int lineNo) {
    const auto it = kTypes.find(name);
    if (it == kTypes.end()) throw InputError(file, lineNo, "cannot parse as PLY: unknown property type '" + name + "'");
    return it->second;
  };
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // OpenMesh splits header lines where we would not (a stray carriage return starts a new line for it)
    // and then reads garbage counts: refuse control characters inside the header.
    if (std::any_of(line.begin(), line.end(), [](char c) { return static_cast<unsigned char>(c) < 32 && c != '\t'; }))
      throw InputError(file, lineNo, "cannot parse as PLY: control character in a header line");
    std::istringstream ss(line);
    std::string kw, extra;
    ss >> kw;
    if (kw == "end_header") {
      if (!formatSeen) throw InputError(file, lineNo, "cannot parse as PLY: no 'format' line in the header");
      std::uintmax_t need = 0;
      for (const PlyElement& e : elements) {
        // ASCII: each value takes at least 2 bytes ("0 "); binary: the fixed sizes.
        const std::uintmax_t each =
            static_cast<std::uintmax_t>(ascii ? 2 * static_cast<long>(e.properties.size()) : e.minBytes());
        if (each > 0 && static_cast<std::uintmax_t>(e.count) > fileSize / each)
          throw InputError(file, e.line,
                           "cannot parse as PLY: element '" + e.name + "' " + tooLarge(e.count, "items", fileSize));
        need += each * static_cast<std::uintmax_t>(e.count);
        if (need > fileSize)
          throw InputError(file, e.line,
                           "cannot parse as PLY: the elements declared up to '" + e.name +
                               "' need more than the file's " + std::to_string(fileSize) + " bytes");
      }
      const long vertices = std::max(shape.vertices, 0L);
      if (ascii)
        checkPlyAsciiBody(in, file, lineNo, elements, vertices);
      else
        checkPlyBinaryBody(in, file, bigEndian, elements, vertices);
      return shape;
    }
    if (kw == "format") {
      std::string kind, version, extra;
      ss >> kind >> version;
      if ((kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") || version != "1.0" ||
          (ss >> extra))
        throw InputError(file, lineNo,
                         "cannot parse as PLY: format line '" + line +
                             "' (expected ascii, binary_little_endian or binary_big_endian 1.0)");
      ascii = kind == "ascii";
      bigEndian = kind == "binary_big_endian";
      formatSeen = true;
    } else if (kw == "element") {
      PlyElement e{"", -1, lineNo, {}};
      std::string count;
      if (!(ss >> e.name >> count) || !parseLong(count, e.count) || e.count < 0 || (ss >> extra))
        throw InputError(file, lineNo,
                         "cannot parse as PLY: element line '" + line + "' (expected element NAME COUNT)");
      if (e.name == "vertex") shape.vertices = e.count;
      if (e.name == "face") shape.faces = e.count;
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) throw InputError(file, lineNo, "cannot parse as PLY: 'property' before any 'element'");
      PlyProperty p;
      std::string typeWord;
      ss >> typeWord;
      if (typeWord == "list") {
        std::string countType, itemType;
        if (!(ss >> countType >> itemType >> p.name) || (ss >> extra))
          throw InputError(file, lineNo,
                           "cannot parse as PLY: list property '" + line + "' (expected list COUNT ITEM NAME)");
        p.list = true;
        p.countType = type(countType, lineNo);
        p.type = type(itemType, lineNo);
        if (!p.countType.integer)
          throw InputError(
              file, lineNo,
              "cannot parse as PLY: list property '" + line + "' has a length that is not an integer type");
        p.faceIndices = elements.back().name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (p.faceIndices && !p.type.integer)
          throw InputError(file, lineNo, "cannot parse as PLY: face indices '" + line + "' are not an integer type");
        // OpenMesh 9 reads a face's index count only in these types (any other: it refuses the file).
        const bool readable =
            countType == "uchar" || countType == "uint8" || countType == "int" || (ascii && countType == "uint16");
        if (p.faceIndices && !readable)
          throw InputError(file, lineNo,
                           "cannot parse as PLY: face index count type '" + countType +
                               "' is not supported (use uchar, uint8 or int" + (ascii ? ", uint16" : "") + ")");
      } else {
        if (!(ss >> p.name) || (ss >> extra))
          throw InputError(file, lineNo,
                           "cannot parse as PLY: property line '" + line + "' (expected property TYPE NAME)");
        p.type = type(typeWord, lineNo);
      }
      elements.back().properties.push_back(p);
    } else if (kw != "comment" && kw != "obj_info" && !kw.empty()) {
      throw InputError(file, lineNo, "cannot parse as PLY: unknown header line '" + line + "'");
    }
  }
  throw InputError(file, 0, "cannot parse as PLY: header has no 'end_header'");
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

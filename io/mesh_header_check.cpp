#include "io/mesh_header_check.h"

#include "base/input_error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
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
    // The rest of the line is a face colour for OpenMesh: at most 4 numbers, none negative (a negative
    // value sends OpenMesh's ASCII reader into an endless loop that grows without bound: fuzz finding).
    std::string rest;
    while (in.peek() != '\n' && in.peek() != EOF) rest.push_back(static_cast<char>(in.get()));
    std::istringstream colour(rest);
    int values = 0;
    for (std::string c; colour >> c; ++values) {
      double x = 0.0;
      if (!parseDouble(c, x) || !(x >= 0.0) || values == 4)
        throw InputError(file, line,
                         "face " + std::to_string(f) + ": '" + c +
                             "' after the vertex indices is no colour value (up to 4 numbers, none negative)");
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
    return b[0] | (b[1] << 8) | (std::uint32_t{b[2]} << 16) | (std::uint32_t{b[3]} << 24);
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
      const std::uint32_t u = word("in vertex", v, nv);
      float x = 0.0f;
      std::memcpy(&x, &u, 4);
      if (!std::isfinite(x))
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

PlyShape checkPlyHeader(std::istream& in, const std::string& file, std::uintmax_t fileSize) {
  static const std::map<std::string, int> kTypeBytes = {{"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},
                                                        {"short", 2}, {"ushort", 2},  {"int16", 2},  {"uint16", 2},
                                                        {"int", 4},   {"uint", 4},    {"int32", 4},  {"uint32", 4},
                                                        {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  struct Element {
    std::string name;
    long count;
    long minBytes = 0;  // smallest encoding of one element
    long values = 0;    // values per element (a list counts its length value)
    int line;
  };
  PlyShape shape;
  std::vector<Element> elements;
  bool ascii = false, formatSeen = false;
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw InputError(file, 1, "cannot parse as PLY: the file does not start with 'ply'");
  auto typeBytes = [&](const std::string& type, int lineNo) {
    const auto it = kTypeBytes.find(type);
    if (it == kTypeBytes.end())
      throw InputError(file, lineNo, "cannot parse as PLY: unknown property type '" + type + "'");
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
      for (const Element& e : elements) {
        // ASCII: each value takes at least 2 bytes ("0 "); binary: the fixed sizes.
        const std::uintmax_t each = static_cast<std::uintmax_t>(ascii ? 2 * e.values : e.minBytes);
        if (each > 0 && static_cast<std::uintmax_t>(e.count) > fileSize / each)
          throw InputError(file, e.line,
                           "cannot parse as PLY: element '" + e.name + "' " + tooLarge(e.count, "items", fileSize));
        need += each * static_cast<std::uintmax_t>(e.count);
        if (need > fileSize)
          throw InputError(file, e.line,
                           "cannot parse as PLY: the elements declared up to '" + e.name +
                               "' need more than the file's " + std::to_string(fileSize) + " bytes");
      }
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
      formatSeen = true;
    } else if (kw == "element") {
      Element e{"", -1, 0, 0, lineNo};
      std::string count;
      if (!(ss >> e.name >> count) || !parseLong(count, e.count) || e.count < 0 || (ss >> extra))
        throw InputError(file, lineNo,
                         "cannot parse as PLY: element line '" + line + "' (expected element NAME COUNT)");
      if (e.name == "vertex") shape.vertices = e.count;
      if (e.name == "face") shape.faces = e.count;
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) throw InputError(file, lineNo, "cannot parse as PLY: 'property' before any 'element'");
      std::string type, countType, itemType, name;
      ss >> type;
      if (type == "list") {
        if (!(ss >> countType >> itemType >> name) || (ss >> extra))
          throw InputError(file, lineNo,
                           "cannot parse as PLY: list property '" + line + "' (expected list COUNT ITEM NAME)");
        elements.back().minBytes += typeBytes(countType, lineNo);
        elements.back().values += 1;
        typeBytes(itemType, lineNo);
      } else {
        if (!(ss >> name) || (ss >> extra))
          throw InputError(file, lineNo,
                           "cannot parse as PLY: property line '" + line + "' (expected property TYPE NAME)");
        elements.back().minBytes += typeBytes(type, lineNo);
        elements.back().values += 1;
      }
    } else if (kw != "comment" && kw != "obj_info" && !kw.empty()) {
      throw InputError(file, lineNo, "cannot parse as PLY: unknown header line '" + line + "'");
    }
  }
  throw InputError(file, 0, "cannot parse as PLY: header has no 'end_header'");
}

}  // namespace ab::mesh_check

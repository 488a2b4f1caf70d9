// PLY checks (header and body) of mesh_header_check.h.
#include "base/input_error.h"
#include "io/mesh_check_common.h"
#include "io/mesh_header_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ab::mesh_check {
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

// PLY lines may end in CR LF.
void stripCarriageReturn(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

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
        stripCarriageReturn(line);
      } while (line.find_first_not_of(" \t") == std::string::npos);
      std::istringstream words(line);
      std::string tok;
      // The next value, of type `t`, named `what` in messages; integers come back in `integer`.
      auto value = [&](const PlyType& t, const std::string& what, long& integer) {
        if (!(words >> tok))
          throw InputError(file, lineNo,
                           "cannot parse as PLY: " + itemWhere(e.name, item) + "the line ends before " + what);
        if (t.integer) {
          const auto [lo, hi] = integerRange(t);
          const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), integer);
          if (ec == std::errc::result_out_of_range && end == tok.data() + tok.size())
            integer = tok[0] == '-' ? std::numeric_limits<long>::min() : std::numeric_limits<long>::max();
          else if (ec != std::errc() || end != tok.data() + tok.size())
            throw InputError(file, lineNo,
                             "cannot parse as PLY: " + itemWhere(e.name, item) + "'" + tok + "' is not an integer (" +
                                 what + " is " + typeName(t) + ")");
          if (integer < lo || integer > hi)
            throw InputError(file, lineNo,
                             "cannot parse as PLY: " + itemWhere(e.name, item) + tok + " does not fit the " +
                                 typeName(t) + " of " + what);
        } else {
          double x = 0.0;
          if (!parseDouble(tok, x) || !std::isfinite(x))
            throw InputError(file, lineNo, itemWhere(e.name, item) + "not a finite number: '" + tok + "'");
          if (t.bytes == 4 && !fitsFloat(x))
            throw InputError(
                file, lineNo,
                "cannot parse as PLY: " + itemWhere(e.name, item) + tok + " does not fit the float of " + what);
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
          if (p.faceIndices) checkVertexIndex(file, lineNo, e.name, item, integer, vertices);
        }
      }
      if (words >> tok)
        throw InputError(
            file, lineNo,
            "cannot parse as PLY: " + itemWhere(e.name, item) + "'" + tok + "' after the values the header declares");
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
          if (p.faceIndices) checkVertexIndex(file, 0, e.name, item, index, vertices);
        }
      }
    }
  }
}

// The PLY number types by name, in both the old (char, uint) and the sized (int8, uint32) spellings.
PlyType plyType(const std::string& name, const std::string& file, int lineNo) {
  static const std::map<std::string, PlyType> kTypes = {
      {"char", {1, true, true}},    {"uchar", {1, true, false}},   {"int8", {1, true, true}},
      {"uint8", {1, true, false}},  {"short", {2, true, true}},    {"ushort", {2, true, false}},
      {"int16", {2, true, true}},   {"uint16", {2, true, false}},  {"int", {4, true, true}},
      {"uint", {4, true, false}},   {"int32", {4, true, true}},    {"uint32", {4, true, false}},
      {"float", {4, false, true}},  {"float32", {4, false, true}}, {"double", {8, false, true}},
      {"float64", {8, false, true}}};
  const auto it = kTypes.find(name);
  if (it == kTypes.end()) throw InputError(file, lineNo, "cannot parse as PLY: unknown property type '" + name + "'");
  return it->second;
}

// What a PLY header declares, read a line at a time after its `ply` line.
class PlyHeader {
 public:
  explicit PlyHeader(const std::string& file) : file_(file) {}

  // One header line, its carriage return stripped; true at `end_header`.
  bool read(const std::string& line, int lineNo) {
    // OpenMesh splits header lines where we would not (a stray carriage return starts a new line for it)
    // and then reads garbage counts: refuse control characters inside the header.
    if (std::any_of(line.begin(), line.end(), [](char c) { return static_cast<unsigned char>(c) < 32 && c != '\t'; }))
      throw InputError(file_, lineNo, "cannot parse as PLY: control character in a header line");
    std::istringstream ss(line);
    std::string kw;
    ss >> kw;
    if (kw == "end_header") {
      if (!formatSeen_) throw InputError(file_, lineNo, "cannot parse as PLY: no 'format' line in the header");
      return true;
    }
    if (kw == "format") {
      format(ss, line, lineNo);
    } else if (kw == "element") {
      element(ss, line, lineNo);
    } else if (kw == "property") {
      property(ss, line, lineNo);
    } else if (kw != "comment" && kw != "obj_info" && !kw.empty()) {
      throw InputError(file_, lineNo, "cannot parse as PLY: unknown header line '" + line + "'");
    }
    return false;
  }

  // The body after `end_header` (on line `lineNo`): first every element bounded by the file size.
  PlyShape checkBody(std::istream& in, int lineNo, std::uintmax_t fileSize) const {
    checkFitsFile(fileSize);
    PlyShape shape = shape_;
    for (const PlyElement& e : elements_)
      if (e.name == "vertex")
        shape.vertexProperties = static_cast<long>(e.properties.size());
      else if (e.name == "tristrips")
        shape.tristrips = true;
    const long vertices = std::max(shape_.vertices, 0L);
    if (ascii_)
      checkPlyAsciiBody(in, file_, lineNo, elements_, vertices);
    else
      checkPlyBinaryBody(in, file_, bigEndian_, elements_, vertices);
    return shape;
  }

 private:
  void format(std::istringstream& ss, const std::string& line, int lineNo) {
    std::string kind, version, extra;
    ss >> kind >> version;
    if ((kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") || version != "1.0" ||
        (ss >> extra))
      throw InputError(file_, lineNo,
                       "cannot parse as PLY: format line '" + line +
                           "' (expected ascii, binary_little_endian or binary_big_endian 1.0)");
    ascii_ = kind == "ascii";
    bigEndian_ = kind == "binary_big_endian";
    formatSeen_ = true;
  }

  void element(std::istringstream& ss, const std::string& line, int lineNo) {
    PlyElement e{"", -1, lineNo, {}};
    std::string count, extra;
    if (!(ss >> e.name >> count) || !parseLong(count, e.count) || e.count < 0 || (ss >> extra))
      throw InputError(file_, lineNo, "cannot parse as PLY: element line '" + line + "' (expected element NAME COUNT)");
    if (e.name == "vertex") shape_.vertices = e.count;
    if (e.name == "face") shape_.faces = e.count;
    elements_.push_back(e);
  }

  void property(std::istringstream& ss, const std::string& line, int lineNo) {
    if (elements_.empty()) throw InputError(file_, lineNo, "cannot parse as PLY: 'property' before any 'element'");
    std::string typeWord;
    ss >> typeWord;
    if (typeWord == "list") {
      elements_.back().properties.push_back(listProperty(ss, line, lineNo));
      return;
    }
    PlyProperty p;
    std::string extra;
    if (!(ss >> p.name) || (ss >> extra))
      throw InputError(file_, lineNo,
                       "cannot parse as PLY: property line '" + line + "' (expected property TYPE NAME)");
    p.type = plyType(typeWord, file_, lineNo);
    elements_.back().properties.push_back(p);
  }

  // `property list COUNT ITEM NAME` of the last element; face indices as OpenMesh can read them.
  PlyProperty listProperty(std::istringstream& ss, const std::string& line, int lineNo) const {
    PlyProperty p;
    std::string countType, itemType, extra;
    if (!(ss >> countType >> itemType >> p.name) || (ss >> extra))
      throw InputError(file_, lineNo,
                       "cannot parse as PLY: list property '" + line + "' (expected list COUNT ITEM NAME)");
    p.list = true;
    p.countType = plyType(countType, file_, lineNo);
    p.type = plyType(itemType, file_, lineNo);
    if (!p.countType.integer)
      throw InputError(file_, lineNo,
                       "cannot parse as PLY: list property '" + line + "' has a length that is not an integer type");
    p.faceIndices = elements_.back().name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
    if (p.faceIndices && !p.type.integer)
      throw InputError(file_, lineNo, "cannot parse as PLY: face indices '" + line + "' are not an integer type");
    // OpenMesh 9 reads a face's index count only in these types (any other: it refuses the file).
    const bool readable =
        countType == "uchar" || countType == "uint8" || countType == "int" || (ascii_ && countType == "uint16");
    if (p.faceIndices && !readable)
      throw InputError(file_, lineNo,
                       "cannot parse as PLY: face index count type '" + countType +
                           "' is not supported (use uchar, uint8 or int" + (ascii_ ? ", uint16" : "") + ")");
    return p;
  }

  // Every element's smallest encoding, and all of them together, inside the file.
  void checkFitsFile(std::uintmax_t fileSize) const {
    std::uintmax_t need = 0;
    for (const PlyElement& e : elements_) {
      // ASCII: each value takes at least 2 bytes ("0 "); binary: the fixed sizes.
      const std::uintmax_t each =
          static_cast<std::uintmax_t>(ascii_ ? 2 * static_cast<long>(e.properties.size()) : e.minBytes());
      if (each > 0 && static_cast<std::uintmax_t>(e.count) > fileSize / each)
        throw InputError(file_, e.line,
                         "cannot parse as PLY: element '" + e.name + "' " + tooLarge(e.count, "items", fileSize));
      need += each * static_cast<std::uintmax_t>(e.count);
      if (need > fileSize)
        throw InputError(file_, e.line,
                         "cannot parse as PLY: the elements declared up to '" + e.name +
                             "' need more than the file's " + std::to_string(fileSize) + " bytes");
    }
  }

  const std::string& file_;
  PlyShape shape_;
  std::vector<PlyElement> elements_;
  bool ascii_ = false, bigEndian_ = false, formatSeen_ = false;
};

}  // namespace

PlyShape checkPly(std::istream& in, const std::string& file, std::uintmax_t fileSize) {
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw InputError(file, 1, "cannot parse as PLY: the file does not start with 'ply'");
  PlyHeader header(file);
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    stripCarriageReturn(line);
    if (header.read(line, lineNo)) return header.checkBody(in, lineNo, fileSize);
  }
  throw InputError(file, 0, "cannot parse as PLY: header has no 'end_header'");
}

}  // namespace ab::mesh_check

#include "io/obj_subdiv_tags.h"

#include "base/input_error.h"
#include "geometry/subdiv/control_mesh_edges.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <utility>

namespace ab {
namespace {

struct Tag {
  std::string name;
  std::vector<long> ints;
  std::vector<float> floats;
  std::vector<std::string> strings;
};

template <typename T>
bool parseNumber(const std::string& token, T& out) {
  const char* begin = token.data() + (!token.empty() && token[0] == '+');
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return !token.empty() && ec == std::errc() && ptr == end;
}

Tag parseTag(const ObjTagLine& line, const std::string& file) {
  std::istringstream ss(line.text);
  std::string kw, counts;
  Tag tag;
  ss >> kw >> tag.name;
  if (tag.name.empty()) throw InputError(file, line.line, "'t' needs a tag name");
  auto fail = [&](const std::string& what) { throw InputError(file, line.line, "tag '" + tag.name + "': " + what); };
  if (!(ss >> counts)) fail("missing the argument counts NI/NF[/NS]");
  long n[3] = {0, 0, 0};
  std::istringstream cs(counts);
  int parts = 0;
  for (std::string part; std::getline(cs, part, '/') && parts < 4; ++parts)
    if (parts > 2 || !parseNumber(part, n[parts]) || n[parts] < 0 || n[parts] > 100000000)
      fail("'" + counts + "' is not NI/NF or NI/NF/NS (counts of integer, float and string arguments)");
  if (parts < 2) fail("'" + counts + "' is not NI/NF or NI/NF/NS (counts of integer, float and string arguments)");
  std::vector<std::string> args;
  for (std::string a; ss >> a;) args.push_back(a);
  if (static_cast<long>(args.size()) != n[0] + n[1] + n[2])
    fail("'" + counts + "' announces " + std::to_string(n[0] + n[1] + n[2]) + " arguments, the line has " +
         std::to_string(args.size()));
  size_t k = 0;
  for (long i = 0; i < n[0]; ++i, ++k) {
    long v = 0;
    if (!parseNumber(args[k], v)) fail("integer argument '" + args[k] + "' is not an integer");
    tag.ints.push_back(v);
  }
  for (long i = 0; i < n[1]; ++i, ++k) {
    float v = 0;
    if (!parseNumber(args[k], v) || !std::isfinite(v)) {
      double wide = 0.0;  // a number, but not a float (1e308): say so
      if (parseNumber(args[k], wide) && std::isfinite(wide))
        fail("float argument '" + args[k] + "' is beyond the float range (3.4e38)");
      fail("float argument '" + args[k] + "' is not a number");
    }
    tag.floats.push_back(v);
  }
  for (long i = 0; i < n[2]; ++i, ++k) tag.strings.push_back(args[k]);
  return tag;
}

// One sharpness for all items or one each; sharpness below 0 is refused (OpenSubdiv would clamp it).
std::vector<float> sharpnessPerItem(const Tag& tag, size_t items, const std::function<void(const std::string&)>& fail) {
  if (tag.floats.size() != 1 && tag.floats.size() != items)
    fail("expected 1 sharpness or " + std::to_string(items) + " (one each), found " +
         std::to_string(tag.floats.size()));
  std::vector<float> out(items, tag.floats.empty() ? 0.0f : tag.floats[0]);
  if (tag.floats.size() == items) out = tag.floats;
  for (float s : out)
    if (s < 0) fail("negative sharpness " + std::to_string(s));
  return out;
}

}  // namespace

const char* boundaryInterpolationName(BoundaryInterpolation b) {
  switch (b) {
    case BoundaryInterpolation::None:
      return "none";
    case BoundaryInterpolation::EdgeOnly:
      return "edges only";
    case BoundaryInterpolation::EdgeAndCorner:
      break;
  }
  return "edges and corners";
}

ObjTagReport applyObjSubdivTags(const std::vector<ObjTagLine>& tags, const std::string& file, ControlMesh& mesh) {
  ObjTagReport report;
  const long nv = static_cast<long>(mesh.points.size()), nf = static_cast<long>(mesh.faceSizes.size());
  std::set<std::string> warned;
  std::set<std::pair<int, int>> edges;  // of the mesh, filled at the first crease
  auto isEdge = [&](int a, int b) {
    if (edges.empty()) edges = controlMeshEdges(mesh);
    return edges.count({std::min(a, b), std::max(a, b)}) > 0;
  };
  for (const ObjTagLine& line : tags) {
    const Tag tag = parseTag(line, file);
    const std::function<void(const std::string&)> fail = [&](const std::string& what) {
      throw InputError(file, line.line, "tag '" + tag.name + "': " + what);
    };
    auto checkIndex = [&](long i, long count, const char* what) {
      if (i < 0 || i >= count)
        fail(std::string(what) + " index " + std::to_string(i) + " out of range 0.." + std::to_string(count - 1) +
             " (tag indices start at 0)");
      return static_cast<int>(i);
    };
    auto oneString = [&](std::initializer_list<const char*> allowed) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : " or ") + std::string(a);
      if (tag.strings.size() != 1 || !tag.ints.empty() || !tag.floats.empty())
        fail("expected 0/0/1 and one of " + list);
      for (const char* a : allowed)
        if (tag.strings[0] == a) return tag.strings[0];
      fail("'" + tag.strings[0] + "' is not " + list);
      return std::string();
    };
    if (tag.name == "crease") {
      if (tag.ints.empty() || tag.ints.size() % 2 != 0) fail("expected pairs of vertex indices (one pair per edge)");
      const std::vector<float> s = sharpnessPerItem(tag, tag.ints.size() / 2, fail);
      for (size_t e = 0; e < s.size(); ++e) {
        const int a = checkIndex(tag.ints[2 * e], nv, "vertex"), b = checkIndex(tag.ints[2 * e + 1], nv, "vertex");
        if (!isEdge(a, b)) fail("(" + std::to_string(a) + ", " + std::to_string(b) + ") is not an edge of the mesh");
        mesh.creaseEdges.push_back(a);
        mesh.creaseEdges.push_back(b);
        mesh.creaseSharpness.push_back(s[e]);
        ++report.creases;
      }
    } else if (tag.name == "corner") {
      if (tag.ints.empty()) fail("expected vertex indices");
      const std::vector<float> s = sharpnessPerItem(tag, tag.ints.size(), fail);
      for (size_t c = 0; c < s.size(); ++c) {
        mesh.cornerVertices.push_back(checkIndex(tag.ints[c], nv, "vertex"));
        mesh.cornerSharpness.push_back(s[c]);
        ++report.corners;
      }
    } else if (tag.name == "hole") {
      if (tag.ints.empty()) fail("expected face indices");
      for (long f : tag.ints) mesh.holeFaces.push_back(checkIndex(f, nf, "face"));
      report.holes += static_cast<int>(tag.ints.size());
    } else if (tag.name == "interpolateboundary") {
      if (tag.ints.size() != 1 || tag.ints[0] < 0 || tag.ints[0] > 2)
        fail("expected 1/0 and one of 0 (none), 1 (edges and corners), 2 (edges only)");
      mesh.boundary = tag.ints[0] == 0   ? BoundaryInterpolation::None
                      : tag.ints[0] == 1 ? BoundaryInterpolation::EdgeAndCorner
                                         : BoundaryInterpolation::EdgeOnly;
      report.boundaryGiven = true;
    } else if (tag.name == "creasemethod" || tag.name == "smoothtriangles") {
      // The defaults (normal, catmark) are what we evaluate. The alternatives are not taken: OpenSubdiv's limit
      // evaluation (Bfr, and Far's patch tables) does not reproduce Chaikin's rule (at a vertex joining
      // creases of sharpness 2.3 and 0.7 its limit is off by 3% of the crease's height from the uniformly
      // refined limit), and smooth triangles are not checked against a reference here.
      const bool creasing = tag.name == "creasemethod";
      const std::string value = creasing ? oneString({"normal", "chaikin"}) : oneString({"catmark", "smooth"});
      if (value != (creasing ? "normal" : "catmark") && warned.insert(tag.name + " " + value).second)
        report.warnings.push_back(file + ":" + std::to_string(line.line) + ": tag '" + tag.name + " " + value +
                                  "' ignored (not supported by the limit evaluation; " +
                                  (creasing ? "uniform creasing" : "Catmark triangles") + " used)");
    } else if (warned.insert(tag.name).second) {
      const bool faceVarying = tag.name.rfind("facevarying", 0) == 0;
      report.warnings.push_back(file + ":" + std::to_string(line.line) + ": tag '" + tag.name + "' ignored (" +
                                (faceVarying ? "face-varying data is not read" : "not supported") + ")");
    }
  }
  return report;
}

}  // namespace ab

#include "io/obj_freeform.h"

#include "base/format.h"
#include "base/input_error.h"
#include "geometry/nurbs/nurbs_edit.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ab {
namespace {

struct Statement {
  int line = 0;  // line of the statement's first physical line
  std::vector<std::string> tokens;
};

// Reads one logical statement: joins `\`-continued lines, strips # comments, splits on whitespace.
bool nextStatement(std::istream& in, int& lineNo, Statement& st) {
  std::string physical, logical;
  st.tokens.clear();
  while (std::getline(in, physical)) {
    ++lineNo;
    if (logical.empty()) st.line = lineNo;
    if (!physical.empty() && physical.back() == '\r') physical.pop_back();
    if (auto hash = physical.find('#'); hash != std::string::npos) physical.resize(hash);
    bool continued = !physical.empty() && physical.back() == '\\';
    if (continued) physical.pop_back();
    logical += physical;
    logical += ' ';
    if (continued) continue;
    std::istringstream ss(logical);
    for (std::string t; ss >> t;) st.tokens.push_back(t);
    if (!st.tokens.empty()) return true;
    logical.clear();
  }
  if (!logical.empty()) {
    std::istringstream ss(logical);
    for (std::string t; ss >> t;) st.tokens.push_back(t);
  }
  return !st.tokens.empty();
}

struct Vertex {
  glm::dvec3 p;
  double w;
  int line;
};

// The state of one `surf` ... `end` block.
struct PendingSurface {
  int line = 0;
  double s0 = 0, s1 = 0, t0 = 0, t1 = 0;
  std::vector<int> indices;  // 0-based vertex indices
  std::optional<std::vector<double>> knotsU, knotsV;
  int degU = 0, degV = 0;
  bool rational = false;
};

class Parser {
 public:
  Parser(std::istream& in, const std::string& file) : in_(in), file_(file) {}

  SurfaceModel run() {
    Statement st;
    bool any = false;
    while (nextStatement(in_, lineNo_, st)) {
      any = true;
      statement(st);
    }
    if (!any) throw InputError(file_, 0, "empty file (no statements)");
    if (pending_) throw InputError(file_, pending_->line, "surf block is not closed by 'end'");
    if (model_.faces.empty()) throw InputError(file_, 0, "no free-form surface ('surf' ... 'end') found");
    model_.properties.emplace_back("format", "Wavefront OBJ free-form (B-spline)");
    return std::move(model_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const { throw InputError(file_, line, what); }

  double number(const Statement& st, size_t i) const {
    const std::string& t = st.tokens[i];
    double x = 0;
    const char* b = t.data();
    if (*b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, t.data() + t.size(), x);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(x))
      fail(st.line, "'" + t + "' is not a number (in '" + st.tokens[0] + "' statement)");
    return x;
  }

  int integer(const Statement& st, size_t i) const {
    double x = number(st, i);
    if (x != std::floor(x) || std::abs(x) > 1e9) fail(st.line, "'" + st.tokens[i] + "' is not an integer");
    return static_cast<int>(x);
  }

  void statement(const Statement& st) {
    const std::string& kw = st.tokens[0];
    const size_t n = st.tokens.size();
    if (kw == "v") {
      if (n != 4 && n != 5) fail(st.line, "'v' needs x y z [w], found " + std::to_string(n - 1) + " values");
      vertices_.push_back({{number(st, 1), number(st, 2), number(st, 3)}, n == 5 ? number(st, 4) : 1.0, st.line});
    } else if (kw == "cstype") {
      // Curves (curv, curv2 for trimming) may use other types; only a surf needs bspline, so the check
      // waits for the surf, and names this line.
      bool rat = n >= 2 && st.tokens[1] == "rat";
      size_t typeIndex = rat ? 2 : 1;
      if (n != typeIndex + 1) fail(st.line, "'cstype' needs [rat] TYPE");
      const std::string& type = st.tokens[typeIndex];
      if (type != "bspline" && type != "bezier" && type != "bmatrix" && type != "cardinal" && type != "taylor")
        fail(st.line, "unknown cstype '" + type + "' (OBJ knows bmatrix, bezier, bspline, cardinal, taylor)");
      cstype_ = type;
      cstypeLine_ = st.line;
      rational_ = rat;
    } else if (kw == "deg") {
      // One degree for curves, two for surfaces.
      if (n != 2 && n != 3) fail(st.line, "'deg' needs du (curves) or du dv (surfaces)");
      degU_ = integer(st, 1);
      degV_ = n == 3 ? integer(st, 2) : 0;
      if (degU_ < 1 || degU_ > kMaxNurbsDegree || (n == 3 && (degV_ < 1 || degV_ > kMaxNurbsDegree)))
        fail(st.line, "degree " + std::to_string(degU_) + (n == 3 ? " x " + std::to_string(degV_) : "") +
                          " out of range 1.." + std::to_string(kMaxNurbsDegree));
    } else if (kw == "surf") {
      beginSurface(st);
    } else if (kw == "curv" || kw == "curv2") {
      // Space and trimming curves do not change the surfaces: skip the block up to its 'end'.
      if (pending_)
        fail(st.line,
             "'" + kw + "' inside a surf block (missing 'end' for line " + std::to_string(pending_->line) + ")");
      curveBlock_ = true;
    } else if (kw == "parm") {
      if (curveBlock_) return;
      if (!pending_) fail(st.line, "'parm' outside a surf ... end block");
      if (n < 3 || (st.tokens[1] != "u" && st.tokens[1] != "v")) fail(st.line, "'parm' needs u|v and knot values");
      std::vector<double> knots;
      for (size_t i = 2; i < n; ++i) {
        if (st.tokens[i] == "closed") continue;  // a hint of some writers; the knots say it all
        knots.push_back(number(st, i));
        // Knots of 1e308 overflow every span computation (all values NaN); models stay within 1e30.
        if (std::abs(knots.back()) > 1e30) fail(st.line, "knot " + st.tokens[i] + " is beyond 1e30");
      }
      (st.tokens[1] == "u" ? pending_->knotsU : pending_->knotsV) = std::move(knots);
    } else if (kw == "end") {
      if (curveBlock_) {
        curveBlock_ = false;
        return;
      }
      if (!pending_) fail(st.line, "'end' without a surf block");
      endSurface(st.line);
    } else if (kw == "sp" && curveBlock_) {
      // Special points of a curve (the specification's Example 9): read past, like the curve itself.
    } else if (kw == "trim" || kw == "hole" || kw == "scrv" || kw == "sp") {
      if (!pending_) fail(st.line, "'" + kw + "' outside a surf, curv or curv2 ... end block");
      if (!warnedTrim_) model_.properties.emplace_back("note", "OBJ trimming curves are ignored");
      warnedTrim_ = true;
    } else if (kw == "step" || kw == "bmat") {
      fail(st.line, "'" + kw + "' is only used by unsupported cstypes");
    }
    // Everything else (vt, vn, vp, g, o, s, mtllib, usemtl, curv, curv2, ...) does not affect surfaces.
  }

  void beginSurface(const Statement& st) {
    if (pending_)
      fail(st.line, "'surf' inside another surf block (missing 'end' for line " + std::to_string(pending_->line) + ")");
    if (curveBlock_) fail(st.line, "'surf' inside a curve block (missing 'end')");
    if (cstype_.empty()) fail(st.line, "'surf' before any 'cstype' statement");
    if (cstype_ != "bspline")
      fail(cstypeLine_, "unsupported cstype '" + cstype_ + "' for the surf at line " + std::to_string(st.line) +
                            " (only bspline and rat bspline surfaces are supported)");
    if (degU_ == 0) fail(st.line, "'surf' before any 'deg' statement");
    if (degV_ == 0) fail(st.line, "'surf' needs a surface degree 'deg du dv' (the last 'deg' had one value)");
    if (st.tokens.size() < 6) fail(st.line, "'surf' needs s0 s1 t0 t1 and control point indices");
    PendingSurface s;
    s.line = st.line;
    s.s0 = number(st, 1);
    s.s1 = number(st, 2);
    s.t0 = number(st, 3);
    s.t1 = number(st, 4);
    s.degU = degU_;
    s.degV = degV_;
    s.rational = rational_;
    const int count = static_cast<int>(vertices_.size());
    for (size_t i = 5; i < st.tokens.size(); ++i) {
      std::string t = st.tokens[i].substr(0, st.tokens[i].find('/'));
      Statement one{st.line, {st.tokens[0], t}};
      int idx = integer(one, 1);
      int resolved = idx > 0 ? idx - 1 : count + idx;
      if (idx == 0 || resolved < 0 || resolved >= count)
        fail(st.line, "control point index " + std::to_string(idx) + " out of range (" + std::to_string(count) +
                          " vertices defined so far)");
      s.indices.push_back(resolved);
    }
    pending_ = std::move(s);
  }

  void endSurface(int endLine) {
    PendingSurface s = std::move(*pending_);
    pending_.reset();
    if (!s.knotsU) fail(endLine, "surf block of line " + std::to_string(s.line) + " has no 'parm u' knots");
    if (!s.knotsV) fail(endLine, "surf block of line " + std::to_string(s.line) + " has no 'parm v' knots");
    const int nu = static_cast<int>(s.knotsU->size()) - s.degU - 1;
    const int nv = static_cast<int>(s.knotsV->size()) - s.degV - 1;
    const long long expected = static_cast<long long>(nu) * nv;
    if (nu < s.degU + 1 || nv < s.degV + 1 || expected != static_cast<long long>(s.indices.size()))
      fail(s.line, "surf has " + std::to_string(s.indices.size()) + " control points but parm u (" +
                       std::to_string(s.knotsU->size()) + " knots, degree " + std::to_string(s.degU) +
                       ") and parm v (" + std::to_string(s.knotsV->size()) + " knots, degree " +
                       std::to_string(s.degV) + ") need " + std::to_string(std::max(nu, 0)) + " x " +
                       std::to_string(std::max(nv, 0)) + (nu > 0 && nv > 0 ? " = " + std::to_string(expected) : ""));
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    for (int idx : s.indices) {
      const Vertex& vx = vertices_[static_cast<size_t>(idx)];
      if (s.rational && !(vx.w > 0.0))
        fail(vx.line, "weight " + formatNumber(vx.w) + " of vertex " + std::to_string(idx + 1) +
                          " is not positive (used by the rational surf at line " + std::to_string(s.line) + ")");
      points.push_back(vx.p);
      weights.push_back(s.rational ? vx.w : 1.0);
    }
    std::shared_ptr<NurbsSurface> surface;
    try {
      surface = std::make_shared<NurbsSurface>(s.degU, s.degV, *s.knotsU, *s.knotsV, nu, nv, points, weights);
    } catch (const GeometryError& e) {
      fail(s.line, e.what());
    }
    ModelFace face;
    face.domain = surface->domain();
    const ParamDomain& full = face.domain;
    auto inside = [](double a, double lo, double hi) {
      double tol = 1e-12 * std::max(1.0, std::abs(hi - lo));
      return a >= lo - tol && a <= hi + tol;
    };
    if (!(s.s0 < s.s1) || !(s.t0 < s.t1))
      fail(s.line, "surf parameter range s0 s1 t0 t1 must have s0 < s1 and t0 < t1");
    if (!inside(s.s0, full.u0, full.u1) || !inside(s.s1, full.u0, full.u1) || !inside(s.t0, full.v0, full.v1) ||
        !inside(s.t1, full.v0, full.v1))
      fail(s.line, "surf range [" + formatNumber(s.s0) + ", " + formatNumber(s.s1) + "] x [" + formatNumber(s.t0) +
                       ", " + formatNumber(s.t1) + "] lies outside the knot domain [" + formatNumber(full.u0) + ", " +
                       formatNumber(full.u1) + "] x [" + formatNumber(full.v0) + ", " + formatNumber(full.v1) + "]");
    face.domain = {std::max(s.s0, full.u0), std::min(s.s1, full.u1), std::max(s.t0, full.v0), std::min(s.t1, full.v1)};
    face.surface = std::move(surface);
    face.name = "surf@" + std::to_string(s.line);
    model_.faces.push_back(std::move(face));
  }

  std::istream& in_;
  const std::string& file_;
  int lineNo_ = 0;
  std::vector<Vertex> vertices_;
  std::string cstype_;  // of the last cstype statement; empty before the first
  int cstypeLine_ = 0;
  bool rational_ = false, warnedTrim_ = false, curveBlock_ = false;
  int degU_ = 0, degV_ = 0;
  std::optional<PendingSurface> pending_;
  SurfaceModel model_;
};

}  // namespace

bool objHasFreeformSurfaces(std::istream& in) {
  std::string line;
  while (std::getline(in, line)) {
    size_t i = line.find_first_not_of(" \t");
    if (i != std::string::npos && line.compare(i, 4, "surf") == 0 &&
        (line.size() == i + 4 || line[i + 4] == ' ' || line[i + 4] == '\t'))
      return true;
  }
  return false;
}

SurfaceModel readObjFreeform(std::istream& in, const std::string& fileName) { return Parser(in, fileName).run(); }

namespace {

// %.17g: every double round-trips through strtod / from_chars.
std::string exact(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

void writeObjSurfaceBlock(std::ostream& out, const NurbsSurface& s, const ParamDomain& domain, long firstIndex) {
  const bool rat = s.isRational();
  for (int j = 0; j < s.countV(); ++j)
    for (int i = 0; i < s.countU(); ++i) {
      const glm::dvec3& p = s.point(i, j);
      out << "v " << exact(p.x) << ' ' << exact(p.y) << ' ' << exact(p.z);
      if (rat) out << ' ' << exact(s.weight(i, j));
      out << '\n';
    }
  out << "cstype " << (rat ? "rat " : "") << "bspline\n";
  out << "deg " << s.degreeU() << ' ' << s.degreeV() << '\n';
  out << "surf " << exact(domain.u0) << ' ' << exact(domain.u1) << ' ' << exact(domain.v0) << ' ' << exact(domain.v1);
  const long count = static_cast<long>(s.countU()) * s.countV();
  for (long k = 0; k < count; ++k) out << ' ' << (firstIndex > 0 ? firstIndex + k : k - count);
  out << '\n';
  for (const auto& [name, knots] : {std::pair{"u", &s.knotsU()}, {"v", &s.knotsV()}}) {
    out << "parm " << name;
    for (double k : *knots) out << ' ' << exact(k);
    out << '\n';
  }
}

void writeObjFreeform(std::ostream& out, const SurfaceModel& model, const std::string& header) {
  if (!header.empty()) {
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  long written = 0;  // vertices so far: surf indices are absolute, 1-based
  for (size_t f = 0; f < model.faces.size(); ++f) {
    const ModelFace& face = model.faces[f];
    const NurbsSurface* s = plainNurbs(*face.surface);
    if (!s)
      throw std::invalid_argument("face " + std::to_string(f) + " (" + face.surface->kind() +
                                  ") is not a plain NURBS surface and cannot be written as OBJ free-form");
    writeObjSurfaceBlock(out, *s, face.domain, written + 1);
    written += static_cast<long>(s->countU()) * s->countV();
    out << "end\n";
  }
}

}  // namespace ab

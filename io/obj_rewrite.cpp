// rewriteObjFace (io/obj_freeform.h): `edit` and the viewer's save-OBJ change one surface of a file that may
// hold much else (vp, curv, curv2, trims, polygon faces, groups); everything they do not change is copied.
#include "io/obj_freeform.h"

#include "base/input_error.h"

#include <sstream>
#include <string>
#include <vector>

namespace ab {
namespace {

// One logical statement as written (its physical lines, `\` continuations included) and its tokens
// (comments stripped).
struct RawStatement {
  std::string text;
  std::vector<std::string> tokens;
};

bool nextRawStatement(std::istream& in, RawStatement& st) {
  st.text.clear();
  st.tokens.clear();
  std::string physical, logical;
  while (std::getline(in, physical)) {
    st.text += physical;
    st.text += '\n';
    std::string code = physical;
    if (!code.empty() && code.back() == '\r') code.pop_back();
    if (auto hash = code.find('#'); hash != std::string::npos) code.resize(hash);
    const bool continued = !code.empty() && code.back() == '\\';
    if (continued) code.pop_back();
    logical += code + ' ';
    if (continued) continue;
    std::istringstream ss(logical);
    for (std::string t; ss >> t;) st.tokens.push_back(t);
    return true;
  }
  if (!st.text.empty()) {
    std::istringstream ss(logical);
    for (std::string t; ss >> t;) st.tokens.push_back(t);
  }
  return !st.text.empty();
}

// The first token of a statement's vertex references: f, l, p, fo list them all; surf after s0 s1 t0 t1;
// curv after u0 u1. 0 for statements without vertex references.
std::size_t firstVertexReference(const std::vector<std::string>& tokens) {
  if (tokens.empty()) return 0;
  const std::string& kw = tokens[0];
  if (kw == "f" || kw == "l" || kw == "p" || kw == "fo") return 1;
  if (kw == "surf") return 5;
  if (kw == "curv") return 3;
  return 0;
}

// Renumbers the vertex references of a statement after `inserted` vertices were put in after the first
// `before` of the original file; `seen` counts the original file's vertices before the statement. Returns
// false when nothing changed (the statement is then copied as written).
bool renumber(std::vector<std::string>& tokens, long before, long inserted, long seen) {
  bool changed = false;
  for (std::size_t i = firstVertexReference(tokens); i > 0 && i < tokens.size(); ++i) {
    std::string& t = tokens[i];
    const std::size_t slash = t.find('/');
    long index = 0;
    try {
      index = std::stol(t.substr(0, slash));
    } catch (const std::exception&) {
      continue;  // the reader refused or ignored it already
    }
    const long absolute = index > 0 ? index : seen + 1 + index;
    if (absolute <= before) {
      if (index < 0) index -= inserted, changed = true;
    } else if (index > 0) {
      index += inserted, changed = true;
    }
    t = std::to_string(index) + (slash == std::string::npos ? std::string() : t.substr(slash));
  }
  return changed;
}

std::string joined(const std::vector<std::string>& tokens) {
  std::string out;
  for (const std::string& t : tokens) out += (out.empty() ? "" : " ") + t;
  return out + "\n";
}

}  // namespace

void rewriteObjFace(std::istream& original, std::ostream& out, int face, const NurbsSurface& surface,
                    const ParamDomain& domain, const std::string& header) {
  if (!header.empty()) {
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  const long inserted = static_cast<long>(surface.countU()) * surface.countV();
  long seen = 0, before = -1;  // original vertices so far; before: those ahead of the new ones (-1: not yet)
  int surfaces = 0;
  bool inBlock = false;     // inside the replaced face's surf ... end
  std::string cstype, deg;  // the statements in effect in the original, as written
  RawStatement st;
  while (nextRawStatement(original, st)) {
    const std::string kw = st.tokens.empty() ? std::string() : st.tokens[0];
    if (inBlock) {
      if (kw == "parm") continue;  // written with the new surf
      out << st.text;
      if (kw == "end") {
        inBlock = false;
        const bool rational = surface.isRational();
        if (cstype != (rational ? "cstype rat bspline\n" : "cstype bspline\n") && !cstype.empty()) out << cstype;
        if (!deg.empty()) out << deg;  // restates the original's degree for what follows
      }
      continue;
    }
    if (kw == "cstype") cstype = joined(st.tokens);
    if (kw == "deg") deg = joined(st.tokens);
    if (kw == "surf" && surfaces++ == face) {
      before = seen;
      writeObjSurfaceBlock(out, surface, domain, 0);
      inBlock = true;
      continue;
    }
    if (before >= 0 && renumber(st.tokens, before, inserted, seen))
      out << joined(st.tokens);
    else
      out << st.text;
    if (kw == "v") ++seen;
  }
  if (before < 0) throw InputError("", 0, "the file has no free-form surface " + std::to_string(face));
}

}  // namespace ab

// The precision plan of docs/gpu-precision.md, measured: exact per-pixel evaluation through the shared
// header compiled as GLSL in float (AB_EXACT_FLOAT 1, what "precision": "float" renders with) and in
// double, read back from a compute shader, against geometry's double evaluation (NurbsSurface +
// computeAttributes, what probe prints) for every attribute. Sets: the NURBS examples and the fitted
// Catmull-Clark patches of quad_mesh.obj, seeded random rational surfaces of degrees 1-6, and the CAD
// faces of tests/data (plus the STEP files of $AB_PRECISION_EXTRA_DIR when set, for the doc's table).
// Prints the table (also written to BUILD/gpu-precision-table.md) and holds the "auto" rule to it.
#include "render_fixtures.h"

#include "render/prepared_scene.h"

#include "geometry/model/attributes.h"
#include "io/model_loader.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace ab {
namespace {

// Per attribute: relative errors where the reference is above the noise floor (1e-3 of the largest
// |value| of the face), and the largest error over the face's largest |value| (what a ramp over the
// face's range shows).
struct AttributeErrors {
  std::vector<double> relative;
  double rangeMax = 0.0;
  std::size_t points = 0, belowFloor = 0;
};

struct SetErrors {
  std::string name;
  int maxDegree = 0;
  std::size_t faces = 0;
  double knotRatio = 0.0;  // floatKnotRatio of the set's exact faces
  AttributeErrors floatPath[kAttributeCount], doublePath[kAttributeCount];
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// Degree of a patch-table face: bicubic (Catmull-Clark) or quartic (Loop box splines, Gregory triangles).
int patchDegree(const PreparedScene& p, std::size_t f) {
  const int type = p.subPatches[static_cast<std::size_t>(p.patchFaces[f].firstPatch)].type;
  return type == 5 || type == 10 ? 4 : 3;  // Far::PatchDescriptor LOOP, GREGORY_TRIANGLE
}

// Evaluates `perFace` random points on every exact face of `model` in both GLSL precisions.
SetErrors measure(const std::string& name, const SurfaceModel& model, int perFace, std::uint64_t seed) {
  SetErrors out;
  out.name = name;
  const PreparedScene p = test::prepareFaceData(model, name);
  const shared::UniformBlock block = makeUniformBlock(p, 64, 64, 0.0);
  out.knotRatio = floatKnotRatio(p.faces, p.knots);
  std::vector<test::SharedCase> cases;
  std::vector<double> want;
  std::vector<int> faceOf;
  for (std::size_t f = 0; f < model.faces.size(); ++f) {
    const bool patchFace = p.faces[f].kind == shared::kFacePatches;  // OpenSubdiv patch table (bicubic / quartic)
    if (p.faces[f].kind == shared::kFaceInterpolated) continue;
    out.faces += 1;
    out.maxDegree =
        std::max({out.maxDegree, p.faces[f].degreeU, p.faces[f].degreeV, patchFace ? patchDegree(p, f) : 0});
    for (const auto& [u0, v0] : test::randomParameters(model.faces[f].domain, perFace, seed + f)) {
      // The fragment stage sees float (u,v): the reference is taken at the same point.
      const float u = static_cast<float>(u0), v = static_cast<float>(v0);
      const GeometricAttributes a = computeAttributes(model.faces[f].surface->evaluate(u, v));
      for (Attribute attr : kAllAttributes) {
        cases.push_back({{u, v, 0.0f, 0.0f}, {4, static_cast<int>(f), static_cast<int>(attr), 0}});
        want.push_back(a.value(attr));
        faceOf.push_back(static_cast<int>(f));
      }
    }
  }
  if (cases.empty()) return out;
  const std::vector<glm::vec4> inFloat = test::runSharedCases(block, cases, p.faces, p.knots, p.controlPoints, true,
                                                              p.patchFaces, p.subPatches, p.patchPoints);
  const std::vector<glm::vec4> inDouble = test::runSharedCases(block, cases, p.faces, p.knots, p.controlPoints, false,
                                                               p.patchFaces, p.subPatches, p.patchPoints);
  // The scale of each attribute on its face: its own largest |value| for su, sv, n; the largest second
  // derivative for suu, suv, svv; the largest |k1|, |k2| for H, k1, k2 and its square for K. So an
  // attribute that is zero on a face (suv or K of a cylinder) sits below the floor instead of being
  // measured relative to rounding noise.
  auto group = [](int a) {
    const Attribute x = kAllAttributes[a];
    if (x == Attribute::Suu || x == Attribute::Suv || x == Attribute::Svv) return 1;
    if (x == Attribute::H || x == Attribute::K1 || x == Attribute::K2 || x == Attribute::K) return 2;
    return 0;
  };
  std::vector<double> scale(model.faces.size() * kAttributeCount, 0.0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!std::isfinite(want[i])) continue;
    const int a = cases[i].mode.z;
    const Attribute x = kAllAttributes[a];
    double* face = &scale[static_cast<std::size_t>(faceOf[i]) * kAttributeCount];
    if (group(a) == 0) face[a] = std::max(face[a], std::abs(want[i]));
    if (group(a) == 1)
      face[static_cast<int>(Attribute::Suu)] = std::max(face[static_cast<int>(Attribute::Suu)], std::abs(want[i]));
    if (x == Attribute::K1 || x == Attribute::K2)
      face[static_cast<int>(Attribute::H)] = std::max(face[static_cast<int>(Attribute::H)], std::abs(want[i]));
  }
  auto scaleOf = [&](int f, int a) {
    const double* face = &scale[static_cast<std::size_t>(f) * kAttributeCount];
    if (group(a) == 1) return face[static_cast<int>(Attribute::Suu)];
    if (group(a) == 2) {
      const double c = face[static_cast<int>(Attribute::H)];
      return kAllAttributes[a] == Attribute::K ? c * c : c;
    }
    return face[a];
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!std::isfinite(want[i])) continue;
    const int a = cases[i].mode.z;
    const double s = scaleOf(faceOf[i], a);
    auto add = [&](AttributeErrors& e, const glm::vec4& got) {
      const double x = static_cast<double>(got.x) + static_cast<double>(got.y);
      const double err = std::isfinite(x) && got.w == 1.0f ? std::abs(x - want[i]) : HUGE_VAL;
      e.points += 1;
      e.rangeMax = std::max(e.rangeMax, s > 0.0 ? err / s : err);
      if (std::abs(want[i]) > 1e-3 * s)
        e.relative.push_back(err / std::abs(want[i]));
      else
        e.belowFloor += 1;
    };
    add(out.floatPath[a], inFloat[i]);
    add(out.doublePath[a], inDouble[i]);
  }
  return out;
}

SurfaceModel singleFace(const NurbsSurface& s) {
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(s));
  return m;
}

std::string formatError(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x == 0.0 ? "0" : "%.1e", x);
  return buf;
}

// The table of docs/gpu-precision.md: per set and attribute, p99 and max relative error of the float path
// above the floor, its largest error over the face range, and the double path's max relative error.
std::string table(const std::vector<SetErrors>& sets) {
  std::ostringstream t;
  t << "| set | faces | max degree | knot ratio | attribute | float p99 rel | float max rel | float max / scale |"
       " double max rel | below floor |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SetErrors& s : sets)
    for (int a = 0; a < kAttributeCount; ++a) {
      const AttributeErrors& f = s.floatPath[a];
      const AttributeErrors& d = s.doublePath[a];
      const bool ok = quantile(f.relative, 0.99) < 1e-4;
      t << "| " << s.name << " | " << s.faces << " | " << s.maxDegree << " | " << formatError(s.knotRatio) << " | "
        << attributeName(kAllAttributes[a]) << " | " << (ok ? "" : "**") << formatError(quantile(f.relative, 0.99))
        << (ok ? "" : "**") << " | " << formatError(quantile(f.relative, 1.0)) << " | " << formatError(f.rangeMax)
        << " | " << formatError(quantile(d.relative, 1.0)) << " | " << f.belowFloor << " of " << f.points << " |\n";
    }
  return t.str();
}

double worstFloatP99(const SetErrors& s, bool firstOrderOnly) {
  double w = 0.0;
  for (int a = 0; a < kAttributeCount; ++a) {
    const Attribute x = kAllAttributes[a];
    if (firstOrderOnly && x != Attribute::Su && x != Attribute::Sv && x != Attribute::N) continue;
    w = std::max(w, quantile(s.floatPath[a].relative, 0.99));
  }
  return w;
}

TEST(GpuPrecision, FloatPathAgainstDoubleOnExamplesRandomSurfacesAndCad) {
  std::vector<SetErrors> sets;
  for (const char* example : {"torus.obj", "sphere.obj", "bicubic.obj", "quad_mesh.obj"})
    sets.push_back(measure(example, loadModel(test::examplePath(example)), 400, 11));
  sets.push_back(
      measure("Catmull-Clark cube (patch table)", buildSubdivModel(test::cubeMesh(), SubdivScheme::Catmark), 200, 5));
  sets.push_back(
      measure("Catmull-Clark n-gons (patch table)", buildSubdivModel(test::ngonMesh(), SubdivScheme::Catmark), 200, 5));
  sets.push_back(
      measure("Loop octahedron (patch table)", buildSubdivModel(test::octahedronMesh(), SubdivScheme::Loop), 200, 5));
  for (int degree = 1; degree <= 6; ++degree) {
    SurfaceModel m;
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      test::RandomSurfaceSpec spec;
      spec.degreeU = spec.degreeV = degree;
      spec.maxMultiplicity = 1;  // C^(p-1): curvatures are defined everywhere
      for (ModelFace& f : singleFace(test::makeRandomSurface(1000 * degree + seed, spec)).faces) m.faces.push_back(f);
    }
    sets.push_back(measure("random rational, degree " + std::to_string(degree), m, 250, 7));
  }
  std::vector<std::string> cad = {std::string(AB_TEST_DATA_DIR) + "/cad_sample.step",
                                  std::string(AB_TEST_DATA_DIR) + "/screw.step",
                                  std::string(AB_TEST_DATA_DIR) + "/face_recognition_sample_part.stp"};
  if (const char* extra = std::getenv("AB_PRECISION_EXTRA_DIR"))
    for (const char* f : {"11752.stp", "as1_pe_203.stp"})
      if (std::filesystem::exists(std::string(extra) + "/" + f)) cad.push_back(std::string(extra) + "/" + f);
  for (const std::string& file : cad)
    sets.push_back(measure(std::filesystem::path(file).filename().string(), loadModel(file), 40, 3));

  const std::string t = table(sets);
  std::printf("%s", t.c_str());
  std::ofstream(std::string(AB_BINARY_DIR) + "/gpu-precision-table.md") << t;

  for (const SetErrors& s : sets) {
    ASSERT_GT(s.faces, 0u) << s.name;
    // The double path is the reference arithmetic up to the single-precision tangent of the half-angle map.
    for (int a = 0; a < kAttributeCount; ++a)
      EXPECT_LT(quantile(s.doublePath[a].relative, 0.99), 1e-5) << s.name << " " << attributeName(kAllAttributes[a]);
    // The "auto" rule (floatIsEnough, render/prepared_scene.h): float for first-order attributes on faces
    // whose knots float represents well. It must meet the plan's 1e-4 (p99 above the floor) there.
    if (s.knotRatio <= kFloatKnotRatio) {
      EXPECT_LT(worstFloatP99(s, true), 1e-4) << s.name << ": first-order attributes go to float under 'auto'";
    }
  }
}

}  // namespace
}  // namespace ab

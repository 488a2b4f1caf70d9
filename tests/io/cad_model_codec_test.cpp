// The isolated CAD reader hands the child's model back through cad_model_codec: the model that arrives
// must be the one the child built, bit for bit (info and probe print the same numbers as an in-process
// read), and a transfer with a section this reader does not know must still decode.
#include "io/cad_model_codec.h"

#include "base/input_error.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"
#include "io/cad_reader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <string>

namespace ab {
namespace {

const std::string kData = AB_TEST_DATA_DIR;

// Bitwise equality of doubles (NaN == NaN), so "identical" means identical.
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameSample(const SurfaceSample& a, const SurfaceSample& b, const std::string& at) {
  const glm::dvec3* x[] = {&a.p, &a.su, &a.sv, &a.suu, &a.suv, &a.svv};
  const glm::dvec3* y[] = {&b.p, &b.su, &b.sv, &b.suu, &b.suv, &b.svv};
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(same((*x[i])[k], (*y[i])[k])) << at << " derivative " << i;
}

void expectSameModel(const SurfaceModel& a, const SurfaceModel& b) {
  EXPECT_EQ(a.lengthUnit, b.lengthUnit);
  EXPECT_EQ(a.properties, b.properties);
  EXPECT_EQ(a.warnings, b.warnings);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    const ModelEdge &e = a.edges[i], &d = b.edges[i];
    EXPECT_EQ(e.degenerate, d.degenerate) << "edge " << i;
    EXPECT_EQ(e.t, d.t) << "edge " << i;
    EXPECT_EQ(e.points, d.points) << "edge " << i;
    ASSERT_EQ(e.uses.size(), d.uses.size()) << "edge " << i;
    for (std::size_t k = 0; k < e.uses.size(); ++k) {
      EXPECT_EQ(e.uses[k].face, d.uses[k].face) << "edge " << i;
      EXPECT_EQ(e.uses[k].uv, d.uses[k].uv) << "edge " << i;
    }
  }
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    const ModelFace &f = a.faces[i], &g = b.faces[i];
    const std::string at = "face " + std::to_string(i);
    ASSERT_EQ(f.boundary.size(), g.boundary.size()) << at;
    for (std::size_t k = 0; k < f.boundary.size(); ++k) {
      ASSERT_EQ(f.boundary[k].size(), g.boundary[k].size()) << at;
      for (std::size_t j = 0; j < f.boundary[k].size(); ++j) {
        EXPECT_EQ(f.boundary[k][j].edge, g.boundary[k][j].edge) << at;
        EXPECT_EQ(f.boundary[k][j].use, g.boundary[k][j].use) << at;
        EXPECT_EQ(f.boundary[k][j].reversed, g.boundary[k][j].reversed) << at;
      }
    }
    EXPECT_EQ(f.name, g.name) << at;
    EXPECT_EQ(f.surface->kind(), g.surface->kind()) << at;
    EXPECT_TRUE(same(f.domain.u0, g.domain.u0) && same(f.domain.u1, g.domain.u1) && same(f.domain.v0, g.domain.v0) &&
                same(f.domain.v1, g.domain.v1))
        << at;
    ASSERT_EQ(f.trims.size(), g.trims.size()) << at;
    for (std::size_t k = 0; k < f.trims.size(); ++k) {
      EXPECT_EQ(f.trims[k].outer, g.trims[k].outer);
      EXPECT_EQ(f.trims[k].uv, g.trims[k].uv) << at << " loop " << k;
    }
    const std::optional<NurbsData> n = f.surface->nurbsData(), m = g.surface->nurbsData();
    ASSERT_EQ(n.has_value(), m.has_value()) << at;
    if (n) {
      EXPECT_EQ(n->surface->knotsU(), m->surface->knotsU()) << at;
      EXPECT_EQ(n->surface->knotsV(), m->surface->knotsV()) << at;
      EXPECT_EQ(n->surface->homogeneousControlPoints(), m->surface->homogeneousControlPoints()) << at;
      EXPECT_EQ(n->mapBreaksU, m->mapBreaksU) << at;
      EXPECT_EQ(n->mapBreaksV, m->mapBreaksV) << at;
      EXPECT_TRUE(same(n->offset, m->offset)) << at;
    }
    for (double s : {0.0, 0.17, 0.5, 0.91, 1.0})
      for (double t : {0.0, 0.33, 0.72, 1.0}) {
        const double u = f.domain.u0 + s * (f.domain.u1 - f.domain.u0),
                     v = f.domain.v0 + t * (f.domain.v1 - f.domain.v0);
        expectSameSample(f.surface->evaluate(u, v), g.surface->evaluate(u, v), at);
      }
  }
}

TEST(CadModelCodec, IsolatedReadEqualsInProcessReadOnTheSampleFiles) {
  for (const char* name : {"cad_sample.step", "cad_sample.igs", "screw.step", "face_recognition_sample_part.stp",
                           "bug23171_tube_surf.igs"}) {
    SCOPED_TRACE(name);
    const SurfaceModel isolated = readCadFile(kData + "/" + name), direct = readCadFileInProcess(kData + "/" + name);
    EXPECT_EQ(isolated.source, kData + "/" + name);
    expectSameModel(isolated, direct);
  }
}

TEST(CadModelCodec, RoundTripKeepsReparameterizedAndUnconvertedFaces) {
  cad::CadTransfer t;
  t.model = readCadFileInProcess(kData + "/cad_sample.step");
  bool reparam = false;
  for (const ModelFace& f : t.model.faces)
    reparam = reparam || dynamic_cast<const ReparamNurbsSurface*>(f.surface.get());
  EXPECT_TRUE(reparam) << "the sample should hold faces in native angles";
  t.model.warnings = {"warning: x: face 3 (offset) skipped: because"};
  ModelFace placeholder = t.model.faces[0];
  placeholder.surface = nullptr;  // what an unconverted face becomes on the wire
  placeholder.boundary.clear();   // and it has no edges
  t.model.faces.push_back(placeholder);
  const cad::CadTransfer back = cad::decodeCadTransfer(cad::encodeCadTransfer(t));
  EXPECT_FALSE(back.failure);
  ASSERT_EQ(back.model.faces.size(), t.model.faces.size());
  EXPECT_EQ(back.model.faces.back().surface->kind(), "unconverted");
  t.model.faces.pop_back();
  SurfaceModel rest = back.model;
  rest.faces.pop_back();
  expectSameModel(rest, t.model);
}

TEST(CadModelCodec, UnknownSectionsAreSkippedAndBrokenTransfersRefused) {
  cad::CadTransfer t;
  t.model.lengthUnit = "inch";
  std::string bytes = cad::encodeCadTransfer(t);
  // Append a section of a later revision ("XTRA") and raise the section count at offset 12.
  const std::string payload = "data of a later format";
  const std::uint64_t size = payload.size();
  bytes += "XTRA" + std::string(reinterpret_cast<const char*>(&size), sizeof size) + payload;
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 12, 4);
  ++count;
  std::memcpy(bytes.data() + 12, &count, 4);
  EXPECT_EQ(cad::decodeCadTransfer(bytes).model.lengthUnit, "inch");
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, std::size_t{20}, bytes.size() - 1})
    EXPECT_THROW(cad::decodeCadTransfer(std::string_view(bytes).substr(0, cut)), std::runtime_error) << cut;
}

TEST(CadModelCodec, EdgeTopologyTravelsAndBadReferencesAreRefused) {
  cad::CadTransfer t;
  t.model = readCadFileInProcess(kData + "/screw.step");
  ASSERT_FALSE(t.model.edges.empty());
  std::size_t shared = 0;
  for (const ModelEdge& e : t.model.edges) shared += e.uses.size() >= 2 ? 1 : 0;
  EXPECT_GT(shared, t.model.edges.size() / 2) << "a solid's edges bound two faces";
  for (const ModelFace& f : t.model.faces) EXPECT_FALSE(f.boundary.empty());
  expectSameModel(cad::decodeCadTransfer(cad::encodeCadTransfer(t)).model, t.model);
  // A boundary that names an edge use of another face is a broken transfer.
  t.model.faces[0].boundary = t.model.faces[1].boundary;
  EXPECT_THROW(cad::decodeCadTransfer(cad::encodeCadTransfer(t)), std::runtime_error);
}

TEST(CadModelCodec, ReaderRefusalTravelsAsItsMessage) {
  cad::CadTransfer t;
  t.failure = "reader failure: STEP reader: syntax error";
  EXPECT_EQ(*cad::decodeCadTransfer(cad::encodeCadTransfer(t)).failure, *t.failure);
}

}  // namespace
}  // namespace ab

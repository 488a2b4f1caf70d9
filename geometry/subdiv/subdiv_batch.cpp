// SubdivFace::batchEvaluator: the geometric attributes of many (s,t) of one face through the mesh's patch
// table, the values of SubdivFace::evaluate + computeAttributes bit for bit (the same locate, patch basis
// and sums, subdiv_limit.cpp), with what repeats between the points of a batch done once: the face's chunk
// and flags, and the patch lookup (a point inside the previous point's patch takes that patch without a
// descent of Far::PatchMap's quadtree).
#include "geometry/model/attributes.h"
#include "geometry/subdiv/internal/subdiv_limit.h"

#include <algorithm>

namespace ab {

namespace osd = OpenSubdiv;

namespace {

// Whether Far::PatchMap::FindPatch would give the patch of `param` for (u,v) of its ptex face (clamped into
// [0,1]^2): the patch's dyadic cell, lower edges in, upper edges out but at 1 (the quadtree's descent takes
// the upper quadrant from its median on). Quads and the unsplit cell of a triangle only: the quadtree of a
// triangle's deeper patches splits along diagonals.
bool cellHolds(const osd::Far::PatchParam& param, bool triangle, double u, double v) {
  const int depth = param.GetDepth() - (param.NonQuadRoot() ? 1 : 0);
  if (depth == 0) return true;
  if (triangle) return false;
  const double size = 1.0 / static_cast<double>(1 << depth);
  const double u0 = param.GetU() * size, v0 = param.GetV() * size, u1 = u0 + size, v1 = v0 + size;
  return u >= u0 && (u < u1 || u1 == 1.0) && v >= v0 && (v < v1 || v1 == 1.0);
}

class SubdivAttributeBatch final : public BatchAttributeEvaluator {
 public:
  // regular: the face's one B-spline patch (SubdivFace::regularCvs()), or null.
  SubdivAttributeBatch(const SubdivLimit& limit, int face, const int* regular, const osd::Far::PatchParam& param)
      : limit_(limit), face_(face), regular_(regular), regularParam_(param) {}

  void evaluate(std::span<const double> u, std::span<const double> v,
                std::span<GeometricAttributes> out) const override {
    const SubdivLimit::Chunk* chunk = limit_.chunks.empty() ? nullptr : &limit_.chunkOf(face_);
    const osd::Far::PatchTable::PatchHandle* last = nullptr;
    int lastPtex = -1;
    for (size_t i = 0; i < u.size(); ++i) {
      if (regular_ != nullptr) {  // a regular face: its one patch, without the per-face reads of locateLimit
        out[i] = computeAttributes(evaluateRegularFace(limit_, regular_, regularParam_, u[i], v[i]));
        continue;
      }
      LimitLocation where;
      if (!locateLimit(limit_, face_, u[i], v[i], where)) {
        out[i] = computeAttributes(nanSample());
        continue;
      }
      if (chunk == nullptr) {
        out[i] = computeAttributes(evaluateBilinear(limit_, face_, where.at, where.subFaces));
        continue;
      }
      const double a = std::clamp(where.at.a, 0.0, 1.0), b = std::clamp(where.at.b, 0.0, 1.0);
      if (last == nullptr || where.ptex != lastPtex ||
          !cellHolds(chunk->table->GetPatchParam(*last), where.triangle, a, b)) {
        last = chunk->map->FindPatch(where.ptex, a, b);
        lastPtex = where.ptex;
      }
      out[i] = computeAttributes(last == nullptr ? nanSample() : evaluatePatch(limit_, *chunk, *last, where));
    }
  }

 private:
  const SubdivLimit& limit_;
  int face_;
  const int* regular_;
  osd::Far::PatchParam regularParam_;
};

}  // namespace

// A regular face: stage 0 its patch's control vertex indices (the face object holds where they are), stage 1
// the control points. Any other face: stage 0 what locateLimit reads (flags, size, tiling, first ptex face),
// stage 1 its patch's control vertex indices (through Far::PatchMap's descent), stage 2 the control points.
void SubdivFace::prefetch(int stage, double u, double v) const {
  const SubdivLimit& limit = *limit_;
  if (const int* cvs = regularCvs()) {
    if (stage == 0) {
      __builtin_prefetch(cvs);
      __builtin_prefetch(cvs + 15);
    } else if (stage == 1) {
      for (int c = 0; c < 16; ++c) __builtin_prefetch(&limit.points[static_cast<size_t>(cvs[c])]);
    }
    return;
  }
  if (stage == 0) {
    const size_t f = static_cast<size_t>(face_);
    __builtin_prefetch(limit.flags.data() + f);
    __builtin_prefetch(limit.faceSizes.data() + f);
    __builtin_prefetch(limit.subFaceColumns.data() + f);
    __builtin_prefetch(limit.firstPtex.data() + f);
    return;
  }
  LimitLocation where;
  if (limit.chunks.empty() || !locateLimit(limit, face_, u, v, where)) return;
  const SubdivLimit::Chunk& chunk = limit.chunkOf(face_);
  const osd::Far::PatchTable::PatchHandle* h =
      chunk.map->FindPatch(where.ptex, std::clamp(where.at.a, 0.0, 1.0), std::clamp(where.at.b, 0.0, 1.0));
  if (h == nullptr) return;
  const size_t array = static_cast<size_t>(h->arrayIndex);
  const int* cvs = &chunk.cvs[static_cast<size_t>(chunk.arrayFirstCv[array] + h->vertIndex)];
  const int count = chunk.arrayCvCount[array];
  if (stage == 1) {
    __builtin_prefetch(cvs);
    __builtin_prefetch(cvs + count - 1);
    return;
  }
  for (int c = 0; c < count; ++c) __builtin_prefetch(&limit.points[static_cast<size_t>(cvs[c])]);
}

bool SubdivFace::evaluateBatch(std::span<const double> u, std::span<const double> v,
                               std::span<GeometricAttributes> out) const {
  SubdivAttributeBatch(*limit_, face_, regularCvs(), patchParam(regularParam_)).evaluate(u, v, out);
  return true;
}

std::unique_ptr<BatchAttributeEvaluator> SubdivFace::batchEvaluator() const {
  return std::make_unique<SubdivAttributeBatch>(*limit_, face_, regularCvs(), patchParam(regularParam_));
}

}  // namespace ab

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
  SubdivAttributeBatch(const SubdivLimit& limit, int face) : limit_(limit), face_(face) {}

  void evaluate(std::span<const double> u, std::span<const double> v,
                std::span<GeometricAttributes> out) const override {
    const SubdivLimit::Chunk* chunk = limit_.chunks.empty() ? nullptr : &limit_.chunkOf(face_);
    const osd::Far::PatchTable::PatchHandle* last = nullptr;
    int lastPtex = -1;
    for (size_t i = 0; i < u.size(); ++i) {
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
};

}  // namespace

std::unique_ptr<BatchAttributeEvaluator> SubdivFace::batchEvaluator() const {
  return std::make_unique<SubdivAttributeBatch>(*limit_, face_);
}

}  // namespace ab

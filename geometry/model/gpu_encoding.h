#pragma once
// GpuFaceEncoder: where a surface kind writes itself for exact per-pixel evaluation on the GPU (and in the
// CPU renderer, which reads the same buffers through kernels/): the buffers of kernels/gpu_layout.h that its
// evaluator reads and the face's records. Each kind encodes itself (Surface::encodeForGpu): NURBS in
// geometry/nurbs/nurbs_gpu.cpp, subdivision faces in geometry/subdiv/subdiv_gpu.cpp; render gathers.
#include "kernels/gpu_layout.h"

#include <glm/vec4.hpp>

#include <map>
#include <memory>
#include <vector>

namespace ab {

// What encoders build once per model and share between its faces (a control mesh's patch table), keyed by
// the owner's identity (the control mesh).
class GpuEncodingCache {
 public:
  template <class T, class Make>
  const T& get(const void* key, Make make) {
    auto it = entries_.find(key);
    if (it == entries_.end()) it = entries_.emplace(key, std::make_shared<const T>(make())).first;
    return *static_cast<const T*>(it->second.get());
  }

 private:
  std::map<const void*, std::shared_ptr<const void>> entries_;
};

struct GpuFaceEncoder {
  std::vector<double>& knots;                 // knot vectors and parameter-map breaks (kernels/nurbs_eval.h)
  std::vector<glm::dvec4>& controlPoints;     // homogeneous control points, patch points (w = 1)
  std::vector<shared::SubPatch>& subPatches;  // OpenSubdiv patches (kernels/patch_eval.h)
  std::vector<int>& patchPoints;              // per patch control point, its index into controlPoints
  shared::FaceParams& face;                   // the face's NURBS fields (degrees, counts, offsets, maps)
  shared::PatchFace& patches;                 // the face's patches
  GpuEncodingCache& cache;
};

}  // namespace ab

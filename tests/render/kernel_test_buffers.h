#pragma once
// What a compute-shader test of the kernels needs on the GL side: the storage buffers the kernels read
// (parameters and ramps, faces, breaks, knots, control points), uploaded and bound at the binding points
// of kernels/gpu_layout.h, and one dispatch per test case.
#include "kernels/gpu_layout.h"
#include "render/gl_program.h"

#include <vector>

namespace ab::test {

struct KernelTestBuffers {
  GlBuffer params, faces, breaks, knots, controlPoints;

  // Knots and control points in double (dvec4) or, for the float programs (AB_EXACT_FLOAT), in float (vec4).
  template <class Knot, class ControlPoint>
  KernelTestBuffers(const shared::UniformBlock& block, const std::vector<shared::FaceParams>& faceData,
                    const std::vector<Knot>& knotData, const std::vector<ControlPoint>& controlPointData)
      : faces(faceData), breaks(std::vector<float>{0.0f}), knots(knotData), controlPoints(controlPointData) {
    params.upload(&block, sizeof block);
    params.bindUniform(shared::kBindingParams);
    faces.bindStorage(shared::kBindingFaces);
    breaks.bindStorage(shared::kBindingBreaks);
    knots.bindStorage(shared::kBindingKnots);
    controlPoints.bindStorage(shared::kBindingControlPoints);
  }
};

// Runs `program` once per case (local size 1) and waits for its buffer writes.
inline void dispatchCases(const GlProgram& program, std::size_t count) {
  glUseProgram(program.id());
  glDispatchCompute(static_cast<GLuint>(count), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace ab::test

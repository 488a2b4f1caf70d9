#pragma once
// Small RAII helpers over GL objects for render/: programs built from the embedded shader sources (every
// stage gets the shared kernels of kernels/ in front of its own file) and shader storage buffers.
// Private to render/ and tests/render (they include render/gl_api.h).
#include "render/gl_api.h"

#include <string>
#include <string_view>
#include <vector>

namespace ab {

// "#version 450 core", `defines` (e.g. "#define AB_SWITCH_SPACE 1\n..."), the shared headers and storage
// blocks, ready for a stage's own source.
std::string shaderPrelude(const std::string& defines = {});

class GlProgram {
 public:
  // stages: (GL_VERTEX_SHADER | GL_FRAGMENT_SHADER | GL_COMPUTE_SHADER, source without the prelude).
  // Throws std::runtime_error with the compiler's log on failure.
  explicit GlProgram(const std::vector<std::pair<GLenum, std::string_view>>& stages, const std::string& defines = {});
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

class GlBuffer {
 public:
  GlBuffer() { glCreateBuffers(1, &id_); }
  // A storage buffer with the bytes of `data` (at least 16 bytes are allocated).
  template <class T>
  explicit GlBuffer(const std::vector<T>& data) : GlBuffer() {
    upload(data.data(), data.size() * sizeof(T));
  }
  ~GlBuffer() { glDeleteBuffers(1, &id_); }
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;

  void upload(const void* bytes, std::size_t size);
  void bindStorage(GLuint binding) const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, id_); }
  void bindUniform(GLuint binding) const { glBindBufferBase(GL_UNIFORM_BUFFER, binding, id_); }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace ab

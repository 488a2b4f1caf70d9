#include "render/gl_program.h"

#include "shaders/embedded.h"

#include <opensubdiv/osd/glslPatchShaderSource.h>

#include <algorithm>
#include <regex>
#include <stdexcept>

namespace ab {

namespace {

// OpenSubdiv's GLSL patch basis with its scalar type set to the kernels' `double` (which the float path
// of glsl_compat.h turns into float), so exact mode evaluates patches in the scene's precision.
std::string patchBasisSource() {
  static const std::string source = [] {
    std::string s = OpenSubdiv::Osd::GLSLPatchShaderSource::GetPatchBasisShaderSource();
    for (const char* name : {"OSD_REAL", "OSD_REAL_CAST"}) {
      const std::string from = "#define " + std::string(name) + " float";
      const std::size_t at = s.find(from);
      if (at == std::string::npos)
        throw std::runtime_error("OpenSubdiv's GLSL patch basis does not define " + std::string(name));
      s.replace(at, from.size(), "#define " + std::string(name) + " double");
    }
    // The deprecated low-level functions that follow the basis are written for float only; nothing here
    // calls them.
    const std::size_t from = s.find("// The following functions are low-level internal methods");
    const std::size_t to = s.find("#endif /* OPENSUBDIV3_OSD_PATCH_BASIS_H */");
    if (from != std::string::npos && to != std::string::npos && from < to) s.erase(from, to - from);
    // Its literals are float (1.0f / 6.0f and 1.0 / 12.0 would cap the double path at float precision):
    // make each one a double literal cast to OSD_REAL, exact in both paths.
    static const std::regex literal(R"(\b(\d+\.\d*)f?\b)");
    s = std::regex_replace(s, literal, "OSD_REAL_CAST($1lf)");
    return "#define OSD_PATCH_BASIS_GLSL\n" + s;
  }();
  return source;
}

}  // namespace

std::string shaderPrelude(const std::string& defines) {
  std::string s = "#version 450 core\n" + defines;
  // kernels/ in dependency order; buffers.glsl declares the storage blocks the kernels read.
  for (std::string_view part : {shaders::kGlslCompatH, shaders::kAttributeCodesH, shaders::kGpuLayoutH,
                                shaders::kBuffersGlsl, shaders::kNurbsBasisH})
    s.append(part).append("\n");
  s.append(patchBasisSource()).append("\n");
  for (std::string_view part : {shaders::kPatchEvalH, shaders::kAttributeFormulasH, shaders::kOffsetEvalH,
                                shaders::kNurbsEvalH, shaders::kAttributeBlocksH})
    s.append(part).append("\n");
  return s;
}

namespace {

std::string infoLog(GLuint object, bool program) {
  GLint length = 0;
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  program ? glGetProgramInfoLog(object, length, nullptr, log.data())
          : glGetShaderInfoLog(object, length, nullptr, log.data());
  return log;
}

}  // namespace

GlProgram::GlProgram(const std::vector<std::pair<GLenum, std::string_view>>& stages, const std::string& defines) {
  id_ = glCreateProgram();
  const std::string prelude = shaderPrelude(defines);
  std::vector<GLuint> shaders;
  for (const auto& [type, body] : stages) {
    const std::string source = prelude + "#line 1\n" + std::string(body);
    const GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      const std::string log = infoLog(shader, false);
      glDeleteShader(shader);
      for (GLuint s : shaders) glDeleteShader(s);
      glDeleteProgram(id_);
      throw std::runtime_error("GLSL compile error: " + log);
    }
    glAttachShader(id_, shader);
    shaders.push_back(shader);
  }
  glLinkProgram(id_);
  for (GLuint s : shaders) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(id_, true);
    glDeleteProgram(id_);
    throw std::runtime_error("GLSL link error: " + log);
  }
}

GlProgram::~GlProgram() { glDeleteProgram(id_); }

void GlBuffer::upload(const void* bytes, std::size_t size) {
  // Storage blocks with runtime-sized arrays need a non-empty buffer even when nothing is read.
  std::vector<unsigned char> pad;
  if (size < 16) {
    pad.assign(16, 0);
    if (size) std::copy_n(static_cast<const unsigned char*>(bytes), size, pad.begin());
    bytes = pad.data();
    size = pad.size();
  }
  glNamedBufferData(id_, static_cast<GLsizeiptr>(size), bytes, GL_STATIC_DRAW);
}

}  // namespace ab

#include "render/shader.hpp"

#include <vector>

namespace riemlab::render {
namespace {

std::string shader_log(const GlFunctions& gl, GLuint shader) {
  GLint length = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) gl.GetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string program_log(const GlFunctions& gl, GLuint program) {
  GLint length = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) gl.GetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compile(const GlFunctions& gl, GLenum stage, const ShaderSource& source) {
  const GLuint shader = gl.CreateShader(stage);
  const char* text = source.text.c_str();
  const GLint length = static_cast<GLint>(source.text.size());
  gl.ShaderSource(shader, 1, &text, &length);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shader_log(gl, shader);
    gl.DeleteShader(shader);
    throw ShaderError("shader " + source.name + " failed to compile:\n" + log);
  }
  return shader;
}

}  // namespace

ShaderSource shader_file(std::string_view file_name) {
  return {std::string(file_name), std::string(embedded_shader(file_name))};
}

ShaderProgram::ShaderProgram(const GlFunctions& gl, const ShaderSource& vertex,
                             const ShaderSource& fragment)
    : gl_(gl) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex);
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  program_ = gl.CreateProgram();
  gl.AttachShader(program_, vs);
  gl.AttachShader(program_, fs);
  gl.LinkProgram(program_);
  gl.DetachShader(program_, vs);
  gl.DetachShader(program_, fs);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = program_log(gl, program_);
    gl.DeleteProgram(program_);
    throw ShaderError("program " + vertex.name + " + " + fragment.name + " failed to link:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) gl_.DeleteProgram(program_);
}

void ShaderProgram::use() const { gl_.UseProgram(program_); }

GLint ShaderProgram::uniform(const char* name) const {
  return gl_.GetUniformLocation(program_, name);
}

}  // namespace riemlab::render

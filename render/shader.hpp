// GLSL programs. Sources come from shaders/ (embedded at build time, looked up by file name) or,
// for tests, from a string given with a name. A stage that fails to compile, or a program that
// fails to link, throws ShaderError whose what() names the file(s) and carries the driver's log.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "render/gl_functions.hpp"

namespace riemlab::render {

class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The text of an embedded file of shaders/ ("mesh.vert"); throws std::out_of_range if unknown.
std::string_view embedded_shader(std::string_view file_name);

struct ShaderSource {
  std::string name;  // a file name, used in error messages
  std::string text;
};

// Embedded shaders/ file by name.
ShaderSource shader_file(std::string_view file_name);

class ShaderProgram {
 public:
  ShaderProgram(const GlFunctions& gl, const ShaderSource& vertex, const ShaderSource& fragment);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  GLuint id() const { return program_; }
  // Location of a uniform (-1 if the driver optimised it away; setting -1 is a no-op in GL).
  GLint uniform(const char* name) const;

 private:
  const GlFunctions& gl_;
  GLuint program_ = 0;
};

}  // namespace riemlab::render

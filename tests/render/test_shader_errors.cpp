// A shader that fails to compile raises ShaderError with its file name and the driver's log.
#include <catch2/catch.hpp>

#include <string>

#include "render/shader.hpp"
#include "tests/render/gl_fixture.hpp"

using namespace riemlab;

TEST_CASE("a broken shader raises an error naming the file, with the driver's log") {
  auto& context = test::gl_context();
  const render::ShaderSource vertex = render::shader_file("flat.vert");
  const render::ShaderSource broken{"broken_on_purpose.frag",
                                    "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0) + undefined_name; }\n"};
  try {
    render::ShaderProgram program(context.gl(), vertex, broken);
    FAIL("a broken shader compiled");
  } catch (const render::ShaderError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("broken_on_purpose.frag") != std::string::npos);
    CHECK(what.find("undefined_name") != std::string::npos);  // from the driver's log
  }
}

TEST_CASE("stages that do not link raise an error naming both files") {
  auto& context = test::gl_context();
  // Each stage compiles on its own; the vertex stage has no main(), which only linking detects.
  const render::ShaderSource vertex{"needs_input.vert",
                                    "#version 330 core\nvoid helper() { gl_Position = vec4(0); }\n"};
  const render::ShaderSource fragment{"wants_other.frag",
                                      "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n"};
  try {
    render::ShaderProgram program(context.gl(), vertex, fragment);
    FAIL("mismatched stages linked");
  } catch (const render::ShaderError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("needs_input.vert") != std::string::npos);
    CHECK(what.find("wants_other.frag") != std::string::npos);
  }
}

TEST_CASE("every embedded shader compiles and unknown names are refused") {
  auto& context = test::gl_context();
  for (const char* stem : {"sphere", "mesh", "flat"}) {
    INFO(stem);
    CHECK_NOTHROW(render::ShaderProgram(context.gl(), render::shader_file(std::string(stem) + ".vert"),
                                        render::shader_file(std::string(stem) + ".frag")));
  }
  CHECK_THROWS_AS(render::embedded_shader("no_such.frag"), std::out_of_range);
}

#include "shader.hpp"

#include <vector>

namespace rotviz::render {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram) {
    gl::GetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    gl::GetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  if (isProgram) {
    gl::GetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    gl::GetShaderInfoLog(object, length, nullptr, log.data());
  }
  std::string text(log.data());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
    text.pop_back();
  }
  for (char& c : text) {
    c = c == '\n' ? ' ' : c;  // one line
  }
  return text;
}

Result<Shader> compile(GLenum stage, const ShaderSource& source) {
  Shader shader(gl::CreateShader(stage));
  const GLchar* text = source.text.data();
  const auto length = static_cast<GLint>(source.text.size());
  gl::ShaderSource(shader.id(), 1, &text, &length);
  gl::CompileShader(shader.id());
  GLint ok = GL_FALSE;
  gl::GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    return Error{std::string(source.file) + ": compile error: " + infoLog(shader.id(), false)};
  }
  return shader;
}

}  // namespace

Result<Program> buildProgram(const ShaderSource& vertex, const ShaderSource& geometry,
                             const ShaderSource& fragment) {
  ROTVIZ_TRY_ASSIGN(Shader vs, compile(GL_VERTEX_SHADER, vertex));
  Shader gs;
  if (!geometry.text.empty()) {
    Result<Shader> compiled = compile(GL_GEOMETRY_SHADER, geometry);
    if (!compiled) {
      return compiled.error();
    }
    gs = std::move(compiled).value();
  }
  ROTVIZ_TRY_ASSIGN(Shader fs, compile(GL_FRAGMENT_SHADER, fragment));
  Program program(gl::CreateProgram());
  gl::AttachShader(program.id(), vs.id());
  if (gs) {
    gl::AttachShader(program.id(), gs.id());
  }
  gl::AttachShader(program.id(), fs.id());
  gl::LinkProgram(program.id());
  GLint ok = GL_FALSE;
  gl::GetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    return Error{std::string(vertex.file) + " + " + std::string(fragment.file) +
                 ": link error: " + infoLog(program.id(), true)};
  }
  return program;
}

}  // namespace rotviz::render

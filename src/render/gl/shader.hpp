// Shader programs from the GLSL sources embedded from shaders/. Compile and link errors come
// back with the info log and the file name. Private to rotviz::render.
#pragma once

#include <string>
#include <string_view>

#include "gl_objects.hpp"
#include "rotviz/base/result.hpp"

namespace rotviz::render {

struct ShaderSource {
  std::string_view file;  // "shaders/mesh.vert", for messages
  std::string_view text;
};

// Links a program from a vertex, an optional geometry (empty file) and a fragment shader.
Result<Program> buildProgram(const ShaderSource& vertex, const ShaderSource& geometry,
                             const ShaderSource& fragment);

}  // namespace rotviz::render

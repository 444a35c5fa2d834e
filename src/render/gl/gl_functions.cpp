#include "gl.hpp"

namespace rotviz::render::gl {

#define ROTVIZ_GL_DEFINE(name, upper) PFNGL##upper##PROC name = nullptr;
ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_DEFINE)
#undef ROTVIZ_GL_DEFINE

Result<void> load(void* (*lookup)(const char* name)) {
  std::string missing;
  // `name` is an identifier pasted into declarations: it cannot take parentheses.
  // NOLINTBEGIN(bugprone-macro-parentheses)
#define ROTVIZ_GL_LOAD(name, upper)                                \
  name = reinterpret_cast<PFNGL##upper##PROC>(lookup("gl" #name)); \
  if (name == nullptr && missing.empty()) {                        \
    missing = "gl" #name;                                          \
  }
  ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_LOAD)
#undef ROTVIZ_GL_LOAD
  // NOLINTEND(bugprone-macro-parentheses)
  if (!missing.empty()) {
    return Error{"the OpenGL function " + missing + " is not available"};
  }
  return {};
}

}  // namespace rotviz::render::gl

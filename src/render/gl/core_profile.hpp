// The OpenGL versions both contexts ask for, newest first: 4.5 core, then 3.3 core (what the
// shaders need at least). Private to rotviz::render_gl.
#pragma once

#include <array>
#include <utility>

namespace rotviz::render {

inline constexpr std::array<std::pair<int, int>, 2> kCoreProfileVersions{{{4, 5}, {3, 3}}};

// The first context that `create(major, minor)` makes, the newest version first; `none` where
// it makes none.
template <typename Context, typename Create>
Context newestCoreContext(Create create, Context none) {
  for (const auto& [major, minor] : kCoreProfileVersions) {
    if (Context context = create(major, minor); context != none) {
      return context;
    }
  }
  return none;
}

}  // namespace rotviz::render

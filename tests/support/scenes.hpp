// Scene text parsed and resolved in tests, with the parse or resolve error reported as a test
// failure (and an empty value returned) rather than thrown.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/scene/scene_file.hpp"

namespace rotviz::test {

// One store for a test program, so that a file is read once.
inline MeshStore& meshStore() {
  static MeshStore store;
  return store;
}

inline SceneFile sceneOf(const std::string& text, const std::string& folder = "/scenes") {
  Result<SceneFile> scene = parseScene(text, "fig.json", folder);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message());
  return scene.ok() ? std::move(scene).value() : SceneFile{};
}

inline ResolvedScene resolved(const SceneFile& file, const Overrides& overrides = {}) {
  Result<ResolvedScene> scene = resolveScene(&file, overrides, meshStore());
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message());
  return scene.ok() ? std::move(scene).value() : ResolvedScene{};
}

}  // namespace rotviz::test

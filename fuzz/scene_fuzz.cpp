// libFuzzer target: the scene-file loader (JSON → validated scene, nothing rendered), and the
// resolution of the rotations of a scene that validated.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rotviz/scene/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const rotviz::Result<rotviz::SceneFile> scene = rotviz::parseScene(text, "fuzz.json", "");
  if (scene && !scene->rotations.empty()) {
    (void)rotviz::resolveComposition(scene->rotations);
  }
  return 0;
}

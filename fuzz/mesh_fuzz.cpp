// libFuzzer target: mesh loading through rotviz's wrapper around assimp, with the project's
// limits (size, triangle count, finite vertices, no degenerate-only meshes). The first byte
// picks the format the rest is read as. A mesh that loads must satisfy the wrapper's promises.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "rotviz/scene/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  static const char* const kFormats[] = {"obj", "ply", "stl", "off", "gltf", "glb"};
  const std::string format = kFormats[data[0] % (sizeof kFormats / sizeof kFormats[0])];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  const rotviz::Result<std::shared_ptr<const rotviz::MeshData>> mesh =
      rotviz::loadMeshFromMemory(bytes, format, "fuzz." + format);
  if (mesh) {
    const rotviz::MeshData& m = **mesh;
    if (m.indices.empty() || m.indices.size() % 3 != 0 || m.positions.size() != m.normals.size()) {
      std::abort();
    }
    for (const std::uint32_t index : m.indices) {
      if (index >= m.positions.size()) {
        std::abort();
      }
    }
    for (const Eigen::Vector3f& p : m.positions) {
      if (!p.allFinite()) {
        std::abort();
      }
    }
  }
  return 0;
}

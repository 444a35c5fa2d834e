// libFuzzer target: the decoder of the mesh importer's reply (rotviz/scene/mesh_import.hpp),
// the bytes rotviz reads back from the child process that ran assimp — which may have been
// corrupted there. Whatever decodes must satisfy loadMesh's promises, and encoding it again
// must give the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rotviz/scene/mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view reply(reinterpret_cast<const char*>(data), size);
  rotviz::MeshLimits limits;
  limits.maxTriangles = 1000;
  const rotviz::MeshResult mesh = rotviz::decodeMeshReply(reply, "fuzz.mesh", limits);
  if (mesh) {
    const rotviz::MeshData& m = **mesh;
    if (m.indices.empty() || m.indices.size() % 3 != 0 || m.triangleCount() > 1000 ||
        m.positions.size() != m.normals.size()) {
      std::abort();
    }
    for (const std::uint32_t index : m.indices) {
      if (index >= m.positions.size()) {
        std::abort();
      }
    }
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      if (!m.positions[v].allFinite() || !m.normals[v].allFinite()) {
        std::abort();
      }
    }
  }
  if (mesh.ok() && rotviz::encodeMeshReply(mesh) != reply) {
    std::abort();
  }
  return 0;
}

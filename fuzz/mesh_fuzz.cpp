// libFuzzer target: mesh loading through rotviz's wrapper around assimp, with the project's
// limits (size, triangle count, finite vertices, no degenerate-only meshes), the way the CLI
// loads `--mesh` and scene-file meshes: from a file, whose extension picks assimp's importer.
// The first byte picks the extension, the rest is the file. A mesh that loads must satisfy the
// wrapper's promises.
//
// Assimp runs in this process (MeshImport::InProcess), so that the fuzzer sees the coverage of
// rotviz's checks and a crash shows where it happens. rotviz itself runs assimp in a child
// process; with ROTVIZ_FUZZ_MESH_ISOLATED=1 in the environment the target does too, which is
// how scripts/fuzz.sh replays the crashes found inside assimp: they must end as errors.
// ROTVIZ_FUZZ_MESH_MEMORY=1 reads from memory instead (loadMeshFromMemory, which the embedded
// wedge uses).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "rotviz/scene/mesh.hpp"

namespace {

const char* const kFormats[] = {"obj", "ply", "stl", "off", "gltf", "glb"};

// A private folder for the file, made on first use and removed with what it holds at exit.
class ScratchFolder {
 public:
  ScratchFolder() {
    const char* tmp = std::getenv("TMPDIR");
    path_ = std::string(tmp != nullptr ? tmp : "/tmp") + "/rotviz-mesh-fuzz-XXXXXX";
    if (::mkdtemp(path_.data()) == nullptr) {
      std::perror("mesh_fuzz: mkdtemp");
      std::abort();
    }
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    for (const char* extension : kFormats) {
      std::remove((path_ + "/fuzz." + extension).c_str());
    }
    ::rmdir(path_.c_str());
  }

  // Writes `bytes` to fuzz.<extension> in the folder and returns its path.
  std::string write(const std::string& extension, std::string_view bytes) const {
    const std::string file = path_ + "/fuzz." + extension;
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (out == nullptr || std::fwrite(bytes.data(), 1, bytes.size(), out) != bytes.size() ||
        std::fclose(out) != 0) {
      std::perror("mesh_fuzz: writing the scratch file");
      std::abort();
    }
    return file;
  }

 private:
  std::string path_;
};

// An environment variable set to something other than "" or "0".
bool switchedOn(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' && std::string_view(value) != "0";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  static const bool isolated = switchedOn("ROTVIZ_FUZZ_MESH_ISOLATED");
  static const bool memory = switchedOn("ROTVIZ_FUZZ_MESH_MEMORY");
  static const ScratchFolder scratch;
  const std::string format = kFormats[data[0] % (sizeof kFormats / sizeof kFormats[0])];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  rotviz::MeshLimits limits;
  limits.import = isolated ? rotviz::MeshImport::ChildProcess : rotviz::MeshImport::InProcess;
  const rotviz::Result<std::shared_ptr<const rotviz::MeshData>> mesh =
      memory ? rotviz::loadMeshFromMemory(bytes, format, "fuzz." + format, limits)
             : rotviz::loadMesh(scratch.write(format, bytes), limits);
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

// Meshes as plain CPU data, loaded with assimp from any format it reads (OBJ, PLY, STL, glTF,
// …). Only the scene library sees assimp; the renderer takes MeshData.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz {

// Limits checked before the mesh is used (and the file size before it is read).
inline constexpr std::size_t kMaxMeshTriangles = 5'000'000;
inline constexpr std::uintmax_t kMaxMeshFileBytes = 512ull << 20;
// Limits of the importer's child process: time (wall clock, watched by rotviz, and CPU, by the
// child itself), and address space beyond what rotviz had mapped when it started the import:
// kMeshImportBaseBytes plus kMeshImportBytesPerFileByte per byte of the file, at most
// kMaxMeshImportMemoryBytes. So the file's size bounds the memory too: a 5,000,000-triangle
// binary PLY of 95 MB peaks at 1.9 GB resident and may use 4.8 GB; a 1 MB file, 304 MiB.
inline constexpr double kMaxMeshImportSeconds = 120.0;
inline constexpr std::uint64_t kMaxMeshImportMemoryBytes = 8ull << 30;
inline constexpr std::uint64_t kMeshImportBaseBytes = 256ull << 20;
inline constexpr std::uint64_t kMeshImportBytesPerFileByte = 48;

// Where assimp runs. Assimp 5.2 reads out of bounds on some malformed files (fuzzing found
// such crashes), so by default it runs in a forked child process that sends the mesh back
// through a pipe: a crash, a hang or a runaway allocation there becomes an error naming the
// file. InProcess is for trusted, embedded data and for the fuzzer, which needs coverage.
enum class MeshImport { ChildProcess, InProcess };

struct MeshLimits {
  std::size_t maxTriangles = kMaxMeshTriangles;
  std::uintmax_t maxFileBytes = kMaxMeshFileBytes;
  double maxImportSeconds = kMaxMeshImportSeconds;
  std::uint64_t maxImportMemoryBytes = kMaxMeshImportMemoryBytes;
  MeshImport import = MeshImport::ChildProcess;
  // The child import's stdout and stderr (assimp's and a sanitizer's reports) go where the
  // process's do, for debugging an import; false: to /dev/null, since they would break rotviz's
  // one-line messages. The CLI sets it from ROTVIZ_MESH_IMPORT_STDERR.
  bool importOutput = false;
};

// The import's address-space limit for a file of `fileBytes`: as above, at most
// limits.maxImportMemoryBytes.
std::uint64_t importMemoryFor(std::uintmax_t fileBytes, const MeshLimits& limits);

// Whether maxImportMemoryBytes is enforced (RLIMIT_AS in the child): not in AddressSanitizer
// builds, whose shadow memory needs terabytes of address space.
bool meshImportMemoryLimitApplies();

struct MeshData {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // per vertex; smooth below a 30° crease, else split
  std::vector<std::uint32_t> indices;    // triangles, counter-clockwise seen from outside
  std::string source;                    // the file it came from, for messages

  [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
  // The axis-aligned box of the positions: the one keepBounds stored, else worked out.
  [[nodiscard]] Eigen::AlignedBox3f bounds() const;
  // Stores the box of the positions as they are now, for bounds() (the loaders call it once a
  // mesh is complete: a figure of every frame places the body by its box).
  void keepBounds();

  Eigen::AlignedBox3f box{};  // empty until keepBounds
};

// The axis that is up in a mesh file of this name, by its format: 'y' for glTF (.gltf, .glb, Y-up
// by its specification) and COLLADA (.dae, .zae, which assimp turns Y-up), 'z' for the others
// (OBJ, PLY, STL, 3DS, … as rotviz has always read them, the wedge's own).
char defaultUpAxis(const std::string& source);

// Loads every mesh of the file into one MeshData. Errors name the file and give assimp's
// message: missing, unreadable, not a mesh, empty, non-finite vertices, over the limits, the
// importer crashed or ran out of time or memory.
// The most characters of the importer's message that a mesh error quotes.
inline constexpr std::size_t kMaxImporterMessage = 160;
// assimp's message as a mesh error quotes it: its first line, at most kMaxImporterMessage
// characters, and every word (3 or more characters, without the quotes and punctuation around
// it) that occurs in `file`, the bytes the importer read, replaced by "…". assimp's readers quote
// what they read (Quick3D: "Signature string is: root:x:0"), and a file that a scene from
// elsewhere names must not reach the terminal through them.
std::string importerMessage(std::string_view message, std::string_view file);

Result<std::shared_ptr<const MeshData>> loadMesh(const std::string& path,
                                                 const MeshLimits& limits = {});

// Loads meshes and keeps the last kKept it loaded, so that a batch or the panels that name one
// mesh read it once: a child-process import of an OBJ costs tens of milliseconds (assimp's 16 MiB
// read buffer is faulted in afresh each time). Keyed by the path, the file's size and time of
// modification, and the triangle limit. (A change to a file the mesh refers to, an OBJ's .mtl
// say, is not seen; those carry no geometry rotviz uses.) Passed explicitly to what loads
// meshes, like the GL context to what draws; safe to share between threads.
class MeshStore {
 public:
  explicit MeshStore(MeshLimits limits = {});
  Result<std::shared_ptr<const MeshData>> load(const std::string& path);

 private:
  struct Key {
    std::string path;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type modified;
    std::size_t maxTriangles = 0;
    bool operator==(const Key&) const = default;
  };
  static constexpr std::size_t kKept = 8;
  MeshLimits limits_;
  std::mutex mutex_;
  std::deque<std::pair<Key, std::shared_ptr<const MeshData>>> entries_;
};

// The same from bytes in memory; `formatHint` is the file extension ("obj").
Result<std::shared_ptr<const MeshData>> loadMeshFromMemory(std::string_view bytes,
                                                           const std::string& formatHint,
                                                           const std::string& name,
                                                           const MeshLimits& limits = {});

// The wedge of the default figure (assets/wedge.obj, embedded, read with assimp): half of the
// unit cube [0,1]×[−1,0]×[0,1] below the plane z = x; its slanted face's diagonal is
// (0,0,0)→(1,−1,1).
std::shared_ptr<const MeshData> wedgeMesh();

}  // namespace rotviz

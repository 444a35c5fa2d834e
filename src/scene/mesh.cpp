#include "rotviz/scene/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <system_error>
#include <utility>
#include <vector>

#include "rotviz/scene/mesh_import.hpp"
#include "rotviz/scene/values.hpp"
#include "rotviz_scene_embedded.hpp"

namespace rotviz {
namespace {

// Read as the file has it (only triangulated), so that the vertices can be checked before
// later steps merge or drop the non-finite ones; then the rest of the processing.
constexpr unsigned kReadFlags = aiProcess_ValidateDataStructure | aiProcess_Triangulate;
// Normals that a file lacks are made by creaseNormals below, not by assimp: its
// GenSmoothNormals gives each shared corner one normal, so the faces of a cube read from PLY or
// OFF (corners shared, as such files have them) would be shaded as if round.
constexpr unsigned kProcessFlags =
    aiProcess_JoinIdenticalVertices | aiProcess_SortByPType | aiProcess_PreTransformVertices;

// The smoothing limit: faces meeting at less than this share their corners' normals.
constexpr float kSmoothingDeg = 30.0f;

// How much of a file importerMessage compares against.
constexpr std::size_t kMessageCheckBytes = 64u << 20;

std::string fileHead(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(kMessageCheckBytes, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

}  // namespace

std::string importerMessage(std::string_view message, std::string_view file) {
  message = message.substr(0, message.find_first_of("\r\n"));
  std::string out;
  std::size_t at = 0;
  while (at < message.size()) {
    if (message[at] == ' ') {
      out += ' ';
      ++at;
      continue;
    }
    const std::size_t end = std::min(message.find(' ', at), message.size());
    std::string_view word = message.substr(at, end - at);
    at = end;
    // The word without the quotes and punctuation a message puts around what it quotes.
    constexpr std::string_view kAround = "'\"`,.;:()[]{}<>";
    const std::size_t first = word.find_first_not_of(kAround);
    if (first == std::string_view::npos) {
      out += word;
      continue;
    }
    const std::size_t last = word.find_last_not_of(kAround);
    const std::string_view core = word.substr(first, last - first + 1);
    const bool fromFile = core.size() >= 3 && file.find(core) != std::string_view::npos;
    out += word.substr(0, first);
    out += fromFile ? std::string_view("\u2026") : core;
    out += word.substr(last + 1);
  }
  if (characterCount(out) > kMaxImporterMessage) {
    out = std::string(leadingCharacters(out, kMaxImporterMessage)) + "\u2026";
  }
  return out;
}

namespace {

// Error when a vertex of the file as read is NaN or infinite.
Result<void> checkFinite(const aiScene* scene, const std::string& name) {
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return Error{name + ": vertex " + std::to_string(v) + " has a non-finite coordinate"};
      }
    }
  }
  return {};
}

// Reads with kReadFlags, checks, then applies kProcessFlags. `file` gives the bytes the importer
// read, for importerMessage.
Result<const aiScene*> process(Assimp::Importer& importer, const aiScene* scene,
                               const std::string& name, const std::function<std::string()>& file) {
  if (scene == nullptr) {
    return Error{name +
                 ": cannot load mesh: " + importerMessage(importer.GetErrorString(), file())};
  }
  ROTVIZ_TRY(checkFinite(scene, name));
  const aiScene* processed = importer.ApplyPostProcessing(kProcessFlags);
  if (processed == nullptr) {
    return Error{name +
                 ": cannot process mesh: " + importerMessage(importer.GetErrorString(), file())};
  }
  return processed;
}

// Normals for a part that has none: each corner of a triangle gets the area-weighted mean of
// the normals of the triangles round that corner's vertex that lie within kSmoothingDeg of its
// own, so that a cube's faces are flat and a sphere's facets smooth; a vertex whose triangles
// fall into several such groups is split into one vertex each. `positions` and `indices` are
// the part's (indices into positions) and are replaced by the split ones.
void creaseNormals(std::vector<Eigen::Vector3f>& positions, std::vector<std::uint32_t>& indices,
                   std::vector<Eigen::Vector3f>& normals) {
  const std::size_t faces = indices.size() / 3;
  std::vector<Eigen::Vector3f> weighted(faces);  // twice the area, along the normal
  std::vector<Eigen::Vector3f> unit(faces);
  std::vector<std::vector<std::uint32_t>> around(positions.size());
  for (std::size_t f = 0; f < faces; ++f) {
    const Eigen::Vector3f& a = positions[indices[3 * f]];
    weighted[f] = (positions[indices[3 * f + 1]] - a).cross(positions[indices[3 * f + 2]] - a);
    const float length = weighted[f].norm();
    unit[f] = length > 0.0f ? Eigen::Vector3f(weighted[f] / length) : Eigen::Vector3f::Zero();
    for (int k = 0; k < 3; ++k) {
      around[indices[3 * f + k]].push_back(static_cast<std::uint32_t>(f));
    }
  }
  const float limit = std::cos(kSmoothingDeg * 3.14159265f / 180.0f);
  std::vector<Eigen::Vector3f> outPositions;
  std::vector<Eigen::Vector3f> outNormals;
  std::vector<std::uint32_t> outIndices(indices.size());
  // For each vertex, the split copies made so far: their normal and their new index.
  std::vector<std::vector<std::pair<Eigen::Vector3f, std::uint32_t>>> copies(positions.size());
  for (std::size_t f = 0; f < faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = indices[3 * f + k];
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (const std::uint32_t g : around[v]) {
        if (unit[g].dot(unit[f]) >= limit) {
          sum += weighted[g];
        }
      }
      const float length = sum.norm();
      const Eigen::Vector3f normal =
          length > 0.0f ? Eigen::Vector3f(sum / length) : Eigen::Vector3f::Zero();
      std::uint32_t index = 0;
      bool found = false;
      for (const auto& [n, i] : copies[v]) {
        if ((n - normal).squaredNorm() < 1e-10f) {
          index = i;
          found = true;
          break;
        }
      }
      if (!found) {
        index = static_cast<std::uint32_t>(outPositions.size());
        outPositions.push_back(positions[v]);
        outNormals.push_back(normal);
        copies[v].emplace_back(normal, index);
      }
      outIndices[3 * f + k] = index;
    }
  }
  positions = std::move(outPositions);
  normals = std::move(outNormals);
  indices = std::move(outIndices);
}

void configure(Assimp::Importer& importer) {
  // Points and lines carry no surface: drop them.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

MeshResult convert(const aiScene* scene, const std::string& name, const MeshLimits& limits) {
  if (scene == nullptr || scene->mNumMeshes == 0) {
    return Error{name + ": contains no mesh"};
  }
  auto mesh = std::make_shared<MeshData>();
  mesh->source = name;
  std::size_t triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    triangles += scene->mMeshes[m]->mNumFaces;
  }
  if (triangles > limits.maxTriangles) {
    return Error{name + ": has " + std::to_string(triangles) +
                 " triangles, more than the limit of " + std::to_string(limits.maxTriangles)};
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if ((part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) {
      continue;
    }
    // Joined vertices are at most three per triangle; more means unused ones in bulk.
    if (mesh->positions.size() + part->mNumVertices > 3 * limits.maxTriangles) {
      return Error{name + ": has more than " + std::to_string(3 * limits.maxTriangles) +
                   " vertices, three times the triangle limit"};
    }
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Vector3f> normals;
    std::vector<std::uint32_t> indices;
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const Eigen::Vector3f position(p.x, p.y, p.z);
      if (!position.allFinite()) {
        return Error{name + ": vertex " + std::to_string(v) + " has a non-finite coordinate"};
      }
      positions.push_back(position);
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      if (part->HasNormals()) {
        const aiVector3D& n = part->mNormals[v];
        normal = Eigen::Vector3f(n.x, n.y, n.z);
      }
      normals.push_back(normal.allFinite() ? normal : Eigen::Vector3f::Zero());
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) {
        continue;
      }
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= part->mNumVertices) {
          return Error{name + ": face " + std::to_string(f) + " refers to a missing vertex"};
        }
        indices.push_back(face.mIndices[k]);
      }
    }
    if (!part->HasNormals()) {
      creaseNormals(positions, indices, normals);
    }
    const auto base = static_cast<std::uint32_t>(mesh->positions.size());
    mesh->positions.insert(mesh->positions.end(), positions.begin(), positions.end());
    mesh->normals.insert(mesh->normals.end(), normals.begin(), normals.end());
    for (const std::uint32_t i : indices) {
      mesh->indices.push_back(base + i);
    }
  }
  if (mesh->indices.empty()) {
    return Error{name + ": contains no triangles"};
  }
  double area = 0.0;
  for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
    const Eigen::Vector3f& a = mesh->positions[mesh->indices[t]];
    area += (mesh->positions[mesh->indices[t + 1]] - a)
                .cross(mesh->positions[mesh->indices[t + 2]] - a)
                .norm();
  }
  if (!(area > 0.0)) {
    return Error{name + ": all its triangles are degenerate: the mesh has no surface"};
  }
  mesh->keepBounds();
  return std::shared_ptr<const MeshData>(std::move(mesh));
}

MeshResult runImport(const std::function<MeshResult()>& import, const std::string& name,
                     const MeshLimits& limits) {
  return limits.import == MeshImport::InProcess ? import()
                                                : importInChildProcess(import, name, limits);
}

}  // namespace

Eigen::AlignedBox3f MeshData::bounds() const {
  if (!box.isEmpty()) {
    return box;
  }
  Eigen::AlignedBox3f worked;
  for (const Eigen::Vector3f& p : positions) {
    worked.extend(p);
  }
  return worked;
}

void MeshData::keepBounds() {
  box.setEmpty();
  box = bounds();
}

char defaultUpAxis(const std::string& source) {
  std::string ext = std::filesystem::path(source).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb" || ext == ".dae" || ext == ".zae" ? 'y' : 'z';
}

std::uint64_t importMemoryFor(std::uintmax_t fileBytes, const MeshLimits& limits) {
  const std::uint64_t perByte =
      fileBytes > (UINT64_MAX - kMeshImportBaseBytes) / kMeshImportBytesPerFileByte
          ? UINT64_MAX
          : kMeshImportBaseBytes + kMeshImportBytesPerFileByte * fileBytes;
  return std::min(limits.maxImportMemoryBytes, perByte);
}

Result<std::shared_ptr<const MeshData>> loadMesh(const std::string& path, const MeshLimits& given) {
  ROTVIZ_TRY_ASSIGN(const std::uintmax_t size,
                    checkInputFile(path, given.maxFileBytes, "mesh file"));
  if (size == 0) {
    return Error{path + ": the file is empty"};
  }
  MeshLimits limits = given;
  limits.maxImportMemoryBytes = importMemoryFor(size, given);
  return runImport(
      [&path, &limits] {
        Assimp::Importer importer;
        configure(importer);
        const Result<const aiScene*> scene = process(importer, importer.ReadFile(path, kReadFlags),
                                                     path, [&path] { return fileHead(path); });
        return scene ? convert(*scene, path, limits) : MeshResult(scene.error());
      },
      path, limits);
}

MeshStore::MeshStore(MeshLimits limits) : limits_(limits) {}

Result<std::shared_ptr<const MeshData>> MeshStore::load(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  Key key{path, error ? 0 : size, std::filesystem::last_write_time(path, error),
          limits_.maxTriangles};
  const bool cacheable = !error;
  if (cacheable) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [entryKey, mesh] : entries_) {
      if (entryKey == key) {
        return mesh;
      }
    }
  }
  Result<std::shared_ptr<const MeshData>> mesh = loadMesh(path, limits_);
  if (mesh.ok() && cacheable) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() == kKept) {
      entries_.pop_front();
    }
    entries_.emplace_back(std::move(key), *mesh);
  }
  return mesh;
}

Result<std::shared_ptr<const MeshData>> loadMeshFromMemory(std::string_view bytes,
                                                           const std::string& formatHint,
                                                           const std::string& name,
                                                           const MeshLimits& given) {
  MeshLimits limits = given;
  limits.maxImportMemoryBytes = importMemoryFor(bytes.size(), given);
  if (bytes.empty()) {
    return Error{name + ": the file is empty"};
  }
  if (bytes.size() > limits.maxFileBytes) {
    return Error{name + ": " + std::to_string(bytes.size()) +
                 " bytes, more than the mesh file limit of " + std::to_string(limits.maxFileBytes)};
  }
  return runImport(
      [bytes, &formatHint, &name, &limits] {
        Assimp::Importer importer;
        configure(importer);
        const Result<const aiScene*> scene = process(
            importer,
            importer.ReadFileFromMemory(bytes.data(), bytes.size(), kReadFlags, formatHint.c_str()),
            name, [bytes] { return std::string(bytes.substr(0, kMessageCheckBytes)); });
        return scene ? convert(*scene, name, limits) : MeshResult(scene.error());
      },
      name, limits);
}

std::shared_ptr<const MeshData> wedgeMesh() {
  static const std::shared_ptr<const MeshData> wedge = [] {
    // Embedded and known good: no child process needed.
    MeshLimits limits;
    limits.import = MeshImport::InProcess;
    Result<std::shared_ptr<const MeshData>> mesh =
        loadMeshFromMemory(embedded::wedgeObj(), "obj", "assets/wedge.obj", limits);
    assert(mesh.ok() && "the embedded wedge must load");
    return *mesh;
  }();
  return wedge;
}

}  // namespace rotviz

#include "rotviz/scene/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "rotviz_scene_embedded.hpp"

namespace rotviz {
namespace {

// Read as the file has it (only triangulated), so that the vertices can be checked before
// later steps merge or drop the non-finite ones; then the rest of the processing.
constexpr unsigned kReadFlags = aiProcess_ValidateDataStructure | aiProcess_Triangulate;
constexpr unsigned kProcessFlags = aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                                   aiProcess_SortByPType | aiProcess_PreTransformVertices;

// Error when a vertex of the file as read is NaN or infinite.
Result<bool> checkFinite(const aiScene* scene, const std::string& name) {
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return Error{name + ": vertex " + std::to_string(v) + " has a non-finite coordinate"};
      }
    }
  }
  return true;
}

// Reads with kReadFlags, checks, then applies kProcessFlags.
const aiScene* process(Assimp::Importer& importer, const aiScene* scene, const std::string& name,
                       std::string* error) {
  if (scene == nullptr) {
    *error = name + ": cannot load mesh: " + importer.GetErrorString();
    return nullptr;
  }
  if (Result<bool> finite = checkFinite(scene, name); !finite) {
    *error = finite.error().message;
    return nullptr;
  }
  const aiScene* processed = importer.ApplyPostProcessing(kProcessFlags);
  if (processed == nullptr) {
    *error = name + ": cannot process mesh: " + importer.GetErrorString();
  }
  return processed;
}

void configure(Assimp::Importer& importer) {
  // Smooth normals across edges below 30°, so that a prism stays faceted and a scanned
  // surface looks smooth.
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 30.0f);
  // Points and lines carry no surface: drop them.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

Result<std::shared_ptr<const MeshData>> convert(const aiScene* scene, const std::string& name,
                                                const MeshLimits& limits) {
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
    const auto base = static_cast<std::uint32_t>(mesh->positions.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const Eigen::Vector3f position(p.x, p.y, p.z);
      if (!position.allFinite()) {
        return Error{name + ": vertex " + std::to_string(v) + " has a non-finite coordinate"};
      }
      mesh->positions.push_back(position);
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      if (part->HasNormals()) {
        const aiVector3D& n = part->mNormals[v];
        normal = Eigen::Vector3f(n.x, n.y, n.z);
      }
      mesh->normals.push_back(normal.allFinite() ? normal : Eigen::Vector3f::Zero());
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
        mesh->indices.push_back(base + face.mIndices[k]);
      }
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
  return std::shared_ptr<const MeshData>(std::move(mesh));
}

}  // namespace

Eigen::AlignedBox3f MeshData::bounds() const {
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& p : positions) {
    box.extend(p);
  }
  return box;
}

Result<std::shared_ptr<const MeshData>> loadMesh(const std::string& path,
                                                 const MeshLimits& limits) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    return Error{path + ": no such file"};
  }
  if (!std::filesystem::is_regular_file(status)) {
    return Error{path + ": not a regular file"};
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) {
    return Error{path + ": cannot read: " + error.message()};
  }
  if (size == 0) {
    return Error{path + ": the file is empty"};
  }
  if (size > limits.maxFileBytes) {
    return Error{path + ": " + std::to_string(size) + " bytes, more than the mesh file limit of " +
                 std::to_string(limits.maxFileBytes)};
  }
  Assimp::Importer importer;
  configure(importer);
  std::string failure;
  const aiScene* scene = process(importer, importer.ReadFile(path, kReadFlags), path, &failure);
  if (scene == nullptr) {
    return Error{failure};
  }
  return convert(scene, path, limits);
}

Result<std::shared_ptr<const MeshData>> loadMeshFromMemory(std::string_view bytes,
                                                           const std::string& formatHint,
                                                           const std::string& name,
                                                           const MeshLimits& limits) {
  if (bytes.empty()) {
    return Error{name + ": the file is empty"};
  }
  if (bytes.size() > limits.maxFileBytes) {
    return Error{name + ": " + std::to_string(bytes.size()) +
                 " bytes, more than the mesh file limit of " + std::to_string(limits.maxFileBytes)};
  }
  Assimp::Importer importer;
  configure(importer);
  std::string error;
  const aiScene* scene = process(
      importer,
      importer.ReadFileFromMemory(bytes.data(), bytes.size(), kReadFlags, formatHint.c_str()), name,
      &error);
  if (scene == nullptr) {
    return Error{error};
  }
  return convert(scene, name, limits);
}

std::shared_ptr<const MeshData> wedgeMesh() {
  static const std::shared_ptr<const MeshData> wedge = [] {
    Result<std::shared_ptr<const MeshData>> mesh =
        loadMeshFromMemory(embedded::wedgeObj(), "obj", "assets/wedge.obj");
    assert(mesh.ok() && "the embedded wedge must load");
    return *mesh;
  }();
  return wedge;
}

}  // namespace rotviz

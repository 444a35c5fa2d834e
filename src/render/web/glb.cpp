// The still figure as a glTF 2.0 binary, through tinygltf: each part of the figure a node with
// the surfaces the draw list gives it, in world coordinates, and its material.
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "draw_list.hpp"
#include "geometry.hpp"
#include "plan.hpp"
#include "rotviz/base/limits.hpp"
#include "rotviz/core/version.hpp"
#include "rotviz/render/web.hpp"

namespace rotviz::render {
namespace {

const ContextLimits kGlbLimits{kMaxImageSide, kMaxSamples, "glTF"};

// glTF's colours are linear; rotviz's are sRGB.
double linear(float srgb) {
  const double c = srgb;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// An item's surface in world coordinates: positions, unit normals, triangles (wound
// counter-clockwise from outside also under a mirroring pose).
struct WorldSurface {
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<std::uint32_t> indices;
};

WorldSurface worldSurface(const DrawItem& item) {
  WorldSurface out;
  const Eigen::Matrix4d& model = item.model;
  const Eigen::Matrix3d linearPart = model.block<3, 3>(0, 0);
  Eigen::Matrix3d cofactor;
  cofactor.col(0) = linearPart.col(1).cross(linearPart.col(2));
  cofactor.col(1) = linearPart.col(2).cross(linearPart.col(0));
  cofactor.col(2) = linearPart.col(0).cross(linearPart.col(1));
  const auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    const Eigen::Vector3d world = (model * p.homogeneous()).head<3>();
    Eigen::Vector3d normal = cofactor * n;
    normal = normal.norm() > 0.0 ? normal.normalized() : Eigen::Vector3d::UnitZ();
    for (int k = 0; k < 3; ++k) {
      out.positions.push_back(static_cast<float>(world[k]));
      out.normals.push_back(static_cast<float>(normal[k]));
    }
  };
  if (item.shape == Shape::Mesh) {
    for (std::size_t v = 0; v < item.mesh->positions.size(); ++v) {
      add(item.mesh->positions[v].cast<double>(), item.mesh->normals[v].cast<double>());
    }
    out.indices = item.mesh->indices;
  } else {
    const SurfaceMesh& mesh = item.shape == Shape::Tube ? *item.tube : unitShape(item.shape);
    for (std::size_t v = 0; v + 5 < mesh.vertices.size(); v += 6) {
      const float* f = &mesh.vertices[v];
      add(Eigen::Vector3d(f[0], f[1], f[2]), Eigen::Vector3d(f[3], f[4], f[5]));
    }
    out.indices = mesh.indices;
  }
  if (linearPart.determinant() < 0.0) {
    for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) {
      std::swap(out.indices[t + 1], out.indices[t + 2]);
    }
  }
  return out;
}

class GlbBuilder {
 public:
  GlbBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = kVersionName;
    model_.buffers.emplace_back();
  }

  // The node of a part, made at its first item.
  int nodeOf(const std::string& part) {
    const std::string name = part.empty() ? "part" : part;
    const auto found = nodes_.find(name);
    if (found != nodes_.end()) {
      return found->second;
    }
    tinygltf::Node node;
    node.name = name;
    model_.nodes.push_back(node);
    const int index = static_cast<int>(model_.nodes.size() - 1);
    children_.push_back(index);
    return nodes_[name] = index;
  }

  void add(const DrawItem& item) {
    const WorldSurface surface = worldSurface(item);
    if (surface.indices.empty()) {
      return;
    }
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = accessor(surface.positions, true);
    primitive.attributes["NORMAL"] = accessor(surface.normals, false);
    primitive.indices = indexAccessor(surface.indices);
    primitive.material = materialOf(item.color, item.specular);
    const int node = nodeOf(item.part);
    if (model_.nodes[static_cast<std::size_t>(node)].mesh < 0) {
      tinygltf::Mesh mesh;
      mesh.name = model_.nodes[static_cast<std::size_t>(node)].name;
      model_.meshes.push_back(mesh);
      model_.nodes[static_cast<std::size_t>(node)].mesh =
          static_cast<int>(model_.meshes.size() - 1);
    }
    model_.meshes[static_cast<std::size_t>(model_.nodes[static_cast<std::size_t>(node)].mesh)]
        .primitives.push_back(primitive);
  }

  std::string finish(const Figure& figure, const DrawList& list, const RenderOptions& options) {
    // The root turns rotviz's z up to glTF's y up and holds the anchors and the labels.
    tinygltf::Node root;
    root.name = "rotviz";
    root.matrix = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};  // column-major
    root.children = children_;
    tinygltf::Value::Object anchors;
    for (const auto& [name, world] : figure.anchors) {
      anchors[name] = point(world);
    }
    tinygltf::Value::Array labels;
    const std::map<std::string, Anchor> placed =
        list.anchors(figure, options.width, options.height);
    for (const Label& label : figure.labels) {
      tinygltf::Value::Object entry;
      entry["name"] = tinygltf::Value(label.name);
      entry["text"] = tinygltf::Value(label.text);
      const auto found = placed.find(label.name);
      entry["tex"] = tinygltf::Value(found != placed.end() ? found->second.tex : std::string());
      entry["anchor"] = point(label.anchor);
      entry["color"] = tinygltf::Value(tinygltf::Value::Array{
          tinygltf::Value(double(label.color.r)), tinygltf::Value(double(label.color.g)),
          tinygltf::Value(double(label.color.b)), tinygltf::Value(double(label.color.a))});
      labels.emplace_back(entry);
    }
    tinygltf::Value::Object extras;
    extras["anchors"] = tinygltf::Value(anchors);
    extras["labels"] = tinygltf::Value(labels);
    extras["up"] = tinygltf::Value(std::string("z (turned to glTF's y by this node)"));
    root.extras = tinygltf::Value(extras);
    model_.nodes.push_back(root);
    tinygltf::Scene scene;
    scene.name = "rotviz figure";
    scene.nodes = {static_cast<int>(model_.nodes.size() - 1)};
    model_.scenes.push_back(scene);
    model_.defaultScene = 0;
    model_.buffers[0].data = bytes_;
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    writer.WriteGltfSceneToStream(&model_, out, false, true);
    return out.str();
  }

 private:
  static tinygltf::Value point(const Eigen::Vector3d& p) {
    return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(p.x()), tinygltf::Value(p.y()),
                                                  tinygltf::Value(p.z())});
  }

  int view(const void* data, std::size_t size, int target) {
    while (bytes_.size() % 4 != 0) {
      bytes_.push_back(0);
    }
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bytes_.size();
    v.byteLength = size;
    v.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    bytes_.insert(bytes_.end(), begin, begin + size);
    model_.bufferViews.push_back(v);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  int accessor(const std::vector<float>& values, bool bounds) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = values.size() / 3;
    a.type = TINYGLTF_TYPE_VEC3;
    if (bounds) {
      a.minValues = {values[0], values[1], values[2]};
      a.maxValues = a.minValues;
      for (std::size_t i = 0; i < values.size(); ++i) {
        a.minValues[i % 3] = std::min(a.minValues[i % 3], double(values[i]));
        a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(values[i]));
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  int indexAccessor(const std::vector<std::uint32_t>& indices) {
    tinygltf::Accessor a;
    a.bufferView = view(indices.data(), indices.size() * sizeof(std::uint32_t),
                        TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.count = indices.size();
    a.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  int materialOf(const Color& color, float specular) {
    const auto key = std::make_tuple(color.r, color.g, color.b, color.a, specular);
    const auto found = materials_.find(key);
    if (found != materials_.end()) {
      return found->second;
    }
    tinygltf::Material m;
    m.name = "material" + std::to_string(model_.materials.size());
    m.pbrMetallicRoughness.baseColorFactor = {linear(color.r), linear(color.g), linear(color.b),
                                              color.a};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 1.0 - 0.6 * specular;
    m.alphaMode = color.a < 1.0f ? "BLEND" : "OPAQUE";
    m.doubleSided = true;
    model_.materials.push_back(m);
    return materials_[key] = static_cast<int>(model_.materials.size() - 1);
  }

  tinygltf::Model model_;
  std::vector<unsigned char> bytes_;
  std::map<std::string, int> nodes_;
  std::vector<int> children_;
  std::map<std::tuple<float, float, float, float, float>, int> materials_;
};

}  // namespace

Result<std::string> writeGlb(const Figure& figure, const RenderOptions& options) {
  ROTVIZ_TRY_ASSIGN(SequencePlan plan, planSequence(
                                           kGlbLimits, 1, [&](int) { return figure; },
                                           [&](int) { return options.camera; }, options, {}));
  const DrawList list = buildDrawList(figure, plan, 0);
  GlbBuilder builder;
  for (const DrawItem& item : list.items) {
    // The casings are the PNG's rims round the strokes, drawn from the camera's side only: not
    // part of the figure's geometry.
    if (!item.casing) {
      builder.add(item);
    }
  }
  return builder.finish(figure, list, options);
}

}  // namespace rotviz::render

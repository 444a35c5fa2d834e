// The web page's data: the draw lists of the still and of the motion's frames as the JSON the
// viewer (viewer.js) reads. Geometry is written once and shared: the unit shapes and meshes as
// base64 float and index buffers, each tube as its path (the viewer sweeps it as geometry.cpp's
// tube() does), and each distinct item once, which the frames name by index.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "draw_list.hpp"
#include "geometry.hpp"
#include "plan.hpp"
#include "rotviz/base/base64.hpp"
#include "rotviz/base/json_text.hpp"
#include "rotviz/base/limits.hpp"
#include "rotviz/render/web.hpp"
#include "rotviz/scene/markup.hpp"
#include "web_page.hpp"

namespace rotviz::render {
namespace {

// The segments round a tube, as addTube makes them.
constexpr int kTubeSegments = 16;

// A label's or title's TeX as KaTeX takes it: the math inside the manifest's $…$.
std::string mathOf(const std::string& tex) {
  if (tex.size() >= 2 && tex.front() == '$' && tex.back() == '$') {
    return tex.substr(1, tex.size() - 2);
  }
  return tex;
}

std::string number(double value) {
  if (!std::isfinite(value)) {
    return "0";
  }
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.7g", value);
  return buffer.data();
}

template <typename Range>
std::string numbers(const Range& values) {
  std::string out = "[";
  bool first = true;
  for (const auto value : values) {
    out += (first ? "" : ",") + number(static_cast<double>(value));
    first = false;
  }
  return out + "]";
}

std::string matrixJson(const Eigen::Matrix4d& m) {  // column-major, as three.js reads it
  return numbers(std::vector<double>(m.data(), m.data() + 16));
}

std::string colorJson(const Color& c) {
  return numbers(std::array<float, 4>{c.r, c.g, c.b, c.a});
}

template <typename T>
std::string bufferOf(const std::vector<T>& values) {
  return "\"" +
         base64(std::string_view(reinterpret_cast<const char*>(values.data()),
                                 values.size() * sizeof(T))) +
         "\"";
}

// The viewer's flags of an item.
enum ItemFlag : unsigned {
  kOutline = 1,
  kXray = 2,
  kCasing = 4,
  kEmphasised = 8,
  kDisc = 16,
};

class DataWriter {
 public:
  explicit DataWriter(const RenderOptions& options) : options_(options) {}

  // The frame's items and labels, as {"items": [...], "labels": [...]}.
  std::string frame(const Figure& figure, const DrawList& list) {
    std::string items = "[";
    for (const DrawItem& item : list.items) {
      items += (items.size() > 1 ? "," : "") + std::to_string(itemIndex(item));
    }
    items += "]";
    const std::map<std::string, Anchor> anchors =
        list.anchors(figure, options_.width, options_.height);
    std::string labels = "[";
    for (const PlacedLabel& placed : list.labels) {
      const Label& label = *placed.label;
      const auto found = anchors.find(label.name);
      if (found == anchors.end() || !found->second.textBox) {
        continue;
      }
      const Anchor& anchor = found->second;
      labels +=
          std::string(labels.size() > 1 ? "," : "") + "{\"name\":" + jsonString(label.name) +
          ",\"text\":" + jsonString(label.text) + ",\"tex\":" + jsonString(mathOf(anchor.tex)) +
          ",\"anchor\":" +
          numbers(std::array<double, 3>{anchor.world.x(), anchor.world.y(), anchor.world.z()}) +
          ",\"pixel\":" + numbers(std::array<double, 2>{anchor.pixel.x(), anchor.pixel.y()}) +
          ",\"box\":" + numbers(*anchor.textBox) + ",\"color\":" + colorJson(label.color) +
          ",\"halo\":" + colorJson(label.halo) + ",\"drawn\":" + (label.drawn ? "true" : "false") +
          "}";
    }
    labels += "]";
    return "{\"items\":" + items + ",\"labels\":" + labels + "}";
  }

  [[nodiscard]] std::string tables() const {
    std::string out = "\"geometries\":[";
    for (std::size_t i = 0; i < geometries_.size(); ++i) {
      out += (i > 0 ? "," : "") + geometries_[i];
    }
    out += "],\"paths\":[";
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      out += (i > 0 ? "," : "") + paths_[i];
    }
    out += "],\"items\":[";
    for (std::size_t i = 0; i < items_.size(); ++i) {
      out += (i > 0 ? "," : "") + items_[i];
    }
    return out + "]";
  }

 private:
  std::size_t geometryOf(const std::vector<float>& positions, const std::vector<float>& normals,
                         const std::vector<std::uint32_t>& indices,
                         const std::vector<std::uint32_t>& edges) {
    geometries_.push_back("{\"p\":" + bufferOf(positions) + ",\"n\":" + bufferOf(normals) +
                          ",\"i\":" + bufferOf(indices) + ",\"e\":" + bufferOf(edges) + "}");
    return geometries_.size() - 1;
  }

  std::size_t surfaceGeometry(const SurfaceMesh& mesh) {
    std::vector<float> positions;
    std::vector<float> normals;
    for (std::size_t v = 0; v + 5 < mesh.vertices.size(); v += 6) {
      positions.insert(positions.end(), mesh.vertices.begin() + static_cast<std::ptrdiff_t>(v),
                       mesh.vertices.begin() + static_cast<std::ptrdiff_t>(v + 3));
      normals.insert(normals.end(), mesh.vertices.begin() + static_cast<std::ptrdiff_t>(v + 3),
                     mesh.vertices.begin() + static_cast<std::ptrdiff_t>(v + 6));
    }
    return geometryOf(positions, normals, mesh.indices, {});
  }

  std::size_t shapeGeometry(Shape shape) {
    const auto found = shapes_.find(shape);
    if (found != shapes_.end()) {
      return found->second;
    }
    return shapes_[shape] = surfaceGeometry(unitShape(shape));
  }

  std::size_t meshGeometry(const std::shared_ptr<const MeshData>& mesh) {
    const auto found = meshes_.find(mesh.get());
    if (found != meshes_.end()) {
      return found->second;
    }
    std::vector<float> positions;
    std::vector<float> normals;
    for (std::size_t v = 0; v < mesh->positions.size(); ++v) {
      const Eigen::Vector3f& p = mesh->positions[v];
      const Eigen::Vector3f& n = mesh->normals[v];
      positions.insert(positions.end(), {p.x(), p.y(), p.z()});
      normals.insert(normals.end(), {n.x(), n.y(), n.z()});
    }
    kept_.push_back(mesh);
    return meshes_[mesh.get()] = geometryOf(positions, normals, mesh->indices,
                                            featureEdges(*mesh, kOutlineCreaseDeg));
  }

  // A tube's path: the centres of its rings, which are every (segments + 1)-th vertex's ring.
  std::size_t pathOf(const SurfaceMesh& tube, double& radius) {
    const std::size_t ring = kTubeSegments + 1;
    const std::size_t rings = tube.vertices.size() / 6 / ring;
    std::vector<float> points;
    radius = 0.0;
    for (std::size_t r = 0; r < rings; ++r) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (std::size_t s = 0; s < kTubeSegments; ++s) {
        const float* v = &tube.vertices[(r * ring + s) * 6];
        centre += Eigen::Vector3d(v[0], v[1], v[2]);
      }
      centre /= kTubeSegments;
      const float* v = &tube.vertices[r * ring * 6];
      radius = std::max(radius, (Eigen::Vector3d(v[0], v[1], v[2]) - centre).norm());
      points.insert(points.end(), {static_cast<float>(centre.x()), static_cast<float>(centre.y()),
                                   static_cast<float>(centre.z())});
    }
    std::string json = bufferOf(points);
    const auto found = pathIndex_.find(json);
    if (found != pathIndex_.end()) {
      return found->second;
    }
    paths_.push_back(json);
    return pathIndex_[json] = paths_.size() - 1;
  }

  std::size_t itemIndex(const DrawItem& item) {
    std::string json = "{";
    if (item.shape == Shape::Tube) {
      double radius = 0.0;
      const std::size_t path = pathOf(*item.tube, radius);
      json += "\"path\":" + std::to_string(path) + ",\"r\":" + number(radius);
    } else {
      const std::size_t geometry =
          item.shape == Shape::Mesh ? meshGeometry(item.mesh) : shapeGeometry(item.shape);
      json += "\"g\":" + std::to_string(geometry) + ",\"m\":" + matrixJson(item.model);
    }
    unsigned flags = (item.outline ? kOutline : 0U) | (item.xray ? kXray : 0U) |
                     (item.casing ? kCasing : 0U) | (item.emphasised ? kEmphasised : 0U) |
                     (item.shape == Shape::Disc ? kDisc : 0U);
    json += ",\"c\":" + colorJson(item.color) + ",\"s\":" + number(item.specular) +
            ",\"f\":" + std::to_string(flags) + "}";
    const auto found = itemIndex_.find(json);
    if (found != itemIndex_.end()) {
      return found->second;
    }
    items_.push_back(json);
    return itemIndex_[json] = items_.size() - 1;
  }

  const RenderOptions& options_;
  std::vector<std::string> geometries_;
  std::vector<std::string> paths_;
  std::vector<std::string> items_;
  std::map<Shape, std::size_t> shapes_;
  std::map<const MeshData*, std::size_t> meshes_;
  std::vector<std::shared_ptr<const MeshData>> kept_;
  std::map<std::string, std::size_t> pathIndex_;
  std::map<std::string, std::size_t> itemIndex_;
};

// The point the reader turns the figure about: the middle of what the still draws, in the world.
Eigen::Vector3d centreOf(const DrawList& list) {
  Eigen::AlignedBox3d box;
  for (const DrawItem& item : list.items) {
    if (item.shape == Shape::Tube) {
      box.extend(item.bounds);
      continue;
    }
    if (item.bounds.isEmpty()) {
      continue;
    }
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d c =
          item.bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
      box.extend((item.model * c.homogeneous()).hnormalized());
    }
  }
  return box.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(box.center());
}

const ContextLimits kWebLimits{kMaxImageSide, kMaxSamples, "web"};

}  // namespace

std::string jsonString(std::string_view text) {
  return jsonText(text, true);
}

Result<std::string> webPageData(const WebPage& page) {
  const RenderOptions& options = page.options;
  DataWriter writer(options);
  ROTVIZ_TRY_ASSIGN(SequencePlan still, planSequence(
                                            kWebLimits, 1, [&](int) { return page.still; },
                                            [&](int) { return options.camera; }, options, {}));
  const DrawList stillList = buildDrawList(page.still, still, 0);
  const Framing& stillFraming = still.framing(0);
  std::string out = "{\"version\":1,\"width\":" + std::to_string(options.width) +
                    ",\"height\":" + std::to_string(options.height) +
                    ",\"background\":" + colorJson(options.background) +
                    ",\"outlinePx\":" + number(options.outlinePx * options.height / 1200.0) +
                    ",\"tubeSegments\":" + std::to_string(kTubeSegments);
  const Eigen::Vector3d centre = centreOf(stillList);
  out += ",\"centre\":" + numbers(std::array<double, 3>{centre.x(), centre.y(), centre.z()});
  out += ",\"still\":{\"view\":" + matrixJson(stillFraming.view) +
         ",\"projection\":" + matrixJson(stillFraming.projection) +
         ",\"frame\":" + writer.frame(page.still, stillList) + "}";
  if (page.motion && page.motion->frames.size() > 1) {
    const WebMotion& motion = *page.motion;
    const int n = static_cast<int>(motion.frames.size());
    std::vector<int> all(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      all[static_cast<std::size_t>(k)] = k;
    }
    ROTVIZ_TRY_ASSIGN(
        SequencePlan plan,
        planSequence(
            kWebLimits, n, [&](int k) { return motion.frames[static_cast<std::size_t>(k)]; },
            [&](int) { return options.camera; }, options, all));
    std::string frames = "[";
    std::string first;
    bool moves = false;  // whether any frame differs from the first: else no slider
    for (int k = 0; k < n; ++k) {
      const Figure& figure = motion.frames[static_cast<std::size_t>(k)];
      const std::string frame = writer.frame(figure, buildDrawList(figure, plan, k));
      first = k == 0 ? frame : first;
      moves = moves || frame != first;
      frames += (k > 0 ? "," : "") + frame;
    }
    frames += "]";
    const Framing& framing = plan.framing(0);
    if (moves) {
      out += ",\"motion\":{\"view\":" + matrixJson(framing.view) +
             ",\"projection\":" + matrixJson(framing.projection) +
             ",\"fps\":" + number(motion.fps) + ",\"played\":" + numbers(motion.played) +
             ",\"frames\":" + frames + "}";
    }
  }
  if (page.title) {
    out += ",\"title\":{\"text\":" + jsonString(page.title->text) +
           ",\"tex\":" + jsonString(mathOf(titleTex(page.title->text))) +
           ",\"band\":" + number(page.title->bandPx) + ",\"px\":" + number(page.title->fontPx) +
           ",\"color\":" + colorJson(page.title->color) + "}";
  }
  return out + "," + writer.tables() + "}";
}

}  // namespace rotviz::render

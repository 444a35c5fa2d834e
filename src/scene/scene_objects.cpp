// A scene's own objects (vectors, points, labels, discs, arcs, triads, meshes) as figure
// primitives, in the theme's colours unless given.
#include <cmath>

#include "figure_parts.hpp"
#include "rotviz/scene/scene_file.hpp"

namespace rotviz {

void addSceneObjects(Figure& figure, const std::vector<SceneObject>& objects,
                     const Eigen::Matrix3d& pose, const FigureOptions& options, double unit,
                     bool poseMoves) {
  const Palette& palette = paletteFor(options.theme);
  int index = 0;
  for (const SceneObject& o : objects) {
    const std::string name = "object" + std::to_string(index++);
    const Eigen::Matrix3d m = o.transformed ? pose : Eigen::Matrix3d::Identity();
    const bool moves = o.transformed && poseMoves;
    const double det = m.determinant();
    const auto label = [&](const std::string& text, const Eigen::Vector3d& anchor,
                           const Eigen::Vector3d& away, const Color& color) {
      // The scene's own labels stay with `"labels": false`, which turns off the built-in
      // ones (v_i, v_f, the axis, θ, the coordinate axes): a user who wrote a label wants it.
      if (!text.empty()) {
        figure.labels.push_back(Label{"label:" + name, text, anchor, away, color, o.tex});
      }
    };
    switch (o.kind) {
      case SceneObject::Kind::Vector: {
        const Color color = o.color.value_or(o.transformed ? palette.vf : palette.vi);
        Arrow arrow{m * o.from, m * o.to, color, 0.012 * unit * o.lineWidth};
        arrow.moves = moves;
        figure.arrows.push_back(arrow);
        label(o.label, m * o.to, m * o.from, color);
        figure.anchors[name + "_tip"] = m * o.to;
        break;
      }
      case SceneObject::Kind::Point: {
        const Color color = o.color.value_or(palette.arc);
        figure.points.push_back(Point{m * o.at, o.size > 0.0 ? o.size : 0.03 * unit, color, moves});
        label(o.label, m * o.at, Eigen::Vector3d::Zero(), color);
        figure.anchors[name] = m * o.at;
        break;
      }
      case SceneObject::Kind::Label:
        label(o.label, m * o.at, Eigen::Vector3d::Zero(), o.color.value_or(palette.arc));
        break;
      case SceneObject::Kind::Disc: {
        Disc disc{m * o.at, (m * o.normal).normalized(), o.size > 0.0 ? o.size : unit,
                  o.color.value_or(palette.mirror)};
        disc.moves = moves;
        figure.discs.push_back(disc);
        break;
      }
      case SceneObject::Kind::Arc: {
        // A mirror reverses the sense of turning: the image arc turns the other way about the
        // image axis.
        const Eigen::Vector3d axis = (det < 0.0 ? -1.0 : 1.0) * (m * o.normal).normalized();
        const Color color = o.color.value_or(palette.arc);
        Arc arc{
            m * o.at, axis, m * o.start, std::abs(o.angleRad), color, 0.006 * unit * o.lineWidth};
        if (o.angleRad < 0.0) {
          arc.axis = -arc.axis;
        }
        arc.moves = moves;
        figure.arcs.push_back(arc);
        const Eigen::Vector3d middle =
            arc.center + rodrigues(1, arc.axis, 0.5 * arc.angleRad) * (arc.start - arc.center);
        label(o.label, middle, arc.center, color);
        break;
      }
      case SceneObject::Kind::Triad: {
        const double length = o.size > 0.0 ? o.size : 0.3 * unit;
        for (int k = 0; k < 3; ++k) {
          Arrow arrow{m * o.at, m * (o.at + length * Eigen::Vector3d::Unit(k)), palette.triad[k],
                      0.006 * unit * o.lineWidth};
          if (o.color) {
            arrow.color = *o.color;
          }
          arrow.moves = moves;
          figure.arrows.push_back(arrow);
        }
        label(o.label, m * o.at, m * (o.at + Eigen::Vector3d::Constant(length)),
              o.color.value_or(palette.arc));
        break;
      }
      case SceneObject::Kind::Mesh: {
        if (!o.mesh) {
          break;
        }
        Color color = o.color.value_or(o.transformed ? palette.bodyAfter : palette.bodyBefore);
        color.a = static_cast<float>(o.opacity);
        Eigen::Affine3d transform = Eigen::Affine3d::Identity();
        transform.linear() = m * o.scale;
        MeshInstance mesh{o.mesh, transform, color, true};
        mesh.moves = moves;
        figure.meshes.push_back(mesh);
        break;
      }
    }
  }
}

Result<bool> loadSceneMeshes(SceneFile& scene, MeshStore& meshes) {
  for (SceneObject& o : scene.objects) {
    if (o.kind == SceneObject::Kind::Mesh && !o.mesh) {
      Result<std::shared_ptr<const MeshData>> mesh = meshes.load(o.file);
      if (!mesh) {
        return Error{scene.name + ": " + o.fileKey + ": " + mesh.error().message};
      }
      o.mesh = *mesh;
    }
  }
  for (SceneFile& panel : scene.panels) {
    if (Result<bool> ok = loadSceneMeshes(panel, meshes); !ok) {
      return ok;
    }
  }
  return true;
}

}  // namespace rotviz

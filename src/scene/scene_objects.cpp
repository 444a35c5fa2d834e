// A scene's own objects (vectors, points, labels, discs, arcs, triads, meshes) as figure
// primitives, in the theme's colours unless given.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "figure_parts.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/scene_file.hpp"

namespace rotviz {

namespace {

// The symbol a label names: its markup up to the first space or `=` ("\theta_1" of
// "\theta_1 = 90\deg").
std::string_view namedSymbol(std::string_view text) {
  return text.substr(0, std::min(text.find(' '), text.find('=')));
}

// A scene's own label for an angle (`\theta`, `\theta_2 = …`) stands instead of the built-in
// label for the same angle, not beside it.
void replaceBuiltInAngles(Figure& figure) {
  std::vector<std::string> own;  // copies: erasing moves the labels' strings
  for (const Label& label : figure.labels) {
    if (label.name.starts_with("label:object") && label.text.starts_with("\\theta")) {
      own.emplace_back(namedSymbol(label.text));
    }
  }
  if (own.empty()) {
    return;
  }
  std::erase_if(figure.labels, [&](const Label& label) {
    return label.name.starts_with("label:theta") &&
           std::find(own.begin(), own.end(), namedSymbol(label.text)) != own.end();
  });
}

}  // namespace

std::string productName(const std::vector<int>& factors) {
  if (factors.empty()) {
    return "T";
  }
  std::string name;
  for (const int k : factors) {
    name += (name.empty() ? "T" : " T") + std::to_string(k);
  }
  return name;
}

Result<void> checkObjectFactors(const SceneFile& scene, const Composition& rotation) {
  const std::size_t count = rotation.steps.size();
  for (const SceneObject& o : scene.objects) {
    for (const int k : o.factors) {
      if (static_cast<std::size_t>(k) > count) {
        return errorAt(scene.name, o.transformKey,
                       "\"" + productName(o.factors) + "\" names T" + std::to_string(k) +
                           ", but the rotation has " + std::to_string(count) +
                           (count == 1 ? " factor" : " factors"));
      }
    }
  }
  return {};
}

namespace {

// objectPose with the motion the figure plays (playedMotion) made once for all the objects.
Eigen::Matrix3d poseOf(const SceneObject& o, const Composition& rotation, const Composition& played,
                       double t, FigureKind kind) {
  if (!o.transformed) {
    return Eigen::Matrix3d::Identity();
  }
  const std::size_t count = rotation.steps.size();
  // The product as written, the rightmost factor acting first.
  Eigen::Matrix3d product = Eigen::Matrix3d::Identity();
  for (const int k : o.factors) {
    product = product * rotation.steps.at(static_cast<std::size_t>(k - 1)).transform.matrix();
  }
  if (o.factors.empty()) {
    product = rotation.result.matrix();
  }
  if (kind == FigureKind::Still || t >= 1.0) {
    return product;
  }
  if (o.factors.empty()) {
    return poseAt(played, t).matrix;
  }
  // T_K⋯T_1: the first K factors, in order.
  bool prefix = played.steps.size() == count;
  for (std::size_t i = 0; prefix && i < o.factors.size(); ++i) {
    prefix = o.factors[i] == static_cast<int>(o.factors.size() - i);
  }
  if (prefix) {
    const double reached = static_cast<double>(o.factors.size()) / static_cast<double>(count);
    return t >= reached ? product : poseAt(played, t).matrix;
  }
  Composition own;
  for (auto k = o.factors.rbegin(); k != o.factors.rend(); ++k) {
    own.steps.push_back(rotation.steps.at(static_cast<std::size_t>(*k - 1)));
  }
  own.result = Orthogonal::fromTrustedMatrix(product);
  return poseAt(own, t).matrix;
}

}  // namespace

Eigen::Matrix3d objectPose(const SceneObject& o, const Composition& rotation,
                           const FigureOptions& options, double t, FigureKind kind) {
  return poseOf(o, rotation, playedMotion(rotation, options.steps), t, kind);
}

void addSceneObjects(Figure& figure, const std::vector<SceneObject>& objects,
                     const Composition& rotation, const FigureOptions& options, double unit,
                     double t, FigureKind kind) {
  const Palette& palette = paletteFor(options.theme);
  const Composition played = playedMotion(rotation, options.steps);
  int index = 0;
  for (const SceneObject& o : objects) {
    const std::string name = "object" + std::to_string(index++);
    const Eigen::Matrix3d m = poseOf(o, rotation, played, t, kind);
    const bool moves = o.transformed && kind == FigureKind::Frame;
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
        arrow.part = name;
        figure.arrows.push_back(arrow);
        label(o.label, m * o.to, m * o.from, color);
        figure.anchors[name + "_tip"] = m * o.to;
        break;
      }
      case SceneObject::Kind::Point: {
        const Color color = o.color.value_or(palette.arc);
        figure.points.push_back(Point{m * o.at, o.size > 0.0 ? o.size : 0.03 * unit, color, moves});
        figure.points.back().part = name;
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
        disc.part = name;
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
        arc.part = name;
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
          arrow.part = name + ":" + "xyz"[k];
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
        // Posed (turned upright, fitted or scaled, turned, moved), then carried.
        Eigen::Affine3d pose = Eigen::Affine3d::Identity();
        pose.translate(o.translate);
        pose.linear() = o.rotate;
        Eigen::Affine3d carried = Eigen::Affine3d::Identity();
        carried.linear() = m;
        MeshInstance mesh{o.mesh,
                          carried * pose * figure_parts::objectFit(*o.mesh, o.up, o.fit, o.scale),
                          color, true};
        mesh.moves = moves;
        mesh.part = name;
        figure.meshes.push_back(mesh);
        break;
      }
    }
  }
  replaceBuiltInAngles(figure);
}

Result<void> loadSceneMeshes(SceneFile& scene, MeshStore& meshes) {
  for (SceneObject& o : scene.objects) {
    if (o.kind == SceneObject::Kind::Mesh && !o.mesh) {
      Result<std::shared_ptr<const MeshData>> mesh = meshes.load(o.file);
      if (!mesh) {
        return errorAt(scene.name, o.fileKey, mesh.error().message);
      }
      o.mesh = *mesh;
    }
  }
  for (SceneFile& panel : scene.panels) {
    if (Result<void> ok = loadSceneMeshes(panel, meshes); !ok) {
      return ok;
    }
  }
  return {};
}

}  // namespace rotviz

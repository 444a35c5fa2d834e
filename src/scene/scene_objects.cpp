// A scene's own objects (vectors, points, labels, discs, arcs, triads, meshes) as figure
// primitives, in the theme's colours unless given.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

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

namespace {

// Adds one object's primitives to a figure: its shape as the pose `m` carries it, in the
// theme's colours unless it gives its own.
class ObjectPainter {
 public:
  ObjectPainter(Figure& figure, const SceneObject& o, const Palette& palette, double unit,
                const Eigen::Matrix3d& m, bool moves, std::string name)
      : figure_(figure),
        o_(o),
        palette_(palette),
        unit_(unit),
        m_(m),
        moves_(moves),
        name_(std::move(name)) {}

  void operator()(const SceneObject::Vector& v) {
    const Color color = o_.color.value_or(o_.transformed ? palette_.vf : palette_.vi);
    Arrow arrow{m_ * v.from, m_ * v.to, color, 0.012 * unit_ * v.lineWidth};
    arrow.moves = moves_;
    arrow.part = name_;
    figure_.arrows.push_back(arrow);
    label(v, m_ * v.to, m_ * v.from, color);
    figure_.anchors[name_ + "_tip"] = m_ * v.to;
  }
  void operator()(const SceneObject::Point& p) {
    const Color color = o_.color.value_or(palette_.arc);
    figure_.points.push_back(Point{m_ * p.at, p.size > 0.0 ? p.size : 0.03 * unit_, color, moves_});
    figure_.points.back().part = name_;
    label(p, m_ * p.at, Eigen::Vector3d::Zero(), color);
    figure_.anchors[name_] = m_ * p.at;
  }
  void operator()(const SceneObject::Label& l) {
    label(l, m_ * l.at, Eigen::Vector3d::Zero(), o_.color.value_or(palette_.arc));
  }
  void operator()(const SceneObject::Disc& d) {
    Disc disc{m_ * d.at, (m_ * d.normal).normalized(), d.size > 0.0 ? d.size : unit_,
              o_.color.value_or(palette_.mirror)};
    disc.moves = moves_;
    disc.part = name_;
    figure_.discs.push_back(disc);
  }
  void operator()(const SceneObject::Arc& a) {
    // A mirror reverses the sense of turning: the image arc turns the other way about the
    // image axis.
    const Eigen::Vector3d axis =
        (m_.determinant() < 0.0 ? -1.0 : 1.0) * (m_ * a.normal).normalized();
    const Color color = o_.color.value_or(palette_.arc);
    Arc arc{
        m_ * a.at, axis, m_ * a.start, std::abs(a.angleRad), color, 0.006 * unit_ * a.lineWidth};
    if (a.angleRad < 0.0) {
      arc.axis = -arc.axis;
    }
    arc.moves = moves_;
    arc.part = name_;
    figure_.arcs.push_back(arc);
    const Eigen::Vector3d middle =
        arc.center + rodrigues(1, arc.axis, 0.5 * arc.angleRad) * (arc.start - arc.center);
    label(a, middle, arc.center, color);
  }
  void operator()(const SceneObject::Triad& t) {
    const double length = t.size > 0.0 ? t.size : 0.3 * unit_;
    for (int k = 0; k < 3; ++k) {
      Arrow arrow{m_ * t.at, m_ * (t.at + length * Eigen::Vector3d::Unit(k)), palette_.triad[k],
                  0.006 * unit_ * t.lineWidth};
      if (o_.color) {
        arrow.color = *o_.color;
      }
      arrow.moves = moves_;
      arrow.part = name_ + ":" + "xyz"[k];
      figure_.arrows.push_back(arrow);
    }
    label(t, m_ * t.at, m_ * (t.at + Eigen::Vector3d::Constant(length)),
          o_.color.value_or(palette_.arc));
  }
  void operator()(const SceneObject::Mesh& mesh) {
    if (!mesh.data) {
      return;  // not loaded (loadSceneMeshes)
    }
    Color color = o_.color.value_or(o_.transformed ? palette_.bodyAfter : palette_.bodyBefore);
    color.a = static_cast<float>(mesh.opacity);
    // Posed (turned upright, fitted or scaled, turned, moved), then carried.
    Eigen::Affine3d pose = Eigen::Affine3d::Identity();
    pose.translate(mesh.translate);
    pose.linear() = mesh.rotate;
    Eigen::Affine3d carried = Eigen::Affine3d::Identity();
    carried.linear() = m_;
    MeshInstance instance{
        mesh.data,
        carried * pose * figure_parts::objectFit(*mesh.data, mesh.up, mesh.fit, mesh.scale), color,
        true};
    instance.moves = moves_;
    instance.part = name_;
    figure_.meshes.push_back(instance);
  }

 private:
  // The scene's own labels stay with `"labels": false`, which turns off the built-in ones (v_i,
  // v_f, the axis, θ, the coordinate axes): a user who wrote a label wants it.
  void label(const SceneObject::Lettered& lettered, const Eigen::Vector3d& anchor,
             const Eigen::Vector3d& away, const Color& color) {
    if (!lettered.label.empty()) {
      figure_.labels.push_back(
          Label{"label:" + name_, lettered.label, anchor, away, color, lettered.tex});
    }
  }

  Figure& figure_;
  const SceneObject& o_;
  const Palette& palette_;
  double unit_;
  Eigen::Matrix3d m_;
  bool moves_;
  std::string name_;
};

}  // namespace

void addSceneObjects(Figure& figure, const std::vector<SceneObject>& objects,
                     const Composition& rotation, const FigureOptions& options, double unit,
                     double t, FigureKind kind) {
  const Palette& palette = paletteFor(options.theme);
  const Composition played = playedMotion(rotation, options.steps);
  int index = 0;
  for (const SceneObject& o : objects) {
    const bool moves = o.transformed && kind == FigureKind::Frame;
    std::visit(ObjectPainter(figure, o, palette, unit, poseOf(o, rotation, played, t, kind), moves,
                             "object" + std::to_string(index++)),
               o.shape);
  }
  replaceBuiltInAngles(figure);
}

Result<void> loadSceneMeshes(SceneFile& scene, MeshStore& meshes) {
  for (SceneObject& o : scene.objects) {
    if (auto* m = std::get_if<SceneObject::Mesh>(&o.shape); m != nullptr && !m->data) {
      Result<std::shared_ptr<const MeshData>> mesh = meshes.load(m->file);
      if (!mesh) {
        return errorAt(scene.name, m->fileKey, mesh.error().message());
      }
      m->data = *mesh;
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

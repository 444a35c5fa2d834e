#include "rotviz/scene/animation.hpp"

#include <algorithm>
#include <cmath>

#include "figure_parts.hpp"

namespace rotviz {
namespace {

using namespace figure_parts;  // NOLINT(google-build-using-namespace)

// The motion of one factor at fraction s, exactly the factor's matrix at s = 1.
Eigen::Matrix3d stepMotion(const Orthogonal& step, double s) {
  return s >= 1.0 ? step.matrix() : interpolate(step, s);
}

}  // namespace

Result<Easing> parseEasing(const std::string& text) {
  if (text == "linear") {
    return Easing::Linear;
  }
  if (text == "smooth") {
    return Easing::Smooth;
  }
  return Error{"expected linear or smooth, got \"" + text + "\""};
}

Result<bool> Timeline::validate() const {
  if (motionFrames < 1) {
    return Error{"the number of frames must be at least 1, got " + std::to_string(motionFrames)};
  }
  if (holdStart < 0 || holdEnd < 0) {
    return Error{"hold frames cannot be negative"};
  }
  const long long total = static_cast<long long>(holdStart) + motionFrames + holdEnd;
  if (total > kMaxFrames) {
    return Error{"a sequence of " + std::to_string(total) + " frames exceeds the limit of " +
                 std::to_string(kMaxFrames) + " frames"};
  }
  return true;
}

double Timeline::parameter(int index) const {
  const int k = index - holdStart;
  double u = 0.0;
  if (k >= motionFrames) {
    u = loop ? static_cast<double>(motionFrames - 1) / motionFrames : 1.0;
  } else if (k > 0) {
    u = loop ? static_cast<double>(k) / motionFrames : static_cast<double>(k) / (motionFrames - 1);
  } else if (k == 0 && motionFrames == 1 && !loop) {
    u = 1.0;
  }
  if (easing == Easing::Smooth) {
    u = u * u * (3.0 - 2.0 * u);
  }
  return std::clamp(u, 0.0, 1.0);
}

double Timeline::progress(int index) const {
  const int total = totalFrames();
  if (loop) {
    return static_cast<double>(index) / total;
  }
  return total <= 1 ? 0.0 : static_cast<double>(index) / (total - 1);
}

Pose poseAt(const Composition& rotation, double t) {
  Pose pose;
  const std::size_t count = rotation.steps.size();
  if (count == 0) {
    pose.matrix = Eigen::Matrix3d::Identity();
    return pose;
  }
  t = std::clamp(t, 0.0, 1.0);
  if (t >= 1.0) {
    // Exactly T (not a product recomputed in another order), so that v_tip = T v_i at the end.
    pose.matrix = rotation.result.matrix();
    pose.step = count - 1;
    pose.stepFraction = 1.0;
    return pose;
  }
  const double scaled = t * static_cast<double>(count);
  pose.step = std::min(count - 1, static_cast<std::size_t>(scaled));
  pose.stepFraction = std::clamp(scaled - static_cast<double>(pose.step), 0.0, 1.0);
  Eigen::Matrix3d done = Eigen::Matrix3d::Identity();
  for (std::size_t i = 0; i < pose.step; ++i) {
    done = rotation.steps[i].transform.matrix() * done;
  }
  pose.matrix = stepMotion(rotation.steps[pose.step].transform, pose.stepFraction) * done;
  return pose;
}

Figure buildAnimationFrame(const Composition& rotation, const FigureOptions& options, double t) {
  Figure figure;
  const Palette& palette = paletteOf(options);
  const Orthogonal& result = rotation.result;
  const Eigen::Vector3d vi = figureVector(rotation, options.vector);
  const double length = vi.norm();
  const Pose pose = poseAt(rotation, t);
  const bool composite = rotation.steps.size() > 1;
  const auto label = [&](const std::string& name, const std::string& text,
                         const Eigen::Vector3d& anchor, const Eigen::Vector3d& awayFrom,
                         Color color) {
    addLabel(figure, options, name, text, anchor, awayFrom, color);
  };

  // What stays.
  addCoordinateAxes(figure, options, length);
  figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), vi, palette.vi, 0.012 * length});
  label("v_i", labelText(options.labels.vi, "v_i"), vi, Eigen::Vector3d::Zero(), palette.vi);
  figure.anchors["origin"] = Eigen::Vector3d::Zero();
  figure.anchors["vi_tip"] = vi;
  figure.anchors["vf_tip"] = result.apply(vi);
  figure.anchors["axis_tip"] = Eigen::Vector3d::Zero();
  if (result.axis()) {
    const Eigen::Vector3d tip = 1.25 * length * *result.axis();
    figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), tip, palette.axis, 0.014 * length});
    figure.anchors["axis_tip"] = tip;
    label("axis", labelText(options.labels.axis, result.isProper() ? "p" : "n"), tip,
          Eigen::Vector3d::Zero(), palette.axis);
  }
  for (std::size_t i = 0; i < rotation.steps.size(); ++i) {
    const Orthogonal& step = rotation.steps[i].transform;
    if (!step.axis()) {
      continue;
    }
    if (composite) {
      const Eigen::Vector3d tip = 1.1 * length * *step.axis();
      figure.arrows.push_back(
          Arrow{Eigen::Vector3d::Zero(), tip, palette.faintAxis, 0.006 * length});
      label("n_" + std::to_string(i + 1), "n_" + std::to_string(i + 1), tip,
            Eigen::Vector3d::Zero(), palette.faintAxis);
    }
    if (!step.isProper()) {
      figure.discs.push_back(
          Disc{Eigen::Vector3d::Zero(), *step.axis(), 1.15 * length, palette.mirror});
    }
  }
  const std::shared_ptr<const MeshData> body =
      options.showMesh ? (options.mesh ? options.mesh : wedgeMesh()) : nullptr;
  const Eigen::Affine3d placement = bodyPlacement(body ? *body : *wedgeMesh(), vi);
  if (body) {
    figure.meshes.push_back(MeshInstance{body, placement, palette.bodyBefore, true});
  }
  const bool improper = std::any_of(rotation.steps.begin(), rotation.steps.end(),
                                    [](const auto& s) { return !s.transform.isProper(); });
  if (improper) {
    addBodyTriad(figure, palette, placement, Eigen::Matrix3d::Identity(), length, false);
  }

  // What moves: each factor's arc so far (the path of its rotation part, from where the last
  // factor left v), for σ = −1 the drop through the mirror plane, then v and the body at P(t).
  Eigen::Vector3d start = vi;  // v where the factor begins
  for (std::size_t i = 0; i <= pose.step && i < rotation.steps.size(); ++i) {
    const Orthogonal& step = rotation.steps[i].transform;
    const double fraction = i < pose.step ? 1.0 : pose.stepFraction;
    const double swept = fraction * step.angleRad();
    if (step.axis() && fraction > 0.0) {
      const Eigen::Vector3d& n = *step.axis();
      const Eigen::Vector3d center = start.dot(n) * n;
      const double radius = (start - center).norm();
      if (radius > 1e-6 * length && swept > 1e-9) {
        Arc arc{center, n, start, swept, palette.arc, 0.006 * length};
        arc.moves = true;
        figure.arcs.push_back(arc);
        const Eigen::Vector3d middle = center + rodrigues(1, n, 0.5 * swept) * (start - center);
        if (i == pose.step) {
          figure.anchors["arc_mid"] = middle;
        }
        const std::string name = composite ? "theta_" + std::to_string(i + 1) : "theta";
        // A composition's factors are θ₁, θ₂, …; the angle text the options give is a single
        // rotation's.
        const std::string text =
            composite ? formatAngle(swept, options, "\\theta_" + std::to_string(i + 1))
                      : labelText(options.labels.angle, formatAngle(swept, options));
        label(name, text, middle, center, palette.arc);
      }
      if (!step.isProper()) {
        const Eigen::Vector3d turned = rodrigues(1, n, swept) * start;
        const Eigen::Vector3d now = stepMotion(step, fraction) * start;
        if ((turned - now).norm() > 1e-6 * length) {
          Arrow drop{turned, now, palette.arc, 0.004 * length};
          drop.moves = true;
          figure.arrows.push_back(drop);
        }
      }
    }
    start = step.apply(start);
  }
  const Eigen::Vector3d v = pose.matrix * vi;
  Arrow moving{Eigen::Vector3d::Zero(), v, palette.vf, 0.012 * length};
  moving.moves = true;
  figure.arrows.push_back(moving);
  label("v", t >= 1.0 ? labelText(options.labels.vf, "v_f") : "v", v, Eigen::Vector3d::Zero(),
        palette.vf);
  figure.anchors["v_tip"] = v;
  if (body) {
    Eigen::Affine3d moved = Eigen::Affine3d::Identity();
    moved.linear() = pose.matrix;
    MeshInstance after{body, moved * placement, palette.bodyAfter, true};
    after.moves = true;
    figure.meshes.push_back(after);
  }
  if (improper) {
    addBodyTriad(figure, palette, placement, pose.matrix, length, true);
  }
  return figure;
}

}  // namespace rotviz

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotviz/scene/figure.hpp"

namespace rotviz {
namespace {

constexpr double kPi = std::numbers::pi;

// The palette of the default figure: v_i and the body before it in cool tones, v_f and the body
// after in warm ones, so that the eye reads before → after; the axis red as in Tseng's figure.
constexpr Color kAxisGray{0.45f, 0.45f, 0.47f, 1.0f};
constexpr Color kViBlue{0.12f, 0.31f, 0.61f, 1.0f};
constexpr Color kVfOrange{0.90f, 0.38f, 0.0f, 1.0f};
constexpr Color kAxisRed{0.78f, 0.06f, 0.18f, 1.0f};
constexpr Color kFaintRed{0.78f, 0.06f, 0.18f, 0.35f};
constexpr Color kArcInk{0.22f, 0.22f, 0.25f, 1.0f};
constexpr Color kBodyBefore{0.62f, 0.72f, 0.86f, 0.42f};
constexpr Color kBodyAfter{0.99f, 0.79f, 0.50f, 1.0f};
constexpr Color kMirror{0.55f, 0.52f, 0.78f, 0.22f};
constexpr Color kTriad[3] = {
    {0.85f, 0.1f, 0.1f, 1.0f}, {0.1f, 0.6f, 0.15f, 1.0f}, {0.1f, 0.25f, 0.85f, 1.0f}};

std::string formatAngle(double radians) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "\\theta = %.2f\\deg", radians * 180.0 / kPi);
  return buffer;
}

// A unit vector perpendicular to n: n × e_k with e_k the basis vector least aligned with n.
Eigen::Vector3d perpendicularTo(const Eigen::Vector3d& n) {
  int k = 0;
  n.cwiseAbs().minCoeff(&k);
  return n.cross(Eigen::Vector3d::Unit(k)).normalized();
}

// Places a mesh as the wedge is placed: its box normalised onto the unit cube
// [0,1]×[−1,0]×[0,1] (the wedge's own), then turned so that the cube's diagonal (1,−1,1)
// lies along v and scaled to |v|.
Eigen::Affine3d bodyPlacement(const MeshData& mesh, const Eigen::Vector3d& v) {
  const Eigen::AlignedBox3f box = mesh.bounds();
  const double extent = box.sizes().maxCoeff();
  Eigen::Affine3d normalise = Eigen::Affine3d::Identity();
  normalise.scale(1.0 / extent);
  normalise.translate(-Eigen::Vector3d(box.min().x(), box.max().y(), box.min().z()));
  const Eigen::Vector3d diagonal(1.0, -1.0, 1.0);
  const Orthogonal align = Orthogonal::fromVectors(diagonal, v)->rotation;
  Eigen::Affine3d placement = Eigen::Affine3d::Identity();
  placement.linear() = align.matrix() * (v.norm() / std::sqrt(3.0));
  return placement * normalise;
}

}  // namespace

Eigen::Vector3d figureVector(const Composition& rotation,
                             const std::optional<Eigen::Vector3d>& requested) {
  if (rotation.steps.size() == 1 && rotation.steps.front().from) {
    return *rotation.steps.front().from;
  }
  if (requested) {
    return *requested;
  }
  Eigen::Vector3d v = Eigen::Vector3d(1.0, -1.0, 1.0) / std::sqrt(3.0);
  const auto& axis = rotation.result.axis();
  // A vector along the axis does not move: the figure would show nothing turning.
  if (axis && std::abs(axis->dot(v)) > std::cos(10.0 * kPi / 180.0)) {
    return perpendicularTo(*axis);
  }
  return v;
}

Figure buildRotationFigure(const Composition& rotation, const FigureOptions& options) {
  Figure figure;
  const Orthogonal& t = rotation.result;
  const Eigen::Vector3d vi = figureVector(rotation, options.vector);
  const Eigen::Vector3d vf = t.apply(vi);
  const double length = vi.norm();
  const auto label = [&](const std::string& name, const std::string& text,
                         const Eigen::Vector3d& anchor, const Eigen::Vector3d& awayFrom,
                         Color color) {
    if (options.showLabels) {
      figure.labels.push_back(Label{"label:" + name, text, anchor, awayFrom, color});
    }
  };

  // Coordinate axes through the origin, thin and neutral.
  const double axisLength = 1.3 * length;
  const char* axisNames[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    figure.arrows.push_back(
        Arrow{-0.3 * axisLength * e, axisLength * e, kAxisGray, 0.004 * length});
    label(axisNames[k], axisNames[k], axisLength * e, Eigen::Vector3d::Zero(), kAxisGray);
  }

  figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), vi, kViBlue, 0.012 * length});
  figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), vf, kVfOrange, 0.012 * length});
  label("v_i", "v_i", vi, Eigen::Vector3d::Zero(), kViBlue);
  label("v_f", "v_f", vf, Eigen::Vector3d::Zero(), kVfOrange);

  // Each factor's axis of a composition, faint.
  if (rotation.steps.size() > 1) {
    for (std::size_t i = 0; i < rotation.steps.size(); ++i) {
      const auto& axis = rotation.steps[i].transform.axis();
      if (axis) {
        const Eigen::Vector3d tip = 1.1 * length * *axis;
        figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), tip, kFaintRed, 0.006 * length});
        label("n_" + std::to_string(i + 1), "n_" + std::to_string(i + 1), tip,
              Eigen::Vector3d::Zero(), kFaintRed);
      }
    }
  }

  figure.anchors["origin"] = Eigen::Vector3d::Zero();
  figure.anchors["vi_tip"] = vi;
  figure.anchors["vf_tip"] = vf;
  figure.anchors["axis_tip"] = Eigen::Vector3d::Zero();
  if (t.axis()) {
    const Eigen::Vector3d& n = *t.axis();
    const Eigen::Vector3d tip = 1.25 * length * n;
    figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), tip, kAxisRed, 0.014 * length});
    figure.anchors["axis_tip"] = tip;
    // Tseng calls the unit axial rotational vector p; Dubeau's improper T(σ, n, θ) uses n.
    label("axis", t.isProper() ? "p" : "n", tip, Eigen::Vector3d::Zero(), kAxisRed);

    // The path of v_i's tip about the axis: the arc of the rotation part R(n, θ).
    const Eigen::Vector3d center = vi.dot(n) * n;
    const double radius = (vi - center).norm();
    if (radius > 1e-6 * length && t.angleRad() > 1e-9) {
      figure.arcs.push_back(Arc{center, n, vi, t.angleRad(), kArcInk, 0.006 * length});
      const Eigen::Vector3d middle = center + rodrigues(1, n, 0.5 * t.angleRad()) * (vi - center);
      figure.anchors["arc_mid"] = middle;
      label("theta", formatAngle(t.angleRad()), middle, center, kArcInk);
    }
    if (!t.isProper()) {
      // The mirror half of T: from R v_i straight through the plane ⟂ n to T v_i.
      const Eigen::Vector3d turned = rodrigues(1, n, t.angleRad()) * vi;
      if ((turned - vf).norm() > 1e-6 * length) {
        figure.arrows.push_back(Arrow{turned, vf, kArcInk, 0.004 * length});
      }
      figure.discs.push_back(Disc{Eigen::Vector3d::Zero(), n, 1.15 * length, kMirror});
    }
  }

  // The body before (translucent) and after (solid): the wedge, or the user's mesh.
  const std::shared_ptr<const MeshData> body =
      options.showMesh ? (options.mesh ? options.mesh : wedgeMesh()) : nullptr;
  const Eigen::Affine3d placement = bodyPlacement(body ? *body : *wedgeMesh(), vi);
  Eigen::Affine3d moved = Eigen::Affine3d::Identity();
  moved.linear() = t.matrix();
  if (body) {
    figure.meshes.push_back(MeshInstance{body, placement, kBodyBefore, true});
    figure.meshes.push_back(MeshInstance{body, moved * placement, kBodyAfter, true});
  }
  // A right-handed frame on the body: under an improper T it comes out left-handed, which a
  // wedge alone (mirror-symmetric) cannot show.
  if (!t.isProper()) {
    const Eigen::Vector3d corner = placement * Eigen::Vector3d(0.5, -0.5, 0.0);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d tip =
          corner + 0.3 * length * (placement.linear() * Eigen::Vector3d::Unit(k)).normalized();
      figure.arrows.push_back(Arrow{corner, tip, kTriad[k], 0.006 * length});
      figure.arrows.push_back(Arrow{t.apply(corner), t.apply(tip), kTriad[k], 0.006 * length});
    }
  }
  return figure;
}

Result<Color> parseColor(std::string_view text) {
  struct Named {
    const char* name;
    Color color;
  };
  static const Named names[] = {
      {"white", {1, 1, 1, 1}},
      {"black", {0, 0, 0, 1}},
      {"red", {0.78f, 0.06f, 0.18f, 1}},
      {"green", {0.13f, 0.55f, 0.13f, 1}},
      {"blue", {0.12f, 0.31f, 0.61f, 1}},
      {"orange", {0.90f, 0.38f, 0.0f, 1}},
      {"gray", {0.5f, 0.5f, 0.5f, 1}},
      {"grey", {0.5f, 0.5f, 0.5f, 1}},
      {"yellow", {0.95f, 0.8f, 0.1f, 1}},
      {"purple", {0.45f, 0.2f, 0.6f, 1}},
  };
  for (const Named& named : names) {
    if (text == named.name) {
      return named.color;
    }
  }
  const auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9')
      return c - '0';
    if (c >= 'a' && c <= 'f')
      return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
      return c - 'A' + 10;
    return -1;
  };
  if (!text.empty() && text.front() == '#' && (text.size() == 7 || text.size() == 9)) {
    float channels[4] = {0, 0, 0, 1};
    bool valid = true;
    for (std::size_t i = 1; i + 1 < text.size() + 1 && i < text.size(); i += 2) {
      const int high = hex(text[i]);
      const int low = hex(text[i + 1]);
      valid = valid && high >= 0 && low >= 0;
      channels[(i - 1) / 2] = static_cast<float>(high * 16 + low) / 255.0f;
    }
    if (valid) {
      return Color{channels[0], channels[1], channels[2], channels[3]};
    }
  }
  return Error{"expected a colour name (white, black, red, ...) or \"#RRGGBB\", got \"" +
               std::string(text) + "\""};
}

}  // namespace rotviz

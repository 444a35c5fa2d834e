#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "figure_parts.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz {
namespace {

using namespace figure_parts;  // NOLINT(google-build-using-namespace)

constexpr double kPi = std::numbers::pi;

// A unit vector perpendicular to n: n × e_k with e_k the basis vector least aligned with n.
Eigen::Vector3d perpendicularTo(const Eigen::Vector3d& n) {
  int k = 0;
  n.cwiseAbs().minCoeff(&k);
  return n.cross(Eigen::Vector3d::Unit(k)).normalized();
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

std::string figureWarning(const Composition& rotation, const FigureOptions& options) {
  const Orthogonal& t = rotation.result;
  const Eigen::Vector3d vi = figureVector(rotation, options.vector);
  const double length = vi.norm();
  const std::string advice =
      "; give a vector off the axis (--vector X,Y,Z, or the scene's \"vector\") to show the "
      "turn";
  if ((t.apply(vi) - vi).norm() <= 1e-9 * length) {
    if (!t.axis()) {
      return "the rotation is the identity, so v_f = v_i and nothing turns in the figure";
    }
    return "v_i lies along the rotation axis, so T leaves it in place (v_f = v_i) and the figure "
           "has no arc" +
           advice;
  }
  if (const auto& axis = t.axis(); axis && !t.isProper()) {
    if ((vi - vi.dot(*axis) * *axis).norm() <= 1e-6 * length) {
      return "v_i lies along the axis n, so the figure has no arc: T only mirrors it (v_f = -v_i)" +
             advice;
    }
  }
  return {};
}

Figure buildRotationFigure(const Composition& rotation, const FigureOptions& options) {
  Figure figure;
  const Palette& palette = paletteOf(options);
  const Orthogonal& t = rotation.result;
  const Eigen::Vector3d vi = figureVector(rotation, options.vector);
  const Eigen::Vector3d vf = t.apply(vi);
  const double length = vi.norm();
  const auto label = [&](const std::string& name, const std::string& text,
                         const Eigen::Vector3d& anchor, const Eigen::Vector3d& awayFrom,
                         Color color) {
    addLabel(figure, options, name, text, anchor, awayFrom, color);
  };

  addCoordinateAxes(figure, options, length);

  figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), vi, palette.vi, 0.012 * length});
  figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), vf, palette.vf, 0.012 * length});
  label("v_i", labelText(options.labels.vi, "v_i"), vi, Eigen::Vector3d::Zero(), palette.vi);
  label("v_f", labelText(options.labels.vf, "v_f"), vf, Eigen::Vector3d::Zero(), palette.vf);

  // Each factor's axis of a composition, faint.
  if (rotation.steps.size() > 1) {
    for (std::size_t i = 0; i < rotation.steps.size(); ++i) {
      const auto& axis = rotation.steps[i].transform.axis();
      if (axis) {
        const Eigen::Vector3d tip = 1.1 * length * *axis;
        figure.arrows.push_back(
            Arrow{Eigen::Vector3d::Zero(), tip, palette.faintAxis, 0.006 * length});
        label("n_" + std::to_string(i + 1), "n_" + std::to_string(i + 1), tip,
              Eigen::Vector3d::Zero(), palette.faintAxis);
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
    figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), tip, palette.axis, 0.014 * length});
    figure.anchors["axis_tip"] = tip;
    // Tseng calls the unit axial rotational vector p; Dubeau's improper T(σ, n, θ) uses n.
    label("axis", labelText(options.labels.axis, t.isProper() ? "p" : "n"), tip,
          Eigen::Vector3d::Zero(), palette.axis);

    // The path of v_i's tip about the axis: the arc of the rotation part R(n, θ).
    const Eigen::Vector3d center = vi.dot(n) * n;
    const double radius = (vi - center).norm();
    if (radius > 1e-6 * length && t.angleRad() > 1e-9) {
      figure.arcs.push_back(Arc{center, n, vi, t.angleRad(), palette.arc, 0.006 * length});
      const Eigen::Vector3d middle = center + rodrigues(1, n, 0.5 * t.angleRad()) * (vi - center);
      figure.anchors["arc_mid"] = middle;
      label("theta", labelText(options.labels.angle, formatAngle(t.angleRad(), options)), middle,
            center, palette.arc);
    }
    if (!t.isProper()) {
      // The mirror half of T: from R v_i straight through the plane ⟂ n to T v_i.
      const Eigen::Vector3d turned = rodrigues(1, n, t.angleRad()) * vi;
      if ((turned - vf).norm() > 1e-6 * length) {
        figure.arrows.push_back(Arrow{turned, vf, palette.arc, 0.004 * length});
      }
      figure.discs.push_back(Disc{Eigen::Vector3d::Zero(), n, 1.15 * length, palette.mirror});
    }
  }

  // The body before (translucent) and after (solid): the wedge, or the user's mesh.
  const std::shared_ptr<const MeshData> body =
      options.showMesh ? (options.mesh ? options.mesh : wedgeMesh()) : nullptr;
  const Eigen::Affine3d placement = bodyPlacement(body ? *body : *wedgeMesh(), vi);
  Eigen::Affine3d moved = Eigen::Affine3d::Identity();
  moved.linear() = t.matrix();
  if (body) {
    figure.meshes.push_back(MeshInstance{body, placement, palette.bodyBefore, true});
    figure.meshes.push_back(MeshInstance{body, moved * placement, palette.bodyAfter, true});
  }
  // A right-handed frame on the body: under an improper T it comes out left-handed.
  if (!t.isProper()) {
    addBodyTriad(figure, palette, placement, Eigen::Matrix3d::Identity(), length, false);
    addBodyTriad(figure, palette, placement, t.matrix(), length, false);
  }
  return figure;
}

Result<Theme> parseTheme(std::string_view text) {
  for (const Theme theme : {Theme::Document, Theme::Dark, Theme::Print}) {
    if (text == themeName(theme)) {
      return theme;
    }
  }
  return Error{"expected document, dark or print, got \"" + std::string(text) + "\""};
}

const char* themeName(Theme theme) {
  switch (theme) {
    case Theme::Dark:
      return "dark";
    case Theme::Print:
      return "print";
    default:
      return "document";
  }
}

const Palette& paletteFor(Theme theme) {
  // Document: v_i and the body before it in cool tones, v_f and the body after in warm ones,
  // so that the eye reads before → after; the axis red as in Tseng's figure.
  static const Palette document{
      {1.0f, 1.0f, 1.0f, 1.0f},
      {0.45f, 0.45f, 0.47f, 1.0f},
      {0.12f, 0.31f, 0.61f, 1.0f},
      {0.90f, 0.38f, 0.0f, 1.0f},
      {0.78f, 0.06f, 0.18f, 1.0f},
      {0.78f, 0.06f, 0.18f, 0.35f},
      {0.22f, 0.22f, 0.25f, 1.0f},
      {0.62f, 0.72f, 0.86f, 0.42f},
      {0.99f, 0.79f, 0.50f, 1.0f},
      {0.55f, 0.52f, 0.78f, 0.22f},
      {{0.85f, 0.1f, 0.1f, 1.0f}, {0.1f, 0.6f, 0.15f, 1.0f}, {0.1f, 0.25f, 0.85f, 1.0f}}};
  // Dark: the same hues, lighter, on a near-black slate.
  static const Palette dark{
      {0.11f, 0.12f, 0.14f, 1.0f},
      {0.62f, 0.63f, 0.66f, 1.0f},
      {0.40f, 0.62f, 0.95f, 1.0f},
      {1.0f, 0.60f, 0.22f, 1.0f},
      {1.0f, 0.33f, 0.40f, 1.0f},
      {1.0f, 0.33f, 0.40f, 0.40f},
      {0.85f, 0.85f, 0.88f, 1.0f},
      {0.45f, 0.60f, 0.85f, 0.40f},
      {0.98f, 0.72f, 0.40f, 1.0f},
      {0.60f, 0.56f, 0.90f, 0.25f},
      {{1.0f, 0.35f, 0.35f, 1.0f}, {0.35f, 0.85f, 0.40f, 1.0f}, {0.45f, 0.60f, 1.0f, 1.0f}}};
  // Print: what must stay apart differs in lightness (v_i dark, v_f light, the axis black).
  static const Palette print{
      {1.0f, 1.0f, 1.0f, 1.0f},
      {0.50f, 0.50f, 0.50f, 1.0f},
      {0.10f, 0.20f, 0.45f, 1.0f},
      {0.95f, 0.55f, 0.10f, 1.0f},
      {0.05f, 0.05f, 0.05f, 1.0f},
      {0.30f, 0.30f, 0.30f, 0.40f},
      {0.25f, 0.25f, 0.25f, 1.0f},
      {0.80f, 0.84f, 0.90f, 0.45f},
      {0.99f, 0.88f, 0.65f, 1.0f},
      {0.70f, 0.70f, 0.70f, 0.25f},
      {{0.15f, 0.15f, 0.15f, 1.0f}, {0.45f, 0.45f, 0.45f, 1.0f}, {0.75f, 0.75f, 0.75f, 1.0f}}};
  switch (theme) {
    case Theme::Dark:
      return dark;
    case Theme::Print:
      return print;
    default:
      return document;
  }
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

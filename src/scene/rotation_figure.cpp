#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "figure_parts.hpp"
#include "rotviz/scene/animation.hpp"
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

Eigen::Vector2d figureView(const Composition& rotation, const FigureOptions& options,
                           const Eigen::Vector2d& preferred) {
  // The directions the figure is about: v_i, v_f and the net axis as drawn, each step's tip.
  const Eigen::Vector3d vi = figureVector(rotation, options.vector);
  std::vector<Eigen::Vector3d> directions = {vi, rotation.result.apply(vi)};
  const StepsMode mode = effectiveSteps(rotation, options.steps);
  if (const auto& axis = rotation.result.axis(); axis && mode != StepsMode::Factors) {
    directions.push_back(*axis);
  }
  if (mode != StepsMode::Net) {
    Eigen::Vector3d v = vi;
    for (std::size_t i = 0; i + 1 < rotation.steps.size(); ++i) {
      v = rotation.steps[i].transform.apply(v);
      directions.push_back(v);
    }
  }
  const double limit = std::cos(kMinSightAngleDeg * kPi / 180.0);
  const auto clear = [&](double azimuthDeg, double elevationDeg) {
    const double az = azimuthDeg * kPi / 180.0;
    const double el = elevationDeg * kPi / 180.0;
    const Eigen::Vector3d sight(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
    return std::all_of(directions.begin(), directions.end(), [&](const Eigen::Vector3d& d) {
      const double n = d.norm();
      return n == 0.0 || std::abs(sight.dot(d)) / n < limit;
    });
  };
  if (clear(preferred.x(), preferred.y())) {
    return preferred;
  }
  for (int step = 1; step <= 12; ++step) {
    for (const double elevation : {25.0, 15.0, 35.0, 10.0, 40.0}) {
      for (const int sign : {1, -1}) {
        const double azimuth = preferred.x() + sign * 15.0 * step;
        if (clear(azimuth, elevation)) {
          return {azimuth, elevation};
        }
      }
    }
  }
  return preferred;
}

std::string figureWarning(const Composition& rotation, const FigureOptions& options) {
  const Orthogonal& t = rotation.result;
  const Eigen::Vector3d vi = figureVector(rotation, options.vector);
  const double length = vi.norm();
  const std::string advice =
      "; give a vector off the axis (--vector X,Y,Z, or the scene's \"vector\") to show the "
      "turn";
  if (effectiveSteps(rotation, options.steps) != StepsMode::Net) {
    // Drawn step by step, the figure shows a turn when any factor moves v on its way.
    Eigen::Vector3d v = vi;
    for (const ResolvedRotation& step : rotation.steps) {
      const Eigen::Vector3d next = step.transform.apply(v);
      if ((next - v).norm() > 1e-9 * length) {
        return {};
      }
      v = next;
    }
  }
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

Result<MeshFit> parseMeshFit(std::string_view text) {
  for (const MeshFit fit : {MeshFit::Uniform, MeshFit::Stretch, MeshFit::None}) {
    if (text == meshFitName(fit)) {
      return fit;
    }
  }
  return Error{"expected uniform, stretch or none, got \"" + std::string(text) + "\""};
}

const char* meshFitName(MeshFit fit) {
  switch (fit) {
    case MeshFit::Stretch:
      return "stretch";
    case MeshFit::None:
      return "none";
    default:
      return "uniform";
  }
}

Result<char> parseUpAxis(std::string_view text) {
  if (text == "x" || text == "y" || text == "z") {
    return text.front();
  }
  return Error{"expected x, y or z, got \"" + std::string(text) + "\""};
}

Eigen::Matrix3d upConversion(char up) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  if (up == 'y') {
    m << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // a quarter turn about x: y → z, z → −y
  } else if (up == 'x') {
    m << 0, 0, -1, 0, 1, 0, 1, 0, 0;  // a quarter turn about y: x → z, z → −x
  }
  return m;
}

Result<StepsMode> parseSteps(std::string_view text) {
  for (const StepsMode mode :
       {StepsMode::Auto, StepsMode::Factors, StepsMode::Net, StepsMode::Both}) {
    if (text == stepsName(mode)) {
      return mode;
    }
  }
  return Error{"expected auto, factors, net or both, got \"" + std::string(text) + "\""};
}

const char* stepsName(StepsMode mode) {
  switch (mode) {
    case StepsMode::Factors:
      return "factors";
    case StepsMode::Net:
      return "net";
    case StepsMode::Both:
      return "both";
    default:
      return "auto";
  }
}

StepsMode effectiveSteps(const Composition& rotation, StepsMode mode) {
  if (rotation.steps.size() <= 1) {
    return StepsMode::Net;
  }
  if (mode == StepsMode::Auto) {
    return rotation.steps.size() == 2 ? StepsMode::Both : StepsMode::Factors;
  }
  return mode;
}

Composition playedMotion(const Composition& rotation, StepsMode mode) {
  if (rotation.steps.size() <= 1 || effectiveSteps(rotation, mode) != StepsMode::Net) {
    return rotation;
  }
  Composition net;
  ResolvedRotation product;
  product.transform = rotation.result;
  product.lambda = rotation.lambda;
  net.steps.push_back(std::move(product));
  net.result = rotation.result;
  net.lambda = rotation.lambda;
  return net;
}

namespace {

// The order in which a still's labels are placed, each taking the best place left: the
// vectors the figure is about first, then the axes, then the angles. (A frame places what
// stays before what moves, as it builds them, so that what stays keeps its place from frame
// to frame.)
int stillRank(const std::string& name) {
  if (name == "label:v_i") {
    return 1;
  }
  if (name == "label:v_f") {
    return 2;
  }
  if (name.starts_with("label:n_")) {
    return 3;
  }
  if (name == "label:axis") {
    return 4;
  }
  if (name.starts_with("label:step:")) {
    return 5;
  }
  if (name.starts_with("label:theta")) {
    return 6;
  }
  return 0;  // the coordinate axes, built first
}

// Halfway between two colours.
Color between(const Color& a, const Color& b) {
  return Color{0.5f * (a.r + b.r), 0.5f * (a.g + b.g), 0.5f * (a.b + b.b), 0.5f * (a.a + b.a)};
}

// "T_2T_1v_i": the markup of the tip of step K (1-based) of a composition.
std::string stepLabel(std::size_t k) {
  std::string text;
  for (std::size_t i = k; i >= 1; --i) {
    text += "T_" + std::to_string(i);
  }
  return text + "v_i";
}

// Builds one figure, part by part, in the order the parts are drawn and labelled: what stays
// (the axes, v_i, the body before), then what moves (the turns, v, the body after).
class FigureBuilder {
 public:
  FigureBuilder(const Composition& rotation, const FigureOptions& options, double t,
                FigureKind kind)
      : rotation_(rotation),
        options_(options),
        t_(t),
        frame_(kind == FigureKind::Frame),
        palette_(paletteOf(options)),
        mode_(effectiveSteps(rotation, options.steps)),
        played_(playedMotion(rotation, options.steps)),
        vi_(figureVector(rotation, options.vector)),
        length_(vi_.norm()),
        pose_(poseAt(played_, t)),
        body_(options.showMesh ? (options.mesh ? options.mesh : wedgeMesh()) : nullptr),
        placement_(bodyPlacement(body_ ? *body_ : *wedgeMesh(), vi_, options.body)),
        improper_(std::any_of(played_.steps.begin(), played_.steps.end(),
                              [](const auto& s) { return !s.transform.isProper(); })) {}

  Figure build() && {
    addStaying();
    addTurns();
    addMoving();
    if (!frame_) {
      settleStill();
    }
    applyBuiltInTex(figure_, options_.labels);
    makeLegible(figure_, options_.theme);
    return std::move(figure_);
  }

 private:
  void label(const std::string& name, const std::string& text, const Eigen::Vector3d& anchor,
             const Eigen::Vector3d& awayFrom, Color color) {
    addLabel(figure_, options_, name, text, anchor, awayFrom, color);
  }

  Arrow& arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, Color color, double radius,
               std::string part) {
    figure_.arrows.push_back(Arrow{from, to, color, radius});
    figure_.arrows.back().part = std::move(part);
    return figure_.arrows.back();
  }

  // The coordinate axes, v_i, the net axis, each factor's axis, the mirror planes and the body
  // before.
  void addStaying() {
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    const Orthogonal& result = rotation_.result;
    addCoordinateAxes(figure_, options_, length_);
    arrow(origin, vi_, palette_.vi, 0.012 * length_, "v_i");
    label("v_i", labelText(options_.labels.vi, "v_i"), vi_, origin, palette_.vi);
    figure_.anchors["origin"] = origin;
    figure_.anchors["vi_tip"] = vi_;
    figure_.anchors["vf_tip"] = result.apply(vi_);
    figure_.anchors["axis_tip"] = origin;
    if (result.axis() && mode_ != StepsMode::Factors) {
      const Eigen::Vector3d tip = 1.25 * length_ * *result.axis();
      arrow(origin, tip, palette_.axis, 0.014 * length_, "axis");
      figure_.anchors["axis_tip"] = tip;
      // Tseng calls the unit axial rotational vector p; Dubeau's improper T(σ, n, θ) uses n.
      label("axis", labelText(options_.labels.axis, result.isProper() ? "p" : "n"), tip, origin,
            palette_.axis);
    }
    if (rotation_.steps.size() > 1) {
      for (std::size_t i = 0; i < rotation_.steps.size(); ++i) {
        if (const auto& axis = rotation_.steps[i].transform.axis()) {
          const Eigen::Vector3d tip = 1.1 * length_ * *axis;
          const std::string name = "n_" + std::to_string(i + 1);
          arrow(origin, tip, palette_.faintAxis, 0.006 * length_, "axis:" + name);
          label(name, name, tip, origin, palette_.faintAxis);
        }
      }
    }
    for (const ResolvedRotation& step : played_.steps) {
      if (step.transform.axis() && !step.transform.isProper()) {
        figure_.discs.push_back(
            Disc{origin, *step.transform.axis(), 1.15 * length_, palette_.mirror});
        figure_.discs.back().part = "mirror";
      }
    }
    if (body_) {
      figure_.meshes.push_back(MeshInstance{body_, placement_, palette_.bodyBefore, true});
      figure_.meshes.back().part = "body_before";
    }
    if (improper_) {
      addBodyTriad(figure_, palette_, placement_, Eigen::Matrix3d::Identity(), length_, false);
    }
  }

  // The path of v's tip under one factor (or the product): the arc of its rotation part about
  // its axis from `from`, and for σ = −1 the drop through the mirror plane.
  void addTurn(const Orthogonal& step, const Eigen::Vector3d& from, double fraction,
               const std::string& name, const std::string& text, Color color, double tube) {
    const double swept = fraction * step.angleRad();
    if (!step.axis() || fraction <= 0.0) {
      return;
    }
    const Eigen::Vector3d& n = *step.axis();
    const Eigen::Vector3d center = from.dot(n) * n;
    const double radius = (from - center).norm();
    if (radius > 1e-6 * length_ && swept > 1e-9) {
      Arc arc{center, n, from, swept, color, tube * length_};
      arc.moves = true;
      arc.part = "arc:" + name;
      figure_.arcs.push_back(arc);
      const Eigen::Vector3d middle = center + rodrigues(1, n, 0.5 * swept) * (from - center);
      figure_.anchors["arc_mid"] = middle;
      label(name, text, middle, center, color);
    }
    if (!step.isProper()) {
      const Eigen::Vector3d turned = rodrigues(1, n, swept) * from;
      const Eigen::Vector3d now =
          (fraction >= 1.0 ? step.matrix() : interpolate(step, fraction)) * from;
      if ((turned - now).norm() > 1e-6 * length_) {
        arrow(turned, now, color, 0.004 * length_, "drop:" + name).moves = true;
      }
    }
  }

  // Each factor played so far (or the product), the tip of each finished step but the last,
  // and with both shown the product's turn once the factors are done.
  void addTurns() {
    const bool byFactors = played_.steps.size() > 1;
    Eigen::Vector3d start = vi_;  // v where the factor begins
    const std::size_t count = played_.steps.size();
    for (std::size_t i = 0; i <= pose_.step && i < count; ++i) {
      const Orthogonal& step = played_.steps[i].transform;
      const double fraction = i < pose_.step ? 1.0 : pose_.stepFraction;
      // A composition's factors are θ₁, θ₂, …; the angle text the options give is the net
      // rotation's.
      const std::string name = byFactors ? "theta_" + std::to_string(i + 1) : "theta";
      const std::string text =
          byFactors ? formatAngle(fraction * step.angleRad(), step.angleRad(), options_,
                                  "\\theta_" + std::to_string(i + 1))
                    : labelText(options_.labels.angle,
                                formatAngle(fraction * step.angleRad(), step.angleRad(), options_));
      addTurn(step, start, fraction, name, text, palette_.arc, 0.006);
      start = step.apply(start);
      if (i + 1 < count && (i < pose_.step || fraction >= 1.0)) {
        const std::string key = "step:" + std::to_string(i + 1);
        const Color color = between(palette_.vi, palette_.vf);
        arrow(Eigen::Vector3d::Zero(), start, color, 0.010 * length_, key).moves = true;
        figure_.anchors[key] = start;
        label(key, stepLabel(i + 1), start, Eigen::Vector3d::Zero(), color);
      }
    }
    const Orthogonal& result = rotation_.result;
    if (mode_ == StepsMode::Both && t_ >= 1.0) {
      addTurn(result, vi_, 1.0, "theta",
              labelText(options_.labels.angle,
                        formatAngle(result.angleRad(), result.angleRad(), options_)),
              palette_.axis, 0.005);
    }
  }

  // v (v_f in a still) and the body after.
  void addMoving() {
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    const Eigen::Vector3d v = pose_.matrix * vi_;
    Arrow& moving = arrow(origin, v, palette_.vf, 0.012 * length_, frame_ ? "v" : "v_f");
    moving.moves = true;
    moving.emphasised = true;
    if (frame_) {
      label("v", t_ >= 1.0 ? labelText(options_.labels.vf, "v_f") : "v", v, origin, palette_.vf);
      figure_.anchors["v_tip"] = v;
    } else {
      label("v_f", labelText(options_.labels.vf, "v_f"), v, origin, palette_.vf);
    }
    if (body_) {
      Eigen::Affine3d moved = Eigen::Affine3d::Identity();
      moved.linear() = pose_.matrix;
      MeshInstance after{body_, moved * placement_, palette_.bodyAfter, true};
      after.moves = true;
      after.part = "body_after";
      figure_.meshes.push_back(after);
    }
    if (improper_) {
      addBodyTriad(figure_, palette_, placement_, pose_.matrix, length_, true);
    }
  }

  // A still has nothing that moves, and places its labels by importance.
  void settleStill() {
    for (Arrow& a : figure_.arrows) {
      a.moves = false;
    }
    for (Arc& a : figure_.arcs) {
      a.moves = false;
    }
    for (MeshInstance& m : figure_.meshes) {
      m.moves = false;
    }
    std::stable_sort(
        figure_.labels.begin(), figure_.labels.end(),
        [](const Label& a, const Label& b) { return stillRank(a.name) < stillRank(b.name); });
  }

  const Composition& rotation_;
  const FigureOptions& options_;
  double t_;
  bool frame_;
  const Palette& palette_;
  StepsMode mode_;
  Composition played_;
  Eigen::Vector3d vi_;
  double length_;
  Pose pose_;
  std::shared_ptr<const MeshData> body_;
  Eigen::Affine3d placement_;
  bool improper_;
  Figure figure_;
};

}  // namespace

Figure buildFigure(const Composition& rotation, const FigureOptions& options, double t,
                   FigureKind kind) {
  return FigureBuilder(rotation, options, t, kind).build();
}

Figure buildRotationFigure(const Composition& rotation, const FigureOptions& options) {
  return buildFigure(rotation, options, 1.0, FigureKind::Still);
}

Figure buildAnimationFrame(const Composition& rotation, const FigureOptions& options, double t) {
  return buildFigure(rotation, options, t, FigureKind::Frame);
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
      {0.27f, 0.27f, 0.29f, 1.0f},
      {0.12f, 0.31f, 0.61f, 1.0f},
      {0.90f, 0.38f, 0.0f, 1.0f},
      {0.78f, 0.06f, 0.18f, 1.0f},
      {0.78f, 0.06f, 0.18f, 0.35f},
      {0.22f, 0.22f, 0.25f, 1.0f},
      {0.62f, 0.72f, 0.86f, 0.42f},
      {0.99f, 0.79f, 0.50f, 1.0f},
      {0.55f, 0.52f, 0.78f, 0.22f},
      {{0.85f, 0.1f, 0.1f, 1.0f}, {0.1f, 0.6f, 0.15f, 1.0f}, {0.1f, 0.25f, 0.85f, 1.0f}},
      {0.12f, 0.12f, 0.14f, 1.0f}};
  // Dark: the same hues, lighter, on a near-black slate.
  static const Palette dark{
      {0.11f, 0.12f, 0.14f, 1.0f},
      {0.74f, 0.75f, 0.78f, 1.0f},
      {0.60f, 0.78f, 1.0f, 1.0f},
      {1.0f, 0.60f, 0.22f, 1.0f},
      {1.0f, 0.56f, 0.60f, 1.0f},
      {1.0f, 0.56f, 0.60f, 0.40f},
      {0.85f, 0.85f, 0.88f, 1.0f},
      {0.36f, 0.50f, 0.76f, 0.32f},
      {0.98f, 0.72f, 0.40f, 1.0f},
      {0.60f, 0.56f, 0.90f, 0.25f},
      {{1.0f, 0.74f, 0.74f, 1.0f}, {0.55f, 0.95f, 0.60f, 1.0f}, {0.70f, 0.80f, 1.0f, 1.0f}},
      {0.0f, 0.0f, 0.0f, 1.0f}};
  // Print: what must stay apart differs in lightness (v_i dark, v_f light, the axis black).
  static const Palette print{
      {1.0f, 1.0f, 1.0f, 1.0f},
      {0.22f, 0.22f, 0.22f, 1.0f},
      {0.10f, 0.20f, 0.45f, 1.0f},
      {0.95f, 0.55f, 0.10f, 1.0f},
      {0.05f, 0.05f, 0.05f, 1.0f},
      {0.30f, 0.30f, 0.30f, 0.40f},
      {0.25f, 0.25f, 0.25f, 1.0f},
      {0.80f, 0.84f, 0.90f, 0.45f},
      {0.99f, 0.88f, 0.65f, 1.0f},
      {0.70f, 0.70f, 0.70f, 0.25f},
      {{0.15f, 0.15f, 0.15f, 1.0f}, {0.45f, 0.45f, 0.45f, 1.0f}, {0.75f, 0.75f, 0.75f, 1.0f}},
      {0.0f, 0.0f, 0.0f, 1.0f}};
  switch (theme) {
    case Theme::Dark:
      return dark;
    case Theme::Print:
      return print;
    default:
      return document;
  }
}

namespace {

double linearChannel(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double luminanceOf(const Color& c, bool greyscale) {
  if (greyscale) {
    return linearChannel(0.299 * c.r + 0.587 * c.g + 0.114 * c.b);
  }
  return 0.2126 * linearChannel(c.r) + 0.7152 * linearChannel(c.g) + 0.0722 * linearChannel(c.b);
}

}  // namespace

double contrastRatio(const Color& a, const Color& b, bool greyscale) {
  const double la = luminanceOf(a, greyscale);
  const double lb = luminanceOf(b, greyscale);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Color legibleOn(const Color& color, const Color& background, double ratio, bool greyscale) {
  const auto stands = [&](const Color& c) {
    return contrastRatio(c, background, greyscale) >= ratio &&
           (!greyscale || contrastRatio(c, background, false) >= ratio);
  };
  if (stands(color)) {
    return color;
  }
  // Towards black on a light background, towards white on a dark one, by bisection on the mix.
  const bool light = luminanceOf(background, false) > 0.18;
  const float target = light ? 0.0f : 1.0f;
  const auto mix = [&](double f) {
    const auto channel = [&](float c) { return static_cast<float>(c + (target - c) * f); };
    return Color{channel(color.r), channel(color.g), channel(color.b), color.a};
  };
  double lo = 0.0;
  double hi = 1.0;
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (stands(mix(mid)) ? hi : lo) = mid;
  }
  return mix(hi);
}

void makeLegible(Figure& figure, Theme theme) {
  const Palette& palette = paletteFor(theme);
  figure.casing = palette.casing;
  const bool greyscale = theme == Theme::Print;
  for (Label& label : figure.labels) {
    // Text is drawn solid: a faint colour (a composition's factor axes) as it shows on the
    // background, then darkened (lightened) to stand out from it like the others.
    const Color& b = palette.background;
    const float a = std::clamp(label.color.a, 0.0f, 1.0f);
    const Color seen{label.color.r * a + b.r * (1.0f - a), label.color.g * a + b.g * (1.0f - a),
                     label.color.b * a + b.b * (1.0f - a), 1.0f};
    label.color = legibleOn(seen, b, kLabelContrast, greyscale);
    label.halo = b;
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

Result<Color> parseBackground(std::string_view text) {
  if (text == "transparent") {
    return Color{1.0f, 1.0f, 1.0f, 0.0f};
  }
  Result<Color> color = parseColor(text);
  if (!color) {
    return Error{color.error().message() + " (or transparent)"};
  }
  return color;
}

}  // namespace rotviz

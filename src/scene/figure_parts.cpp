#include "figure_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rotviz {
namespace {

// p\pi/q for the smallest q ≤ 12 that gives `radians` within 1e-12, or empty.
std::string piFraction(double radians) {
  constexpr double kPi = std::numbers::pi;
  for (int q = 1; q <= 12; ++q) {
    const double p = std::round(radians * q / kPi);
    if (std::abs(radians - p * kPi / q) <= 1e-12) {
      if (p == 0.0) {
        return "0";
      }
      const std::string numerator =
          (p == 1.0 ? std::string() : std::to_string(static_cast<long long>(p))) + "\\pi";
      return q == 1 ? numerator : numerator + "/" + std::to_string(q);
    }
  }
  return {};
}

}  // namespace

std::string angleLabelText(double radians, const std::string& name, AngleFormat format,
                           int decimals) {
  char buffer[64];
  const int digits = std::clamp(decimals, 0, 10);
  switch (format) {
    case AngleFormat::None:
      return name;
    case AngleFormat::Radians:
      std::snprintf(buffer, sizeof buffer, " = %.*f rad", digits, radians);
      return name + buffer;
    case AngleFormat::Pi:
      if (const std::string fraction = piFraction(radians); !fraction.empty()) {
        return name + " = " + fraction;
      }
      break;
    case AngleFormat::Degrees:
      break;
  }
  std::snprintf(buffer, sizeof buffer, " = %.*f\\deg", digits, radians * 180.0 / std::numbers::pi);
  return name + buffer;
}

int angleDecimalsFor(double wholeRadians, const BuiltInLabels& labels) {
  constexpr int kDecimals = 2;
  if (labels.angleDecimals) {
    return *labels.angleDecimals;
  }
  const double value = labels.angleFormat == AngleFormat::Radians
                           ? wholeRadians
                           : wholeRadians * 180.0 / std::numbers::pi;
  // Round at the decimals printed: what would print as N.00.
  const double scaled = std::round(std::abs(value) * 100.0);
  return std::fmod(scaled, 100.0) == 0.0 ? 0 : kDecimals;
}

void applyBuiltInTex(Figure& figure, const BuiltInLabels& labels) {
  if (labels.tex.empty()) {
    return;
  }
  const std::string vf = figure_parts::labelText(labels.vf, "v_f");
  for (Label& label : figure.labels) {
    const char* key = label.name == "label:v_i"     ? "v_i"
                      : label.name == "label:v_f"   ? "v_f"
                      : label.name == "label:v"     ? (label.text == vf ? "v_f" : nullptr)
                      : label.name == "label:axis"  ? "axis"
                      : label.name == "label:theta" ? "angle"
                                                    : nullptr;
    if (key == nullptr) {
      continue;
    }
    if (const auto at = labels.tex.find(key); at != labels.tex.end()) {
      label.tex = at->second;
    }
  }
}

}  // namespace rotviz

namespace rotviz::figure_parts {

std::string formatAngle(double radians, double wholeRadians, const FigureOptions& options,
                        const std::string& name) {
  return angleLabelText(radians, name, options.labels.angleFormat,
                        angleDecimalsFor(wholeRadians, options.labels));
}

std::string labelText(const std::optional<std::string>& given, const std::string& fallback) {
  return given.value_or(fallback);
}

namespace {

// The mesh turned so that its up axis (`up`, else the format's) is +z.
Eigen::Affine3d uprightOf(const MeshData& mesh, char up) {
  Eigen::Affine3d upright = Eigen::Affine3d::Identity();
  upright.linear() = upConversion(up != 0 ? up : defaultUpAxis(mesh.source));
  return upright;
}

// The box of the mesh once turned by `upright`: its corners turned (a quarter turn keeps a box a
// box).
Eigen::AlignedBox3d turnedBox(const MeshData& mesh, const Eigen::Affine3d& upright) {
  const Eigen::AlignedBox3f original = mesh.bounds();
  Eigen::AlignedBox3d box;
  for (int corner = 0; corner < 8; ++corner) {
    box.extend(
        upright *
        original.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)).cast<double>());
  }
  return box;
}

Eigen::Affine3d scaledBy(double scale) {
  Eigen::Affine3d scaled = Eigen::Affine3d::Identity();
  scaled.linear() *= scale;
  return scaled;
}

}  // namespace

Eigen::Affine3d objectFit(const MeshData& mesh, char up, MeshFit fit, double scale) {
  const Eigen::Affine3d upright = uprightOf(mesh, up);
  if (fit == MeshFit::None) {
    return scaledBy(scale) * upright;
  }
  const Eigen::AlignedBox3d box = turnedBox(mesh, upright);
  const Eigen::Vector3d sizes = box.sizes().cwiseMax(1e-300);
  Eigen::Affine3d normalise = Eigen::Affine3d::Identity();
  if (fit == MeshFit::Stretch) {
    normalise.scale(scale * sizes.cwiseInverse());
  } else {
    normalise.scale(scale / sizes.maxCoeff());
  }
  normalise.translate(-box.center());
  return normalise * upright;
}

Eigen::Affine3d bodyPlacement(const MeshData& mesh, const Eigen::Vector3d& v, const BodyFit& fit) {
  const Eigen::Affine3d upright = uprightOf(mesh, fit.up);
  if (fit.fit == MeshFit::None) {
    return scaledBy(fit.scale) * upright;
  }
  const Eigen::AlignedBox3d box = turnedBox(mesh, upright);
  const Eigen::Vector3d sizes = box.sizes().cwiseMax(1e-300);
  Eigen::Affine3d normalise = Eigen::Affine3d::Identity();
  if (fit.fit == MeshFit::Stretch) {
    normalise.scale(sizes.cwiseInverse());
  } else {
    normalise.scale(1.0 / sizes.maxCoeff());
  }
  normalise.translate(-Eigen::Vector3d(box.min().x(), box.max().y(), box.min().z()));
  normalise = normalise * upright;
  const Eigen::Vector3d diagonal(1.0, -1.0, 1.0);
  const Orthogonal align = Orthogonal::fromVectors(diagonal, v)->rotation;
  Eigen::Affine3d placement = Eigen::Affine3d::Identity();
  placement.linear() = align.matrix() * (v.norm() / std::sqrt(3.0));
  return placement * normalise;
}

void addLabel(Figure& figure, const FigureOptions& options, const std::string& name,
              const std::string& text, const Eigen::Vector3d& anchor,
              const Eigen::Vector3d& awayFrom, Color color) {
  if (!text.empty()) {
    figure.labels.push_back(
        Label{"label:" + name, text, anchor, awayFrom, color, {}, options.showLabels});
  }
}

void addCoordinateAxes(Figure& figure, const FigureOptions& options, double length) {
  const double axisLength = 1.3 * length;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    const Color& gray = paletteOf(options).coordinateAxes;
    Arrow axis{-0.3 * axisLength * e, axisLength * e, gray, 0.004 * length};
    axis.cased = false;
    axis.part = std::string("axis:") + names[k];
    figure.arrows.push_back(axis);
    if (options.labels.axes) {
      addLabel(figure, options, names[k], names[k], axisLength * e, Eigen::Vector3d::Zero(), gray);
    }
  }
}

void addBodyTriad(Figure& figure, const Palette& palette, const Eigen::Affine3d& placement,
                  const Eigen::Matrix3d& pose, double length, bool moves) {
  const Eigen::Vector3d corner = placement * Eigen::Vector3d(0.5, -0.5, 0.0);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d tip =
        corner + 0.3 * length * (placement.linear() * Eigen::Vector3d::Unit(k)).normalized();
    Arrow arrow{pose * corner, pose * tip, palette.triad[k], 0.006 * length};
    arrow.moves = moves;
    arrow.part = std::string(moves ? "triad_after:" : "triad_before:") + "xyz"[k];
    figure.arrows.push_back(arrow);
  }
}

}  // namespace rotviz::figure_parts

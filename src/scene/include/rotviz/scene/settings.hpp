// A figure's settings: the image, the camera, the style, the body, the built-in labels, the
// vector, the steps and the animation, each value optional (unset: not given here). One struct
// serves the scene file's top level, each of its panels and what a caller sets over them (the
// command line's flags, a program's values); `overlay` merges two, and resolving a figure fills
// what is still unset with the defaults of options.hpp.
//
// The order of precedence (docs/scene-format.md, the key `panels`): a flag over a panel's value, a
// panel's over the top level's, the top level's over the default. So a flag reaches every panel.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <tuple>

#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz {

struct Settings {
  struct Image {
    // The size, in pixels ("size", --size) or as a length ("width", --width, in inches, with
    // an optional height): one unit, set or overlaid as a whole.
    std::optional<int> width;
    std::optional<int> height;
    std::optional<double> widthInches;
    std::optional<double> heightInches;
    std::optional<double> dpi;
    std::optional<int> samples;
    std::optional<Color> background;
    std::optional<std::string> compression;  // fast, default, small (checked when read)
    std::optional<bool> crop;                // a PDF or SVG page cropped to what it draws
    std::optional<double> cropMarginPt;      // "margin": round the crop, in big points

    auto size() { return std::tie(width, height, widthInches, heightInches); }
    // The values besides the size.
    auto values() { return std::tie(dpi, samples, background, compression, crop, cropMarginPt); }
  };
  struct Camera {
    // Where the eye is: a view (azimuth and elevation) or an explicit eye with its target and
    // up; one unit, set or overlaid as a whole.
    std::optional<double> azimuthDeg;
    std::optional<double> elevationDeg;
    std::optional<Eigen::Vector3d> eye;
    std::optional<Eigen::Vector3d> target;
    std::optional<Eigen::Vector3d> up;
    std::optional<bool> orthographic;
    std::optional<double> margin;  // of the half-extent, each side
    std::optional<double> fovDeg;  // perspective

    auto pose() { return std::tie(azimuthDeg, elevationDeg, eye, target, up); }
    // The values besides the pose.
    auto values() { return std::tie(orthographic, margin, fovDeg); }
  };
  struct Style {
    std::optional<Theme> theme;
    std::optional<double> fontScale;
    std::optional<double> fontSizePt;  // "font_size": a length, in TeX points
    std::optional<double> lineWidth;   // a factor on every line's thickness
    std::optional<bool> casing;        // the dark rim round each arrow and arc

    auto values() { return std::tie(theme, fontScale, fontSizePt, lineWidth, casing); }
  };
  struct Animation {
    std::optional<int> frames;
    std::optional<double> fps;
    std::optional<int> holdStart;
    std::optional<int> holdEnd;
    std::optional<Easing> easing;
    std::optional<bool> loop;
    std::optional<double> orbitDeg;

    auto values() { return std::tie(frames, fps, holdStart, holdEnd, easing, loop, orbitDeg); }
  };

  Image image;
  Camera camera;
  Style style;
  Animation animation;
  std::optional<Eigen::Vector3d> vector;  // v_i, when the rotation is not from/to
  // The body: a file (relative paths already taken from the scene file's folder; empty: the
  // wedge, as a "mesh" object without "file" says), whether it is drawn, and how it is fitted.
  std::optional<std::string> meshFile;
  std::optional<bool> showMesh;
  std::optional<MeshFit> meshFit;
  std::optional<char> meshUp;  // 'x', 'y', 'z'
  std::optional<double> meshScale;
  std::optional<bool> showLabels;
  std::optional<BuiltInLabels> labels;  // "labels": {...}; overlaid as a whole
  std::optional<StepsMode> steps;       // how a composition is drawn

  // The values besides the groups'.
  auto values() {
    return std::tie(vector, meshFile, showMesh, meshFit, meshUp, meshScale, showLabels, labels,
                    steps);
  }
};

// `parent` with each value `child` gives put over it: key by key, but for the units above (the
// image's size, the camera's eye and the built-in labels' object), which `child` replaces whole
// when it gives any part of them.
Settings overlay(Settings parent, Settings child);
// The same for one group: an animation's values (the flags of animate over a scene's).
Settings::Animation overlay(Settings::Animation parent, Settings::Animation child);

// Whether `camera` gives where the eye is (a view or an eye).
bool givesEye(const Settings::Camera& camera);

}  // namespace rotviz

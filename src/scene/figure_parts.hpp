// Pieces shared by the still figure (rotation_figure.cpp) and the animation frames
// (animation.cpp): the palette, the body's placement, the labelled coordinate axes. Private to
// rotviz::scene.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "rotviz/scene/figure.hpp"

namespace rotviz::figure_parts {

// The palette of the figures: v_i and the body before it in cool tones, v_f and the body after
// in warm ones, so that the eye reads before → after; the axis red as in Tseng's figure.
inline constexpr Color kAxisGray{0.45f, 0.45f, 0.47f, 1.0f};
inline constexpr Color kViBlue{0.12f, 0.31f, 0.61f, 1.0f};
inline constexpr Color kVfOrange{0.90f, 0.38f, 0.0f, 1.0f};
inline constexpr Color kAxisRed{0.78f, 0.06f, 0.18f, 1.0f};
inline constexpr Color kFaintRed{0.78f, 0.06f, 0.18f, 0.35f};
inline constexpr Color kArcInk{0.22f, 0.22f, 0.25f, 1.0f};
inline constexpr Color kBodyBefore{0.62f, 0.72f, 0.86f, 0.42f};
inline constexpr Color kBodyAfter{0.99f, 0.79f, 0.50f, 1.0f};
inline constexpr Color kMirror{0.55f, 0.52f, 0.78f, 0.22f};
inline constexpr Color kTriad[3] = {
    {0.85f, 0.1f, 0.1f, 1.0f}, {0.1f, 0.6f, 0.15f, 1.0f}, {0.1f, 0.25f, 0.85f, 1.0f}};

// `\theta = 125.26\deg`, or with a subscript name such as `\theta_1`.
std::string formatAngle(double radians, const std::string& name = "\\theta");

// Places a mesh as the wedge is placed: its box normalised onto the unit cube
// [0,1]×[−1,0]×[0,1] (the wedge's own), then turned so that the cube's diagonal (1,−1,1)
// lies along v and scaled to |v|.
Eigen::Affine3d bodyPlacement(const MeshData& mesh, const Eigen::Vector3d& v);

// Adds a label to the figure unless labels are off.
void addLabel(Figure& figure, const FigureOptions& options, const std::string& name,
              const std::string& text, const Eigen::Vector3d& anchor,
              const Eigen::Vector3d& awayFrom, Color color);

// The coordinate axes x, y, z through the origin, thin and neutral, scaled to `length`.
void addCoordinateAxes(Figure& figure, const FigureOptions& options, double length);

// The right-handed frame drawn on the body at `placement` and carried by `pose` (which may be
// improper, or singular half-way along a mirror path): under an improper T it comes out
// left-handed, which a wedge alone (mirror-symmetric) cannot show.
void addBodyTriad(Figure& figure, const Eigen::Affine3d& placement, const Eigen::Matrix3d& pose,
                  double length, bool moves);

}  // namespace rotviz::figure_parts

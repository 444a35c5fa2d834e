// Pieces shared by the still figure (rotation_figure.cpp) and the animation frames
// (animation.cpp): the palette, the body's placement, the labelled coordinate axes. Private to
// rotviz::scene.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "rotviz/scene/figure.hpp"

namespace rotviz::figure_parts {

// `\theta = 125.26\deg` (as the options' labels format it), or with a subscript name such as
// `\theta_1`; its decimals those of a rotation by `wholeRadians` (angleDecimalsFor), so that the
// moments of one rotation print alike.
std::string formatAngle(double radians, double wholeRadians, const FigureOptions& options,
                        const std::string& name = "\\theta");

// A built-in label's text: the one the options give, else the default.
std::string labelText(const std::optional<std::string>& given, const std::string& fallback);

// Places a mesh as `fit` says (BodyFit, MeshFit): turned so that its up axis is +z, then fitted
// onto the wedge's unit cube [0,1]×[−1,0]×[0,1], turned so that the cube's diagonal (1,−1,1)
// lies along v and scaled to |v|; or as the file has it, times the fit's scale.
Eigen::Affine3d bodyPlacement(const MeshData& mesh, const Eigen::Vector3d& v, const BodyFit& fit);

// Places a scene object's mesh as `fit` says: turned so that its up axis (`up`, else the
// format's) is +z; with Uniform its box centred on the origin and scaled evenly to a longest side
// of `scale`, with Stretch each side to `scale`; with None as the file has it, times `scale`.
Eigen::Affine3d objectFit(const MeshData& mesh, char up, MeshFit fit, double scale);

// Adds a label to the figure unless labels are off.
void addLabel(Figure& figure, const FigureOptions& options, const std::string& name,
              const std::string& text, const Eigen::Vector3d& anchor,
              const Eigen::Vector3d& awayFrom, Color color);

// The coordinate axes x, y, z through the origin, thin and neutral, scaled to `length`.
void addCoordinateAxes(Figure& figure, const FigureOptions& options, double length);

// The palette of the options' theme.
inline const Palette& paletteOf(const FigureOptions& options) {
  return paletteFor(options.theme);
}

// The right-handed frame drawn on the body at `placement` and carried by `pose` (which may be
// improper, or singular half-way along a mirror path): under an improper T it comes out
// left-handed, which a wedge alone (mirror-symmetric) cannot show.
void addBodyTriad(Figure& figure, const Palette& palette, const Eigen::Affine3d& placement,
                  const Eigen::Matrix3d& pose, double length, bool moves);

}  // namespace rotviz::figure_parts

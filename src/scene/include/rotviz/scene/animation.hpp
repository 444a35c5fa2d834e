// rotviz::Timeline and the frames of an animation: from the identity (t = 0) to T (t = 1)
// along the paths of docs/math.md, as one Figure per frame. No GL here: a frame can be built and
// tested without a context.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/rotation_spec.hpp"

namespace rotviz {

// Limits checked before any work is done.
inline constexpr int kMaxFrames = 100000;  // a sequence's frames, holds included

enum class Easing {
  Linear,  // t proportional to time
  Smooth,  // smoothstep 3u² − 2u³: starts and stops gently
};

// Result<Easing> of "linear" or "smooth".
Result<Easing> parseEasing(const std::string& text);

// Which t each frame of a sequence shows. `motionFrames` frames go from the identity to T
// (t = k/(N−1), or k/N with `loop`, which leaves out the end pose that equals the start of a
// full turn); `holdStart` frames at t = 0 come before them, `holdEnd` at t = 1 after.
struct Timeline {
  int motionFrames = 60;
  int holdStart = 0;
  int holdEnd = 0;
  Easing easing = Easing::Linear;
  bool loop = false;

  // Checks the counts (motionFrames ≥ 1, holds ≥ 0, total within kMaxFrames).
  [[nodiscard]] Result<void> validate() const;
  [[nodiscard]] int totalFrames() const { return holdStart + motionFrames + holdEnd; }
  // t of frame `index` ∈ [0, totalFrames()), eased. A single motion frame shows T (t = 1),
  // or the identity with `loop`.
  [[nodiscard]] double parameter(int index) const;
  // How far the sequence has run at `index`, uneased, 0 at the first frame and 1 at the
  // last (index/total with `loop`): what the camera's orbit follows.
  [[nodiscard]] double progress(int index) const;
};

// Where the motion is at t: P(t) with P(0) = I and P(1) = T. A composition plays its factors
// one after the other, each in an equal share of t, each from the pose the last one left;
// a factor with σ = −1 follows the mirror path (flat at its own half-way point).
struct Pose {
  Eigen::Matrix3d matrix;
  std::size_t step = 0;       // the factor being played
  double stepFraction = 0.0;  // how far into it, in [0, 1]
};
Pose poseAt(const Composition& rotation, double t);

// The figure of frame t: buildFigure(rotation, options, t, FigureKind::Frame). Anchors as in
// the still figure (vf_tip is T v_i, the end) plus v_tip = P(t) v_i, the moving vector's tip.
Figure buildAnimationFrame(const Composition& rotation, const FigureOptions& options, double t);

}  // namespace rotviz

#include "rotviz/scene/animation.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz {
namespace {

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

Result<void> Timeline::validate() const {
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
  return {};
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

}  // namespace rotviz

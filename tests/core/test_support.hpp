// Helpers shared by the core tests: seeded random inputs and comparisons by what a
// transformation does (matrix distance), never by == on parameters.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace rotviz::test {

inline constexpr double kPi = std::numbers::pi;

// Fixed seeds: the same inputs on every run.
class RandomInputs {
 public:
  explicit RandomInputs(unsigned long long seed) : engine_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }

  Eigen::Vector3d unitVector() {
    std::normal_distribution<double> normal;
    Eigen::Vector3d v;
    do {
      v = Eigen::Vector3d(normal(engine_), normal(engine_), normal(engine_));
    } while (v.norm() < 1e-6);
    return v.normalized();
  }

  // A Haar-distributed rotation: a uniform unit quaternion.
  Eigen::Matrix3d haarRotation() {
    std::normal_distribution<double> normal;
    Eigen::Quaterniond q(normal(engine_), normal(engine_), normal(engine_), normal(engine_));
    q.normalize();
    return q.toRotationMatrix();
  }

  // Haar on O(3): a Haar rotation, negated with probability ½.
  Eigen::Matrix3d haarOrthogonal(int sigma) { return double(sigma) * haarRotation(); }

 private:
  std::mt19937_64 engine_;
};

inline double maxAbs(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// |x| reduced to [0, π] modulo 2π.
inline double wrappedAngle(double x) {
  return std::abs(std::remainder(x, 2.0 * kPi));
}

// Distance between (n1, θ1) and (n2, θ2) modulo (n, θ) ~ (−n, −θ) ~ (n, θ + 2kπ): the larger of
// the axis and angle errors for the better of the two signs.
struct AxisAngleError {
  double axis;
  double angle;
};
inline AxisAngleError axisAngleError(const Eigen::Vector3d& n1, double theta1,
                                     const Eigen::Vector3d& n2, double theta2) {
  AxisAngleError best{INFINITY, INFINITY};
  for (const double s : {1.0, -1.0}) {
    const AxisAngleError e{(s * n1 - n2).norm(), wrappedAngle(s * theta1 - theta2)};
    if (std::max(e.axis, e.angle) < std::max(best.axis, best.angle)) {
      best = e;
    }
  }
  return best;
}

}  // namespace rotviz::test

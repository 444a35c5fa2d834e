// Euler angles in all twelve sequences, intrinsic and extrinsic, named explicitly.
//
// The naming is SciPy's: a sequence is three axis letters; upper case ("ZYX") is intrinsic,
// each rotation about an axis of the frame the previous ones moved, so ZYX(a, b, c) =
// Rz(a)·Ry(b)·Rx(c); lower case ("xyz") is extrinsic, about the fixed axes in the order given,
// so xyz(a, b, c) = Rz(c)·Ry(b)·Rx(a). Consecutive axes must differ: six Tait–Bryan
// sequences (three distinct axes) and six proper Euler ones (first = last), in each case.
//
// Angle ranges returned: first and third in (−π, π]; the middle one in [−π/2, π/2]
// (Tait–Bryan) or [0, π] (proper Euler).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>

#include "rotviz/base/result.hpp"
#include "rotviz/core/orthogonal.hpp"

namespace rotviz {

struct EulerSequence {
  std::array<int, 3> axes;  // 0 = x, 1 = y, 2 = z, in the order the name gives them
  bool intrinsic;

  // "ZYX", "xyz", …: the name it parses from.
  [[nodiscard]] std::string name() const;
};

// "ZYX" → intrinsic z, y, x. Mixed case, other letters or equal consecutive axes are errors.
Result<EulerSequence> parseEulerSequence(std::string_view name);

// The rotation matrix of the angles (radians) in the sequence.
Eigen::Matrix3d eulerToMatrix(const EulerSequence& sequence, const Eigen::Vector3d& anglesRad);

// The proper rotation given by the angles.
Orthogonal fromEuler(const EulerSequence& sequence, const Eigen::Vector3d& anglesRad);

struct EulerAngles {
  Eigen::Vector3d anglesRad;
  // The middle angle is within 1e-7 of the value where the first and last axes line up
  // (±π/2 for Tait–Bryan, 0 or π for proper Euler). Only their sum (or difference) is then
  // determined by the matrix. At exact lock (the middle angle's off-axis term below 4 eps,
  // as for a middle angle of exactly π/2 or π) the
  // third angle is 0 and the first carries it, for intrinsic and extrinsic sequences alike
  // (SciPy's rule). Within 1e-7 of lock both outer angles are kept as computed, where SciPy
  // zeroes the third: the angles always reproduce the matrix to a few ulp.
  bool gimbalLock;
};

// Angles of a proper rotation in the sequence. An improper transformation has none:
// the caller must check σ (asserted).
EulerAngles toEuler(const Orthogonal& rotation, const EulerSequence& sequence);

}  // namespace rotviz

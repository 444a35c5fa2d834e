#include "rotviz/core/euler.hpp"

#include <cctype>
#include <cmath>

namespace rotviz {
namespace {

// Below this |cos| (Tait–Bryan) or |sin| (proper Euler) of the middle angle, the first and
// third angles are each determined to no better than eps/value: report gimbal lock.
constexpr double kGimbalLockReport = 1e-7;
// Below this the first and third axes coincide to rounding: the entries the first angle is
// read from are noise, so it is read from the locked form (third angle 0) instead. Either
// way the error in the matrix is about eps: the general form errs by eps/h in the angle,
// which moves the matrix by (eps/h)·h; the locked form by the third angle times h, at most
// π·h ≈ 1.3e-15. Four eps, so that a middle angle of exactly π/2 or π, whose sine or cosine
// rounds to 6e-17 or 1.2e-16, is at lock.
constexpr double kGimbalLockExact = 4.0 * 2.220446049250313e-16;

// The rotation by `angleRad` about basis axis `axis`, written out so its entries are exact
// sines and cosines.
Eigen::Matrix3d basisRotation(int axis, double angleRad) {
  const double c = std::cos(angleRad);
  const double s = std::sin(angleRad);
  const int u = (axis + 1) % 3;
  const int w = (axis + 2) % 3;
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  r(axis, axis) = 1.0;
  r(u, u) = c;
  r(w, w) = c;
  r(w, u) = s;
  r(u, w) = -s;
  return r;
}

// +1 when (i, j, k) is a cyclic order of (0, 1, 2), −1 otherwise.
int parity(int i, int j) {
  return (j - i + 3) % 3 == 1 ? 1 : -1;
}

// Which outer angle is 0 at exact gimbal lock, the other carrying the sum (or difference).
enum class LockedZero { Third, First };

// The intrinsic angles (a, b, c) with R = R_i(a)·R_j(b)·R_k(c).
EulerAngles intrinsicAngles(const Eigen::Matrix3d& r, int i, int j, int k, LockedZero zero) {
  const bool taitBryan = i != k;
  const int l = 3 - i - j;  // the axis that is neither i nor j
  const int s = parity(i, j);
  double a = 0.0;
  double b = 0.0;
  double offAxis = 0.0;  // |cos b| (Tait–Bryan) or sin b (proper Euler)
  if (taitBryan) {
    // R[i][k] = s·sin b; row i's other entries carry cos b.
    offAxis = std::hypot(r(i, i), r(i, j));
    b = std::atan2(s * r(i, k), offAxis);
    a = std::atan2(-s * r(j, k), r(k, k));
  } else {
    // R[i][i] = cos b; column i is R_i(a) applied to (cos b, sin b along the rest).
    offAxis = std::hypot(r(i, j), r(i, l));
    b = std::atan2(offAxis, r(i, i));
    a = std::atan2(r(j, i), -s * r(l, i));
  }
  const bool exactLock = offAxis < kGimbalLockExact;
  if (exactLock && zero == LockedZero::First) {
    // The third angle, read from what is left below, carries the lock.
    a = 0.0;
  } else if (exactLock) {
    // With c = 0, column j of R is R_i(a)·e_j = cos a·e_j + sin a·(e_i × e_j).
    a = std::atan2(s * r(l, j), r(j, j));
  }
  // The third angle from what is left, R_k(c) = R_j(b)ᵀ R_i(a)ᵀ R: it absorbs any error in a,
  // so the angles reproduce R even next to gimbal lock.
  const Eigen::Matrix3d rest =
      basisRotation(j, b).transpose() * basisRotation(i, a).transpose() * r;
  const int u = (k + 1) % 3;
  const int w = (k + 2) % 3;
  const double c = std::atan2(rest(w, u), rest(u, u));
  return EulerAngles{Eigen::Vector3d(a, b, c), offAxis < kGimbalLockReport};
}

}  // namespace

std::string EulerSequence::name() const {
  std::string result;
  for (const int axis : axes) {
    const char letter = static_cast<char>('x' + axis);
    result.push_back(intrinsic ? static_cast<char>(std::toupper(letter)) : letter);
  }
  return result;
}

Result<EulerSequence> parseEulerSequence(std::string_view name) {
  const std::string quoted = "\"" + std::string(name) + "\"";
  if (name.size() != 3) {
    return Error{"Euler sequence " + quoted + " must be three axis letters, e.g. ZYX or xyz"};
  }
  EulerSequence sequence{};
  int upper = 0;
  for (int index = 0; index < 3; ++index) {
    const char letter = name[index];
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(letter)));
    if (lower < 'x' || lower > 'z') {
      return Error{"Euler sequence " + quoted + " may only contain the letters x, y, z"};
    }
    upper += letter != lower ? 1 : 0;
    sequence.axes[index] = lower - 'x';
  }
  if (upper != 0 && upper != 3) {
    return Error{
        "Euler sequence " + quoted +
        " mixes cases: use upper case for intrinsic (ZYX), lower case for extrinsic (xyz)"};
  }
  if (sequence.axes[0] == sequence.axes[1] || sequence.axes[1] == sequence.axes[2]) {
    return Error{"Euler sequence " + quoted + " repeats an axis in consecutive places"};
  }
  sequence.intrinsic = upper == 3;
  return sequence;
}

Eigen::Matrix3d eulerToMatrix(const EulerSequence& sequence, const Eigen::Vector3d& anglesRad) {
  const Eigen::Matrix3d first = basisRotation(sequence.axes[0], anglesRad[0]);
  const Eigen::Matrix3d second = basisRotation(sequence.axes[1], anglesRad[1]);
  const Eigen::Matrix3d third = basisRotation(sequence.axes[2], anglesRad[2]);
  // Intrinsic: each rotation about the moved frame, so they multiply on the right; extrinsic:
  // about the fixed frame, so each new one multiplies on the left.
  return sequence.intrinsic ? Eigen::Matrix3d(first * second * third)
                            : Eigen::Matrix3d(third * second * first);
}

Orthogonal fromEuler(const EulerSequence& sequence, const Eigen::Vector3d& anglesRad) {
  return Orthogonal::fromTrustedMatrix(eulerToMatrix(sequence, anglesRad));
}

EulerAngles toEuler(const Orthogonal& rotation, const EulerSequence& sequence) {
  assert(rotation.isProper() && "toEuler: an improper transformation has no Euler angles");
  const auto& axes = sequence.axes;
  if (sequence.intrinsic) {
    return intrinsicAngles(rotation.matrix(), axes[0], axes[1], axes[2], LockedZero::Third);
  }
  // Extrinsic xyz(a, b, c) = Rz(c)·Ry(b)·Rx(a) = intrinsic ZYX(c, b, a). At exact lock the
  // extrinsic third angle c is the one set to 0, as SciPy does for both kinds: that is the
  // reversed sequence's first.
  EulerAngles reversed =
      intrinsicAngles(rotation.matrix(), axes[2], axes[1], axes[0], LockedZero::First);
  std::swap(reversed.anglesRad[0], reversed.anglesRad[2]);
  return reversed;
}

}  // namespace rotviz

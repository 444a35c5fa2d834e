#include "rotviz/core/orthogonal.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace rotviz {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The entries of a matrix that is orthogonal to rounding carry errors of a few ulp of 1, so a
// value of sinθ·n below this is noise: the sign of the axis is then not fixed by the matrix.
constexpr double kRoundingLevel = 4.0 * kEps;

std::string formatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

bool allFinite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

// Divides by the largest |component| before normalising, so that vectors of 1e-200 or 1e200
// neither underflow nor overflow in the norm. `length` receives |v| as max·|v/max|, which may
// itself overflow to infinity for huge vectors (the caller checks).
Eigen::Vector3d scaledUnit(const Eigen::Vector3d& v, double* scale, double* scaledNorm) {
  const double largest = v.cwiseAbs().maxCoeff();
  const Eigen::Vector3d scaled = v / largest;
  const double norm = scaled.norm();
  *scale = largest;
  *scaledNorm = norm;
  return scaled / norm;
}

int signOfDet(const Eigen::Matrix3d& t) {
  return t.determinant() < 0.0 ? -1 : 1;
}

// θ ∈ [0, π] from s = sinθ ≥ 0 and c = cosθ (both to rounding, not necessarily on the unit
// circle). Never acos(c): it loses half the digits near 0 and π. This is atan2(s, c) reduced by
// hand to one atan of a ratio in [0, ∞], which is as accurate (the ratio carries the relative
// precision of s and c; near π the small s is exact to its last bits) and about a third faster
// than glibc's atan2, the largest single cost of a decomposition.
double angleFromSinCos(double s, double c) {
  return c >= 0.0 ? std::atan(s / c) : kPi - std::atan(s / -c);
}

// What the decomposition reads off T first (docs/math.md, "Recovering (σ, n, θ) from a matrix"): a
// = axial((T − Tᵀ)/2) = sinθ·n and c = (trace T − σ)/2 = cosθ.
struct AxialParts {
  Eigen::Vector3d a;
  double c;
};

AxialParts axialParts(const Eigen::Matrix3d& t, int sigma) {
  return {Eigen::Vector3d(0.5 * (t(2, 1) - t(1, 2)), 0.5 * (t(0, 2) - t(2, 0)),
                          0.5 * (t(1, 0) - t(0, 1))),
          0.5 * (t.trace() - sigma)};
}

// Whether the axis is read from the symmetric part (θ near π for σ = +1, near 0 for σ = −1;
// docs/math.md, the same section), where |a| is small.
bool usesSymmetricPart(const AxialParts& parts, int sigma) {
  return parts.a.norm() < 1.0 - sigma * parts.c;
}

// The one test of "the sign of the axis is free" for every path that makes an Orthogonal
// (axis-angle input tested π − θ and θ == 0 while matrices tested a, so a result
// did not survive a round trip through its own printed matrix in the last-ulp band): on the
// symmetric-part branch, a = sinθ·n is rounding noise along the unit axis n.
bool axisSignIsFree(const AxialParts& parts, int sigma, const Eigen::Vector3d& unitAxis) {
  return usesSymmetricPart(parts, sigma) && std::abs(unitAxis.dot(parts.a)) <= kRoundingLevel;
}

}  // namespace

Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& n) {
  Eigen::Matrix3d m;
  m << 0.0, -n.z(), n.y(), n.z(), 0.0, -n.x(), -n.y(), n.x(), 0.0;
  return m;
}

Eigen::Matrix3d rodrigues(int sigma, const Eigen::Vector3d& unitAxis, double angleRad) {
  assert((sigma == 1 || sigma == -1) && "rodrigues: sigma must be +1 or -1");
  assert(std::abs(unitAxis.norm() - 1.0) < 1e-12 && "rodrigues: unitAxis must have length 1");
  const double half = 0.5 * angleRad;
  // σ − cosθ without cancellation: 1 − cosθ = 2sin²(θ/2) and −1 − cosθ = −2cos²(θ/2).
  const double sigmaMinusCos =
      sigma == 1 ? 2.0 * std::sin(half) * std::sin(half) : -2.0 * std::cos(half) * std::cos(half);
  const Eigen::Matrix3d m = unitAxis * unitAxis.transpose() - Eigen::Matrix3d::Identity();
  return double(sigma) * Eigen::Matrix3d::Identity() + std::sin(angleRad) * crossMatrix(unitAxis) +
         sigmaMinusCos * m;
}

double orthogonalityError(const Eigen::Matrix3d& t) {
  // TᵀT is symmetric: its six distinct entries are the dot products of T's columns. Written
  // out, this is a third of the work of the full product (it runs on every matrix a user gives).
  const auto c0 = t.col(0);
  const auto c1 = t.col(1);
  const auto c2 = t.col(2);
  const double entries[6] = {std::abs(c0.squaredNorm() - 1.0),
                             std::abs(c1.squaredNorm() - 1.0),
                             std::abs(c2.squaredNorm() - 1.0),
                             std::abs(c0.dot(c1)),
                             std::abs(c0.dot(c2)),
                             std::abs(c1.dot(c2))};
  double error = 0.0;
  for (const double entry : entries) {
    if (std::isnan(entry)) {
      return entry;  // max() would drop a NaN; a non-finite matrix must never pass a check
    }
    error = std::max(error, entry);
  }
  return error;
}

Eigen::Vector3d withCanonicalSign(const Eigen::Vector3d& n) {
  const double largest = n.cwiseAbs().maxCoeff();
  // Components within a few ulp of the largest count as tied; the lowest index wins, so
  // (1, 1, 0)/√2 computed as (0.7071…46, 0.7071…57, 0) still keys on x.
  for (int i = 0; i < 3; ++i) {
    if (std::abs(n[i]) >= largest * (1.0 - kRoundingLevel)) {
      return n[i] < 0.0 ? Eigen::Vector3d(-n) : n;
    }
  }
  return n;
}

Orthogonal::Orthogonal()
    : matrix_(Eigen::Matrix3d::Identity()), sigma_(1), axis_(std::nullopt), angleRad_(0.0) {}

Orthogonal::Orthogonal(const Eigen::Matrix3d& matrix, int sigma,
                       std::optional<Eigen::Vector3d> axis, double angleRad)
    : matrix_(matrix), sigma_(sigma), axis_(std::move(axis)), angleRad_(angleRad) {}

Orthogonal Orthogonal::fromCanonicalizedAxisAngle(int sigma, const Eigen::Vector3d& unitAxis,
                                                  double angleRad) {
  // Reduce to (−π, π] and then to [0, π] by flipping the axis: (n, θ) ~ (n, θ + 2kπ) ~ (−n, −θ).
  double theta = std::remainder(angleRad, kTwoPi);
  Eigen::Vector3d n = unitAxis;
  if (theta < 0.0) {
    theta = -theta;
    n = -n;
  }
  // T(1, n, 0) = I whatever n is: no axis. (T(−1, n, θ) is −I only for θ = π exactly, which
  // no double is: sin(π rounded) = 1.2e-16, so the axis of that matrix is defined.)
  if (sigma == 1 && theta == 0.0) {
    return Orthogonal();
  }
  // A half-turn (σ = +1, θ = π) or a pure reflection (σ = −1, θ = 0) is the same for ±n: use
  // the sign rule, as the decomposition of its matrix would. The test is the decomposition's
  // own, on the matrix that is returned, so the two agree in the last-ulp band too: the matrix
  // about −n differs from the one about n by 2 sinθ N, rounding noise there.
  Eigen::Matrix3d m = rodrigues(sigma, n, theta);
  if (axisSignIsFree(axialParts(m, sigma), sigma, n)) {
    const Eigen::Vector3d canonical = withCanonicalSign(n);
    if (canonical != n) {
      n = canonical;
      m = rodrigues(sigma, n, theta);
    }
  }
  return Orthogonal(m, sigma, n, theta);
}

Result<Orthogonal> Orthogonal::fromAxisAngle(const Eigen::Vector3d& axis, double angleRad,
                                             int sigma) {
  if (sigma != 1 && sigma != -1) {
    return Error{"sigma must be +1 or -1, got " + formatNumber(sigma)};
  }
  if (!allFinite(axis)) {
    return Error{"axis has a non-finite component"};
  }
  if (!std::isfinite(angleRad)) {
    return Error{"angle is not finite"};
  }
  const double largest = axis.cwiseAbs().maxCoeff();
  if (largest == 0.0) {
    return Error{"axis is the zero vector"};
  }
  const Eigen::Vector3d scaled = axis / largest;
  return fromCanonicalizedAxisAngle(sigma, scaled / scaled.norm(), angleRad);
}

Orthogonal Orthogonal::fromTrustedMatrix(const Eigen::Matrix3d& t) {
  assert(t.allFinite() && "Orthogonal::fromTrustedMatrix: matrix must be finite");
  const int sigma = signOfDet(t);
  // a = axial((T − Tᵀ)/2) = sinθ·n and c = (trace T − σ)/2 = cosθ (trace T = σ + 2cosθ).
  const AxialParts parts = axialParts(t, sigma);
  const Eigen::Vector3d& a = parts.a;
  const double c = parts.c;
  const double sinTheta = a.norm();
  const double theta = angleFromSinCos(sinTheta, c);

  // a = 0 with cosθ = σ·|c| is T = σI (to the tolerance it was accepted with): no axis.
  // With a = 0 and σc < 0 (half-turn, pure reflection) the axis is defined; see below.
  if (sinTheta == 0.0 && sigma * c > 0.0) {
    return Orthogonal(t, sigma, std::nullopt, sigma == 1 ? 0.0 : kPi);
  }

  Eigen::Vector3d n;
  if (!usesSymmetricPart(parts, sigma)) {
    // The antisymmetric part is the larger one (θ ≤ π/2 for σ = +1, θ ≥ π/2 for σ = −1): its
    // direction is the axis to full relative precision.
    n = a / sinTheta;
  } else {
    // θ near π (σ = +1) or near 0 (σ = −1): sinθ is small and a/|a| would amplify rounding.
    // The symmetric part holds the axis instead: P = σ(S − cI) = (1 − σc)·nnᵀ with
    // 1 − σc ∈ (1, 2]. Its column with the largest diagonal entry is the best conditioned
    // multiple of n (Dubeau's T± construction, made continuous).
    // Only the chosen column is formed: P_jk = σ((T_jk + T_kj)/2 − c·δ_jk).
    const Eigen::Vector3d diagonal = double(sigma) * (t.diagonal().array() - c).matrix();
    int column = 0;
    diagonal.maxCoeff(&column);
    Eigen::Vector3d p = 0.5 * double(sigma) * (t.col(column) + t.row(column).transpose());
    p[column] = diagonal[column];
    n = p / p.norm();
    // P fixes n only up to sign; a = sinθ·n fixes the sign unless it is rounding noise
    // (exact half-turn or reflection), where the sign rule decides.
    if (axisSignIsFree(parts, sigma, n)) {
      n = withCanonicalSign(n);
    } else if (n.dot(a) < 0.0) {
      n = -n;
    }
  }
  return Orthogonal(t, sigma, n, theta);
}

Result<MatrixInput> Orthogonal::fromMatrix(const Eigen::Matrix3d& matrix,
                                           const MatrixOptions& options) {
  // A NaN or an infinity makes the orthogonality error NaN or infinite, so the finiteness check
  // is needed only where that test fails or is skipped.
  const double inputError = rotviz::orthogonalityError(matrix);
  if ((!(inputError <= options.tol) || options.orthonormalize) && !matrix.allFinite()) {
    return Error{"matrix has a non-finite entry"};
  }
  if (!options.orthonormalize) {
    if (!(inputError <= options.tol)) {
      return Error{"matrix is not orthogonal: max |T^T T - I| = " + formatNumber(inputError) +
                   " exceeds the tolerance " + formatNumber(options.tol)};
    }
    return MatrixInput{fromTrustedMatrix(matrix), inputError, false};
  }
  // The nearest orthogonal matrix in the Frobenius norm is the polar factor U Vᵀ. It is
  // unique only when the matrix has full rank.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(matrix, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d& singular = svd.singularValues();
  if (!(singular[2] > 8.0 * kEps * singular[0])) {
    return Error{"matrix is singular (singular values " + formatNumber(singular[0]) + ", " +
                 formatNumber(singular[1]) + ", " + formatNumber(singular[2]) +
                 "): it has no unique nearest orthogonal matrix"};
  }
  const Eigen::Matrix3d polar = svd.matrixU() * svd.matrixV().transpose();
  return MatrixInput{fromTrustedMatrix(polar), inputError, true};
}

Result<Orthogonal> Orthogonal::fromQuaternion(const Eigen::Quaterniond& q) {
  // Eigen's Quaterniond(w, x, y, z) constructor stores x, y, z, w; coeffs() is (x, y, z, w).
  const Eigen::Vector4d& coeffs = q.coeffs();
  if (!coeffs.allFinite()) {
    return Error{"quaternion has a non-finite component"};
  }
  const double largest = coeffs.cwiseAbs().maxCoeff();
  if (largest == 0.0) {
    return Error{"quaternion is zero"};
  }
  Eigen::Vector4d unit = coeffs / largest;
  unit /= unit.norm();
  if (unit[3] < 0.0) {
    unit = -unit;  // q and −q are the same rotation; w ≥ 0 gives θ ∈ [0, π]
  }
  const Eigen::Vector3d v = unit.head<3>();
  const double sinHalf = v.norm();
  if (sinHalf == 0.0) {
    return Orthogonal();
  }
  return fromCanonicalizedAxisAngle(1, v / sinHalf, 2.0 * std::atan2(sinHalf, unit[3]));
}

Result<VectorRotation> Orthogonal::fromVectors(const Eigen::Vector3d& vi, const Eigen::Vector3d& vf,
                                               const std::optional<Eigen::Vector3d>& halfTurnAxis) {
  if (!allFinite(vi)) {
    return Error{"v_i has a non-finite component"};
  }
  if (!allFinite(vf)) {
    return Error{"v_f has a non-finite component"};
  }
  if (vi.cwiseAbs().maxCoeff() == 0.0) {
    return Error{"v_i is the zero vector: it has no direction"};
  }
  if (vf.cwiseAbs().maxCoeff() == 0.0) {
    return Error{"v_f is the zero vector: it has no direction"};
  }
  double scaleI = 0.0;
  double normI = 0.0;
  double scaleF = 0.0;
  double normF = 0.0;
  const Eigen::Vector3d ai = scaledUnit(vi, &scaleI, &normI);
  const Eigen::Vector3d af = scaledUnit(vf, &scaleF, &normF);
  const double lambda = (scaleF / scaleI) * (normF / normI);
  if (!std::isfinite(lambda) || lambda == 0.0) {
    return Error{"the length ratio |v_f|/|v_i| = " + formatNumber(scaleF / scaleI) + " * " +
                 formatNumber(normF / normI) + " is out of the range of double"};
  }

  const Eigen::Vector3d v = ai.cross(af);
  const double c = ai.dot(af);
  if (v.cwiseAbs().maxCoeff() == 0.0) {
    if (c > 0.0) {
      return VectorRotation{Orthogonal(), lambda, false};  // parallel: the identity
    }
    // Antiparallel: every half-turn about an axis perpendicular to v_i is right.
    Eigen::Vector3d axis;
    if (halfTurnAxis) {
      if (!allFinite(*halfTurnAxis) || halfTurnAxis->cwiseAbs().maxCoeff() == 0.0) {
        return Error{"the half-turn axis must be a finite nonzero vector"};
      }
      axis = *halfTurnAxis / halfTurnAxis->cwiseAbs().maxCoeff();
      axis.normalize();
      if (std::abs(axis.dot(ai)) > 1e-9) {
        return Error{"the half-turn axis must be perpendicular to v_i (|n . v_i/|v_i|| = " +
                     formatNumber(std::abs(axis.dot(ai))) + ")"};
      }
      axis = (axis - axis.dot(ai) * ai).normalized();
    } else {
      // â × e_k with e_k the basis vector least aligned with â (lowest index on ties).
      int k = 0;
      ai.cwiseAbs().minCoeff(&k);
      axis = ai.cross(Eigen::Vector3d::Unit(k)).normalized();
    }
    return VectorRotation{fromCanonicalizedAxisAngle(1, axis, kPi), lambda, true};
  }
  const double theta = std::atan2(v.norm(), c);
  // Re-orthogonalise the axis against â: near antiparallel â × b̂ has rounding error of the
  // size of its own length, and this keeps ‖R â − b̂‖ at 1e-15 all the same.
  const Eigen::Vector3d p = (v - v.dot(ai) * ai).normalized();
  return VectorRotation{fromCanonicalizedAxisAngle(1, p, theta), lambda, false};
}

std::optional<Eigen::Quaterniond> Orthogonal::quaternion() const {
  if (sigma_ != 1) {
    return std::nullopt;
  }
  if (!axis_) {
    return Eigen::Quaterniond::Identity();
  }
  const double half = 0.5 * angleRad_;
  const Eigen::Vector3d v = std::sin(half) * *axis_;
  return Eigen::Quaterniond(std::cos(half), v.x(), v.y(), v.z());  // (w, x, y, z)
}

std::optional<Eigen::Vector3d> Orthogonal::rotationVector() const {
  if (sigma_ != 1) {
    return std::nullopt;
  }
  if (!axis_) {
    return Eigen::Vector3d::Zero();
  }
  return Eigen::Vector3d(angleRad_ * *axis_);
}

Orthogonal Orthogonal::inverse() const {
  // Tᵀ negates the antisymmetric part exactly and keeps the symmetric one, so its
  // decomposition is (σ, −n, θ), or (σ, n, θ) where the sign rule applies.
  return fromTrustedMatrix(matrix_.transpose());
}

Orthogonal Orthogonal::then(const Orthogonal& next) const {
  return fromTrustedMatrix(next.matrix_ * matrix_);
}

Orthogonal composeClosedForm(const Orthogonal& t1, const Orthogonal& t2) {
  // T(σ, n, θ) = σ·T(1, n, θ + θ(σ)), θ(+1) = 0, θ(−1) = π. For ±I any axis serves: θ = 0 or π.
  const auto properHalfAngle = [](const Orthogonal& t) {
    return 0.5 * (t.angleRad() + (t.sigma() == -1 ? kPi : 0.0));
  };
  const Eigen::Vector3d n1 = t1.axis().value_or(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d n2 = t2.axis().value_or(Eigen::Vector3d::UnitZ());
  const double h1 = properHalfAngle(t1);
  const double h2 = properHalfAngle(t2);
  const double c1 = std::cos(h1);
  const double s1 = std::sin(h1);
  const double c2 = std::cos(h2);
  const double s2 = std::sin(h2);
  // Dubeau 6.1.2–6.1.3 (the quaternion product q2 q1).
  const double cosHalf = c2 * c1 - s2 * s1 * n2.dot(n1);
  const Eigen::Vector3d sinHalfAxis = s2 * c1 * n2 + c2 * s1 * n1 + s2 * s1 * n2.cross(n1);
  const int sigma = t1.sigma() * t2.sigma();
  const double sinHalf = sinHalfAxis.norm();
  const Eigen::Vector3d n0 = sinHalf > 0.0 ? Eigen::Vector3d(sinHalfAxis / sinHalf)
                                           : Eigen::Vector3d(Eigen::Vector3d::UnitZ());
  // The proper angle 2·atan2 lies in [0, 2π]; back to T(σ0, n0, ·) and reduced mod 2π by the
  // canonicalisation.
  const double properAngle = 2.0 * std::atan2(sinHalf, cosHalf);
  return Orthogonal::fromCanonicalizedAxisAngle(sigma, n0, properAngle - (sigma == -1 ? kPi : 0.0));
}

Eigen::Matrix3d interpolate(const Orthogonal& t, double fraction) {
  const Eigen::Vector3d n = t.axis().value_or(Eigen::Vector3d::UnitZ());
  Eigen::Matrix3d turn = rodrigues(1, n, fraction * t.angleRad());
  if (t.sigma() == 1) {
    return turn;
  }
  // The mirror I − 2nnᵀ reached continuously: the component along n shrinks through zero.
  return turn * (Eigen::Matrix3d::Identity() - 2.0 * fraction * n * n.transpose());
}

}  // namespace rotviz

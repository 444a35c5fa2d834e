// rotviz::Orthogonal — an orthogonal transformation of R³, proper (det +1) or improper (det −1).
//
// Conventions (docs/math.md), used everywhere in rotviz:
// - Matrices act on column vectors, v' = T v; text and JSON give them row-major.
// - T(σ, n, θ) = σI + sinθ·N + (σ − cosθ)·M with N = [n]×, M = nnᵀ − I, n a unit vector.
// - Canonical parameters: θ ∈ [0, π] and axial((T − Tᵀ)/2) = sinθ·n. Where sinθ = 0 but an
//   axis exists (half-turn, or pure reflection) the largest |nᵢ| is made positive, lowest
//   index on ties. T = σI has no axis (θ = 0 for I, θ = π for −I).
// - Composition: "apply T1, then T2" is T2 · T1.
//
// Invariants of every Orthogonal value: the matrix is orthogonal to rounding (or within the
// tolerance it was accepted with), σ = sign(det), and (σ, axis, θ) are its canonical
// parameters, so T(σ, axis, θ) reproduces the matrix to a few ulp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "rotviz/base/result.hpp"

namespace rotviz {

// Default tolerance on max |TᵀT − I| for matrices given by a user.
inline constexpr double kDefaultOrthogonalityTol = 1e-9;

// The Rodrigues form T(σ, n, θ). `unitAxis` must have unit length (asserted), `sigma` ±1.
// σ − cosθ is evaluated as 2sin²(θ/2) or −2cos²(θ/2), so there is no cancellation near the
// ends of the angle range.
Eigen::Matrix3d rodrigues(int sigma, const Eigen::Vector3d& unitAxis, double angleRad);

// [n]×, the matrix with N v = n × v.
Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& n);

// max |TᵀT − I| over the entries.
double orthogonalityError(const Eigen::Matrix3d& t);

struct MatrixOptions {
  double tol = kDefaultOrthogonalityTol;
  // Replace the matrix by its nearest orthogonal matrix (the polar factor of its SVD) instead
  // of rejecting it when it is not orthogonal within tol.
  bool orthonormalize = false;
};

class Orthogonal;
Orthogonal composeClosedForm(const Orthogonal& t1, const Orthogonal& t2);

// What Orthogonal::fromMatrix found out about the matrix it was given.
struct MatrixInput;
// The rotation taking one direction to another, with Tseng's length ratio beside it.
struct VectorRotation;

class Orthogonal {
 public:
  // The identity.
  Orthogonal();

  // T(σ, n, θ) for any nonzero finite axis (normalised here), any finite angle and σ = ±1.
  static Result<Orthogonal> fromAxisAngle(const Eigen::Vector3d& axis, double angleRad,
                                          int sigma = 1);
  // Validates the matrix (finite, orthogonal within options.tol, or orthonormalised on
  // request), then decomposes it.
  static Result<MatrixInput> fromMatrix(const Eigen::Matrix3d& matrix,
                                        const MatrixOptions& options = {});
  // Any nonzero finite quaternion; it is normalised. q and −q give the same rotation.
  static Result<Orthogonal> fromQuaternion(const Eigen::Quaterniond& q);
  // The rotation about v_i × v_f taking the direction of v_i to that of v_f (docs/math.md). When
  // they are exactly antiparallel any half-turn about an axis perpendicular to v_i is right:
  // `halfTurnAxis` picks it (it must be perpendicular to v_i), or else the one docs/math.md names.
  static Result<VectorRotation> fromVectors(
      const Eigen::Vector3d& vi, const Eigen::Vector3d& vf,
      const std::optional<Eigen::Vector3d>& halfTurnAxis = std::nullopt);

  // Decomposes a matrix that the caller knows to be orthogonal (no validation). Programmer
  // error if it is not; use fromMatrix for anything from outside.
  static Orthogonal fromTrustedMatrix(const Eigen::Matrix3d& matrix);

  [[nodiscard]] const Eigen::Matrix3d& matrix() const { return matrix_; }
  [[nodiscard]] int sigma() const { return sigma_; }
  [[nodiscard]] bool isProper() const { return sigma_ == 1; }
  // The canonical unit axis; nullopt when T = σI.
  [[nodiscard]] const std::optional<Eigen::Vector3d>& axis() const { return axis_; }
  // The canonical angle, in [0, π].
  [[nodiscard]] double angleRad() const { return angleRad_; }
  [[nodiscard]] double det() const { return matrix_.determinant(); }
  [[nodiscard]] double orthogonalityError() const { return rotviz::orthogonalityError(matrix_); }

  // (cos θ/2, sin θ/2 · n) with w ≥ 0; nullopt for an improper transformation, which has none.
  [[nodiscard]] std::optional<Eigen::Quaterniond> quaternion() const;
  // θ·n (zero for the identity); nullopt for an improper transformation.
  [[nodiscard]] std::optional<Eigen::Vector3d> rotationVector() const;

  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& v) const { return matrix_ * v; }
  [[nodiscard]] Orthogonal inverse() const;
  // "this first, then `next`": next · this, by the matrix product.
  [[nodiscard]] Orthogonal then(const Orthogonal& next) const;

 private:
  friend Orthogonal composeClosedForm(const Orthogonal& t1, const Orthogonal& t2);

  Orthogonal(const Eigen::Matrix3d& matrix, int sigma, std::optional<Eigen::Vector3d> axis,
             double angleRad);
  // Canonical parameters of T(σ, n, θ) from exact inputs (n unit, θ any finite angle).
  static Orthogonal fromCanonicalizedAxisAngle(int sigma, const Eigen::Vector3d& unitAxis,
                                               double angleRad);

  Eigen::Matrix3d matrix_;
  int sigma_;
  std::optional<Eigen::Vector3d> axis_;
  double angleRad_;
};

struct MatrixInput {
  Orthogonal transform;
  double inputOrthogonalityError;  // max |TᵀT − I| of the matrix as given
  bool orthonormalized;            // true when the polar factor replaced the given matrix
};

struct VectorRotation {
  Orthogonal rotation;
  double lambda;      // |v_f| / |v_i|, Tseng's length ratio; never folded into the matrix
  bool antiparallel;  // the half-turn axis was chosen, not determined by the vectors
};

// The composition "t1 first, then t2" from Dubeau's closed forms (6.1.1–6.1.3): each factor
// is written as σ·T(1, n, θ + θ(σ)) with θ(+1) = 0, θ(−1) = π, the proper parts are composed
// by the half-angle (quaternion) formulas, and σ = σ1σ2. Agrees with t1.then(t2) to ~1e-14.
Orthogonal composeClosedForm(const Orthogonal& t1, const Orthogonal& t2);

// The motion from the identity (t = 0) to T (t = 1) used for animation (docs/math.md):
// σ = +1: T(1, n, tθ); σ = −1: R(n, tθ)·(I − 2t nnᵀ), which flattens the body onto the mirror
// plane at t = ½ and ends exactly at T. The intermediate matrices of the σ = −1 path are not
// orthogonal: that is the point of it. For T = −I (no axis) n = e_z is used.
Eigen::Matrix3d interpolate(const Orthogonal& t, double fraction);

// The largest |nᵢ| made positive (lowest index on ties): the sign rule for axes whose sign
// the matrix does not fix.
Eigen::Vector3d withCanonicalSign(const Eigen::Vector3d& n);

}  // namespace rotviz

// Property tests of the decomposition over many random orthogonal matrices of both σ and over
// the adversarial regions θ = 10⁻ᵏ and π − 10⁻ᵏ, k = 1..15.
#include <gtest/gtest.h>

#include "rotviz/core/orthogonal.hpp"
#include "test_support.hpp"

namespace rotviz {
namespace {

using test::kPi;
using test::maxAbs;

// ‖T(σ,n,θ) − T‖ ≤ 3e-15 was measured for this algorithm; 1e-14 leaves a margin.
constexpr double kReconstructionTol = 1e-14;
// The canonical parameters of an exactly given (n, θ) come back within a few ulp of π.
constexpr double kAngleTol = 4e-15;
// Axis error: the matrix entries keep relative precision near the degenerate ends, so the
// axis comes back to rounding level there too.
constexpr double kAxisTol = 1e-14;
constexpr int kRandomPerSigma = 100000;

void expectValidDecomposition(const Eigen::Matrix3d& m, const Orthogonal& t, int sigma) {
  ASSERT_EQ(t.sigma(), sigma);
  ASSERT_TRUE(t.axis().has_value());
  const Eigen::Vector3d& n = *t.axis();
  EXPECT_NEAR(n.norm(), 1.0, 1e-15);
  EXPECT_GE(t.angleRad(), 0.0);
  EXPECT_LE(t.angleRad(), kPi);
  const Eigen::Matrix3d rebuilt = rodrigues(sigma, n, t.angleRad());
  EXPECT_LT(maxAbs(rebuilt, m), kReconstructionTol);
  EXPECT_LT(orthogonalityError(rebuilt), kReconstructionTol);
  EXPECT_NEAR(rebuilt.determinant(), sigma, kReconstructionTol);
  // Canonical sign: axial((T − Tᵀ)/2) = sinθ·n with sinθ ≥ 0.
  const Eigen::Vector3d a(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
  EXPECT_GE(a.dot(n), -1e-15);
}

TEST(Properties, RandomOrthogonalMatricesBothSigma) {
  for (const int sigma : {1, -1}) {
    test::RandomInputs random(sigma == 1 ? 1 : 2);
    double worst = 0.0;
    for (int i = 0; i < kRandomPerSigma; ++i) {
      const Eigen::Matrix3d m = random.haarOrthogonal(sigma);
      const Result<MatrixInput> input = Orthogonal::fromMatrix(m);
      ASSERT_TRUE(input.ok());
      const Orthogonal& t = input->transform;
      expectValidDecomposition(m, t, sigma);
      worst = std::max(worst, maxAbs(rodrigues(sigma, *t.axis(), t.angleRad()), m));
      if (HasFailure()) {
        FAIL() << "at sample " << i << " sigma " << sigma;
      }
    }
    RecordProperty(sigma == 1 ? "worst_reconstruction_proper" : "worst_reconstruction_improper",
                   std::to_string(worst));
  }
}

TEST(Properties, QuaternionRotatesLikeTheMatrix) {
  test::RandomInputs random(3);
  for (int i = 0; i < kRandomPerSigma / 10; ++i) {
    const Orthogonal t = Orthogonal::fromTrustedMatrix(random.haarRotation());
    const Eigen::Quaterniond q = *t.quaternion();
    EXPECT_GE(q.w(), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const Eigen::Vector3d v = random.unitVector();
    // q v q* as a quaternion product, not through Eigen's matrix conversion.
    const Eigen::Quaterniond rotated =
        q * Eigen::Quaterniond(0.0, v.x(), v.y(), v.z()) * q.conjugate();
    EXPECT_LT((rotated.vec() - t.apply(v)).norm(), kReconstructionTol);
    // And the quaternion gives the same transformation back.
    EXPECT_LT(maxAbs(Orthogonal::fromQuaternion(q)->matrix(), t.matrix()), kReconstructionTol);
  }
}

TEST(Properties, ComposeEqualsProduct) {
  test::RandomInputs random(4);
  for (int i = 0; i < kRandomPerSigma / 10; ++i) {
    const int s1 = i % 2 == 0 ? 1 : -1;
    const int s2 = (i / 2) % 2 == 0 ? 1 : -1;
    const Orthogonal t1 = Orthogonal::fromTrustedMatrix(random.haarOrthogonal(s1));
    const Orthogonal t2 = Orthogonal::fromTrustedMatrix(random.haarOrthogonal(s2));
    // What "t1, then t2" means, independently of how then() computes it: each basis vector
    // carried by t1, then by t2, is a column of the result (the test once compared
    // then() with the very product it computes, so it could not fail).
    Eigen::Matrix3d applied;
    for (int k = 0; k < 3; ++k) {
      applied.col(k) = t2.apply(t1.apply(Eigen::Vector3d::Unit(k)));
    }
    const Orthogonal composed = t1.then(t2);
    EXPECT_LT(maxAbs(composed.matrix(), applied), kReconstructionTol);
    EXPECT_EQ(composed.sigma(), s1 * s2);
    // The order matters: the other order is another transformation (Haar-random factors do
    // not commute).
    EXPECT_GT(maxAbs(t2.then(t1).matrix(), applied), 1e-6);
    EXPECT_LT(maxAbs(composeClosedForm(t1, t2).matrix(), applied), 1e-14);
  }
}

// θ = 10⁻ᵏ and π − 10⁻ᵏ for both σ: the regions where acos and a/|a| fail.
TEST(Properties, AdversarialAnglesNearZeroAndPi) {
  test::RandomInputs random(5);
  double worstAngle = 0.0;
  double worstAxis = 0.0;
  for (const int sigma : {1, -1}) {
    for (int k = 1; k <= 15; ++k) {
      for (const double theta : {std::pow(10.0, -k), kPi - std::pow(10.0, -k)}) {
        for (int trial = 0; trial < 200; ++trial) {
          const Eigen::Vector3d n = random.unitVector();
          const Eigen::Matrix3d m = rodrigues(sigma, n, theta);
          const Result<MatrixInput> input = Orthogonal::fromMatrix(m);
          ASSERT_TRUE(input.ok());
          const Orthogonal& t = input->transform;
          expectValidDecomposition(m, t, sigma);
          const auto e = test::axisAngleError(*t.axis(), t.angleRad(), n, theta);
          worstAngle = std::max(worstAngle, e.angle);
          worstAxis = std::max(worstAxis, e.axis);
          ASSERT_LT(e.angle, kAngleTol) << "sigma " << sigma << " theta " << theta;
          ASSERT_LT(e.axis, kAxisTol) << "sigma " << sigma << " theta " << theta;
        }
      }
    }
  }
  RecordProperty("worst_angle_error", std::to_string(worstAngle));
  RecordProperty("worst_axis_error", std::to_string(worstAxis));
}

// Matrices given with the tolerated non-orthogonality still decompose to something whose
// reconstruction is as close to them as the tolerance allows.
TEST(Properties, SlightlyNonOrthogonalInputWithinTolerance) {
  test::RandomInputs random(6);
  for (int i = 0; i < 1000; ++i) {
    const int sigma = i % 2 == 0 ? 1 : -1;
    Eigen::Matrix3d m = random.haarOrthogonal(sigma);
    m(i % 3, (i / 3) % 3) += 2e-10;
    const Result<MatrixInput> input = Orthogonal::fromMatrix(m);
    ASSERT_TRUE(input.ok());
    const Orthogonal& t = input->transform;
    EXPECT_LT(maxAbs(rodrigues(sigma, *t.axis(), t.angleRad()), m), 1e-9);
  }
}

}  // namespace
}  // namespace rotviz

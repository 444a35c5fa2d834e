// The papers' numbered identities (Dubeau 4.2.2–4.2.5, 6.1.1–6.1.3, 6.2.1, 6.3.1; Tseng 4-3),
// each checked on random inputs of both σ.
#include <gtest/gtest.h>

#include "rotviz/core/orthogonal.hpp"
#include "test_support.hpp"

namespace rotviz {
namespace {

using test::kPi;
using test::maxAbs;

// Products and sums of a handful of O(1) terms: ~10 ulp; 1e-14 gives margin.
constexpr double kIdentityTol = 1e-14;
constexpr int kTrials = 2000;

struct Params {
  int sigma;
  Eigen::Vector3d n;
  double theta;
};

class Identities : public ::testing::TestWithParam<int> {
 protected:
  Params randomParams() {
    return Params{GetParam(), random_.unitVector(), random_.uniform(-2.0 * kPi, 2.0 * kPi)};
  }
  test::RandomInputs random_{GetParam() == 1 ? 101u : 202u};
};

TEST_P(Identities, Dubeau_4_2_2_EquivalentParametersAndInverse) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma, n, theta] = randomParams();
    const Eigen::Matrix3d t = rodrigues(sigma, n, theta);
    EXPECT_LT(maxAbs(rodrigues(sigma, -n, -theta), t), kIdentityTol);
    EXPECT_LT(maxAbs(rodrigues(sigma, n, theta + 2.0 * kPi), t), kIdentityTol);
    EXPECT_LT(maxAbs(rodrigues(sigma, n, theta - 4.0 * kPi), t), kIdentityTol);
    const Eigen::Matrix3d inverse = t.inverse();
    EXPECT_LT(maxAbs(rodrigues(sigma, n, -theta), inverse), kIdentityTol);
    EXPECT_LT(maxAbs(rodrigues(sigma, -n, theta), inverse), kIdentityTol);
    EXPECT_LT(maxAbs(t.transpose(), inverse), kIdentityTol);
  }
}

TEST_P(Identities, Dubeau_4_2_3_AxisIsNormalToTheMotion) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma, n, theta] = randomParams();
    const Eigen::Matrix3d t = rodrigues(sigma, n, theta);
    const Eigen::Vector3d v = random_.unitVector() * random_.uniform(0.1, 10.0);
    EXPECT_LT(std::abs(n.dot((t - sigma * Eigen::Matrix3d::Identity()) * v)), kIdentityTol * 10);
  }
}

TEST_P(Identities, Dubeau_4_2_4_Trace) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma, n, theta] = randomParams();
    EXPECT_NEAR(rodrigues(sigma, n, theta).trace(), sigma + 2.0 * std::cos(theta), kIdentityTol);
  }
}

TEST_P(Identities, Dubeau_4_2_5_SymmetricAndAntisymmetricParts) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma, n, theta] = randomParams();
    const Eigen::Matrix3d t = rodrigues(sigma, n, theta);
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d m = n * n.transpose() - identity;
    const Eigen::Matrix3d s = 0.5 * (t + t.transpose());
    const Eigen::Matrix3d a = 0.5 * (t - t.transpose());
    EXPECT_LT(maxAbs(s, sigma * identity + (sigma - std::cos(theta)) * m), kIdentityTol);
    EXPECT_LT(maxAbs(a, std::sin(theta) * crossMatrix(n)), kIdentityTol);
    EXPECT_LT(maxAbs(t, sigma * identity + a + (s - sigma * identity)), kIdentityTol);
  }
}

TEST_P(Identities, SpecialAngles) {
  for (int i = 0; i < kTrials / 10; ++i) {
    const int sigma = GetParam();
    const Eigen::Vector3d n = random_.unitVector();
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    // T(σ, n, (1−σ)π/2) = σI and T(σ, n, (1+σ)π/2) = σ(I − 2(I − nnᵀ)).
    EXPECT_LT(maxAbs(rodrigues(sigma, n, (1 - sigma) * kPi / 2), sigma * identity), kIdentityTol);
    EXPECT_LT(maxAbs(rodrigues(sigma, n, (1 + sigma) * kPi / 2),
                     sigma * (identity - 2.0 * (identity - n * n.transpose()))),
              kIdentityTol);
  }
}

TEST_P(Identities, Dubeau_6_1_1_SameAxisAddsAngles) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma2, n, theta2] = randomParams();
    const int sigma1 = i % 2 == 0 ? 1 : -1;
    const double theta1 = random_.uniform(-kPi, kPi);
    EXPECT_LT(maxAbs(rodrigues(sigma2, n, theta2) * rodrigues(sigma1, n, theta1),
                     rodrigues(sigma1 * sigma2, n, theta1 + theta2)),
              kIdentityTol);
  }
}

// The closed forms (half-angle / quaternion product, improper factors written as σ·T(1, n,
// θ + π)) agree with the matrix product; docs/math.md asks for ~1e-14.
TEST_P(Identities, Dubeau_6_1_2_ClosedFormCompositionEqualsProduct) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma2, n2, theta2] = randomParams();
    const int sigma1 = i % 2 == 0 ? 1 : -1;
    const Orthogonal t1 =
        *Orthogonal::fromAxisAngle(random_.unitVector(), random_.uniform(-kPi, kPi), sigma1);
    const Orthogonal t2 = *Orthogonal::fromAxisAngle(n2, theta2, sigma2);
    const Orthogonal closed = composeClosedForm(t1, t2);
    const Orthogonal product = t1.then(t2);
    EXPECT_EQ(closed.sigma(), sigma1 * sigma2);
    EXPECT_LT(maxAbs(closed.matrix(), t2.matrix() * t1.matrix()), kIdentityTol);
    EXPECT_GE(closed.angleRad(), 0.0);
    EXPECT_LE(closed.angleRad(), kPi);
    if (closed.axis() && product.axis()) {
      const auto e = test::axisAngleError(*closed.axis(), closed.angleRad(), *product.axis(),
                                          product.angleRad());
      EXPECT_LT(e.angle, 1e-13);
    }
  }
}

TEST_P(Identities, ClosedFormWithIdentityFactors) {
  const int sigma = GetParam();
  const Orthogonal t = *Orthogonal::fromAxisAngle(Eigen::Vector3d(1, 2, 3), 0.7, sigma);
  for (const Orthogonal& other :
       {Orthogonal(), *Orthogonal::fromAxisAngle(Eigen::Vector3d::UnitX(), kPi, -1)}) {
    EXPECT_LT(maxAbs(composeClosedForm(t, other).matrix(), other.matrix() * t.matrix()),
              kIdentityTol);
    EXPECT_LT(maxAbs(composeClosedForm(other, t).matrix(), t.matrix() * other.matrix()),
              kIdentityTol);
  }
}

// T(a × b) = σ·(Ta) × (Tb): the σ matters.
TEST_P(Identities, Dubeau_6_2_1_CrossProduct) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma, n, theta] = randomParams();
    const Eigen::Matrix3d t = rodrigues(sigma, n, theta);
    const Eigen::Vector3d a = random_.unitVector() * 2.0;
    const Eigen::Vector3d b = random_.unitVector() * 3.0;
    EXPECT_LT((t * a.cross(b) - sigma * (t * a).cross(t * b)).norm(), kIdentityTol * 10);
  }
}

// T₂T₁ = T(σ₁, σ₂T₂n₁, θ₁)·T₂: the σ₂ matters.
TEST_P(Identities, Dubeau_6_3_1_NonCommutativity) {
  for (int i = 0; i < kTrials; ++i) {
    const auto [sigma2, n2, theta2] = randomParams();
    const int sigma1 = i % 2 == 0 ? 1 : -1;
    const Eigen::Vector3d n1 = random_.unitVector();
    const double theta1 = random_.uniform(-kPi, kPi);
    const Eigen::Matrix3d t1 = rodrigues(sigma1, n1, theta1);
    const Eigen::Matrix3d t2 = rodrigues(sigma2, n2, theta2);
    const Eigen::Vector3d moved = (sigma2 * (t2 * n1)).normalized();
    EXPECT_LT(maxAbs(t2 * t1, rodrigues(sigma1, moved, theta1) * t2), kIdentityTol);
  }
}

INSTANTIATE_TEST_SUITE_P(BothSigma, Identities, ::testing::Values(1, -1),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return param.param == 1 ? "proper" : "improper";
                         });

// Tseng (4-3): r' = r + sinθ·p × r − (1 − cosθ)(r − (p·r)p), the geometric form of Q(p, θ).
TEST(Tseng, GeometricFormEqualsMatrix) {
  test::RandomInputs random(42);
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Vector3d p = random.unitVector();
    const double theta = random.uniform(-kPi, kPi);
    const Eigen::Vector3d r = random.unitVector() * random.uniform(0.1, 5.0);
    const Eigen::Vector3d geometric =
        r + std::sin(theta) * p.cross(r) - (1.0 - std::cos(theta)) * (r - p.dot(r) * p);
    EXPECT_LT((rodrigues(1, p, theta) * r - geometric).norm(), kIdentityTol * 10);
  }
}

// The improper form factors as a rotation and the mirror normal to the axis, which commute.
TEST(Dubeau, ImproperIsRotationTimesMirror) {
  test::RandomInputs random(43);
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Vector3d n = random.unitVector();
    const double theta = random.uniform(-kPi, kPi);
    const Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
    EXPECT_LT(maxAbs(rodrigues(-1, n, theta), rodrigues(1, n, theta) * mirror), kIdentityTol);
    EXPECT_LT(maxAbs(rodrigues(-1, n, theta), mirror * rodrigues(1, n, theta)), kIdentityTol);
  }
}

}  // namespace
}  // namespace rotviz

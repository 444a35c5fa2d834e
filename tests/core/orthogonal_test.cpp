// Hand-picked cases for rotviz::Orthogonal: one test aimed at each numerical branch of the
// decomposition and at each rule of docs/math.md for the inputs (the sign rule, the half-turn
// axis, the conventions).
#include "rotviz/core/orthogonal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "test_support.hpp"

namespace rotviz {
namespace {

using test::kPi;
using test::maxAbs;

// A correct double-precision decomposition is a few ulp from the truth; 1e-14 leaves a margin
// of ~50 ulp and none for the 1e-8 errors of acos-based formulas.
constexpr double kTight = 1e-14;

Orthogonal decomposed(const Eigen::Matrix3d& m) {
  Result<MatrixInput> input = Orthogonal::fromMatrix(m);
  EXPECT_TRUE(input.ok()) << (input.ok() ? "" : input.error().message());
  return input->transform;
}

TEST(Orthogonal, IdentityHasNoAxis) {
  const Orthogonal t = decomposed(Eigen::Matrix3d::Identity());
  EXPECT_EQ(t.sigma(), 1);
  EXPECT_FALSE(t.axis().has_value());
  EXPECT_EQ(t.angleRad(), 0.0);
  ASSERT_TRUE(t.quaternion().has_value());
  EXPECT_EQ(t.quaternion()->w(), 1.0);
  EXPECT_EQ(t.rotationVector()->norm(), 0.0);
}

TEST(Orthogonal, MinusIdentityHasNoAxisAndAnglePi) {
  const Orthogonal t = decomposed(-Eigen::Matrix3d::Identity());
  EXPECT_EQ(t.sigma(), -1);
  EXPECT_FALSE(t.axis().has_value());
  EXPECT_EQ(t.angleRad(), kPi);
  EXPECT_FALSE(t.quaternion().has_value());
}

TEST(Orthogonal, HalfTurnsAboutEachBasisAxis) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d m =
        2.0 * Eigen::Vector3d::Unit(k) * Eigen::Vector3d::Unit(k).transpose() -
        Eigen::Matrix3d::Identity();
    const Orthogonal t = decomposed(m);
    EXPECT_EQ(t.sigma(), 1);
    ASSERT_TRUE(t.axis().has_value());
    EXPECT_EQ(*t.axis(), Eigen::Vector3d::Unit(k)) << "axis " << k;  // sign rule: positive
    EXPECT_EQ(t.angleRad(), kPi);
  }
}

// The sign of a half-turn's axis is free; the largest component is made positive, the lowest
// index winning ties, whichever sign the input had.
TEST(Orthogonal, NearPiAxisSign) {
  const Result<Orthogonal> t = Orthogonal::fromAxisAngle(Eigen::Vector3d(-1.0, -1.0, 0.0), kPi);
  ASSERT_TRUE(t.ok());
  EXPECT_GT(t->axis()->x(), 0.0);
  EXPECT_GT(t->axis()->y(), 0.0);
  const Orthogonal again = decomposed(t->matrix());
  EXPECT_LT((*again.axis() - *t->axis()).norm(), kTight);
  EXPECT_LT(std::abs(again.angleRad() - kPi), kTight);

  // Just short of π the sign is fixed by sinθ·n, not by the rule.
  const Result<Orthogonal> near =
      Orthogonal::fromAxisAngle(Eigen::Vector3d(-0.6, -0.8, 0.0), kPi - 1e-6);
  ASSERT_TRUE(near.ok());
  const Orthogonal nearAgain = decomposed(near->matrix());
  EXPECT_LT((*nearAgain.axis() - Eigen::Vector3d(-0.6, -0.8, 0.0)).norm(), 1e-9);
}

// Regression: axis-angle input and matrix input decided "the sign is free" by
// different tests in the last-ulp band, so --axis 0,0,-1 --angle 3.1415926535897922rad gave
// +z (with the matrix about +z) although its sinθ = 1.0e-15 fixes −z, and a result did not
// survive a round trip through its own printed matrix. Over θ = π − k ulp and k·1e-16, both σ,
// basis and random axes of both signs: the axis of T(σ, n, θ) is the axis the decomposition of
// its matrix, printed at 17 digits and read back, gives; and where the sign is not free it is
// the sign given.
TEST(Orthogonal, AxisSignSurvivesItsPrintedMatrix) {
  test::RandomInputs random(77);
  std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(),
                                       -Eigen::Vector3d::UnitX(), Eigen::Vector3d(-1, -1, 0)};
  for (int i = 0; i < 8; ++i) {
    axes.push_back(random.unitVector());
  }
  std::vector<double> angles;
  double nearPi = kPi;
  for (int k = 0; k <= 40; ++k) {
    angles.push_back(nearPi);
    nearPi = std::nextafter(nearPi, 0.0);
    angles.push_back(k * 1e-16);
  }
  int freeSigns = 0;
  for (const int sigma : {1, -1}) {
    for (const Eigen::Vector3d& given : axes) {
      const Eigen::Vector3d n = given.normalized();
      for (const double theta : angles) {
        const Result<Orthogonal> t = Orthogonal::fromAxisAngle(n, theta, sigma);
        ASSERT_TRUE(t.ok());
        Eigen::Matrix3d printed;
        for (int k = 0; k < 9; ++k) {
          char text[32];
          std::snprintf(text, sizeof text, "%.17g", t->matrix()(k / 3, k % 3));
          printed(k / 3, k % 3) = std::strtod(text, nullptr);
        }
        ASSERT_EQ(printed, t->matrix());
        const Orthogonal back = decomposed(printed);
        ASSERT_EQ(back.axis().has_value(), t->axis().has_value()) << sigma << " " << theta;
        if (!t->axis()) {
          continue;
        }
        EXPECT_GT(back.axis()->dot(*t->axis()), 1.0 - 1e-12)
            << "sigma " << sigma << " theta " << theta << " axis " << n.transpose();
        // The sign given is kept unless sinθ is rounding noise on the symmetric branch.
        const bool free = std::abs(std::sin(theta)) < 1e-15 &&
                          ((sigma == 1 && theta > 1.0) || (sigma == -1 && theta < 1.0));
        freeSigns += free ? 1 : 0;
        if (!free && theta != 0.0) {
          EXPECT_GT(t->axis()->dot(n), 0.0) << "sigma " << sigma << " theta " << theta;
        }
      }
    }
  }
  EXPECT_GT(freeSigns, 0);
}

TEST(Orthogonal, PureReflectionIsImproperWithAngleZero) {
  const Orthogonal t = decomposed(Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal().toDenseMatrix());
  EXPECT_EQ(t.sigma(), -1);
  EXPECT_EQ(t.angleRad(), 0.0);
  ASSERT_TRUE(t.axis().has_value());
  EXPECT_EQ(*t.axis(), Eigen::Vector3d::UnitZ());
}

// acos(c) near c = 1 loses half the digits: θ = 1e-8 would come back off by ~1e-8. atan2 of
// the antisymmetric and symmetric parts keeps them all.
TEST(Orthogonal, NearZeroAngleKeepsDigits) {
  const Eigen::Vector3d n = Eigen::Vector3d(2.0, -3.0, 6.0) / 7.0;
  for (const double theta : {1e-8, 1e-12, 1e-15}) {
    const Orthogonal t = decomposed(rodrigues(1, n, theta));
    EXPECT_LT(std::abs(t.angleRad() - theta), 1e-14 * theta) << theta;  // relative
    EXPECT_LT((*t.axis() - n).norm(), kTight) << theta;
  }
}

// For σ = +1 near π (and σ = −1 near 0) a = sinθ·n is tiny; the axis comes from the symmetric
// part instead, and stays accurate where a/|a| would not.
TEST(Orthogonal, NearPiUsesSymmetricPart) {
  const Eigen::Vector3d n = Eigen::Vector3d(2.0, -3.0, 6.0) / 7.0;
  for (const double gap : {1e-3, 1e-8, 1e-12}) {
    const Orthogonal proper = decomposed(rodrigues(1, n, kPi - gap));
    const auto e1 = test::axisAngleError(*proper.axis(), proper.angleRad(), n, kPi - gap);
    EXPECT_LT(e1.axis, kTight) << gap;
    EXPECT_LT(e1.angle, kTight) << gap;
    const Orthogonal improper = decomposed(rodrigues(-1, n, gap));
    const auto e2 = test::axisAngleError(*improper.axis(), improper.angleRad(), n, gap);
    EXPECT_EQ(improper.sigma(), -1);
    EXPECT_LT(e2.axis, kTight) << gap;
    EXPECT_LT(e2.angle, kTight) << gap;
  }
}

TEST(Orthogonal, RejectsNonOrthogonalWithMeasuredError) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(0, 1) = 1e-6;
  const Result<MatrixInput> input = Orthogonal::fromMatrix(m);
  ASSERT_FALSE(input.ok());
  EXPECT_NE(input.error().message().find("1e-06"), std::string::npos) << input.error().message();
  EXPECT_NE(input.error().message().find("1e-09"), std::string::npos) << input.error().message();
  // A looser tolerance accepts it.
  EXPECT_TRUE(Orthogonal::fromMatrix(m, MatrixOptions{1e-5, false}).ok());
}

TEST(Orthogonal, OrthonormalizeTakesThePolarFactor) {
  test::RandomInputs random(7);
  const Eigen::Matrix3d q = random.haarOrthogonal(-1);
  Eigen::Matrix3d perturbed = q;
  perturbed(1, 2) += 1e-4;
  const Result<MatrixInput> input = Orthogonal::fromMatrix(perturbed, MatrixOptions{1e-9, true});
  ASSERT_TRUE(input.ok());
  EXPECT_TRUE(input->orthonormalized);
  EXPECT_GT(input->inputOrthogonalityError, 1e-5);
  EXPECT_LT(input->transform.orthogonalityError(), 1e-15);
  EXPECT_EQ(input->transform.sigma(), -1);
  EXPECT_LT(maxAbs(input->transform.matrix(), q), 1e-4);

  const Result<MatrixInput> singular =
      Orthogonal::fromMatrix(Eigen::Matrix3d::Zero(), MatrixOptions{1e-9, true});
  ASSERT_FALSE(singular.ok());
  EXPECT_NE(singular.error().message().find("singular"), std::string::npos);
}

TEST(Orthogonal, RejectsNonFiniteInput) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Orthogonal::fromMatrix(m).ok());
  EXPECT_FALSE(Orthogonal::fromMatrix(m, MatrixOptions{1e-9, true}).ok());
  EXPECT_FALSE(Orthogonal::fromAxisAngle(Eigen::Vector3d(INFINITY, 0, 0), 1.0).ok());
  EXPECT_FALSE(Orthogonal::fromAxisAngle(Eigen::Vector3d::UnitX(), NAN).ok());
  EXPECT_FALSE(Orthogonal::fromQuaternion(Eigen::Quaterniond(NAN, 0, 0, 0)).ok());
}

TEST(Orthogonal, AxisAnglePolicy) {
  EXPECT_FALSE(Orthogonal::fromAxisAngle(Eigen::Vector3d::Zero(), 1.0).ok());
  const Result<Orthogonal> badSigma = Orthogonal::fromAxisAngle(Eigen::Vector3d::UnitZ(), 1.0, 0);
  ASSERT_FALSE(badSigma.ok());
  EXPECT_NE(badSigma.error().message().find("sigma"), std::string::npos);
  // Any length of axis; any angle, reduced to [0, π] with the axis flipped as needed.
  const Result<Orthogonal> t =
      Orthogonal::fromAxisAngle(Eigen::Vector3d(0.0, 0.0, 1e-300), 2.0 * kPi - 0.5);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->angleRad(), 0.5, kTight);
  EXPECT_EQ(*t->axis(), -Eigen::Vector3d::UnitZ());
}

TEST(Orthogonal, QuaternionInput) {
  EXPECT_FALSE(Orthogonal::fromQuaternion(Eigen::Quaterniond(0, 0, 0, 0)).ok());
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;
  const double theta = 2.5;
  const Eigen::Quaterniond q(std::cos(theta / 2), std::sin(theta / 2) * n.x(),
                             std::sin(theta / 2) * n.y(), std::sin(theta / 2) * n.z());
  const Orthogonal fromQ = *Orthogonal::fromQuaternion(q);
  EXPECT_LT(maxAbs(fromQ.matrix(), rodrigues(1, n, theta)), kTight);
  // −q is the same rotation; an unnormalised q too.
  const Eigen::Quaterniond minusQ(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_LT(maxAbs(Orthogonal::fromQuaternion(minusQ)->matrix(), fromQ.matrix()), kTight);
  const Eigen::Quaterniond tinyQ(1e-200 * q.w(), 1e-200 * q.x(), 1e-200 * q.y(), 1e-200 * q.z());
  EXPECT_LT(maxAbs(Orthogonal::fromQuaternion(tinyQ)->matrix(), fromQ.matrix()), kTight);
  // Out: w ≥ 0 and (w, x, y, z) = (cos θ/2, sin θ/2 · n).
  const Eigen::Quaterniond out = *fromQ.quaternion();
  EXPECT_NEAR(out.w(), q.w(), kTight);
  EXPECT_LT((out.vec() - q.vec()).norm(), kTight);
}

// Tseng's example: v_i = (1, −1, 1)/√3 → v_f = (0, 0, −1), exactly as docs/math.md writes it.
TEST(FromVectors, TsengExample) {
  const double r3 = 1.0 / std::sqrt(3.0);
  const Eigen::Vector3d vi(r3, -r3, r3);
  const Eigen::Vector3d vf(0.0, 0.0, -1.0);
  const Result<VectorRotation> r = Orthogonal::fromVectors(vi, vf);
  ASSERT_TRUE(r.ok());
  EXPECT_LT((r->rotation.apply(vi) - vf).norm(), 1e-15);
  EXPECT_NEAR(r->lambda, 1.0, 1e-15);
  EXPECT_NEAR(r->rotation.angleRad(), 2.186276035465284, 1e-15);  // acos(−1/√3), 125.26°
  EXPECT_LT((*r->rotation.axis() - Eigen::Vector3d(1.0, 1.0, 0.0).normalized()).norm(), 1e-15);
  const double a = (1.0 - r3) / 2.0;
  const double b = (1.0 + r3) / 2.0;
  Eigen::Matrix3d exact;
  exact << a, b, r3, b, a, -r3, -r3, r3, -r3;
  EXPECT_LT(maxAbs(r->rotation.matrix(), exact), 1e-15);
}

TEST(FromVectors, AntiparallelChoosesDocumentedAxis) {
  const auto axisFor = [](const Eigen::Vector3d& v) {
    const Result<VectorRotation> r = Orthogonal::fromVectors(v, -2.0 * v);
    EXPECT_TRUE(r.ok());
    EXPECT_TRUE(r->antiparallel);
    EXPECT_EQ(r->rotation.angleRad(), kPi);
    EXPECT_NEAR(r->lambda, 2.0, 1e-15);
    EXPECT_LT((r->rotation.apply(v.normalized()) + v.normalized()).norm(), 1e-15);
    return *r->rotation.axis();
  };
  EXPECT_EQ(axisFor(Eigen::Vector3d::UnitX()), Eigen::Vector3d::UnitZ());  // e1 → −e1 gives e3
  EXPECT_EQ(axisFor(Eigen::Vector3d::UnitZ()), Eigen::Vector3d::UnitY());  // e3 → −e3 gives e2
  EXPECT_LT(std::abs(axisFor(Eigen::Vector3d(1.0, 2.0, 3.0)).dot(Eigen::Vector3d(1, 2, 3))), 1e-15);
}

TEST(FromVectors, AntiparallelHonoursGivenAxis) {
  const Eigen::Vector3d v = Eigen::Vector3d::UnitX();
  const Result<VectorRotation> r = Orthogonal::fromVectors(v, -v, Eigen::Vector3d(0.0, 3.0, 4.0));
  ASSERT_TRUE(r.ok());
  EXPECT_LT((*r->rotation.axis() - Eigen::Vector3d(0.0, 0.6, 0.8)).norm(), kTight);
  const Result<VectorRotation> skew =
      Orthogonal::fromVectors(v, -v, Eigen::Vector3d(1.0, 1.0, 0.0));
  ASSERT_FALSE(skew.ok());
  EXPECT_NE(skew.error().message().find("perpendicular"), std::string::npos);
}

// Within 1e-15 rad of antiparallel, plain â × b̂ is off by 0.1; re-orthogonalising the axis
// against â keeps the map at rounding level.
TEST(FromVectors, NearAntiparallelStaysExact) {
  test::RandomInputs random(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = random.unitVector();
    const Eigen::Vector3d perp = a.cross(random.unitVector()).normalized();
    for (const double gap : {1e-6, 1e-10, 1e-13, 1e-15}) {
      const Eigen::Vector3d b = (-a * std::cos(gap) + perp * std::sin(gap)).normalized();
      const Result<VectorRotation> r = Orthogonal::fromVectors(a, b);
      ASSERT_TRUE(r.ok());
      EXPECT_LT((r->rotation.apply(a) - b).norm(), 4e-15) << "gap " << gap;
      EXPECT_LT(r->rotation.orthogonalityError(), 4e-15);
    }
  }
}

TEST(FromVectors, ExtremeMagnitudes) {
  for (const double scale : {1e-200, 1e200, 1e-310}) {
    const Eigen::Vector3d vi = scale * Eigen::Vector3d(1.0, 2.0, -1.0);
    const Eigen::Vector3d vf = scale * Eigen::Vector3d(0.0, 3.0, 1.0);
    const Result<VectorRotation> r = Orthogonal::fromVectors(vi, vf);
    ASSERT_TRUE(r.ok()) << scale;
    EXPECT_NEAR(r->lambda, std::sqrt(10.0 / 6.0), 1e-14) << scale;
    EXPECT_LT((r->rotation.apply(Eigen::Vector3d(1, 2, -1).normalized()) -
               Eigen::Vector3d(0, 3, 1).normalized())
                  .norm(),
              1e-15);
  }
  // λ = 1e400 is not a double: an error, not an infinity in the output.
  EXPECT_FALSE(
      Orthogonal::fromVectors(Eigen::Vector3d(1e-200, 0, 0), Eigen::Vector3d(0, 1e200, 0)).ok());
}

TEST(FromVectors, DegenerateInputs) {
  EXPECT_FALSE(Orthogonal::fromVectors(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()).ok());
  EXPECT_FALSE(Orthogonal::fromVectors(Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()).ok());
  EXPECT_FALSE(Orthogonal::fromVectors(Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::UnitX()).ok());
  const Result<VectorRotation> same =
      Orthogonal::fromVectors(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(2, 4, 6));
  ASSERT_TRUE(same.ok());
  EXPECT_FALSE(same->rotation.axis().has_value());
  EXPECT_EQ(same->rotation.angleRad(), 0.0);
  EXPECT_NEAR(same->lambda, 2.0, 1e-15);
}

TEST(Interpolate, EndsAtIdentityAndTarget) {
  test::RandomInputs random(3);
  for (const int sigma : {1, -1}) {
    for (int trial = 0; trial < 100; ++trial) {
      const Orthogonal t = Orthogonal::fromTrustedMatrix(random.haarOrthogonal(sigma));
      EXPECT_LT(maxAbs(interpolate(t, 0.0), Eigen::Matrix3d::Identity()), kTight);
      EXPECT_LT(maxAbs(interpolate(t, 1.0), t.matrix()), kTight);
      // Continuous: small steps in t move the matrix by small amounts.
      for (int k = 0; k < 20; ++k) {
        EXPECT_LT(maxAbs(interpolate(t, k / 20.0), interpolate(t, (k + 1) / 20.0)), 0.5);
      }
    }
  }
}

// The improper path flattens the body onto the mirror plane halfway, and the rotation part
// is half done there.
TEST(Interpolate, ImproperPathPassesThroughMirrorPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, -2.0, 2.0) / 3.0;
  const Orthogonal t = *Orthogonal::fromAxisAngle(n, 1.2, -1);
  const Eigen::Matrix3d half = interpolate(t, 0.5);
  EXPECT_NEAR(half.determinant(), 0.0, kTight);
  EXPECT_LT((n.transpose() * half).norm(), kTight);  // everything lands in the plane ⟂ n
  EXPECT_GT(interpolate(t, 0.25).determinant(), 0.0);
  EXPECT_LT(interpolate(t, 0.75).determinant(), 0.0);
  // −I has no axis; the path still ends there.
  const Orthogonal minusI = Orthogonal::fromTrustedMatrix(-Eigen::Matrix3d::Identity());
  ASSERT_FALSE(minusI.axis().has_value());
  EXPECT_LT(maxAbs(interpolate(minusI, 1.0), -Eigen::Matrix3d::Identity()), kTight);
}

TEST(Orthogonal, InverseAndThen) {
  test::RandomInputs random(5);
  for (const int sigma : {1, -1}) {
    const Orthogonal t = Orthogonal::fromTrustedMatrix(random.haarOrthogonal(sigma));
    EXPECT_LT(maxAbs(t.then(t.inverse()).matrix(), Eigen::Matrix3d::Identity()), kTight);
    EXPECT_LT(maxAbs(t.inverse().matrix(), t.matrix().transpose()), 0.0 + 1e-300);
    EXPECT_EQ(t.inverse().sigma(), sigma);
    EXPECT_LT((*t.inverse().axis() + *t.axis()).norm(), kTight);
  }
  // A half-turn is its own inverse, axis and all.
  const Orthogonal half = *Orthogonal::fromAxisAngle(Eigen::Vector3d(0, 1, 1), kPi);
  EXPECT_LT((*half.inverse().axis() - *half.axis()).norm(), kTight);
}

}  // namespace
}  // namespace rotviz

// Euler angles: the convention checked against SciPy's values (computed independently with
// scipy.spatial.transform.Rotation.from_euler), and round trips in all 24 named sequences.
#include "rotviz/core/euler.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rotviz {
namespace {

using test::kPi;
using test::maxAbs;

constexpr double kRoundTripTol = 1e-14;

Eigen::Matrix3d rowMajor(const std::array<double, 9>& values) {
  Eigen::Matrix3d m;
  m << values[0], values[1], values[2], values[3], values[4], values[5], values[6], values[7],
      values[8];
  return m;
}

Eigen::Vector3d degrees(double a, double b, double c) {
  return Eigen::Vector3d(a, b, c) * (kPi / 180.0);
}

struct SciPyCase {
  const char* sequence;
  Eigen::Vector3d anglesDeg;
  std::array<double, 9> matrix;
};

TEST(Euler, MatchesSciPyConvention) {
  const SciPyCase cases[] = {
      {"ZYX",
       {30, 20, 10},
       {0.8137976813493736, -0.44096961052988237, 0.37852230636979245, 0.4698463103929541,
        0.8825641192593855, 0.01802831123629728, -0.34202014332566866, 0.16317591116653482,
        0.9254165783983233}},
      {"xyz",
       {30, 20, 10},
       {0.9254165783983233, 0.01802831123629728, 0.37852230636979245, 0.16317591116653482,
        0.8825641192593855, -0.44096961052988237, -0.34202014332566866, 0.4698463103929541,
        0.8137976813493736}},
      {"ZXZ",
       {40, -70, 15},
       {0.6830416995686313, -0.41062212029706346, -0.6040227735550535, 0.6886964235851638,
        0.0867094317514262, 0.7198463103929541, -0.24321034680169384, -0.9076733711903685,
        0.3420201433256689}},
      {"yzy",
       {-120, 35, 80},
       {0.7817464020909812, -0.09960050292505122, -0.6155910189686676, -0.28678821817552286,
        0.8191520442889917, -0.4967317648921541, 0.5537373752362346, 0.5648625214636234,
        0.61180491262513}},
  };
  for (const SciPyCase& c : cases) {
    const EulerSequence sequence = *parseEulerSequence(c.sequence);
    const Eigen::Vector3d angles = c.anglesDeg * (kPi / 180.0);
    EXPECT_LT(maxAbs(eulerToMatrix(sequence, angles), rowMajor(c.matrix)), 1e-15) << c.sequence;
    // And back: to the same angles where they lie in the principal ranges (ZXZ's middle
    // angle −70° does not: it comes back as +70° with the outer angles moved by 180°).
    const EulerAngles back = toEuler(fromEuler(sequence, angles), sequence);
    EXPECT_LT(maxAbs(eulerToMatrix(sequence, back.anglesRad), rowMajor(c.matrix)), 1e-15);
    if (angles[1] >= 0.0) {
      EXPECT_LT((back.anglesRad - angles).cwiseAbs().maxCoeff(), kRoundTripTol) << c.sequence;
    }
    EXPECT_FALSE(back.gimbalLock);
  }
}

std::vector<std::string> allSequences() {
  std::vector<std::string> names;
  const char axes[] = {'x', 'y', 'z'};
  for (const char a : axes) {
    for (const char b : axes) {
      for (const char c : axes) {
        if (a != b && b != c) {
          names.push_back({a, b, c});
          names.push_back({char(a - 32), char(b - 32), char(c - 32)});
        }
      }
    }
  }
  return names;
}

TEST(Euler, AllTwentyFourSequencesRoundTrip) {
  const auto names = allSequences();
  ASSERT_EQ(names.size(), 24u);
  test::RandomInputs random(9);
  for (const std::string& name : names) {
    const EulerSequence sequence = *parseEulerSequence(name);
    EXPECT_EQ(sequence.name(), name);
    for (int i = 0; i < 500; ++i) {
      const Orthogonal t = Orthogonal::fromTrustedMatrix(random.haarRotation());
      const EulerAngles angles = toEuler(t, sequence);
      EXPECT_LT(maxAbs(eulerToMatrix(sequence, angles.anglesRad), t.matrix()), kRoundTripTol)
          << name;
      const bool taitBryan = sequence.axes[0] != sequence.axes[2];
      EXPECT_LE(std::abs(angles.anglesRad[1]), taitBryan ? kPi / 2 : kPi) << name;
      if (!taitBryan) {
        EXPECT_GE(angles.anglesRad[1], 0.0) << name;
      }
    }
  }
}

// At and next to gimbal lock only the sum (or difference) of the outer angles is fixed: the
// lock is reported and the angles still reproduce the matrix.
TEST(Euler, GimbalLockIsReportedAndExact) {
  for (const std::string& name : allSequences()) {
    const EulerSequence sequence = *parseEulerSequence(name);
    const bool taitBryan = sequence.axes[0] != sequence.axes[2];
    for (const double lockAngle :
         taitBryan ? std::vector<double>{kPi / 2, -kPi / 2} : std::vector<double>{0.0, kPi}) {
      for (const double offset : {0.0, 1e-13, 1e-9}) {
        const Eigen::Vector3d angles(0.7, lockAngle + (lockAngle > 0 ? -offset : offset), -0.3);
        const Eigen::Matrix3d m = eulerToMatrix(sequence, angles);
        const EulerAngles back = toEuler(Orthogonal::fromTrustedMatrix(m), sequence);
        EXPECT_TRUE(back.gimbalLock) << name << " offset " << offset;
        EXPECT_LT(maxAbs(eulerToMatrix(sequence, back.anglesRad), m), kRoundTripTol)
            << name << " offset " << offset;
      }
    }
    // At exact lock the third angle is the one set to 0, intrinsic or extrinsic (SciPy's
    // convention; extrinsic sequences zeroed the first).
    for (const double lockAngle :
         taitBryan ? std::vector<double>{kPi / 2, -kPi / 2} : std::vector<double>{0.0, kPi}) {
      const Eigen::Matrix3d m = eulerToMatrix(sequence, Eigen::Vector3d(0.7, lockAngle, -0.3));
      const EulerAngles back = toEuler(Orthogonal::fromTrustedMatrix(m), sequence);
      EXPECT_LT(std::abs(back.anglesRad[2]), 1e-15) << name << " at " << lockAngle;
      EXPECT_GT(std::abs(back.anglesRad[0]), 0.1) << name << " at " << lockAngle;
      EXPECT_LT(maxAbs(eulerToMatrix(sequence, back.anglesRad), m), kRoundTripTol) << name;
    }
    const EulerAngles clear =
        toEuler(fromEuler(sequence, degrees(10, taitBryan ? 45 : 60, 20)), sequence);
    EXPECT_FALSE(clear.gimbalLock) << name;
  }
}

TEST(Euler, RejectsBadSequences) {
  for (const char* bad : {"", "XY", "XYZX", "XXY", "XYY", "Xyz", "abc", "x1z"}) {
    EXPECT_FALSE(parseEulerSequence(bad).ok()) << bad;
  }
}

}  // namespace
}  // namespace rotviz

// Rotation specs and value parsing: each accepted form, and each class of bad input with the
// message naming the input.
#include "rotviz/scene/rotation_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

constexpr double kPi = std::numbers::pi;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Values, Numbers) {
  EXPECT_EQ(*parseNumber("1.5"), 1.5);
  EXPECT_EQ(*parseNumber(" -2e-3 "), -2e-3);
  EXPECT_EQ(*parseNumber("+4"), 4.0);
  for (const char* bad : {"", "abc", "1.5x", "nan", "inf", "-inf", "1e999", "--1", "+-1"}) {
    const Result<double> r = parseNumber(bad);
    EXPECT_FALSE(r.ok()) << bad;
  }
}

TEST(Values, Lists) {
  EXPECT_EQ(*parseVector3("1,-2,3.5"), Eigen::Vector3d(1, -2, 3.5));
  const Result<Eigen::Vector3d> two = parseVector3("1,2");
  ASSERT_FALSE(two.ok());
  EXPECT_TRUE(contains(two.error().message(), "expected 3")) << two.error().message();
  EXPECT_TRUE(contains(two.error().message(), "got 2")) << two.error().message();
  EXPECT_FALSE(parseVector3("1,2,3,4").ok());
  EXPECT_FALSE(parseVector3("1,,3").ok());
  EXPECT_FALSE(parseVector3("1,nan,3").ok());
}

TEST(Values, AnglesWithUnits) {
  EXPECT_EQ(*parseAngleRad("180deg"), kPi);  // exactly the double π
  EXPECT_EQ(*parseAngleRad("90"), kPi / 2);  // bare numbers are degrees
  EXPECT_EQ(*parseAngleRad("0.5rad"), 0.5);
  EXPECT_NEAR(*parseAngleRad("30deg"), kPi / 6, 1e-16);
  const Result<double> unit = parseAngleRad("30grad");
  ASSERT_FALSE(unit.ok());
  EXPECT_TRUE(contains(unit.error().message(), "unknown angle unit")) << unit.error().message();
  EXPECT_FALSE(parseAngleRad("deg").ok());
  EXPECT_FALSE(parseAngleRad("nan").ok());
  EXPECT_FALSE(parseAngleRad("1e400rad").ok());
}

// Lengths in a document's units: inches, centimetres, millimetres, TeX points
// (72.27 to the inch) and PostScript's big points (72).
TEST(Values, LengthsWithUnits) {
  EXPECT_EQ(*parseLength("3.3in"), 3.3);
  EXPECT_NEAR(*parseLength("8.5cm"), 8.5 / 2.54, 1e-15);
  EXPECT_NEAR(*parseLength("85mm"), 85 / 25.4, 1e-15);
  EXPECT_NEAR(*parseLength("72.27pt"), 1.0, 1e-15);
  EXPECT_NEAR(*parseLength("72bp"), 1.0, 1e-15);
  EXPECT_EQ(*parseLengthPoints("9pt"), 9.0);  // exactly as given
  EXPECT_NEAR(*parseLengthPoints("1in"), 72.27, 1e-12);
  for (const char* bad : {"3", "3.3px", "in", "-1in", "0mm", "500in", "nanin", "3.3 in"}) {
    EXPECT_FALSE(parseLength(bad).ok()) << bad;
  }
  EXPECT_TRUE(contains(parseLength("3").error().message(), "3.3in")) << "the message shows how";
}

// Regression: what mathematicians type. The grammar: [number] [pi | π] [/N]
// [deg | ° | rad]; a multiple of π is in radians, a bare number in degrees.
TEST(Values, AnglesAsMathematiciansWriteThem) {
  EXPECT_EQ(*parseAngleRad("90\u00b0"), kPi / 2);
  EXPECT_EQ(*parseAngleRad("pi/2"), kPi / 2);
  EXPECT_EQ(*parseAngleRad("\u03c0/2"), kPi / 2);
  EXPECT_EQ(*parseAngleRad("2pi/3"), 2 * kPi / 3);
  EXPECT_EQ(*parseAngleRad("-\u03c0/4"), -kPi / 4);
  EXPECT_EQ(*parseAngleRad("pi"), kPi);
  EXPECT_EQ(*parseAngleRad("-pi"), -kPi);
  EXPECT_EQ(*parseAngleRad("1.5pi rad"), 1.5 * kPi);
  EXPECT_EQ(*parseAngleRad("2 pi"), 2 * kPi);
  EXPECT_NEAR(*parseAngleRad("360/7deg"), 2 * kPi / 7, 1e-15);
  EXPECT_EQ(*parseAngleRad("1/4rad"), 0.25);
  for (const char* bad :
       {"pi/0", "pi/", "pi/2deg", "90\u00b0\u00b0", "pi/x", "pie", "2pi/-3", "/2", "pi/1.5"}) {
    EXPECT_FALSE(parseAngleRad(bad).ok()) << bad;
  }
  EXPECT_TRUE(contains(parseAngleRad("pi/2deg").error().message(), "radians")) << "pi/2deg";
}

TEST(RotationSpec, ParsesEachForm) {
  const auto resolved = [](const char* text) {
    const Result<RotationSpec> spec = parseRotationSpec(text, "spec");
    EXPECT_TRUE(spec.ok()) << text << ": " << (spec.ok() ? "" : spec.error().message());
    const Result<ResolvedRotation> r = resolveRotation(*spec);
    EXPECT_TRUE(r.ok()) << text << ": " << (r.ok() ? "" : r.error().message());
    return *r;
  };
  const ResolvedRotation axisAngle = resolved("axis=0,0,2;angle=90deg");
  EXPECT_NEAR(axisAngle.transform.angleRad(), kPi / 2, 1e-15);
  EXPECT_EQ(*axisAngle.transform.axis(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(resolved("axis=0,0,1;angle=0.3rad;improper").transform.sigma(), -1);
  EXPECT_EQ(resolved("axis=0,0,1;angle=0.3rad;sigma=-1").transform.sigma(), -1);
  // improper=true / false, as in scene files.
  EXPECT_EQ(resolved("axis=0,0,1;angle=0.3rad;improper=true").transform.sigma(), -1);
  EXPECT_EQ(resolved("axis=0,0,1;angle=0.3rad;improper=false").transform.sigma(), 1);
  EXPECT_EQ(resolved("axis=0,0,1;angle=pi/3;improper=false;sigma=-1").transform.sigma(), -1);
  const ResolvedRotation fromTo = resolved("from=1,0,0;to=0,2,0");
  EXPECT_NEAR(fromTo.lambda, 2.0, 1e-15);
  EXPECT_LT((fromTo.transform.apply(Eigen::Vector3d::UnitX()) - Eigen::Vector3d::UnitY()).norm(),
            1e-15);
  const ResolvedRotation antiparallel = resolved("from=1,0,0;to=-1,0,0;half-turn-axis=0,1,0");
  EXPECT_EQ(*antiparallel.transform.axis(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(antiparallel.notes.size(), 1u);
  EXPECT_EQ(resolved("matrix=1,0,0,0,-1,0,0,0,-1").transform.angleRad(), kPi);
  // Row-major: the (0,1) entry is the second number.
  const ResolvedRotation quarter = resolved("matrix=0,-1,0,1,0,0,0,0,1");
  EXPECT_EQ(*quarter.transform.axis(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(resolved("quat=0,0,0,3").transform.angleRad(), kPi, 1e-15);
  EXPECT_NEAR(resolved("euler=ZYX:90,0,0").transform.angleRad(), kPi / 2, 1e-15);
  EXPECT_NEAR(resolved("euler=xyz:0.5rad,0,0").transform.angleRad(), 0.5, 1e-15);
}

TEST(RotationSpec, BadSpecsNameTheKey) {
  struct Bad {
    const char* text;
    const char* expect;
  };
  const Bad cases[] = {
      {"axis=0,0,1", "needs angle"},
      {"angle=30", "needs axis"},
      {"axis=0,0;angle=30", "axis: expected 3"},
      {"axis=0,0,0;angle=30", "zero vector"},
      {"axis=0,0,1;angle=30furlongs", "unknown angle unit"},
      {"axis=0,0,1;angle=30;sigma=0", "sigma must be 1 or -1"},
      {"axis=0,0,1;angle=30;sigma=2", "sigma must be 1 or -1"},
      {"axis=0,0,1;angel=30", "did you mean angle"},
      {"axis=0,0,1;angle=30;matrix=1,0,0,0,1,0,0,0,1", "conflicting"},
      {"axis=0,0,1;axis=1,0,0;angle=3", "given twice"},
      {"from=1,0,0", "needs to"},
      {"from=0,0,0;to=1,0,0", "zero vector"},
      {"matrix=1,0,0", "expected 9"},
      {"quat=0,0,0,0", "zero quaternion"},
      {"quat=1,0,0", "expected 4"},
      {"euler=ZYX:1,2", "three angles"},
      {"euler=ZZX:1,2,3", "repeats an axis"},
      {"euler=30,20,10", "SEQ:A,B,C"},
      {"improper", "no rotation given"},
      {"from=1,0,0;to=0,1,0;improper", "applies only to an axis and angle"},
      {"axis=0,0,1;angle=30;improper=yes", "expected no value, true or false"},
      {"axis=0,0,1;angle=30;improper=true;sigma=1", "contradicts improper"},
      {"", "empty"},
  };
  for (const Bad& bad : cases) {
    const Result<RotationSpec> spec = parseRotationSpec(bad.text, "--rotation 1");
    ASSERT_FALSE(spec.ok()) << bad.text;
    EXPECT_TRUE(contains(spec.error().message(), bad.expect))
        << bad.text << " -> " << spec.error().message();
    EXPECT_TRUE(contains(spec.error().message(), "--rotation 1")) << spec.error().message();
  }
}

TEST(RotationSpec, ResolveErrorsNameTheSpec) {
  const Result<RotationSpec> spec = parseRotationSpec("matrix=2,0,0,0,2,0,0,0,2", "--matrix");
  ASSERT_TRUE(spec.ok());
  const Result<ResolvedRotation> r = resolveRotation(*spec);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.error().message(), "--matrix: matrix is not orthogonal"))
      << r.error().message();
  EXPECT_TRUE(contains(r.error().message(), "= 3")) << r.error().message();
  MatrixOptions loose;
  loose.orthonormalize = true;
  const Result<ResolvedRotation> fixed = resolveRotation(*spec, loose);
  ASSERT_TRUE(fixed.ok());
  EXPECT_EQ(fixed->notes.size(), 1u);
}

TEST(Composition, FirstGivenActsFirst) {
  const RotationSpec z = *parseRotationSpec("axis=0,0,1;angle=90", "1");
  const RotationSpec x = *parseRotationSpec("axis=1,0,0;angle=90", "2");
  const Composition c = *resolveComposition({z, x});
  ASSERT_EQ(c.steps.size(), 2u);
  const Eigen::Matrix3d expected = c.steps[1].transform.matrix() * c.steps[0].transform.matrix();
  EXPECT_LT((c.result.matrix() - expected).cwiseAbs().maxCoeff(), 1e-300 + 0.0);
  // e_x → (z first) e_y → (x second) e_z.
  EXPECT_LT((c.result.apply(Eigen::Vector3d::UnitX()) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(DefaultExample, IsTsengs) {
  const ResolvedRotation r = *resolveRotation(defaultExampleSpec());
  EXPECT_NEAR(r.transform.angleRad() * 180.0 / kPi, 125.26438968275465, 1e-12);
  EXPECT_LT((r.transform.apply(*r.from) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
}

}  // namespace
}  // namespace rotviz

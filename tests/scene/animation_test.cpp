// The animation's timeline, poses and frame figures (docs/math.md, "Animating from the identity to
// T"): each checked against what the motion must do (the identity at the start, exactly T at the
// end, the mirror path flat half-way), not against earlier output.
#include "rotviz/scene/animation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rotviz {
namespace {

constexpr double kPi = std::numbers::pi;

Composition rotationOf(const std::vector<RotationSpec>& specs) {
  Result<Composition> c = resolveComposition(specs);
  EXPECT_TRUE(c.ok());
  return *c;
}

RotationSpec axisAngle(const char* axis, const char* angle, int sigma = 1) {
  Result<RotationSpec> spec = parseRotationSpec(
      std::string("axis=") + axis + ";angle=" + angle + (sigma < 0 ? ";sigma=-1" : ""), "test");
  EXPECT_TRUE(spec.ok());
  return *spec;
}

TEST(Timeline, EndsAndSteps) {
  Timeline t;
  t.motionFrames = 5;
  EXPECT_EQ(t.totalFrames(), 5);
  EXPECT_EQ(t.parameter(0), 0.0);
  EXPECT_EQ(t.parameter(2), 0.5);
  EXPECT_EQ(t.parameter(4), 1.0);
  EXPECT_EQ(t.progress(4), 1.0);
}

TEST(Timeline, LoopLeavesOutTheEndPose) {
  Timeline t;
  t.motionFrames = 4;
  t.loop = true;
  EXPECT_EQ(t.parameter(0), 0.0);
  EXPECT_EQ(t.parameter(1), 0.25);
  EXPECT_EQ(t.parameter(3), 0.75);
  EXPECT_EQ(t.progress(3), 0.75);
}

TEST(Timeline, HoldsRepeatTheEndPoses) {
  Timeline t;
  t.motionFrames = 3;
  t.holdStart = 2;
  t.holdEnd = 1;
  ASSERT_EQ(t.totalFrames(), 6);
  const double expected[] = {0.0, 0.0, 0.0, 0.5, 1.0, 1.0};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(t.parameter(k), expected[k]) << k;
  }
}

TEST(Timeline, SmoothEasingKeepsTheEndsAndIsMonotonic) {
  Timeline t;
  t.motionFrames = 41;
  t.easing = Easing::Smooth;
  EXPECT_EQ(t.parameter(0), 0.0);
  EXPECT_EQ(t.parameter(20), 0.5);
  EXPECT_EQ(t.parameter(40), 1.0);
  EXPECT_LT(t.parameter(1), 1.0 / 40);  // starts slower than linear
  for (int k = 1; k < 41; ++k) {
    EXPECT_GT(t.parameter(k), t.parameter(k - 1)) << k;
  }
}

TEST(Timeline, SingleFrameShowsT) {
  Timeline t;
  t.motionFrames = 1;
  EXPECT_EQ(t.parameter(0), 1.0);
}

TEST(Timeline, Limits) {
  Timeline t;
  t.motionFrames = 0;
  EXPECT_FALSE(t.validate().ok());
  t.motionFrames = 10;
  t.holdEnd = -1;
  EXPECT_FALSE(t.validate().ok());
  t.holdEnd = kMaxFrames;
  const Result<void> tooMany = t.validate();
  ASSERT_FALSE(tooMany.ok());
  EXPECT_NE(tooMany.error().message().find(std::to_string(kMaxFrames)), std::string::npos);
  EXPECT_FALSE(parseEasing("bouncy").ok());
  EXPECT_EQ(*parseEasing("smooth"), Easing::Smooth);
}

TEST(Pose, ProperStartsAtIdentityEndsAtTAndStaysARotation) {
  const Composition c = rotationOf({axisAngle("1,2,-1", "140deg")});
  EXPECT_EQ(poseAt(c, 0.0).matrix, Eigen::Matrix3d::Identity());
  EXPECT_EQ(poseAt(c, 1.0).matrix, c.result.matrix());
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, -1).normalized();
  for (const double t : {0.1, 0.37, 0.5, 0.9}) {
    const Eigen::Matrix3d p = poseAt(c, t).matrix;
    EXPECT_LT(orthogonalityError(p), 1e-14) << t;
    EXPECT_NEAR(p.determinant(), 1.0, 1e-14) << t;
    EXPECT_LT((p - rodrigues(1, n, t * 140.0 * kPi / 180.0)).cwiseAbs().maxCoeff(), 1e-14) << t;
  }
}

TEST(Pose, ImproperIsFlatHalfWayAndEndsAtT) {
  const Composition c = rotationOf({axisAngle("0,0,1", "90deg", -1)});
  EXPECT_EQ(poseAt(c, 0.0).matrix, Eigen::Matrix3d::Identity());
  EXPECT_LT((poseAt(c, 1.0).matrix - c.result.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::Matrix3d half = poseAt(c, 0.5).matrix;
  // Everything lands in the mirror plane z = 0: the body is flat.
  EXPECT_LT((half * Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_NEAR(half.determinant(), 0.0, 1e-15);
  // Before half-way the body keeps its handedness, after it the mirror image's.
  EXPECT_GT(poseAt(c, 0.4).matrix.determinant(), 0.0);
  EXPECT_LT(poseAt(c, 0.6).matrix.determinant(), 0.0);
}

TEST(Pose, CompositionPlaysFactorAfterFactor) {
  const RotationSpec first = axisAngle("1,0,0", "60deg");
  const RotationSpec second = axisAngle("0,0,1", "30deg");
  const Composition c = rotationOf({first, second});
  const Composition one = rotationOf({first});
  const Composition two = rotationOf({second});
  EXPECT_EQ(poseAt(c, 0.5).matrix, one.result.matrix());  // the first factor done
  EXPECT_EQ(poseAt(c, 0.5).step, 1u);
  const Eigen::Matrix3d quarter = poseAt(c, 0.25).matrix;  // half of the first
  EXPECT_LT((quarter - rodrigues(1, Eigen::Vector3d::UnitX(), kPi / 6)).cwiseAbs().maxCoeff(),
            1e-15);
  const Eigen::Matrix3d threeQuarters = poseAt(c, 0.75).matrix;  // then half of the second
  EXPECT_LT((threeQuarters - rodrigues(1, Eigen::Vector3d::UnitZ(), kPi / 12) * one.result.matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
  EXPECT_LT(
      (poseAt(c, 1.0).matrix - two.result.matrix() * one.result.matrix()).cwiseAbs().maxCoeff(),
      1e-15);
}

TEST(AnimationFrame, TheMovingVectorGoesFromViToTvi) {
  const Composition example = [] {
    Result<Composition> r = resolveComposition({defaultExampleSpec()});
    return *r;
  }();
  const FigureOptions options;
  const Figure start = buildAnimationFrame(example, options, 0.0);
  const Figure end = buildAnimationFrame(example, options, 1.0);
  const Eigen::Vector3d vi = Eigen::Vector3d(1, -1, 1) / std::sqrt(3.0);
  EXPECT_LT((start.anchors.at("v_tip") - vi).norm(), 1e-15);
  EXPECT_LT((end.anchors.at("v_tip") - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  EXPECT_EQ(end.anchors.at("v_tip"), example.result.apply(vi));
  EXPECT_EQ(start.anchors.at("vf_tip"), end.anchors.at("vf_tip"));
  EXPECT_TRUE(start.arcs.empty());  // nothing swept yet
  ASSERT_EQ(end.arcs.size(), 1u);
  EXPECT_NEAR(end.arcs.front().angleRad, example.result.angleRad(), 1e-15);
}

TEST(AnimationFrame, WhatStaysIsTheSameInEveryFrame) {
  const Composition c = rotationOf({axisAngle("1,1,0", "120deg", -1)});
  const FigureOptions options;
  const Figure a = buildAnimationFrame(c, options, 0.3);
  const Figure b = buildAnimationFrame(c, options, 0.8);
  std::vector<const Arrow*> staticA;
  std::vector<const Arrow*> staticB;
  for (const Arrow& arrow : a.arrows) {
    if (!arrow.moves) {
      staticA.push_back(&arrow);
    }
  }
  for (const Arrow& arrow : b.arrows) {
    if (!arrow.moves) {
      staticB.push_back(&arrow);
    }
  }
  ASSERT_EQ(staticA.size(), staticB.size());
  ASSERT_FALSE(staticA.empty());
  for (std::size_t i = 0; i < staticA.size(); ++i) {
    EXPECT_EQ(staticA[i]->from, staticB[i]->from);
    EXPECT_EQ(staticA[i]->to, staticB[i]->to);
  }
  ASSERT_EQ(a.discs.size(), 1u);  // the mirror plane, in every frame
  // The body before stays; the body after moves.
  ASSERT_EQ(a.meshes.size(), 2u);
  EXPECT_FALSE(a.meshes[0].moves);
  EXPECT_TRUE(a.meshes[1].moves);
  EXPECT_TRUE(a.meshes[0].transform.isApprox(b.meshes[0].transform, 0.0));
}

TEST(AnimationFrame, ImproperVectorCrossesTheMirrorHalfWay) {
  const Composition c = rotationOf({axisAngle("0,0,1", "90deg", -1)});
  const Figure half = buildAnimationFrame(c, FigureOptions{}, 0.5);
  EXPECT_LT(std::abs(half.anchors.at("v_tip").z()), 1e-15);
}

}  // namespace
}  // namespace rotviz

// A composition's figure step by step (figure.steps): the intermediate tips T_K⋯T_1 v_i, each
// factor's arc about its own axis from where the last one left v, the net arc; in stills and in
// frames. Expected values are worked out by hand from the factors (quarter turns about the
// coordinate axes), not taken from the code's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz {
namespace {

constexpr double kPi = std::numbers::pi;

RotationSpec spec(const std::string& text) {
  Result<RotationSpec> s = parseRotationSpec(text, "test");
  EXPECT_TRUE(s.ok()) << text;
  return *s;
}

Composition compose(const std::vector<std::string>& texts) {
  std::vector<RotationSpec> specs;
  for (const std::string& t : texts) {
    specs.push_back(spec(t));
  }
  Result<Composition> c = resolveComposition(specs);
  EXPECT_TRUE(c.ok());
  return *c;
}

// A quarter turn about x, then one about z, drawn for v = (1, −1, 1):
// T₁v = (1, −1, −1) (x fixed; y → z, z → −y), T₂T₁v = (1, 1, −1) (x → y, y → −x).
Composition quarterTurns() {
  return compose({"axis=1,0,0;angle=90deg", "axis=0,0,1;angle=90deg"});
}

FigureOptions withVector(StepsMode mode) {
  FigureOptions options;
  options.vector = Eigen::Vector3d(1, -1, 1);
  options.steps = mode;
  return options;
}

bool hasLabel(const Figure& figure, const std::string& name) {
  return std::any_of(figure.labels.begin(), figure.labels.end(),
                     [&](const Label& l) { return l.name == name; });
}

const Label& labelNamed(const Figure& figure, const std::string& name) {
  const auto it = std::find_if(figure.labels.begin(), figure.labels.end(),
                               [&](const Label& l) { return l.name == name; });
  EXPECT_NE(it, figure.labels.end()) << name;
  return *it;
}

// Where an arc ends: its start turned by its angle about its axis through its centre.
Eigen::Vector3d arcEnd(const Arc& arc) {
  return arc.center + Eigen::AngleAxisd(arc.angleRad, arc.axis) * (arc.start - arc.center);
}

TEST(Steps, ModesFollowTheFactorCount) {
  const Composition one = compose({"axis=0,0,1;angle=30deg"});
  const Composition two = quarterTurns();
  const Composition three =
      compose({"axis=1,0,0;angle=90deg", "axis=0,0,1;angle=90deg", "axis=0,1,0;angle=90deg"});
  EXPECT_EQ(effectiveSteps(one, StepsMode::Factors), StepsMode::Net);
  EXPECT_EQ(effectiveSteps(two, StepsMode::Auto), StepsMode::Both);
  EXPECT_EQ(effectiveSteps(three, StepsMode::Auto), StepsMode::Factors);
  EXPECT_EQ(effectiveSteps(three, StepsMode::Net), StepsMode::Net);
  EXPECT_EQ(playedMotion(two, StepsMode::Factors).steps.size(), 2u);
  const Composition net = playedMotion(two, StepsMode::Net);
  ASSERT_EQ(net.steps.size(), 1u);
  EXPECT_EQ(net.steps[0].transform.matrix(), two.result.matrix());
  for (const char* name : {"auto", "factors", "net", "both"}) {
    EXPECT_STREQ(stepsName(*parseSteps(name)), name);
  }
  EXPECT_FALSE(parseSteps("all").ok());
}

TEST(Steps, TheStillShowsEachStepAndTheNetTurn) {
  const Composition c = quarterTurns();
  const Figure figure = buildRotationFigure(c, withVector(StepsMode::Both));
  EXPECT_LT((figure.anchors.at("step:1") - Eigen::Vector3d(1, -1, -1)).norm(), 1e-15);
  EXPECT_LT((figure.anchors.at("vf_tip") - Eigen::Vector3d(1, 1, -1)).norm(), 1e-15);
  EXPECT_EQ(figure.anchors.count("step:2"), 0u);  // the last step's tip is v_f
  // Two factor arcs, each from where the last left v to the next tip, about its own axis;
  // then the net arc from v_i to v_f.
  ASSERT_EQ(figure.arcs.size(), 3u);
  EXPECT_EQ(figure.arcs[0].axis, Eigen::Vector3d::UnitX());
  EXPECT_LT((figure.arcs[0].start - Eigen::Vector3d(1, -1, 1)).norm(), 1e-15);
  EXPECT_LT((arcEnd(figure.arcs[0]) - Eigen::Vector3d(1, -1, -1)).norm(), 1e-12);
  EXPECT_EQ(figure.arcs[1].axis, Eigen::Vector3d::UnitZ());
  EXPECT_LT((arcEnd(figure.arcs[1]) - Eigen::Vector3d(1, 1, -1)).norm(), 1e-12);
  EXPECT_NEAR(figure.arcs[2].angleRad, 2.0 * kPi / 3.0, 1e-12);  // about (1,1,1)/√3
  EXPECT_LT((arcEnd(figure.arcs[2]) - Eigen::Vector3d(1, 1, -1)).norm(), 1e-12);
  EXPECT_EQ(labelNamed(figure, "label:step:1").text, "T_1v_i");
  EXPECT_EQ(labelNamed(figure, "label:theta_1").text, "\\theta_1 = 90\\deg");
  EXPECT_EQ(labelNamed(figure, "label:theta_2").text, "\\theta_2 = 90\\deg");
  EXPECT_EQ(labelNamed(figure, "label:theta").text, "\\theta = 120\\deg");
  for (const char* name : {"label:v_i", "label:v_f", "label:axis", "label:n_1", "label:n_2"}) {
    EXPECT_TRUE(hasLabel(figure, name)) << name;
  }
  // A still moves nothing, and places v_i's and v_f's labels first.
  for (const Arrow& a : figure.arrows) {
    EXPECT_FALSE(a.moves);
  }
  const auto at = [&](const std::string& name) {
    return std::find_if(figure.labels.begin(), figure.labels.end(),
                        [&](const Label& l) { return l.name == name; }) -
           figure.labels.begin();
  };
  EXPECT_LT(at("label:v_f"), at("label:n_1"));
  EXPECT_LT(at("label:axis"), at("label:theta_1"));
}

// A composition's factor axes are drawn faint, and their labels n₁, n₂ took that colour with
// its alpha: (235,171,182) on white, 1.9:1, where every label is promised 6:1. A label is solid
// text: its colour as the faint one shows on the background, made to stand 6:1 like the others,
// in each theme (and in greyscale for print).
TEST(Steps, FactorAxisLabelsStandLikeTheOthers) {
  for (const Theme theme : {Theme::Document, Theme::Dark, Theme::Print}) {
    FigureOptions options = withVector(StepsMode::Both);
    options.theme = theme;
    const Figure figure = buildRotationFigure(quarterTurns(), options);
    const Color& background = paletteFor(theme).background;
    for (const char* name : {"label:n_1", "label:n_2"}) {
      // A copy: newer GCCs take the name's temporary string for one a reference may hold.
      const Label label = labelNamed(figure, name);
      EXPECT_EQ(label.color.a, 1.0f) << name;
      EXPECT_GE(contrastRatio(label.color, background), kLabelContrast - 1e-6) << name;
      if (theme == Theme::Print) {
        EXPECT_GE(contrastRatio(label.color, background, true), kLabelContrast - 1e-6) << name;
      }
    }
    for (const Label& label : figure.labels) {
      EXPECT_EQ(label.color.a, 1.0f) << label.name;
      EXPECT_GE(contrastRatio(label.color, background), kLabelContrast - 1e-6) << label.name;
    }
  }
}

TEST(Steps, FactorsAloneAndNetAlone) {
  const Composition c = quarterTurns();
  const Figure factors = buildRotationFigure(c, withVector(StepsMode::Factors));
  EXPECT_EQ(factors.arcs.size(), 2u);
  EXPECT_FALSE(hasLabel(factors, "label:axis"));
  EXPECT_FALSE(hasLabel(factors, "label:theta"));
  EXPECT_EQ(factors.anchors.at("axis_tip"), Eigen::Vector3d::Zero());  // no net axis drawn
  EXPECT_EQ(factors.anchors.count("step:1"), 1u);

  const Figure net = buildRotationFigure(c, withVector(StepsMode::Net));
  ASSERT_EQ(net.arcs.size(), 1u);
  EXPECT_NEAR(net.arcs[0].angleRad, 2.0 * kPi / 3.0, 1e-12);
  EXPECT_EQ(net.anchors.count("step:1"), 0u);
  EXPECT_TRUE(hasLabel(net, "label:axis"));
  EXPECT_TRUE(hasLabel(net, "label:n_1"));  // the factors' axes, faint
  EXPECT_FALSE(hasLabel(net, "label:theta_1"));
}

TEST(Steps, EveryIntermediateTipIsAPartialProduct) {
  // x, then z, then y, each a quarter turn: v = (1, −1, 1) → (1, −1, −1) → (1, 1, −1)
  // → (−1, 1, −1) (about y: z → x, x → −z).
  const Composition c =
      compose({"axis=1,0,0;angle=90deg", "axis=0,0,1;angle=90deg", "axis=0,1,0;angle=90deg"});
  const Figure figure = buildRotationFigure(c, withVector(StepsMode::Auto));
  EXPECT_LT((figure.anchors.at("step:1") - Eigen::Vector3d(1, -1, -1)).norm(), 1e-15);
  EXPECT_LT((figure.anchors.at("step:2") - Eigen::Vector3d(1, 1, -1)).norm(), 1e-15);
  EXPECT_LT((figure.anchors.at("vf_tip") - Eigen::Vector3d(-1, 1, -1)).norm(), 1e-15);
  EXPECT_EQ(labelNamed(figure, "label:step:2").text, "T_2T_1v_i");
  EXPECT_EQ(figure.arcs.size(), 3u);  // auto: the factors alone for three
}

TEST(Steps, FramesReachEachTipInTurn) {
  const Composition c = quarterTurns();
  const FigureOptions options = withVector(StepsMode::Both);
  const Figure early = buildAnimationFrame(c, options, 0.25);  // half-way through T₁
  EXPECT_EQ(early.anchors.count("step:1"), 0u);
  ASSERT_EQ(early.arcs.size(), 1u);
  EXPECT_NEAR(early.arcs[0].angleRad, kPi / 4.0, 1e-12);
  const Figure later = buildAnimationFrame(c, options, 0.75);  // half-way through T₂
  EXPECT_LT((later.anchors.at("step:1") - Eigen::Vector3d(1, -1, -1)).norm(), 1e-15);
  EXPECT_EQ(later.arcs.size(), 2u);  // no net arc before the end
  EXPECT_FALSE(hasLabel(later, "label:theta"));
  const Figure end = buildAnimationFrame(c, options, 1.0);
  EXPECT_EQ(end.arcs.size(), 3u);
  EXPECT_EQ(labelNamed(end, "label:v").text, "v_f");
  // Net: one motion about the product's axis, so half-way v has turned 60° about (1,1,1)/√3.
  const Figure half = buildAnimationFrame(c, withVector(StepsMode::Net), 0.5);
  const Eigen::Vector3d expected =
      Eigen::AngleAxisd(kPi / 3.0, Eigen::Vector3d(1, 1, 1).normalized()) *
      Eigen::Vector3d(1, -1, 1);
  EXPECT_LT((half.anchors.at("v_tip") - expected).norm(), 1e-12);
}

TEST(Steps, EachImproperFactorHasItsMirror) {
  const Composition c = compose({"axis=1,0,0;angle=90deg;sigma=-1", "axis=0,0,1;angle=90deg"});
  const Figure factors = buildRotationFigure(c, withVector(StepsMode::Factors));
  ASSERT_EQ(factors.discs.size(), 1u);
  EXPECT_EQ(factors.discs[0].normal, Eigen::Vector3d::UnitX());
  // T₁ = T(−1, x, 90°) turns (1, −1, 1) to R_x v = (1, −1, −1) and mirrors it in the plane
  // x = 0: (−1, −1, −1); the drop runs from R_x v to T₁ v.
  EXPECT_LT((factors.anchors.at("step:1") - Eigen::Vector3d(-1, -1, -1)).norm(), 1e-15);
  const bool drop = std::any_of(factors.arrows.begin(), factors.arrows.end(), [](const Arrow& a) {
    return (a.from - Eigen::Vector3d(1, -1, -1)).norm() < 1e-12 &&
           (a.to - Eigen::Vector3d(-1, -1, -1)).norm() < 1e-12;
  });
  EXPECT_TRUE(drop);
}

TEST(Steps, AStepByStepFigureWarnsOnlyWhenNothingTurns) {
  // About z, then about x: the product turns about (1, −1, 1), which leaves v = (1, −1, 1)
  // in place, but each factor moves it.
  const Composition c = compose({"axis=0,0,1;angle=90deg", "axis=1,0,0;angle=90deg"});
  EXPECT_LT((c.result.apply(Eigen::Vector3d(1, -1, 1)) - Eigen::Vector3d(1, -1, 1)).norm(), 1e-15);
  EXPECT_EQ(figureWarning(c, withVector(StepsMode::Both)), "");
  EXPECT_NE(figureWarning(c, withVector(StepsMode::Net)).find("v_i lies along"), std::string::npos);
}

}  // namespace
}  // namespace rotviz

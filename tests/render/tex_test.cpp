// Labels as TeX for the PDF+LaTeX output: the markup of rotviz's labels turned into TeX math
// that a document typesets in its own font.
#include <gtest/gtest.h>

#include "rotviz/render/vector.hpp"

namespace rotviz::render {
namespace {

TEST(LabelTex, MarkupBecomesTexMath) {
  EXPECT_EQ(labelTex("v_i"), "$v_{i}$");
  EXPECT_EQ(labelTex("v_{ab}"), "$v_{\\mathrm{ab}}$");  // a word, upright as in the PNG
  EXPECT_EQ(labelTex("x^2"), "$x^{2}$");
  EXPECT_EQ(labelTex("\\theta = 125.26\\deg"), "$\\theta=125.26^{\\circ}$");
  EXPECT_EQ(labelTex("θ = 90°"), "$\\theta=90^{\\circ}$");  // the characters themselves too
  EXPECT_EQ(labelTex("a \\times b"), "$a\\times b$");
  EXPECT_EQ(labelTex("n_0 = (0.881, 0.236, 0.409)"), "$n_{0}=(0.881,0.236,0.409)$");
  // Words stay upright and keep their spaces; TeX's special characters are escaped.
  EXPECT_EQ(labelTex("A quarter turn"), "$\\mathrm{A}\\ \\mathrm{quarter}\\ \\mathrm{turn}$");
  EXPECT_EQ(labelTex("50% & #1"), "$50\\%\\&\\#1$");
  EXPECT_EQ(labelTex("T_2T_1"), "$T_{2}T_{1}$");
}

}  // namespace
}  // namespace rotviz::render

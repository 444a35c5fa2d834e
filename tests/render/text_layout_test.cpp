// The labels' glyphs laid out from the atlas (GL-free): accents over their letters, radicals'
// bars over their argument, bold from the bold face, and markup errors refused.
#include <gtest/gtest.h>

#include "text.hpp"

namespace rotviz::render {
namespace {

constexpr float kPx = 40.0f;

LaidOutLabel laidOut(const std::string& text) {
  Result<TextAtlas> atlas = TextAtlas::build({text}, kPx);
  EXPECT_TRUE(atlas) << atlas.error().message();
  return atlas ? atlas->layout(text) : LaidOutLabel{};
}

TEST(TextLayout, AnAccentSitsCentredJustAboveItsLetter) {
  for (const char* text : {"\\hat{n}", "\\vec{v}", "\\hat{\\mathbf{n}}", "\\bar{x}"}) {
    SCOPED_TRACE(text);
    const LaidOutLabel l = laidOut(text);
    ASSERT_EQ(l.quads.size(), 2u);
    ASSERT_EQ(l.glyphs.size(), 2u);
    const GlyphQuad& letter = l.quads[0];
    const GlyphQuad& accent = l.quads[1];
    EXPECT_LE(accent.y1, letter.y0);               // above the letter
    EXPECT_GE(accent.y1, letter.y0 - 0.2f * kPx);  // and near it
    const float letterMid = 0.5f * (letter.x0 + letter.x1);
    const float accentMid = 0.5f * (accent.x0 + accent.x1);
    EXPECT_NEAR(accentMid, letterMid, 0.12f * kPx);  // over it (leaning with italic)
    EXPECT_LE(l.top, accent.y0);                     // inside the label's box
    EXPECT_EQ(l.glyphs[1].style, FontStyle::Regular);
  }
}

TEST(TextLayout, ARadicalsBarCoversItsArgument) {
  const LaidOutLabel l = laidOut("\\sqrt{2}");
  ASSERT_EQ(l.rules.size(), 1u);
  ASSERT_EQ(l.quads.size(), 3u);  // √, 2 and the bar
  const GlyphQuad& sign = l.quads[0];
  const GlyphQuad& two = l.quads[1];
  const GlyphQuad& bar = l.rules[0];
  EXPECT_LE(bar.x0, sign.x1);  // joined to the sign
  EXPECT_GE(bar.x1, two.x1);   // over the whole argument
  EXPECT_LE(bar.y1, two.y0 + 1.0f);
  EXPECT_GE(bar.y1 - bar.y0, 1.0f);
  // Drawn from the atlas's solid rows: its texture coordinates are one point.
  EXPECT_EQ(l.quads[2].s0, l.quads[2].s1);
  EXPECT_EQ(l.quads[2].t0, l.quads[2].t1);
  EXPECT_GT(l.quads[2].t0, 0.99f);
}

TEST(TextLayout, BoldLettersComeFromTheBoldFace) {
  const LaidOutLabel bold = laidOut("\\mathbf{v}_i");
  ASSERT_EQ(bold.glyphs.size(), 2u);
  EXPECT_EQ(bold.glyphs[0].style, FontStyle::Bold);
  EXPECT_EQ(bold.glyphs[1].style, FontStyle::Italic);
  const LaidOutLabel plain = laidOut("v_i");
  EXPECT_GT(bold.quads[0].x1 - bold.quads[0].x0, plain.quads[0].x1 - plain.quads[0].x0);
}

TEST(TextLayout, MarkupErrorsAreRefusedNamingTheLabel) {
  const Result<TextAtlas> atlas = TextAtlas::build({"v_i", "\\frac{1}{2}"}, kPx);
  ASSERT_FALSE(atlas);
  EXPECT_NE(atlas.error().message().find("\\frac{1}{2}"), std::string::npos);
  EXPECT_NE(atlas.error().message().find("unknown command \\frac"), std::string::npos);
}

// v_{i}^{(0)}: the superscript stacked over the subscript, as TeX sets it, from where the
// subscript begins (it came after it: v_i⁽⁰⁾ read as v_i followed by a power), and what follows
// after the longer of the two; a script after a letter between them is not stacked.
TEST(TextLayout, ASuperscriptRightAfterASubscriptStandsAboveIt) {
  const LaidOutLabel both = laidOut("v_{i}^{(0)}w");
  ASSERT_EQ(both.glyphs.size(), 6u);  // v i ( 0 ) w
  const PlacedGlyph& i = both.glyphs[1];
  const PlacedGlyph& open = both.glyphs[2];
  EXPECT_FLOAT_EQ(open.x, i.x);
  EXPECT_LT(open.y, i.y);  // above
  const PlacedGlyph& w = both.glyphs[5];
  EXPECT_GE(w.x, both.glyphs[4].x);  // after the superscript, the longer
  const LaidOutLabel apart = laidOut("v_{i}x^{(0)}");
  ASSERT_EQ(apart.glyphs.size(), 6u);
  EXPECT_GT(apart.glyphs[3].x, apart.glyphs[1].x);
  // The other way round too.
  const LaidOutLabel down = laidOut("x^{2}_{k}");
  ASSERT_EQ(down.glyphs.size(), 3u);
  EXPECT_FLOAT_EQ(down.glyphs[2].x, down.glyphs[1].x);
}

}  // namespace
}  // namespace rotviz::render

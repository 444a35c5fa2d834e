// The TeX pictures that put a figure's labels back as LaTeX: the .pdf_tex of --latex and the
// TikZ overlay of --overlay. Each label goes at the side of its box that faces its anchor, at
// the box's middle height, in units of the figure's width from its bottom-left corner.
#include "rotviz/pipeline/latex.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rotviz {
namespace {

// A 400×300 figure: a label right of its anchor, one left of it, one centred over it.
const std::vector<TexLabel> kLabels = {
    {"$v_{i}$", {100, 150}, {110, 140, 30, 20}, {0.1f, 0.2f, 0.6f, 1}},
    {"$y$", {100, 60}, {60, 50, 30, 20}, {0.5f, 0.5f, 0.5f, 1}},
    {"$\\theta=90^{\\circ}$", {200, 290}, {160, 270, 80, 20}, {0, 0, 0, 1}}};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(TexPictures, TheOverlayAnchorsEachLabelAtTheSideFacingItsAnchor) {
  const std::string tikz = tikzPicture("fig.png", "fig.tikz", 400, 300, 240.0, kLabels);
  EXPECT_TRUE(contains(tikz, "\\input{fig.tikz}"));
  EXPECT_TRUE(contains(tikz, "\\def\\svgwidth{240.000000bp}"));
  EXPECT_TRUE(contains(tikz, "rectangle (1,0.750000)"));
  EXPECT_TRUE(contains(tikz, "{\\includegraphics[width=\\svgwidth]{fig.png}}"));
  // x = 110/400, y = (300 − 150)/400; the box's right end 90/400 for the left one.
  EXPECT_TRUE(contains(tikz,
                       "\\node[anchor=west] at (0.275000,0.375000) "
                       "{\\color[rgb]{0.100000,0.200000,0.600000}$v_{i}$};"));
  EXPECT_TRUE(contains(tikz, "\\node[anchor=east] at (0.225000,0.600000)"));
  EXPECT_TRUE(contains(tikz, "\\node[anchor=center] at (0.500000,0.050000)"));
  EXPECT_TRUE(contains(tikz, "$\\theta=90^{\\circ}$"));
}

TEST(TexPictures, ThePdfTexPutsTheSameLabelsInAPicture) {
  const std::string tex = pdfTexPicture("fig.pdf", 400, 300, 240.0, kLabels);
  EXPECT_TRUE(contains(tex, "\\begin{picture}(1,0.750000)"));
  EXPECT_TRUE(contains(tex, "\\setlength{\\unitlength}{240.000000bp}"));
  EXPECT_TRUE(contains(tex, "\\put(0.275000,0.375000){\\makebox(0,0)[l]{"));
  EXPECT_TRUE(contains(tex, "\\put(0.225000,0.600000){\\makebox(0,0)[r]{"));
  EXPECT_TRUE(contains(tex, "\\put(0.500000,0.050000){\\makebox(0,0){"));
}

}  // namespace
}  // namespace rotviz

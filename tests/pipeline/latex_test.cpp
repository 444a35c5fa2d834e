// The TeX pictures that put a figure's labels back as LaTeX: the .pdf_tex of --latex and the
// TikZ overlay of --overlay. Each label goes at the side of its box that faces its anchor, at
// the box's middle height, in units of the figure's width from its bottom-left corner.
#include "rotviz/pipeline/latex.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "../support/tools.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/scene/tex_subset.hpp"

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

// What a name TeX would read as more than a name is refused for a .pdf_tex or an overlay.
TEST(TexPictures, AFileNameIsOnlyAName) {
  EXPECT_TRUE(checkTexFileName("-o", "out/f_0001.pdf").ok());
  EXPECT_TRUE(checkTexFileName("-o", "a}b/fig-2+x.pdf").ok());  // the folder is not named
  for (const char* name : {"a}\\input{secret}{.pdf", "a b.pdf", "a%.pdf", "a\nb.pdf", "a$.pdf"}) {
    const Result<void> ok = checkTexFileName("-o", name);
    ASSERT_FALSE(ok.ok()) << name;
    EXPECT_NE(ok.error().message().find("LaTeX reads this file's name"), std::string::npos);
  }
}

// Strings made at random (seeded) from math and from hostile pieces: every one the subset takes
// is typeset by pdflatex, -shell-escape on, with and without amsmath, without an error, and none
// reaches the shell; the subset refuses most of them, so the pieces do meet.
TEST(TexPictures, EveryTexTheSubsetTakesTypesets) {
  const std::vector<std::string> pieces = {"a",
                                           "x",
                                           "2",
                                           " ",
                                           "+",
                                           "=",
                                           "(",
                                           ")",
                                           "'",
                                           "_",
                                           "^",
                                           "{",
                                           "}",
                                           "[",
                                           "]",
                                           "<",
                                           "\\alpha",
                                           "\\frac",
                                           "\\sqrt",
                                           "\\mathbf",
                                           "\\hat",
                                           "\\vec",
                                           "\\boldsymbol",
                                           "\\text{ab}",
                                           "\\text{",
                                           "\\,",
                                           "\\cdot",
                                           "\\prime",
                                           "\\sum",
                                           "\\{",
                                           "\\|",
                                           "\\input",
                                           "%",
                                           "$",
                                           "\\\\",
                                           "#",
                                           "&",
                                           "~",
                                           "\\immediate\\write18{touch pwned}",
                                           "\\end{document}",
                                           "\\iffalse",
                                           "\\ldots",
                                           "\\text{é}",
                                           "\\sin",
                                           "\\quad"};
  std::mt19937 random(20261220);
  std::uniform_int_distribution<std::size_t> piece(0, pieces.size() - 1);
  std::uniform_int_distribution<int> length(1, 9);
  std::vector<TexLabel> labels;
  int refused = 0;
  for (int tries = 0; tries < 200000 && labels.size() < 400; ++tries) {
    std::string tex;
    for (int n = length(random); n > 0; --n) {
      tex += pieces[piece(random)];
    }
    if (checkTexSubset(tex).ok()) {
      const double y = 2.0 + static_cast<double>(labels.size() % 100) * 3.0;
      labels.push_back({"$" + tex + "$", {10, y}, {20, y - 1, 20, 2}, {0, 0, 0, 1}});
    } else {
      ++refused;
    }
  }
  ASSERT_GE(labels.size(), 400u);
  EXPECT_GT(refused, 400);
  const std::filesystem::path folder = test::testFolder("tex-typesets");
  image::Image blank(4, 3);
  ASSERT_TRUE(image::writePng(blank, (folder / "fig.png").string()).ok());
  test::writeBytes(folder / "fig.pdf_tex", pdfTexPicture("fig.png", 400, 300, 240.0, labels));
  for (const std::string preamble : {"", "\\usepackage{amsmath}"}) {
    test::writeBytes(folder / "doc.tex", "\\documentclass{article}\\usepackage{graphicx,color}" +
                                             preamble +
                                             "\n\\begin{document}\n\\input{fig.pdf_tex}\n"
                                             "\\end{document}\n");
    test::toolOutput("cd '" + folder.string() +
                     "' && pdflatex -shell-escape -interaction=nonstopmode -halt-on-error doc.tex");
    EXPECT_FALSE(std::filesystem::exists(folder / "pwned"));
  }
}

}  // namespace
}  // namespace rotviz

// The smaller SVG of svg_compact.hpp, on Cairo's own forms: each distinct style a class of one
// sheet, coordinates to 1/100 point, the move after a closing Z dropped, the glyphs in <defs>
// untouched; and anything of another shape left as it was.
#include "svg_compact.hpp"  // private to rotviz::render

#include <gtest/gtest.h>

#include <string>

namespace rotviz::render {
namespace {

TEST(SvgCompact, PathDataToHundredthsWithoutTheLastMove) {
  EXPECT_EQ(compactPathData("M 205.171875 515.566406 L 205.59375 515.457031 L 204.859375 "
                            "515.617188 Z M 205.171875 515.566406 "),
            "M205.17 515.57L205.59 515.46L204.86 515.62Z");
  // Integers, negatives, a -0 and a curve; a move that starts another subpath stays.
  EXPECT_EQ(compactPathData("M 1 -2.004 C 0.001 -0.004 3.5 4.126 10 0 Z M 7 8 L 9 10 Z M 7 8 "),
            "M1 -2C0 0 3.5 4.13 10 0ZM7 8L9 10Z");
  // Exponents are numbers too.
  EXPECT_EQ(compactPathData("M 1e-07 2.5E+01 L 3 4"), "M0 25L3 4");
}

TEST(SvgCompact, StylesLoseInitialValuesAndTakeHexColours) {
  EXPECT_EQ(compactStyle("fill-rule:nonzero;fill:rgb(20%,20%,22.745098%);fill-opacity:1;"
                         "stroke-width:0.375;stroke-linecap:butt;stroke-linejoin:round;"
                         "stroke:rgb(100%,0%,50.196078%);stroke-opacity:1;stroke-miterlimit:10;"),
            "fill:#33333a;stroke-width:0.375;stroke-linejoin:round;stroke:#ff0080;"
            "stroke-miterlimit:10;");
  // Not an 8-bit colour, or a translucent fill: as they are.
  EXPECT_EQ(compactStyle("fill:rgb(20.1%,0%,0%);fill-opacity:0.35;"),
            "fill:rgb(20.1%,0%,0%);fill-opacity:0.35;");
}

TEST(SvgCompact, OneSheetOfClassesForTheDrawing) {
  std::string svg =
      "<?xml version=\"1.0\"?>\n<svg width=\"10pt\" height=\"10pt\">\n<defs>\n<symbol "
      "id=\"glyph0-1\">\n<path style=\"stroke:none;\" d=\"M 1.3125 4.640625 Z \"/>\n</symbol>\n"
      "</defs>\n<path style=\"fill:rgb(0%,0%,0%);\" d=\"M 0 0 L 1 1 Z M 0 0 \"/>\n"
      "<path style=\"fill:rgb(100%,100%,100%);\" d=\"M 2 2 L 3 3 Z \"/>\n"
      "<path style=\"fill:rgb(0%,0%,0%);\" d=\"M 4 4 L 5 5 Z \"/>\n"
      "<path style=\"fill:rgb(0%,0%,0%);\" transform=\"matrix(1,0,0,1,0,0)\" d=\"M 6 6 \"/>\n"
      "</svg>\n";
  compactSvg(svg);
  EXPECT_EQ(svg,
            "<?xml version=\"1.0\"?>\n<svg width=\"10pt\" height=\"10pt\">\n"
            "<style type=\"text/css\">\n.s0{fill:#000000;}\n.s1{fill:#ffffff;}\n</style>\n"
            "<defs>\n<symbol id=\"glyph0-1\">\n<path style=\"stroke:none;\" d=\"M 1.3125 "
            "4.640625 Z \"/>\n</symbol>\n</defs>\n"
            "<path class=\"s0\" d=\"M0 0L1 1Z\"/>\n<path class=\"s1\" d=\"M2 2L3 3Z\"/>\n"
            "<path class=\"s0\" d=\"M4 4L5 5Z\"/>\n"
            "<path style=\"fill:rgb(0%,0%,0%);\" transform=\"matrix(1,0,0,1,0,0)\" d=\"M 6 6 "
            "\"/>\n</svg>\n");
  // Without paths of its form: as it was.
  std::string other = "<svg><rect x=\"0\"/></svg>";
  compactSvg(other);
  EXPECT_EQ(other, "<svg><rect x=\"0\"/></svg>");
}

}  // namespace
}  // namespace rotviz::render

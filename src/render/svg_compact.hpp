// A smaller SVG of the same picture (private to rotviz::render; GL-free). Cairo writes each of
// a page's polygons as a <path> with its whole style inline (fill, stroke, widths, joins: two
// thirds of the file) and its coordinates to 1/1000000 of a point. Here each distinct style
// becomes a class of one <style> sheet, coordinates keep two decimals (1/100 of a point, 3.5
// micrometres; points shared by neighbouring polygons round alike, so they still meet), and
// the move Cairo writes after each closing Z is dropped. The glyphs in <defs> are left as they
// are, so that a <use> of them draws the same in every viewer.
#pragma once

#include <string>
#include <string_view>

namespace rotviz::render {

// `d` with its numbers to two decimals (no trailing zeros, no "-0"), no spaces by its commands'
// letters, and without a move after its last Z.
std::string compactPathData(std::string_view d);

// A style attribute's declarations without those that say SVG's initial values (fill-rule
// nonzero, opacities 1, butt caps), and 8-bit rgb(…%) colours as #rrggbb.
std::string compactStyle(std::string_view style);

// Rewrites Cairo's SVG `svg` as above; an SVG of another shape is left as it is where it
// differs.
void compactSvg(std::string& svg);

}  // namespace rotviz::render

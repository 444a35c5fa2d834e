// Label text with stb_truetype: the labels' markup (rotviz/scene/markup.hpp) drawn from a
// glyph atlas packed for the labels at hand, and the layout of each label in pixels. Private
// to rotviz::render.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/markup.hpp"

namespace rotviz::render {

// One glyph quad in pixels relative to the label's origin (the left end of its baseline; y
// grows downwards), with its atlas texture coordinates.
struct GlyphQuad {
  float x0, y0, x1, y1;
  float s0, t0, s1, t1;
};

// One glyph as an outline font draws it (vector output): which face and glyph, its pen position
// on the baseline relative to the label's origin, and the font's em size, all in pixels.
struct PlacedGlyph {
  int glyph = 0;  // the glyph index in the font file
  FontStyle style = FontStyle::Regular;
  float x = 0, y = 0;
  float emPx = 0;
};

struct LaidOutLabel {
  std::vector<GlyphQuad> quads;  // the glyphs, accents and radicals' bars
  std::vector<PlacedGlyph> glyphs;
  std::vector<GlyphQuad> rules;  // the radicals' bars alone (x0, y0, x1, y1), for outline output
  // The box the label occupies, relative to its origin: from the font's ascent to its descent
  // (so labels of one size have one height), and from 0 to the advance.
  float left = 0, top = 0, right = 0, bottom = 0;
};

// The label font's line height (ascent to descent, the size the atlas is packed at) for an em
// of 1: a font size in points times this is the size labelPixels means.
double labelHeightPerEm();

// The label fonts' files (DejaVu Sans, Oblique and Bold), embedded in the library.
std::string_view labelFontFile(FontStyle style);

class TextAtlas {
 public:
  // Packs the glyphs the given label texts need at `pixelHeight` (and 0.7× for scripts).
  static Result<TextAtlas> build(const std::vector<std::string>& texts, float pixelHeight);

  [[nodiscard]] LaidOutLabel layout(const std::string& text) const;
  [[nodiscard]] const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  struct Face;  // one font at one size, with its packed glyphs
  struct Ink;   // one set character's ink box and pen span

  // Sets the glyph at a pen position into the label; what it inked and where the pen ends.
  Ink placeGlyph(const Face& face, int index, float penX, float penY, LaidOutLabel& out) const;
  // Sets the characters along the baseline, scripts raised and lowered; each one's ink.
  std::vector<Ink> setCharacters(const Markup& markup, LaidOutLabel& out) const;
  // Sets a radical's bar or an accent over the characters it marks.
  void decorate(const Markup& markup, const Decoration& d, const std::vector<Ink>& inks,
                LaidOutLabel& out) const;
  [[nodiscard]] float baselineOf(int level) const;

  std::vector<Face> faces_;
  std::vector<std::uint8_t> pixels_;
  int width_ = 0;
  int height_ = 0;
  float pixelHeight_ = 0;

 public:
  TextAtlas();
  ~TextAtlas();
  TextAtlas(TextAtlas&&) noexcept;
  TextAtlas& operator=(TextAtlas&&) noexcept;
};

}  // namespace rotviz::render

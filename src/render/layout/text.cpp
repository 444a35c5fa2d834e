// The one translation unit holding the stb_truetype (and stb_rect_pack) implementation.
#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "rotviz_render_layout_embedded.hpp"

#define STB_RECT_PACK_IMPLEMENTATION
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#define STBRP_STATIC
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_rect_pack.h>
#include <stb/stb_truetype.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace rotviz::render {
namespace {

constexpr float kScriptScale = 0.7f;
constexpr float kSubscriptDrop = 0.22f;    // of the main size, below the baseline
constexpr float kSuperscriptRise = 0.42f;  // of the main size, above the baseline
constexpr float kAccentGap = 0.06f;        // of the size, between a letter and its accent
constexpr float kRadicalBar = 0.055f;      // of the size, the thickness of a radical's bar
constexpr float kObliqueSlant = 0.2f;      // DejaVu Sans Oblique's slant, dx/dy
constexpr int kStyles = 3;                 // FontStyle: regular, italic, bold
constexpr int kSolidRows = 2;              // of full coverage, under the packed glyphs

int faceIndex(FontStyle style, int level) {
  return static_cast<int>(style) * 2 + (level != 0 ? 1 : 0);
}

}  // namespace

double labelHeightPerEm() {
  static const double ratio = [] {
    stbtt_fontinfo info;
    const auto* data =
        reinterpret_cast<const unsigned char*>(labelFontFile(FontStyle::Regular).data());
    if (stbtt_InitFont(&info, data, stbtt_GetFontOffsetForIndex(data, 0)) == 0) {
      return 1.0;
    }
    return static_cast<double>(stbtt_ScaleForMappingEmToPixels(&info, 1.0f) /
                               stbtt_ScaleForPixelHeight(&info, 1.0f));
  }();
  return ratio;
}

std::string_view labelFontFile(FontStyle style) {
  switch (style) {
    case FontStyle::Italic:
      return embedded::dejavuSansOblique();
    case FontStyle::Bold:
      return embedded::dejavuSansBold();
    case FontStyle::Regular:
      break;
  }
  return embedded::dejavuSans();
}

struct TextAtlas::Face {
  FontStyle style = FontStyle::Regular;
  bool script = false;
  float size = 0;
  float emPx = 0;
  std::vector<int> glyphs;  // the glyph index of each codepoint
  std::vector<int> codepoints;
  std::vector<stbtt_packedchar> packed;
  float ascent = 0;
  float descent = 0;

  // The index of a codepoint among the packed ones, or −1.
  [[nodiscard]] int find(std::uint32_t codepoint) const {
    const auto found =
        std::lower_bound(codepoints.begin(), codepoints.end(), static_cast<int>(codepoint));
    return found == codepoints.end() || *found != static_cast<int>(codepoint)
               ? -1
               : static_cast<int>(found - codepoints.begin());
  }
};

TextAtlas::TextAtlas() = default;
TextAtlas::~TextAtlas() = default;
TextAtlas::TextAtlas(TextAtlas&&) noexcept = default;
TextAtlas& TextAtlas::operator=(TextAtlas&&) noexcept = default;

Result<TextAtlas> TextAtlas::build(const std::vector<std::string>& texts, float pixelHeight) {
  TextAtlas atlas;
  atlas.pixelHeight_ = pixelHeight;
  std::set<int> wanted[kStyles * 2];  // by faceIndex
  for (const std::string& text : texts) {
    Result<Markup> markup = parseMarkup(text);
    if (!markup) {
      return Error{"the label \"" + text + "\": " + markup.error().message()};
    }
    for (const StyledChar& c : markup->chars) {
      wanted[faceIndex(c.style, c.level)].insert(static_cast<int>(c.codepoint));
    }
    // Accents are drawn from the upright face of their letters' size.
    for (const Decoration& d : markup->decorations) {
      if (d.accent != 0 && d.first < d.last) {
        wanted[faceIndex(FontStyle::Regular, markup->chars[d.first].level)].insert(
            static_cast<int>(d.accent));
      }
    }
  }
  for (int style = 0; style < kStyles; ++style) {
    for (int script = 0; script < 2; ++script) {
      Face face;
      face.style = static_cast<FontStyle>(style);
      face.script = script == 1;
      face.size = pixelHeight * (script == 1 ? kScriptScale : 1.0f);
      const std::set<int>& codepoints = wanted[style * 2 + script];
      face.codepoints.assign(codepoints.begin(), codepoints.end());
      if (face.codepoints.empty()) {
        face.codepoints.push_back(' ');
      }
      face.packed.resize(face.codepoints.size());
      stbtt_fontinfo info;
      const auto* data = reinterpret_cast<const unsigned char*>(labelFontFile(face.style).data());
      if (stbtt_InitFont(&info, data, stbtt_GetFontOffsetForIndex(data, 0)) == 0) {
        return Error{"the embedded label font cannot be read"};
      }
      int ascent = 0;
      int descent = 0;
      int gap = 0;
      stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
      const float scale = stbtt_ScaleForPixelHeight(&info, face.size);
      face.ascent = static_cast<float>(ascent) * scale;
      face.descent = static_cast<float>(descent) * scale;
      face.emPx = scale / stbtt_ScaleForMappingEmToPixels(&info, 1.0f);
      for (const int codepoint : face.codepoints) {
        face.glyphs.push_back(stbtt_FindGlyphIndex(&info, codepoint));
      }
      atlas.faces_.push_back(std::move(face));
    }
  }
  // Grow the atlas until everything fits. Below the packed square, kSolidRows of full
  // coverage: the radicals' bars are drawn from there.
  const int oversample = pixelHeight < 48.0f ? 2 : 1;
  for (int side = 256; side <= 8192; side *= 2) {
    atlas.pixels_.assign(static_cast<std::size_t>(side) * (side + kSolidRows), 0);
    stbtt_pack_context context;
    if (stbtt_PackBegin(&context, atlas.pixels_.data(), side, side, 0, 1, nullptr) == 0) {
      return Error{"cannot start packing the label font atlas"};
    }
    stbtt_PackSetOversampling(&context, static_cast<unsigned>(oversample),
                              static_cast<unsigned>(oversample));
    bool fits = true;
    for (Face& face : atlas.faces_) {
      stbtt_pack_range range{};
      range.font_size = face.size;
      range.array_of_unicode_codepoints = face.codepoints.data();
      range.num_chars = static_cast<int>(face.codepoints.size());
      range.chardata_for_range = face.packed.data();
      const auto* data = reinterpret_cast<const unsigned char*>(labelFontFile(face.style).data());
      fits = fits && stbtt_PackFontRanges(&context, data, 0, &range, 1) != 0;
    }
    stbtt_PackEnd(&context);
    if (fits) {
      std::fill(atlas.pixels_.begin() + static_cast<std::ptrdiff_t>(side) * side,
                atlas.pixels_.end(), std::uint8_t{255});
      atlas.width_ = side;
      atlas.height_ = side + kSolidRows;
      return atlas;
    }
  }
  return Error{"the label glyphs do not fit an 8192x8192 atlas (labels too large)"};
}

struct TextAtlas::Ink {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // empty for a space
  float penStart = 0, penEnd = 0;
  bool inked = false;
};

float TextAtlas::baselineOf(int level) const {
  return level < 0   ? kSubscriptDrop * pixelHeight_
         : level > 0 ? -kSuperscriptRise * pixelHeight_
                     : 0.0f;
}

TextAtlas::Ink TextAtlas::placeGlyph(const Face& face, int index, float penX, float penY,
                                     LaidOutLabel& out) const {
  float x = penX;
  float y = penY;
  out.glyphs.push_back(
      PlacedGlyph{face.glyphs[static_cast<std::size_t>(index)], face.style, x, y, face.emPx});
  stbtt_aligned_quad quad;
  stbtt_GetPackedQuad(face.packed.data(), width_, height_, index, &x, &y, &quad, 0);
  const bool inked = quad.x1 > quad.x0;
  if (inked) {
    out.quads.push_back({quad.x0, quad.y0, quad.x1, quad.y1, quad.s0, quad.t0, quad.s1, quad.t1});
    out.right = std::max(out.right, quad.x1);
  }
  out.right = std::max(out.right, x);
  return Ink{quad.x0, quad.y0, quad.x1, quad.y1, penX, x, inked};
}

std::vector<TextAtlas::Ink> TextAtlas::setCharacters(const Markup& markup,
                                                     LaidOutLabel& out) const {
  std::vector<Ink> inks(markup.chars.size());
  float x = 0.0f;
  // A subscript followed at once by a superscript (or the other way round) is set as TeX sets
  // v_{i}^{(0)}: the second above (below) the first, from where the first began, and what
  // comes next after the longer of the two.
  int runLevel = 0;
  float runStart = 0.0f;
  float firstEnd = 0.0f;
  bool stacked = false;
  for (std::size_t k = 0; k < markup.chars.size(); ++k) {
    const StyledChar& c = markup.chars[k];
    const Face& face = faces_[static_cast<std::size_t>(faceIndex(c.style, c.level))];
    const int index = face.find(c.codepoint);
    if (index < 0) {
      continue;
    }
    if (c.level != runLevel) {
      if (runLevel != 0 && c.level != 0 && !stacked) {
        firstEnd = x;
        x = runStart;
        stacked = true;
      } else {
        if (stacked) {
          x = std::max(x, firstEnd);
        }
        stacked = false;
        runStart = x;
      }
      runLevel = c.level;
    }
    const float baseline = baselineOf(c.level);
    inks[k] = placeGlyph(face, index, x, baseline, out);
    x = inks[k].penEnd;
    if (c.level < 0) {
      out.bottom = std::max(out.bottom, baseline - face.descent);
    } else if (c.level > 0) {
      out.top = std::min(out.top, baseline - face.ascent);
    }
  }
  return inks;
}

void TextAtlas::decorate(const Markup& markup, const Decoration& d, const std::vector<Ink>& inks,
                         LaidOutLabel& out) const {
  // The ink of the characters marked (their pen span where they have none).
  float x0 = inks[d.first].penStart;
  float x1 = inks[d.last - 1].penEnd;
  float top = baselineOf(markup.chars[d.first].level) - 0.5f * pixelHeight_;
  float bottom = baselineOf(markup.chars[d.first].level);
  bool inked = false;
  bool italic = false;
  for (std::size_t k = d.first; k < d.last; ++k) {
    if (inks[k].inked) {
      x0 = inked ? std::min(x0, inks[k].x0) : inks[k].x0;
      x1 = inked ? std::max(x1, inks[k].x1) : inks[k].x1;
      top = inked ? std::min(top, inks[k].y0) : inks[k].y0;
      bottom = inked ? std::max(bottom, inks[k].y1) : inks[k].y1;
      inked = true;
    }
    italic = italic || markup.chars[k].style == FontStyle::Italic;
  }
  const float size = pixelHeight_ * (markup.chars[d.first].level != 0 ? kScriptScale : 1.0f);
  if (d.accent == 0) {
    // A radical's bar: from the top of the sign on over its argument, drawn from the atlas's
    // solid rows.
    const Ink& sign = inks[d.first - 1];
    const float thickness = std::max(1.0f, kRadicalBar * size);
    const float barTop = std::min(sign.inked ? sign.y0 : top, top - kAccentGap * size);
    const float barLeft = sign.inked ? sign.x1 - 0.5f * thickness : x0;
    const float barRight = std::max(x1, inks[d.last - 1].penEnd);
    const float s = 0.5f;
    const float t = (static_cast<float>(height_) - 0.5f * kSolidRows) / static_cast<float>(height_);
    out.quads.push_back({barLeft, barTop, barRight, barTop + thickness, s, t, s, t});
    out.rules.push_back({barLeft, barTop, barRight, barTop + thickness, 0, 0, 0, 0});
    out.top = std::min(out.top, barTop);
    out.right = std::max(out.right, barRight);
    return;
  }
  const Face& face =
      faces_[static_cast<std::size_t>(faceIndex(FontStyle::Regular, markup.chars[d.first].level))];
  const int index = face.find(d.accent);
  if (index < 0) {
    return;
  }
  // The mark's own ink at a pen at the origin, then moved: centred over the letters (leaning
  // with italic ones) and just above them.
  float px = 0.0f;
  float py = 0.0f;
  stbtt_aligned_quad mark;
  stbtt_GetPackedQuad(face.packed.data(), width_, height_, index, &px, &py, &mark, 0);
  const float dy = top - kAccentGap * size - mark.y1;
  const float lean =
      italic ? kObliqueSlant * (0.5f * (top + bottom) - (0.5f * (mark.y0 + mark.y1) + dy)) : 0.0f;
  const float dx = 0.5f * (x0 + x1) - 0.5f * (mark.x0 + mark.x1) + lean;
  placeGlyph(face, index, dx, dy, out);
  out.top = std::min(out.top, mark.y0 + dy);
}

LaidOutLabel TextAtlas::layout(const std::string& text) const {
  LaidOutLabel out;
  const Face& main = faces_[0];
  out.top = -main.ascent;
  out.bottom = -main.descent;
  Result<Markup> parsed = parseMarkup(text);
  if (!parsed) {
    return out;  // build() has refused it
  }
  const std::vector<Ink> inks = setCharacters(*parsed, out);
  for (const Decoration& d : parsed->decorations) {
    if (d.first < d.last) {
      decorate(*parsed, d, inks, out);
    }
  }
  return out;
}

}  // namespace rotviz::render

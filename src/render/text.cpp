// The one translation unit holding the stb_truetype (and stb_rect_pack) implementation.
#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "rotviz/render/vector.hpp"
#include "rotviz_render_embedded.hpp"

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

std::uint32_t commandCodepoint(const std::string& name) {
  static const std::map<std::string, std::uint32_t> commands = {
      {"theta", 0x3B8}, {"sigma", 0x3C3}, {"lambda", 0x3BB}, {"pi", 0x3C0},     {"alpha", 0x3B1},
      {"beta", 0x3B2},  {"gamma", 0x3B3}, {"phi", 0x3C6},    {"psi", 0x3C8},    {"omega", 0x3C9},
      {"deg", 0xB0},    {"cdot", 0xB7},   {"times", 0xD7},   {"minus", 0x2212}, {"sqrt", 0x221A}};
  const auto it = commands.find(name);
  return it == commands.end() ? 0 : it->second;
}

// Decodes one UTF-8 character at `i`, advancing it; invalid bytes become U+FFFD.
std::uint32_t decodeUtf8(const std::string& text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char first = byte(i);
  int extra = 0;
  std::uint32_t code = first;
  if (first >= 0xF0) {
    extra = 3;
    code = first & 0x07u;
  } else if (first >= 0xE0) {
    extra = 2;
    code = first & 0x0Fu;
  } else if (first >= 0xC0) {
    extra = 1;
    code = first & 0x1Fu;
  } else if (first >= 0x80) {
    ++i;
    return 0xFFFD;
  }
  ++i;
  for (int k = 0; k < extra; ++k) {
    if (i >= text.size() || (byte(i) & 0xC0) != 0x80) {
      return 0xFFFD;
    }
    code = (code << 6) | (byte(i) & 0x3Fu);
    ++i;
  }
  return code;
}

bool isLetter(std::uint32_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= 0x391 && c <= 0x3C9);
}

}  // namespace

std::vector<StyledChar> parseMarkup(const std::string& text) {
  std::vector<StyledChar> chars;
  std::size_t i = 0;
  // Reads one unit (a character or a \command) at i.
  const auto readUnit = [&](int level) {
    if (text[i] == '\\') {
      std::size_t end = i + 1;
      while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end])) != 0) {
        ++end;
      }
      const std::uint32_t code = commandCodepoint(text.substr(i + 1, end - i - 1));
      if (code != 0) {
        chars.push_back({code, false, level});
        i = end;
        return;
      }
    }
    chars.push_back({decodeUtf8(text, i), false, level});
  };
  while (i < text.size()) {
    const char c = text[i];
    if ((c == '_' || c == '^') && i + 1 < text.size()) {
      const int level = c == '_' ? -1 : 1;
      ++i;
      if (text[i] == '{') {
        const std::size_t close = text.find('}', i);
        const std::size_t end = close == std::string::npos ? text.size() : close;
        ++i;
        while (i < end) {
          readUnit(level);
        }
        i = end + (close == std::string::npos ? 0 : 1);
      } else {
        readUnit(level);
      }
      continue;
    }
    readUnit(0);
  }
  // Single letters are variables, set in italic; words stay upright.
  for (std::size_t k = 0; k < chars.size(); ++k) {
    if (!isLetter(chars[k].codepoint)) {
      continue;
    }
    const bool letterBefore =
        k > 0 && chars[k - 1].level == chars[k].level && isLetter(chars[k - 1].codepoint);
    const bool letterAfter = k + 1 < chars.size() && chars[k + 1].level == chars[k].level &&
                             isLetter(chars[k + 1].codepoint);
    chars[k].italic = !letterBefore && !letterAfter;
    // The one-letter words of English prose, "a", "A" and "I", stay upright when a word of two
    // or more letters follows them: "a composition", "A quarter turn" (titles), not "a × b".
    const std::uint32_t c = chars[k].codepoint;
    const auto letterAt = [&](std::size_t j) {
      return j < chars.size() && chars[j].level == 0 && isLetter(chars[j].codepoint);
    };
    if (chars[k].italic && chars[k].level == 0 && (c == 'a' || c == 'A' || c == 'I') &&
        k + 1 < chars.size() && chars[k + 1].codepoint == ' ' && letterAt(k + 2) &&
        letterAt(k + 3)) {
      chars[k].italic = false;
    }
  }
  return chars;
}

std::string labelTex(const std::string& markup) {
  static const std::map<std::uint32_t, std::string> commands = {
      {0x3B8, "\\theta"}, {0x3C3, "\\sigma"}, {0x3BB, "\\lambda"}, {0x3C0, "\\pi"},
      {0x3B1, "\\alpha"}, {0x3B2, "\\beta"},  {0x3B3, "\\gamma"},  {0x3C6, "\\phi"},
      {0x3C8, "\\psi"},   {0x3C9, "\\omega"}, {0xB0, "^{\\circ}"}, {0xB7, "\\cdot "},
      {0xD7, "\\times "}, {0x2212, "-"},      {0x221A, "\\surd "}};
  const std::vector<StyledChar> chars = parseMarkup(markup);
  const auto utf8 = [](std::uint32_t c) {
    std::string out;
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
    return out;
  };
  const auto one = [&](const StyledChar& c) -> std::string {
    if (const auto it = commands.find(c.codepoint); it != commands.end()) {
      return it->second;
    }
    switch (c.codepoint) {
      case '#':
      case '$':
      case '%':
      case '&':
      case '_':
      case '{':
      case '}':
        return std::string("\\") + static_cast<char>(c.codepoint);
      case '\\':
        return "\\backslash ";
      case '^':
        return "\\hat{}";
      case '~':
        return "\\sim ";
      case ' ':
        return "\\ ";
      default:
        break;
    }
    return utf8(c.codepoint);
  };
  std::string out = "$";
  for (std::size_t k = 0; k < chars.size();) {
    const int level = chars[k].level;
    std::string run;
    // Upright words in \mathrm, italic letters and signs as they are.
    while (k < chars.size() && chars[k].level == level) {
      const bool word = isLetter(chars[k].codepoint) && !chars[k].italic;
      if (word) {
        std::string letters;
        while (k < chars.size() && chars[k].level == level && isLetter(chars[k].codepoint) &&
               !chars[k].italic) {
          letters += one(chars[k]);
          ++k;
        }
        run += "\\mathrm{" + letters + "}";
        continue;
      }
      // Spaces around signs are TeX's to set; a space between words stays.
      if (chars[k].codepoint == ' ') {
        const bool wordBefore = k > 0 && isLetter(chars[k - 1].codepoint) && !chars[k - 1].italic;
        const bool wordAfter =
            k + 1 < chars.size() && isLetter(chars[k + 1].codepoint) && !chars[k + 1].italic;
        run += wordBefore && wordAfter ? "\\ " : "";
        ++k;
        continue;
      }
      run += one(chars[k]);
      ++k;
    }
    out += level < 0 ? "_{" + run + "}" : level > 0 ? "^{" + run + "}" : run;
  }
  return out + "$";
}

double labelHeightPerEm() {
  static const double ratio = [] {
    stbtt_fontinfo info;
    const auto* data = reinterpret_cast<const unsigned char*>(labelFontFile(false).data());
    if (stbtt_InitFont(&info, data, stbtt_GetFontOffsetForIndex(data, 0)) == 0) {
      return 1.0;
    }
    return static_cast<double>(stbtt_ScaleForMappingEmToPixels(&info, 1.0f) /
                               stbtt_ScaleForPixelHeight(&info, 1.0f));
  }();
  return ratio;
}

std::string_view labelFontFile(bool italic) {
  return italic ? embedded::dejavuSansOblique() : embedded::dejavuSans();
}

struct TextAtlas::Face {
  bool italic = false;
  bool script = false;
  float size = 0;
  float emPx = 0;
  std::vector<int> glyphs;  // the glyph index of each codepoint
  std::vector<int> codepoints;
  std::vector<stbtt_packedchar> packed;
  float ascent = 0;
  float descent = 0;
};

TextAtlas::TextAtlas() = default;
TextAtlas::~TextAtlas() = default;
TextAtlas::TextAtlas(TextAtlas&&) noexcept = default;
TextAtlas& TextAtlas::operator=(TextAtlas&&) noexcept = default;

Result<TextAtlas> TextAtlas::build(const std::vector<std::string>& texts, float pixelHeight) {
  TextAtlas atlas;
  atlas.pixelHeight_ = pixelHeight;
  const std::string_view fonts[2] = {labelFontFile(false), labelFontFile(true)};
  std::set<int> wanted[2][2];  // [italic][script]
  for (const std::string& text : texts) {
    for (const StyledChar& c : parseMarkup(text)) {
      wanted[c.italic ? 1 : 0][c.level != 0 ? 1 : 0].insert(static_cast<int>(c.codepoint));
    }
  }
  for (int italic = 0; italic < 2; ++italic) {
    for (int script = 0; script < 2; ++script) {
      Face face;
      face.italic = italic == 1;
      face.script = script == 1;
      face.size = pixelHeight * (script == 1 ? kScriptScale : 1.0f);
      face.codepoints.assign(wanted[italic][script].begin(), wanted[italic][script].end());
      if (face.codepoints.empty()) {
        face.codepoints.push_back(' ');
      }
      face.packed.resize(face.codepoints.size());
      stbtt_fontinfo info;
      const auto* data = reinterpret_cast<const unsigned char*>(fonts[italic].data());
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
  // Grow the atlas until everything fits.
  const int oversample = pixelHeight < 48.0f ? 2 : 1;
  for (int side = 256; side <= 8192; side *= 2) {
    atlas.pixels_.assign(static_cast<std::size_t>(side) * side, 0);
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
      const auto* data = reinterpret_cast<const unsigned char*>(fonts[face.italic ? 1 : 0].data());
      fits = fits && stbtt_PackFontRanges(&context, data, 0, &range, 1) != 0;
    }
    stbtt_PackEnd(&context);
    if (fits) {
      atlas.width_ = side;
      atlas.height_ = side;
      return atlas;
    }
  }
  return Error{"the label glyphs do not fit an 8192x8192 atlas (labels too large)"};
}

LaidOutLabel TextAtlas::layout(const std::string& text) const {
  LaidOutLabel out;
  const Face& main = faces_[0];
  out.top = -main.ascent;
  out.bottom = -main.descent;
  float x = 0.0f;
  for (const StyledChar& c : parseMarkup(text)) {
    const Face& face = faces_[(c.italic ? 2 : 0) + (c.level != 0 ? 1 : 0)];
    const auto found = std::lower_bound(face.codepoints.begin(), face.codepoints.end(),
                                        static_cast<int>(c.codepoint));
    if (found == face.codepoints.end() || *found != static_cast<int>(c.codepoint)) {
      continue;
    }
    const auto index = static_cast<int>(found - face.codepoints.begin());
    const float baseline = c.level < 0   ? kSubscriptDrop * pixelHeight_
                           : c.level > 0 ? -kSuperscriptRise * pixelHeight_
                                         : 0.0f;
    float y = baseline;
    out.glyphs.push_back(PlacedGlyph{face.glyphs[static_cast<std::size_t>(index)], face.italic, x,
                                     baseline, face.emPx});
    stbtt_aligned_quad quad;
    stbtt_GetPackedQuad(face.packed.data(), width_, height_, index, &x, &y, &quad, 0);
    if (quad.x1 > quad.x0) {
      out.quads.push_back({quad.x0, quad.y0, quad.x1, quad.y1, quad.s0, quad.t0, quad.s1, quad.t1});
    }
    if (c.level < 0) {
      out.bottom = std::max(out.bottom, baseline - face.descent);
    } else if (c.level > 0) {
      out.top = std::min(out.top, baseline - face.ascent);
    }
    out.right = std::max(out.right, x);
    for (const GlyphQuad& q : out.quads) {
      out.right = std::max(out.right, q.x1);
    }
  }
  return out;
}

}  // namespace rotviz::render

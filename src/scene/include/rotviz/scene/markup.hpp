// The markup of labels and titles: a small part of TeX's math notation that every backend
// draws the same way (the PNG's glyph atlas, the vector output's fonts) and that turns into
// TeX for a document's own typesetting (--latex). See docs/scene-format.md, "Label markup".
//
//   v_i  v_{ab}  x^2                    subscripts and superscripts (one level)
//   \theta \pi \Omega …                 Greek letters; \deg (°), \cdot, \times, \pm, \infty, …
//   \mathbf{v}  \mathrm{rad}  \text{…}  bold, upright, upright text; \mathit{…} italic
//   \hat{n}  \vec{v}  \bar{x}  \tilde{x}  \dot{x}   accents
//   \sqrt{3}  \sqrt2                    the radical with its bar over the argument
//   { … }                               a group; \{ \} \_ \^ \\ \$ \% \# \& the characters
//
// Single letters are variables, set in italic (lowercase Greek too); words, digits, signs and
// capital Greek are upright, and so are "a", "A" and "I" before a word (prose). Anything else
// that starts with a backslash, and an unmatched brace, is an error.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz {

enum class FontStyle : std::uint8_t { Regular, Italic, Bold };

// A character of parsed markup.
struct StyledChar {
  std::uint32_t codepoint = 0;
  FontStyle style = FontStyle::Regular;
  int level = 0;  // 0 baseline, −1 subscript, +1 superscript
};

// A mark over the characters [first, last): an accent glyph centred over them, or (accent 0)
// the bar of a radical, which is the character just before `first`.
struct Decoration {
  std::uint32_t accent = 0;
  std::size_t first = 0;
  std::size_t last = 0;
};

struct Markup {
  std::vector<StyledChar> chars;
  std::vector<Decoration> decorations;
};

// The characters and marks of `text`, or what is wrong with it ("unknown command \foo").
Result<Markup> parseMarkup(std::string_view text);

// The markup as TeX math, between dollars: "$v_{i}$", "$\theta=125.26^{\circ}$". Words are set
// in \mathrm, as the image sets them upright. Text that is not valid markup is set as it is, in
// \mathrm with TeX's special characters escaped.
std::string labelTex(std::string_view text);

// A title's markup as TeX: as labelTex, but its words (and the single spaces between them) in
// \text, the document's text font, and a colon before a space as punctuation: "T_2: T_2T_1
// first" is "$T_{2}\mathpunct{:}\ T_{2}T_{1}\ \text{first}$".
std::string titleTex(std::string_view text);

// The markup's characters as plain UTF-8, without its styles, levels and accents ("v_i": "vi",
// "\theta = 125.26\deg": "θ = 125.26°", "\sqrt{3}": "√3"): the text a search or a screen reader
// finds. Text that is not valid markup is given back as it is.
std::string labelPlainText(std::string_view text);

}  // namespace rotviz

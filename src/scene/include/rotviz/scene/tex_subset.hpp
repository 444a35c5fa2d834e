// The TeX that rotviz takes from a scene (a label's "tex") and hands to a document: a small,
// stated part of LaTeX's math mode, so that a scene from elsewhere can set math in a paper but
// can neither read nor write files, run commands under -shell-escape, define or redefine
// anything, nor end or unbalance the document around it. docs/scene-format.md ("TeX from a
// scene") lists what it holds; an author's own scene can pass any TeX with --raw-tex.
//
// What it holds, as the content of $…$:
// - letters, digits, spaces and the signs + - = ( ) [ ] / | , . ; : ! ? ' * < >;
// - groups { … } (at most kMaxTexDepth deep), and sub- and superscripts _x, ^{…}, each at most
//   once on one base;
// - the commands of kTexCommands (Greek letters, the markup's accents and fonts, \sqrt, \frac,
//   \cdot, \times, a few relations and operators, the spaces \, \; \: \! and "\ "), each with
//   the arguments it takes; \sqrt may take one [n]; an argument (of a command or a script)
//   is a group, a character, or one of the commands TeX makes a single math character of
//   (Greek, \prime, \infty, \partial, \nabla): x^\alpha, but x^{\sum};
// - the escaped signs \{ \} \_ \# \$ \% \& and \|;
// - \text{…} of plain text: ASCII letters and digits, the Latin-1 letters LaTeX's default font
//   encoding sets (é, ß, Ø, …), spaces and a few signs; no TeX specials, no braces.
// Nothing else: no control characters, no %, $, #, &, ~, no other command (\input, \write,
// \def, \catcode, \csname, \if…, \end, …).
#pragma once

#include <string_view>

#include "rotviz/base/result.hpp"

namespace rotviz {

inline constexpr int kMaxTexDepth = 16;

// Ok when `tex` lies in the subset above; else an Error whose message names the first thing that
// does not ("\input is not in the TeX a scene may give (…)").
Result<void> checkTexSubset(std::string_view tex);

}  // namespace rotviz

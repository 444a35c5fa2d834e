// The labels' markup: which letters are set in italic (variables), upright (words) and bold;
// scripts, accents and radicals; errors for what it does not know; and its TeX for --latex.
#include "rotviz/scene/markup.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz {
namespace {

// The styles of the characters, as a string: 'i' italic, '.' upright, 'b' bold.
std::string slants(const std::string& text) {
  std::string out;
  const Result<Markup> markup = parseMarkup(text);
  EXPECT_TRUE(markup) << text << ": " << markup.error().message();
  for (const StyledChar& c : markup ? markup->chars : std::vector<StyledChar>{}) {
    out += c.style == FontStyle::Italic ? 'i' : c.style == FontStyle::Bold ? 'b' : '.';
  }
  return out;
}

std::string errorOf(const std::string& text) {
  const Result<Markup> markup = parseMarkup(text);
  return markup ? std::string("(no error)") : markup.error().message();
}

TEST(Markup, SingleLettersAreVariablesWordsAreNot) {
  EXPECT_EQ(slants("v_i"), "ii");  // v and its subscript i, each a lone letter at its level
  EXPECT_EQ(slants("a × b"), "i...i");
  EXPECT_EQ(slants("T_1 then T_2"), "i.......i.");
  EXPECT_EQ(slants("Ta"), "..");  // a two-letter word
  EXPECT_EQ(slants("\\theta = 90"), "i.....");
  EXPECT_EQ(slants("\\Omega"), ".");  // capital Greek is upright, as in TeX
}

// "a", "A" and "I" before a word are English words of a title, upright; before a sign, or
// alone, they are variables.
TEST(Markup, OneLetterWordsOfProseStayUpright) {
  EXPECT_EQ(slants("A quarter turn"), std::string(14, '.'));
  EXPECT_EQ(slants("Animation: a composition, factor after factor"), std::string(45, '.'));
  EXPECT_EQ(slants("a b"), "i.i");  // b is one letter: not a word
  EXPECT_EQ(slants("a = Tb"), "i.....");
  EXPECT_EQ(slants("I"), "i");
}

TEST(Markup, StylesScriptsAndGroups) {
  EXPECT_EQ(slants("\\mathbf{v}_i"), "bi");
  EXPECT_EQ(slants("\\mathbf v_f"), "bi");  // one unit without braces, as TeX takes it
  EXPECT_EQ(slants("\\mathrm{d}x"), ".i");
  EXPECT_EQ(slants("\\text{a b}"), "...");
  EXPECT_EQ(slants("\\mathit{rad}"), "iii");
  EXPECT_EQ(slants("{ab}"), "..");  // braces group and do not print
  const Result<Markup> m = parseMarkup("x^{2k}_0");
  ASSERT_TRUE(m);
  ASSERT_EQ(m->chars.size(), 4u);
  EXPECT_EQ(m->chars[1].level, 1);
  EXPECT_EQ(m->chars[2].level, 1);
  EXPECT_EQ(m->chars[3].level, -1);
  EXPECT_EQ(m->chars[3].codepoint, static_cast<std::uint32_t>('0'));
}

TEST(Markup, AccentsAndRadicalsMarkTheirArgument) {
  const Result<Markup> hat = parseMarkup("\\hat{\\mathbf{n}} = 1");
  ASSERT_TRUE(hat);
  ASSERT_EQ(hat->decorations.size(), 1u);
  EXPECT_EQ(hat->decorations[0].accent, 0x302u);
  EXPECT_EQ(hat->decorations[0].first, 0u);
  EXPECT_EQ(hat->decorations[0].last, 1u);
  EXPECT_EQ(hat->chars[0].style, FontStyle::Bold);

  // \sqrt2: the radical sign, then the argument under its bar (accent 0).
  const Result<Markup> root = parseMarkup("(1, 1, 1)/\\sqrt3");
  ASSERT_TRUE(root);
  ASSERT_EQ(root->decorations.size(), 1u);
  const Decoration& bar = root->decorations[0];
  EXPECT_EQ(bar.accent, 0u);
  EXPECT_EQ(root->chars[bar.first - 1].codepoint, 0x221Au);
  EXPECT_EQ(root->chars[bar.first].codepoint, static_cast<std::uint32_t>('3'));
  EXPECT_EQ(bar.last, bar.first + 1);

  const Result<Markup> vec = parseMarkup("\\vec{ab}");
  ASSERT_TRUE(vec);
  EXPECT_EQ(vec->decorations[0].accent, 0x20D7u);
  EXPECT_EQ(vec->decorations[0].last - vec->decorations[0].first, 2u);
}

TEST(Markup, EscapesAndSymbols) {
  const Result<Markup> m = parseMarkup("\\{\\}\\_\\\\\\deg\\pm\\infty");
  ASSERT_TRUE(m);
  std::u32string got;
  for (const StyledChar& c : m->chars) {
    got += static_cast<char32_t>(c.codepoint);
  }
  EXPECT_EQ(got, U"{}_\\°±∞");
}

// What the markup does not know is an error, never drawn as it is.
TEST(Markup, UnknownCommandsAndUnmatchedBracesAreErrors) {
  EXPECT_NE(errorOf("\\frac{1}{2}").find("unknown command \\frac"), std::string::npos);
  EXPECT_NE(errorOf("\\aspin").find("unknown command \\aspin"), std::string::npos);
  EXPECT_NE(errorOf("\\!").find("unknown command \\!"), std::string::npos);
  EXPECT_EQ(errorOf("v_{i"), "a { without its }");
  EXPECT_EQ(errorOf("v}"), "a } without its {");
  EXPECT_EQ(errorOf("v_"), "_ with nothing after it");
  EXPECT_EQ(errorOf("n\\hat"), "\\hat with nothing after it");
  EXPECT_EQ(errorOf("x^{a_b}"), "a script inside a script (_)");
  EXPECT_EQ(errorOf("\\"), "a \\ at the end");
}

// A title is prose: its words were set in \mathrm (math roman, without the document's text font
// or its spaces) and "T_2: T_2T_1" got TeX's relation colon, spaced as in "a : b". Its words
// and the single spaces between them are \text now, and a colon before a space is punctuation;
// labels keep \mathrm (units: "2.19 rad").
TEST(LabelTex, ATitlesWordsAreTextAndItsColonPunctuation) {
  EXPECT_EQ(titleTex("T_2: T_2T_1"), "$T_{2}\\mathpunct{:}T_{2}T_{1}$");
  EXPECT_EQ(titleTex("Two panels"), "$\\text{Two panels}$");
  EXPECT_EQ(titleTex("Dubeau 6.3.1: T_1 T_2 first"),
            "$\\text{Dubeau}\\ 6.3.1\\mathpunct{:}T_{1}T_{2}\\ \\text{first}$");
  EXPECT_EQ(titleTex("a : b"), "$a:b$");  // a ratio keeps its colon
  EXPECT_EQ(labelTex("Two panels"), "$\\mathrm{Two}\\ \\mathrm{panels}$");
  EXPECT_EQ(labelTex("T_2: T_2T_1"), "$T_{2}:T_{2}T_{1}$");
}

TEST(LabelTex, MarkupBecomesTexMath) {
  EXPECT_EQ(labelTex("v_i"), "$v_{i}$");
  EXPECT_EQ(labelTex("v_{ab}"), "$v_{\\mathrm{ab}}$");  // a word, upright as in the PNG
  EXPECT_EQ(labelTex("x^2"), "$x^{2}$");
  EXPECT_EQ(labelTex("\\theta = 125.26\\deg"), "$\\theta=125.26^{\\circ}$");
  EXPECT_EQ(labelTex("θ = 90°"), "$\\theta=90^{\\circ}$");  // the characters themselves too
  EXPECT_EQ(labelTex("a \\times b"), "$a\\times b$");
  EXPECT_EQ(labelTex("n_0 = (0.881, 0.236, 0.409)"), "$n_{0}=(0.881,0.236,0.409)$");
  // Words stay upright and keep their spaces; TeX's special characters are escaped.
  EXPECT_EQ(labelTex("A quarter turn"), "$\\mathrm{A}\\ \\mathrm{quarter}\\ \\mathrm{turn}$");
  EXPECT_EQ(labelTex("50% & #1"), "$50\\%\\&\\#1$");
  EXPECT_EQ(labelTex("T_2T_1"), "$T_{2}T_{1}$");
}

TEST(LabelTex, StylesAccentsAndRadicals) {
  EXPECT_EQ(labelTex("\\mathbf{v}_i"), "$\\mathbf{v}_{i}$");
  EXPECT_EQ(labelTex("\\hat{\\mathbf{n}}"), "$\\hat{\\mathbf{n}}$");
  EXPECT_EQ(labelTex("\\vec v"), "$\\vec{v}$");
  EXPECT_EQ(labelTex("(1, 1, 1)/\\sqrt3"), "$(1,1,1)/\\sqrt{3}$");
  EXPECT_EQ(labelTex("\\theta x"), "$\\theta x$");  // the command's name ends at the space
  EXPECT_EQ(labelTex("\\text{in turn}"), "$\\mathrm{in\\ turn}$");
  EXPECT_EQ(labelTex("\\Omega"), "$\\mathrm{\\Omega}$");
  // Not markup: set as it is, in \mathrm, its specials escaped.
  EXPECT_EQ(labelTex("\\frac{1}2"), "$\\mathrm{\\backslash frac\\{1\\}2}$");
}

// What a search finds of a label: its characters, without styles, levels and accents.
TEST(LabelPlainText, TheCharactersAlone) {
  EXPECT_EQ(labelPlainText("v_i"), "vi");
  EXPECT_EQ(labelPlainText("\\theta = 125.26\\deg"), "θ = 125.26°");
  EXPECT_EQ(labelPlainText("\\hat{n} = (1, 0, 0)/\\sqrt{3}"), "n = (1, 0, 0)/√3");
  EXPECT_EQ(labelPlainText("\\mathbf{T}_2 \\mathbf{T}_1 v"), "T2 T1 v");
  EXPECT_EQ(labelPlainText("\\frac{1}2"), "\\frac{1}2");  // not markup: as it is
}

}  // namespace
}  // namespace rotviz

// The label markup: which letters are set in italic (variables) and which upright (words).
#include "text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz::render {
namespace {

// The italic flags of the base-level characters, as a string: 'i' italic, '.' upright.
std::string slants(const std::string& text) {
  std::string out;
  for (const StyledChar& c : parseMarkup(text)) {
    out += c.italic ? 'i' : '.';
  }
  return out;
}

TEST(Markup, SingleLettersAreVariablesWordsAreNot) {
  EXPECT_EQ(slants("v_i"), "ii");  // v and its subscript i, each a lone letter at its level
  EXPECT_EQ(slants("a × b"), "i...i");
  EXPECT_EQ(slants("T_1 then T_2"), "i.......i.");
  EXPECT_EQ(slants("Ta"), "..");  // a two-letter word
  EXPECT_EQ(slants("\\theta = 90"), "i.....");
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

}  // namespace
}  // namespace rotviz::render

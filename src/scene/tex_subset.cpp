#include "rotviz/scene/tex_subset.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace rotviz {
namespace {

// A command of the subset and the arguments it takes (`optional`: \sqrt's [n]).
// `bare`: it may stand as another's argument without braces (x^\alpha): a math character to
// TeX. Others (\sum, \ldots, \sin, \quad, …) expand to more than one and need braces there.
struct TexCommand {
  std::string_view name;
  int arguments;
  bool optional = false;
  bool bare = false;
};

// A command TeX makes one math character of (Greek, \\prime, \\infty, …): it may be an argument
// bare.
constexpr TexCommand mathCharacter(std::string_view name) {
  return TexCommand{name, 0, false, true};
}

constexpr std::array kTexCommands = {
    // Greek, lower and upper case, and the var forms.
    mathCharacter("alpha"), mathCharacter("beta"), mathCharacter("gamma"), mathCharacter("delta"),
    mathCharacter("epsilon"), mathCharacter("varepsilon"), mathCharacter("zeta"),
    mathCharacter("eta"), mathCharacter("theta"), mathCharacter("vartheta"), mathCharacter("iota"),
    mathCharacter("kappa"), mathCharacter("lambda"), mathCharacter("mu"), mathCharacter("nu"),
    mathCharacter("xi"), mathCharacter("pi"), mathCharacter("varpi"), mathCharacter("rho"),
    mathCharacter("varrho"), mathCharacter("sigma"), mathCharacter("varsigma"),
    mathCharacter("tau"), mathCharacter("upsilon"), mathCharacter("phi"), mathCharacter("varphi"),
    mathCharacter("chi"), mathCharacter("psi"), mathCharacter("omega"), mathCharacter("Gamma"),
    mathCharacter("Delta"), mathCharacter("Theta"), mathCharacter("Lambda"), mathCharacter("Xi"),
    mathCharacter("Pi"), mathCharacter("Sigma"), mathCharacter("Upsilon"), mathCharacter("Phi"),
    mathCharacter("Psi"), mathCharacter("Omega"),
    // Accents and fonts, as the label markup has them, and a few more of their kind.
    TexCommand{"hat", 1}, TexCommand{"vec", 1}, TexCommand{"bar", 1}, TexCommand{"tilde", 1},
    TexCommand{"dot", 1}, TexCommand{"ddot", 1}, TexCommand{"check", 1}, TexCommand{"breve", 1},
    TexCommand{"widehat", 1}, TexCommand{"widetilde", 1}, TexCommand{"overline", 1},
    TexCommand{"underline", 1}, TexCommand{"mathbf", 1}, TexCommand{"boldsymbol", 1},
    TexCommand{"mathit", 1}, TexCommand{"mathrm", 1}, TexCommand{"mathsf", 1},
    TexCommand{"mathtt", 1}, TexCommand{"mathcal", 1},
    // Roots and fractions.
    TexCommand{"sqrt", 1, true}, TexCommand{"frac", 2},
    // Operators, relations and signs.
    TexCommand{"cdot", 0}, TexCommand{"times", 0}, TexCommand{"pm", 0}, TexCommand{"mp", 0},
    TexCommand{"div", 0}, TexCommand{"ast", 0}, TexCommand{"star", 0}, TexCommand{"circ", 0},
    TexCommand{"bullet", 0}, TexCommand{"wedge", 0}, TexCommand{"vee", 0}, TexCommand{"cap", 0},
    TexCommand{"cup", 0}, TexCommand{"oplus", 0}, TexCommand{"otimes", 0}, TexCommand{"sum", 0},
    TexCommand{"prod", 0}, TexCommand{"int", 0}, TexCommand{"approx", 0}, TexCommand{"neq", 0},
    TexCommand{"ne", 0}, TexCommand{"leq", 0}, TexCommand{"le", 0}, TexCommand{"geq", 0},
    TexCommand{"ge", 0}, TexCommand{"ll", 0}, TexCommand{"gg", 0}, TexCommand{"equiv", 0},
    TexCommand{"sim", 0}, TexCommand{"simeq", 0}, TexCommand{"propto", 0}, TexCommand{"perp", 0},
    TexCommand{"parallel", 0}, TexCommand{"mid", 0}, TexCommand{"in", 0}, TexCommand{"notin", 0},
    TexCommand{"subset", 0}, TexCommand{"subseteq", 0}, TexCommand{"to", 0},
    TexCommand{"rightarrow", 0}, TexCommand{"leftarrow", 0}, TexCommand{"Rightarrow", 0},
    TexCommand{"mapsto", 0}, mathCharacter("infty"), mathCharacter("partial"),
    mathCharacter("nabla"), mathCharacter("prime"), TexCommand{"ldots", 0}, TexCommand{"cdots", 0},
    TexCommand{"hbar", 0}, TexCommand{"ell", 0}, TexCommand{"forall", 0}, TexCommand{"exists", 0},
    TexCommand{"emptyset", 0}, TexCommand{"backslash", 0}, TexCommand{"langle", 0},
    TexCommand{"rangle", 0},
    // Functions set upright.
    TexCommand{"sin", 0}, TexCommand{"cos", 0}, TexCommand{"tan", 0}, TexCommand{"arcsin", 0},
    TexCommand{"arccos", 0}, TexCommand{"arctan", 0}, TexCommand{"sinh", 0}, TexCommand{"cosh", 0},
    TexCommand{"tanh", 0}, TexCommand{"exp", 0}, TexCommand{"log", 0}, TexCommand{"ln", 0},
    TexCommand{"det", 0}, TexCommand{"max", 0}, TexCommand{"min", 0}, TexCommand{"arg", 0},
    TexCommand{"lim", 0},
    // Spaces.
    TexCommand{"quad", 0}, TexCommand{"qquad", 0}};

// One-character commands: thin and medium spaces, a space, escaped specials and \|.
constexpr std::string_view kTexSymbols = ",;:! {}_#$%&|";
// Signs that stand for themselves in math and in \text{…}.
constexpr std::string_view kMathSigns = "+-=()[]/|,.;:!?'*<> ";
constexpr std::string_view kTextSigns = "+-=()[]/,.;:!?' ";
constexpr std::string_view kSubsetNote =
    " is not in the TeX a scene may give (docs/scene-format.md, \"TeX from a scene\"; "
    "--raw-tex lets your own scene's TeX through)";

bool isLetter(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0;
}
bool isDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// How a character looks in a message: itself when printable, else its code.
std::string shown(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7F) {
    return std::string("'") + c + "'";
  }
  static constexpr std::string_view kHex = "0123456789ABCDEF";
  return std::string("the byte 0x") + kHex[u >> 4U] + kHex[u & 0xFU];
}

class SubsetReader {
 public:
  explicit SubsetReader(std::string_view tex) : tex_(tex) {}

  Result<void> read() {
    if (Result<void> ok = list(0, kNoEnd); !ok) {
      return ok;
    }
    if (at_ < tex_.size()) {
      return Error{"a } without its {"};
    }
    return {};
  }

 private:
  // Atoms up to `end` (']' of \sqrt's [n]; kNoEnd: none), a group's '}' or the end of the text.
  static constexpr int kNoEnd = -1;
  Result<void> list(int depth, int end) {
    if (depth > kMaxTexDepth) {
      return Error{"nested more than " + std::to_string(kMaxTexDepth) + " groups deep"};
    }
    // Scripts on the current base. A run of primes is a superscript that a ^ right after it
    // joins (x''^2); any other second superscript is TeX's "double superscript".
    bool sub = false;
    bool sup = false;
    bool afterPrime = false;
    while (at_ < tex_.size() && tex_[at_] != '}' && static_cast<unsigned char>(tex_[at_]) != end) {
      const char c = tex_[at_];
      if (c == '\'' || c == '^') {
        if (sup && !afterPrime) {
          return Error{std::string(c == '^' ? "a second ^" : "a prime after a superscript") +
                       " on one base (TeX's \"double superscript\")"};
        }
        sup = true;
        afterPrime = c == '\'';
        ++at_;
        if (c == '^') {
          if (Result<void> ok = argument(depth, "^"); !ok) {
            return ok;
          }
        }
        continue;
      }
      afterPrime = false;
      if (c == '_') {
        if (sub) {
          return Error{"a second _ on one base (TeX's \"double subscript\")"};
        }
        sub = true;
        ++at_;
        if (Result<void> ok = argument(depth, "_"); !ok) {
          return ok;
        }
        continue;
      }
      // A new base: its scripts start afresh.
      sub = sup = false;
      if (Result<void> ok = atom(depth); !ok) {
        return ok;
      }
    }
    return {};
  }

  // One base: a group, a command with its arguments, or a character.
  Result<void> atom(int depth) {
    const char c = tex_[at_];
    if (c == '{') {
      return group(depth);
    }
    if (c == '\\') {
      return command(depth);
    }
    if (isLetter(c) || isDigit(c) || kMathSigns.find(c) != std::string_view::npos) {
      ++at_;
      return {};
    }
    if (static_cast<unsigned char>(c) >= 0x80) {
      return Error{"a character beyond ASCII outside \\text{…}" + std::string(kSubsetNote)};
    }
    return Error{shown(c) + std::string(kSubsetNote)};
  }

  Result<void> group(int depth) {
    ++at_;  // {
    if (Result<void> ok = list(depth + 1, kNoEnd); !ok) {
      return ok;
    }
    if (at_ >= tex_.size()) {
      return Error{"a { without its }"};
    }
    ++at_;  // }
    return {};
  }

  // The argument of a command or a script: a group, a command that takes none, or a character.
  Result<void> argument(int depth, const std::string& of) {
    while (at_ < tex_.size() && tex_[at_] == ' ') {
      ++at_;
    }
    if (at_ >= tex_.size() || tex_[at_] == '}' || tex_[at_] == '_' || tex_[at_] == '^' ||
        tex_[at_] == '\'') {
      return Error{of + " without its argument"};
    }
    if (tex_[at_] == '\\') {
      return command(depth, true);
    }
    return atom(depth);
  }

  // A command from \ on: its name, then the arguments it takes. `bare`: it stands as an
  // argument itself, so it must take none.
  Result<void> command(int depth, bool bare = false) {
    ++at_;  // backslash
    if (at_ >= tex_.size()) {
      return Error{"a \\ at the end"};
    }
    if (!isLetter(tex_[at_])) {
      const char c = tex_[at_];
      if (bare && kTexSymbols.find(c) != std::string_view::npos) {
        return Error{std::string("\\") + c + " as an argument needs braces around it"};
      }
      if (kTexSymbols.find(c) == std::string_view::npos) {
        return Error{"\\" +
                     (static_cast<unsigned char>(c) >= 0x20 && c != 0x7F
                          ? std::string(1, c)
                          : " followed by " + shown(c)) +
                     std::string(kSubsetNote)};
      }
      ++at_;
      return {};
    }
    const std::size_t start = at_;
    while (at_ < tex_.size() && isLetter(tex_[at_])) {
      ++at_;
    }
    const std::string_view name = tex_.substr(start, at_ - start);
    if (name == "text") {
      if (bare) {
        return Error{"\\text as an argument needs braces around it"};
      }
      return text();
    }
    const auto* found = std::find_if(kTexCommands.begin(), kTexCommands.end(),
                                     [&](const TexCommand& c) { return c.name == name; });
    if (found == kTexCommands.end()) {
      return Error{"\\" + std::string(name) + std::string(kSubsetNote)};
    }
    if (bare && !found->bare) {
      return Error{"\\" + std::string(name) + " as an argument needs braces around it"};
    }
    while (at_ < tex_.size() && tex_[at_] == ' ') {
      ++at_;
    }
    if (found->optional && at_ < tex_.size() && tex_[at_] == '[') {
      ++at_;
      if (Result<void> ok = list(depth + 1, ']'); !ok) {
        return ok;
      }
      if (at_ >= tex_.size() || tex_[at_] != ']') {
        return Error{"\\" + std::string(name) + "[ without its ]"};
      }
      ++at_;
    }
    for (int i = 0; i < found->arguments; ++i) {
      if (Result<void> ok = argument(depth, "\\" + std::string(name)); !ok) {
        return ok;
      }
    }
    return {};
  }

  // \text's argument, from just after its name: {plain text}.
  Result<void> text() {
    while (at_ < tex_.size() && tex_[at_] == ' ') {
      ++at_;
    }
    if (at_ >= tex_.size() || tex_[at_] != '{') {
      return Error{"\\text without its {…}"};
    }
    ++at_;
    while (at_ < tex_.size() && tex_[at_] != '}') {
      const char c = tex_[at_];
      if (isLetter(c) || isDigit(c) || kTextSigns.find(c) != std::string_view::npos) {
        ++at_;
        continue;
      }
      if (Result<void> ok = latinLetter(); !ok) {
        return Error{shown(c) + " in \\text{…}" + std::string(kSubsetNote)};
      }
    }
    if (at_ >= tex_.size()) {
      return Error{"\\text{ without its }"};
    }
    ++at_;
    return {};
  }

  // A letter of the Latin-1 supplement (U+00C0..U+00FF, two bytes of UTF-8) that LaTeX's UTF-8
  // input sets in its default font encoding: not × and ÷, nor Ð, Þ, ð and þ (T1 only).
  Result<void> latinLetter() {
    if (at_ + 1 >= tex_.size()) {
      return Error{"cut"};
    }
    const auto lead = static_cast<unsigned char>(tex_[at_]);
    const auto next = static_cast<unsigned char>(tex_[at_ + 1]);
    constexpr std::string_view kNotSet = "\x90\x97\x9E\xB0\xB7\xBE";
    if (lead != 0xC3 || (next & 0xC0U) != 0x80 ||
        kNotSet.find(static_cast<char>(next)) != std::string_view::npos) {
      return Error{"not a Latin letter"};
    }
    at_ += 2;
    return {};
  }

  std::string_view tex_;
  std::size_t at_ = 0;
};

}  // namespace

Result<void> checkTexSubset(std::string_view tex) {
  return SubsetReader(tex).read();
}

}  // namespace rotviz

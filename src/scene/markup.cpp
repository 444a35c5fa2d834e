#include "rotviz/scene/markup.hpp"

#include <array>
#include <cctype>
#include <optional>

namespace rotviz {
namespace {

struct Symbol {
  const char* name;
  std::uint32_t codepoint;
};

// The commands that stand for one character. The first name of a character is the one TeX
// knows it by, which labelTex writes; \deg and \minus are rotviz's own.
constexpr std::array kSymbols = {
    Symbol{"alpha", 0x3B1},   Symbol{"beta", 0x3B2},    Symbol{"gamma", 0x3B3},
    Symbol{"delta", 0x3B4},   Symbol{"epsilon", 0x3B5}, Symbol{"zeta", 0x3B6},
    Symbol{"eta", 0x3B7},     Symbol{"theta", 0x3B8},   Symbol{"iota", 0x3B9},
    Symbol{"kappa", 0x3BA},   Symbol{"lambda", 0x3BB},  Symbol{"mu", 0x3BC},
    Symbol{"nu", 0x3BD},      Symbol{"xi", 0x3BE},      Symbol{"pi", 0x3C0},
    Symbol{"rho", 0x3C1},     Symbol{"sigma", 0x3C3},   Symbol{"tau", 0x3C4},
    Symbol{"upsilon", 0x3C5}, Symbol{"phi", 0x3C6},     Symbol{"chi", 0x3C7},
    Symbol{"psi", 0x3C8},     Symbol{"omega", 0x3C9},   Symbol{"Gamma", 0x393},
    Symbol{"Delta", 0x394},   Symbol{"Theta", 0x398},   Symbol{"Lambda", 0x39B},
    Symbol{"Xi", 0x39E},      Symbol{"Pi", 0x3A0},      Symbol{"Sigma", 0x3A3},
    Symbol{"Upsilon", 0x3A5}, Symbol{"Phi", 0x3A6},     Symbol{"Psi", 0x3A8},
    Symbol{"Omega", 0x3A9},   Symbol{"cdot", 0xB7},     Symbol{"times", 0xD7},
    Symbol{"pm", 0xB1},       Symbol{"mp", 0x2213},     Symbol{"infty", 0x221E},
    Symbol{"perp", 0x22A5},   Symbol{"circ", 0x2218},   Symbol{"to", 0x2192},
    Symbol{"approx", 0x2248}, Symbol{"neq", 0x2260},    Symbol{"leq", 0x2264},
    Symbol{"geq", 0x2265},    Symbol{"ldots", 0x2026},  Symbol{"deg", 0xB0},
    Symbol{"minus", 0x2212},  Symbol{"surd", 0x221A},
};

struct Accent {
  const char* name;
  std::uint32_t codepoint;  // the combining mark's glyph
};
constexpr std::array kAccents = {Accent{"hat", 0x302}, Accent{"vec", 0x20D7}, Accent{"bar", 0x304},
                                 Accent{"tilde", 0x303}, Accent{"dot", 0x307}};

constexpr std::uint32_t kRadical = 0x221A;

// The markup as a tree: characters, groups, scripts, styles, accents and radicals.
struct Node {
  enum class Kind : std::uint8_t { Char, Group, Script, Style, Accent, Sqrt };
  explicit Node(Kind k) : kind(k) {}
  Kind kind;
  std::uint32_t codepoint = 0;  // Char: the character; Accent: the mark
  int level = 0;                // Script: −1 or +1
  FontStyle style = FontStyle::Regular;
  bool styled = false;  // Char: its style is given, not a letter's by rule
  bool text = false;    // Style: \text, whose spaces stay in TeX too
  std::vector<Node> children;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  Result<std::vector<Node>> sequence(bool inGroup, int level) {
    std::vector<Node> nodes;
    while (i_ < text_.size()) {
      if (text_[i_] == '}') {
        if (!inGroup) {
          return Error{"a } without its {"};
        }
        ++i_;
        return nodes;
      }
      Result<Node> node = unit(level);
      if (!node) {
        return node.error();
      }
      nodes.push_back(std::move(node).value());
    }
    if (inGroup) {
      return Error{"a { without its }"};
    }
    return nodes;
  }

 private:
  Result<Node> unit(int level) {
    const char c = text_[i_];
    if (c == '{') {
      ++i_;
      Result<std::vector<Node>> inside = sequence(true, level);
      if (!inside) {
        return inside.error();
      }
      Node group{Node::Kind::Group};
      group.children = std::move(inside).value();
      return group;
    }
    if (c == '_' || c == '^') {
      if (level != 0) {
        return Error{std::string("a script inside a script (") + c + ")"};
      }
      ++i_;
      Node script{Node::Kind::Script};
      script.level = c == '_' ? -1 : 1;
      Result<Node> argument = this->argument(std::string(1, c), script.level);
      if (!argument) {
        return argument.error();
      }
      script.children.push_back(std::move(argument).value());
      return script;
    }
    if (c == '\\') {
      return command(level);
    }
    Node one{Node::Kind::Char};
    one.codepoint = decodeUtf8();
    return one;
  }

  // What a command or a script applies to: a group or one unit, after any spaces.
  Result<Node> argument(const std::string& what, int level) {
    while (i_ < text_.size() && text_[i_] == ' ') {
      ++i_;
    }
    if (i_ >= text_.size() || text_[i_] == '}') {
      return Error{what + " with nothing after it"};
    }
    return unit(level);
  }

  Result<Node> command(int level) {
    const std::size_t start = ++i_;
    while (i_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[i_])) != 0) {
      ++i_;
    }
    const std::string name(text_.substr(start, i_ - start));
    if (name.empty()) {
      if (i_ >= text_.size()) {
        return Error{"a \\ at the end"};
      }
      const char escaped = text_[i_++];
      if (std::string_view("{}_^\\$%#&~ ,").find(escaped) == std::string_view::npos) {
        return Error{std::string("unknown command \\") + escaped};
      }
      Node one{Node::Kind::Char};
      one.codepoint = escaped == ',' ? 0x2009 : static_cast<std::uint32_t>(escaped);
      return one;
    }
    for (const Symbol& s : kSymbols) {
      if (name == s.name) {
        Node one{Node::Kind::Char};
        one.codepoint = s.codepoint;
        return one;
      }
    }
    const auto withArgument = [&](Node node) -> Result<Node> {
      Result<Node> argument = this->argument("\\" + name, level);
      if (!argument) {
        return argument.error();
      }
      node.children.push_back(std::move(argument).value());
      return node;
    };
    if (name == "mathbf" || name == "mathrm" || name == "mathit" || name == "text") {
      Node style{Node::Kind::Style};
      style.style = name == "mathbf"   ? FontStyle::Bold
                    : name == "mathit" ? FontStyle::Italic
                                       : FontStyle::Regular;
      style.text = name == "text";
      return withArgument(std::move(style));
    }
    for (const Accent& a : kAccents) {
      if (name == a.name) {
        Node accent{Node::Kind::Accent};
        accent.codepoint = a.codepoint;
        return withArgument(std::move(accent));
      }
    }
    if (name == "sqrt") {
      return withArgument(Node{Node::Kind::Sqrt});
    }
    return Error{"unknown command \\" + name +
                 " (labels know Greek letters, \\mathbf, \\mathrm, \\text, \\hat, \\vec, \\bar, "
                 "\\sqrt, \\deg, \\cdot, \\times and a few signs)"};
  }

  // One UTF-8 character, advancing; invalid bytes become U+FFFD.
  std::uint32_t decodeUtf8() {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text_[k]); };
    const unsigned char first = byte(i_);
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
      ++i_;
      return 0xFFFD;
    }
    ++i_;
    for (int k = 0; k < extra; ++k) {
      if (i_ >= text_.size() || (byte(i_) & 0xC0) != 0x80) {
        return 0xFFFD;
      }
      code = (code << 6) | (byte(i_) & 0x3Fu);
      ++i_;
    }
    return code;
  }

  std::string_view text_;
  std::size_t i_ = 0;
};

bool isLetter(std::uint32_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= 0x391 && c <= 0x3C9);
}
bool isCapitalGreek(std::uint32_t c) {
  return c >= 0x391 && c <= 0x3A9;
}

// The tree flattened into characters and marks. Each Char node keeps the index of its
// character, so that the letters' styles decided on the sequence reach the tree again.
struct Flattener {
  Markup out;
  std::vector<bool> byRule;   // the character's style is the letters' rule's
  std::vector<Node*> source;  // the node of each character

  void add(Node& node, int level, std::optional<FontStyle> style) {
    switch (node.kind) {
      case Node::Kind::Char:
        out.chars.push_back({node.codepoint, style.value_or(FontStyle::Regular), level});
        byRule.push_back(!style.has_value());
        source.push_back(&node);
        break;
      case Node::Kind::Group:
        for (Node& child : node.children) {
          add(child, level, style);
        }
        break;
      case Node::Kind::Script:
        add(node.children.front(), node.level, style);
        break;
      case Node::Kind::Style:
        add(node.children.front(), level, node.style);
        break;
      case Node::Kind::Accent:
      case Node::Kind::Sqrt: {
        if (node.kind == Node::Kind::Sqrt) {
          out.chars.push_back({kRadical, FontStyle::Regular, level});
          byRule.push_back(false);
          source.push_back(nullptr);
        }
        const std::size_t first = out.chars.size();
        add(node.children.front(), level, style);
        out.decorations.push_back({node.codepoint, first, out.chars.size()});
        break;
      }
    }
  }

  // Single letters are variables, set in italic; words stay upright.
  void styleLetters() {
    std::vector<StyledChar>& chars = out.chars;
    const auto ruled = [&](std::size_t j, int level) {
      return j < chars.size() && byRule[j] && chars[j].level == level &&
             isLetter(chars[j].codepoint);
    };
    for (std::size_t k = 0; k < chars.size(); ++k) {
      if (!byRule[k] || !isLetter(chars[k].codepoint)) {
        continue;
      }
      const int level = chars[k].level;
      const bool alone = !(k > 0 && ruled(k - 1, level)) && !ruled(k + 1, level);
      bool italic = alone && !isCapitalGreek(chars[k].codepoint);
      // The one-letter words of English prose, "a", "A" and "I", stay upright when a word of
      // two or more letters follows them: "a composition", "A quarter turn" (titles).
      const std::uint32_t c = chars[k].codepoint;
      if (italic && level == 0 && (c == 'a' || c == 'A' || c == 'I') && k + 1 < chars.size() &&
          chars[k + 1].codepoint == ' ' && ruled(k + 2, 0) && ruled(k + 3, 0)) {
        italic = false;
      }
      chars[k].style = italic ? FontStyle::Italic : FontStyle::Regular;
    }
    for (std::size_t k = 0; k < chars.size(); ++k) {
      if (source[k] != nullptr) {
        source[k]->style = chars[k].style;
        source[k]->styled = !byRule[k];
      }
    }
  }
};

Result<std::pair<std::vector<Node>, Markup>> parseTree(std::string_view text) {
  Parser parser(text);
  Result<std::vector<Node>> nodes = parser.sequence(false, 0);
  if (!nodes) {
    return nodes.error();
  }
  std::pair<std::vector<Node>, Markup> out{std::move(nodes).value(), Markup{}};
  Flattener flat;
  for (Node& node : out.first) {
    flat.add(node, 0, std::nullopt);
  }
  flat.styleLetters();
  out.second = std::move(flat.out);
  return out;
}

std::string utf8(std::uint32_t c) {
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
}

// One character as TeX math writes it.
std::string texChar(std::uint32_t c) {
  switch (c) {
    case 0xB0:
      return "^{\\circ}";
    case 0x2212:
      return "-";
    case 0x2009:
      return "\\,";
    case '#':
    case '$':
    case '%':
    case '&':
    case '_':
    case '{':
    case '}':
      return std::string("\\") + static_cast<char>(c);
    case '\\':
      return "\\backslash ";
    case '^':
      return "\\hat{}";
    case '~':
      return "\\sim ";
    default:
      break;
  }
  for (const Symbol& s : kSymbols) {
    if (s.codepoint == c) {
      return std::string("\\") + s.name + " ";
    }
  }
  return utf8(c);
}

bool uprightLetter(const Node& n) {
  return n.kind == Node::Kind::Char && !n.styled && n.style == FontStyle::Regular &&
         isLetter(n.codepoint);
}

std::string tex(const std::vector<Node>& nodes, bool text, bool prose = false);

// What a script, a style, an accent or a radical applies to, without the group's braces.
std::string argumentTex(const Node& node, bool text = false) {
  const Node& child = node.children.front();
  return child.kind == Node::Kind::Group ? tex(child.children, text)
                                         : tex(std::vector<Node>{child}, text);
}

std::string tex(const Node& node) {
  switch (node.kind) {
    case Node::Kind::Char:
      return texChar(node.codepoint);
    case Node::Kind::Group:
      return "{" + tex(node.children, false) + "}";
    case Node::Kind::Script:
      return (node.level < 0 ? "_{" : "^{") + argumentTex(node) + "}";
    case Node::Kind::Style: {
      const char* name = node.style == FontStyle::Bold     ? "\\mathbf{"
                         : node.style == FontStyle::Italic ? "\\mathit{"
                                                           : "\\mathrm{";
      return name + argumentTex(node, node.text) + "}";
    }
    case Node::Kind::Accent:
      for (const Accent& a : kAccents) {
        if (a.codepoint == node.codepoint) {
          return std::string("\\") + a.name + "{" + argumentTex(node) + "}";
        }
      }
      return argumentTex(node);
    case Node::Kind::Sqrt:
      return "\\sqrt{" + argumentTex(node) + "}";
  }
  return {};
}

// A sequence: words in \mathrm, the spaces beside a word kept, other spaces TeX's to set. In
// `prose` (a title's top level), words and the spaces between them in \text, and a colon
// before a space punctuation ("T_2: T_2 T_1"), not TeX's relation.
std::string tex(const std::vector<Node>& nodes, bool text, bool prose) {
  std::string out;
  const auto isChar = [&](std::size_t k, std::uint32_t c) {
    return k < nodes.size() && nodes[k].kind == Node::Kind::Char && nodes[k].codepoint == c;
  };
  for (std::size_t k = 0; k < nodes.size();) {
    const Node& n = nodes[k];
    if (uprightLetter(n)) {
      std::string letters;
      while (k < nodes.size() && uprightLetter(nodes[k])) {
        letters += texChar(nodes[k].codepoint);
        ++k;
        // Words with single spaces between them are one run of text.
        if (prose && isChar(k, ' ') && k + 1 < nodes.size() && uprightLetter(nodes[k + 1])) {
          letters += ' ';
          ++k;
        }
      }
      out += (prose ? "\\text{" : "\\mathrm{") + letters + "}";
      continue;
    }
    if (prose && isChar(k, ':') && k > 0 && !isChar(k - 1, ' ') &&
        (k + 1 == nodes.size() || isChar(k + 1, ' '))) {
      out += "\\mathpunct{:}";
      ++k;
      continue;
    }
    if (n.kind == Node::Kind::Char && n.codepoint == ' ') {
      const bool wordBefore = k > 0 && uprightLetter(nodes[k - 1]);
      const bool wordAfter = k + 1 < nodes.size() && uprightLetter(nodes[k + 1]);
      out += text || wordBefore || wordAfter ? "\\ " : "";
      ++k;
      continue;
    }
    out += tex(n);
    ++k;
  }
  return out;
}

// A command's name is ended by a space only where a letter follows: "\\theta=", "\\times b".
std::string withoutSpacesAfterCommands(const std::string& tex) {
  std::string out;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    out += tex[i];
    if (tex[i] != '\\') {
      continue;
    }
    std::size_t end = i + 1;
    while (end < tex.size() && std::isalpha(static_cast<unsigned char>(tex[end])) != 0) {
      ++end;
    }
    if (end == i + 1) {  // \{, \\, "\ ": the next character is the command
      if (end < tex.size()) {
        out += tex[end];
      }
      i = end;
      continue;
    }
    out.append(tex, i + 1, end - i - 1);
    i = end - 1;
    if (end < tex.size() && tex[end] == ' ' &&
        (end + 1 >= tex.size() || std::isalpha(static_cast<unsigned char>(tex[end + 1])) == 0)) {
      i = end;  // the space is dropped
    }
  }
  return out;
}

}  // namespace

Result<Markup> parseMarkup(std::string_view text) {
  Result<std::pair<std::vector<Node>, Markup>> tree = parseTree(text);
  if (!tree) {
    return tree.error();
  }
  return std::move(tree).value().second;
}

std::string labelTex(std::string_view text) {
  Result<std::pair<std::vector<Node>, Markup>> tree = parseTree(text);
  if (!tree) {
    std::string out = "$\\mathrm{";
    for (const char c : text) {
      out += std::string_view("#$%&_{}").find(c) != std::string_view::npos ? std::string("\\") + c
             : c == '\\' ? std::string("\\backslash ")
             : c == '^'  ? std::string("\\hat{}")
             : c == '~'  ? std::string("\\sim ")
             : c == ' '  ? std::string("\\ ")
                         : std::string(1, c);
    }
    return out + "}$";
  }
  return "$" + withoutSpacesAfterCommands(tex(tree->first, false)) + "$";
}

std::string titleTex(std::string_view text) {
  Result<std::pair<std::vector<Node>, Markup>> tree = parseTree(text);
  if (!tree) {
    return labelTex(text);
  }
  return "$" + withoutSpacesAfterCommands(tex(tree->first, false, true)) + "$";
}

std::string labelPlainText(std::string_view text) {
  Result<Markup> markup = parseMarkup(text);
  if (!markup) {
    return std::string(text);
  }
  std::string out;
  for (const StyledChar& c : markup->chars) {
    out += utf8(c.codepoint);
  }
  return out;
}

}  // namespace rotviz

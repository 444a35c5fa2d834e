// rotviz::jsonText — text as a quoted JSON string: ", \ and the control characters escaped
// (\n and \t by name, the rest as \u00XX); for a string inside an HTML page's script element
// (`inScript`) also <, > and &, so that it never holds `</script>` or `<!--`.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <string_view>

namespace rotviz {

inline void appendJsonText(std::string& out, std::string_view text, bool inScript = false) {
  out += '"';
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        continue;
      case '\\':
        out += "\\\\";
        continue;
      case '\n':
        out += "\\n";
        continue;
      case '\t':
        out += "\\t";
        continue;
      default:
        break;
    }
    if (u < 0x20 || (inScript && (c == '<' || c == '>' || c == '&'))) {
      std::array<char, 8> escaped{};
      std::snprintf(escaped.data(), escaped.size(), "\\u%04x", static_cast<unsigned>(u));
      out += escaped.data();
    } else {
      out += c;
    }
  }
  out += '"';
}

inline std::string jsonText(std::string_view text, bool inScript = false) {
  std::string out;
  out.reserve(text.size() + 2);
  appendJsonText(out, text, inScript);
  return out;
}

}  // namespace rotviz

// rotviz::xmlText — text as it may stand inside an XML or HTML element or a quoted attribute:
// &, <, > and " as entities, and no control character that XML 1.0 cannot carry.
#pragma once

#include <string>
#include <string_view>

namespace rotviz {

inline std::string xmlText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        // XML 1.0 carries no control character but tab, line feed and carriage return: a byte
        // below 0x20 is left out rather than making a file that no XML reader accepts.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') {
          out += c;
        }
    }
  }
  return out;
}

}  // namespace rotviz

// rotviz::base64 — bytes as RFC 4648 base64 (with padding): what data: URLs and the web page's
// buffers carry.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace rotviz {

inline std::string base64(std::string_view bytes) {
  static constexpr std::string_view kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto at = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]));
  };
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (at(i) << 16) | (i + 1 < bytes.size() ? at(i + 1) << 8 : 0U) |
                            (i + 2 < bytes.size() ? at(i + 2) : 0U);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

}  // namespace rotviz

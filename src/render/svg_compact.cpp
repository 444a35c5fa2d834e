#include "svg_compact.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

namespace rotviz::render {
namespace {

bool isNumberChar(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
}

// A number to two decimals, as short as it goes: "12.5", "-0.07", "3".
void appendNumber(std::string& out, std::string_view text) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (*first == '+') {
    ++first;  // from_chars reads no plus sign
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last || !std::isfinite(value)) {
    out += text;  // not a plain number: as it was
    return;
  }
  char buffer[64];
  const auto written =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 2);
  std::string_view rounded(buffer, written.ptr == nullptr ? 0 : written.ptr - buffer);
  if (rounded.find('.') != std::string_view::npos) {
    while (rounded.back() == '0') {
      rounded.remove_suffix(1);
    }
    if (rounded.back() == '.') {
      rounded.remove_suffix(1);
    }
  }
  out += rounded == "-0" ? std::string_view("0") : rounded;
}

// `declaration` with each rgb(R%,G%,B%) that is an 8-bit colour as #rrggbb.
std::string hexColours(std::string_view declaration) {
  std::string out;
  for (std::size_t at = declaration.find("rgb("); at != std::string_view::npos;
       at = declaration.find("rgb(")) {
    out += declaration.substr(0, at);
    const std::size_t end = declaration.find(')', at);
    if (end == std::string_view::npos) {
      break;
    }
    const std::string inside(declaration.substr(at + 4, end - at - 4));
    double channels[3] = {0.0, 0.0, 0.0};
    char tail = '\0';
    bool exact = std::sscanf(inside.c_str(), "%lf%%,%lf%%,%lf%%%c", &channels[0], &channels[1],
                             &channels[2], &tail) == 3;
    char hex[8] = "#";
    for (std::size_t k = 0; k < 3 && exact; ++k) {
      const double byte = channels[k] * 2.55;
      exact = std::abs(byte - std::round(byte)) < 1e-3 && byte >= -1e-3 && byte <= 255.001;
      std::snprintf(&hex[1 + 2 * k], 3, "%02x", static_cast<int>(std::lround(byte)));
    }
    if (exact) {
      out += hex;
    } else {
      out += declaration.substr(at, end + 1 - at);
    }
    declaration.remove_prefix(end + 1);
  }
  out += declaration;
  return out;
}

}  // namespace

std::string compactPathData(std::string_view d) {
  // Cairo ends a closed path with a move to its start ("Z M x y "), which draws nothing.
  std::string_view body = d;
  while (!body.empty() && body.back() == ' ') {
    body.remove_suffix(1);
  }
  if (const std::size_t z = body.rfind('Z'); z != std::string_view::npos) {
    const std::string_view after = body.substr(z + 1);
    if (after.find_first_not_of(" M0123456789.-+eE") == std::string_view::npos &&
        after.find('M') != std::string_view::npos) {
      body = body.substr(0, z + 1);
    }
  }
  // A command's letter needs no space either side ("M1 2L3 4Z").
  std::string out;
  out.reserve(body.size());
  for (std::size_t i = 0; i < body.size();) {
    const char c = body[i];
    if (isNumberChar(c) && c != 'e' && c != 'E') {
      std::size_t j = i;
      while (j < body.size() && isNumberChar(body[j])) {
        ++j;
      }
      appendNumber(out, body.substr(i, j - i));
      i = j;
    } else if (c == ' ' &&
               (out.empty() || std::isalpha(static_cast<unsigned char>(out.back())) ||
                i + 1 >= body.size() || std::isalpha(static_cast<unsigned char>(body[i + 1])))) {
      ++i;
    } else {
      out += c;
      ++i;
    }
  }
  return out;
}

std::string compactStyle(std::string_view style) {
  std::string out;
  while (!style.empty()) {
    const std::size_t end = std::min(style.find(';'), style.size());
    const std::string_view declaration = style.substr(0, end);
    style.remove_prefix(std::min(end + 1, style.size()));
    // SVG's initial values: left out.
    if (declaration.empty() || declaration == "fill-rule:nonzero" ||
        declaration == "fill-opacity:1" || declaration == "stroke-opacity:1" ||
        declaration == "stroke-linecap:butt") {
      continue;
    }
    out += hexColours(declaration);
    out += ';';
  }
  return out;
}

void compactSvg(std::string& svg) {
  constexpr std::string_view kOpen = "<path style=\"";
  constexpr std::string_view kData = "\" d=\"";
  constexpr std::string_view kClose = "\"/>";
  const std::size_t defsEnd = svg.find("</defs>");
  std::size_t pos = defsEnd == std::string::npos ? 0 : defsEnd;
  std::string out(svg, 0, pos);
  out.reserve(svg.size() / 2);
  std::unordered_map<std::string, std::size_t> classes;
  std::vector<const std::string*> order;
  for (std::size_t at = svg.find(kOpen, pos); at != std::string::npos; at = svg.find(kOpen, pos)) {
    const std::size_t styleAt = at + kOpen.size();
    const std::size_t styleEnd = svg.find('"', styleAt);
    const std::size_t dataAt = styleEnd + kData.size();
    const std::size_t dataEnd =
        styleEnd == std::string::npos ? std::string::npos : svg.find('"', dataAt);
    if (dataEnd == std::string::npos || svg.compare(styleEnd, kData.size(), kData) != 0 ||
        svg.compare(dataEnd, kClose.size(), kClose) != 0 ||
        svg.find_first_of("{}<>", styleAt) < styleEnd) {
      out.append(svg, pos, styleAt - pos);  // another shape of <path>: as it is
      pos = styleAt;
      continue;
    }
    out.append(svg, pos, at - pos);
    const auto [entry, added] =
        classes.emplace(svg.substr(styleAt, styleEnd - styleAt), order.size());
    if (added) {
      order.push_back(&entry->first);
    }
    out += "<path class=\"s";
    out += std::to_string(entry->second);
    out += "\" d=\"";
    out += compactPathData(std::string_view(svg).substr(dataAt, dataEnd - dataAt));
    out += kClose;
    pos = dataEnd + kClose.size();
  }
  out.append(svg, pos, std::string::npos);
  if (order.empty()) {
    return;
  }
  // The sheet, first in the document: after the <svg …> tag.
  const std::size_t tag = out.find("<svg");
  const std::size_t tagEnd = tag == std::string::npos ? std::string::npos : out.find('>', tag);
  if (tagEnd == std::string::npos) {
    return;
  }
  std::string sheet = "\n<style type=\"text/css\">\n";
  for (std::size_t k = 0; k < order.size(); ++k) {
    sheet += ".s" + std::to_string(k) + "{" + compactStyle(*order[k]) + "}\n";
  }
  sheet += "</style>";
  out.insert(tagEnd + 1, sheet);
  svg = std::move(out);
}

}  // namespace rotviz::render

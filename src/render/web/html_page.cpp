// The HTML page: one file, no network. The page's data (page_data.cpp), the viewer (viewer.js,
// viewer.css), three.js and KaTeX (Debian's libjs-three and libjs-katex, gzip-compressed at build
// time) and the KaTeX fonts the labels use (fonts-katex, as data: URLs), with the libraries'
// licences.
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/base/base64.hpp"
#include "rotviz/base/xml_text.hpp"
#include "rotviz/core/version.hpp"
#include "rotviz/render/web.hpp"
#include "rotviz_render_web_embedded.hpp"
#include "web_page.hpp"

namespace rotviz::render {
namespace {

namespace embedded = rotviz::render::web_embedded;

// The KaTeX fonts a page may carry: its font-family, weight and style as katex.css names them,
// and the TeX that needs it (empty: every page).
struct KatexFont {
  std::string_view family;
  std::string_view weight;
  std::string_view style;
  std::string_view (*bytes)();
  std::vector<std::string_view> neededBy;
};

const std::vector<KatexFont>& katexFonts() {
  static const std::vector<KatexFont> fonts = {
      {"KaTeX_Main", "400", "normal", embedded::mainRegular, {}},
      {"KaTeX_Math", "400", "italic", embedded::mathItalic, {}},
      {"KaTeX_Main", "700", "normal", embedded::mainBold, {"\\mathbf", "\\textbf", "\\boldsymbol"}},
      {"KaTeX_Main", "400", "italic", embedded::mainItalic, {"\\mathit", "\\textit"}},
      {"KaTeX_Math", "700", "italic", embedded::mathBoldItalic, {"\\boldsymbol", "\\bm"}},
      {"KaTeX_Size1",
       "400",
       "normal",
       embedded::size1Regular,
       {"\\sqrt", "\\frac", "\\left", "\\big", "\\hat", "\\widehat", "\\tilde", "\\vec"}},
      {"KaTeX_Size2", "400", "normal", embedded::size2Regular, {"\\sqrt", "\\left", "\\Big"}},
      {"KaTeX_AMS", "400", "normal", embedded::amsRegular, {"\\mathbb", "\\checkmark"}},
  };
  return fonts;
}

// katex.css without its @font-face rules (which name files beside it), then the fonts the
// page's TeX uses as data: URLs.
std::string katexStyle(const std::string& tex) {
  const std::string_view css = embedded::katexCss();
  std::string out;
  std::size_t at = 0;
  while (at < css.size()) {
    const std::size_t face = css.find("@font-face", at);
    if (face == std::string_view::npos) {
      out.append(css.substr(at));
      break;
    }
    out.append(css.substr(at, face - at));
    const std::size_t end = css.find('}', face);
    at = end == std::string_view::npos ? css.size() : end + 1;
  }
  for (const KatexFont& font : katexFonts()) {
    const bool needed =
        font.neededBy.empty() ||
        std::any_of(font.neededBy.begin(), font.neededBy.end(), [&](std::string_view command) {
          return tex.find(command) != std::string::npos;
        });
    if (needed) {
      out += "\n@font-face{font-family:" + std::string(font.family) +
             ";src:url(data:font/woff2;base64," + base64(font.bytes()) +
             ") format('woff2');font-weight:" + std::string(font.weight) +
             ";font-style:" + std::string(font.style) + "}";
    }
  }
  return out;
}

// Text inside a <script> element that is not JavaScript: never `</` (which could end it).
std::string scriptText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += '\\';
    }
  }
  return out;
}

// Every label's TeX and the title's, for choosing the fonts.
std::string allTex(const std::string& data) {
  std::string tex;
  for (std::size_t at = data.find("\"tex\":"); at != std::string::npos;
       at = data.find("\"tex\":", at + 6)) {
    const std::size_t end = data.find("\",", at + 7);
    tex += data.substr(at + 6, end == std::string::npos ? 0 : end - at - 6);
  }
  std::string unescaped;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    if (tex[i] == '\\' && i + 1 < tex.size() && tex[i + 1] == '\\') {
      ++i;
    }
    unescaped += tex[i];
  }
  return unescaped;
}

}  // namespace

std::optional<WebFormat> webFormatOf(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) {
    return std::nullopt;
  }
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "html" || extension == "htm") {
    return WebFormat::Html;
  }
  if (extension == "glb") {
    return WebFormat::Glb;
  }
  return std::nullopt;
}

Result<std::string> writeHtmlPage(const WebPage& page) {
  ROTVIZ_TRY_ASSIGN(std::string data, webPageData(page));
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<meta name=\"generator\" content=\"" +
      std::string(kVersionName) + "\">\n<title>" + xmlText(page.name) + "</title>\n<style>\n" +
      katexStyle(allTex(data)) + "\n" + std::string(embedded::viewerCss()) +
      "\n</style>\n</head>\n<body class=\"rotviz-page\">\n"
      "<div class=\"rotviz\" id=\"rotviz\">\n";
  if (page.title) {
    out += "<div class=\"rotviz-title\"></div>\n";
  }
  out += "<div class=\"rotviz-figure\"";
  out +=
      "><canvas></canvas><div class=\"rotviz-labels\"></div></div>\n"
      "<div class=\"rotviz-controls\"></div>\n</div>\n"
      "<script type=\"application/json\" id=\"rotviz-data\">" +
      data +
      "</script>\n"
      "<script type=\"application/octet-stream\" id=\"rotviz-three\">" +
      base64(embedded::threeGz()) +
      "</script>\n"
      "<script type=\"application/octet-stream\" id=\"rotviz-katex\">" +
      base64(embedded::katexGz()) + "</script>\n<script>\n" + std::string(embedded::viewerJs()) +
      "</script>\n"
      "<script type=\"text/plain\" id=\"rotviz-licences\">\n"
      "three.js r111 (Debian's libjs-three), MIT licence:\n" +
      scriptText(embedded::threeCopyright()) +
      "\nKaTeX 0.16 (Debian's libjs-katex) and its fonts (fonts-katex), MIT licence and SIL OFL "
      "1.1:\n" +
      scriptText(embedded::katexCopyright()) + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace rotviz::render

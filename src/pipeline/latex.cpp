#include "rotviz/pipeline/latex.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "rotviz/core/version.hpp"
#include "rotviz/scene/markup.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  return buffer;
}

// Where a label's TeX goes, in units of the figure's width from its bottom-left corner: the side
// of its box that faces its anchor (l: left-aligned, r: right-aligned, c: centred), at the box's
// middle height.
struct Placement {
  double x = 0;
  double y = 0;
  char align = 'c';
};

Placement placement(const TexLabel& label, int widthPx, int heightPx) {
  const double w = widthPx;
  const double left = label.box[0];
  const double right = label.box[0] + label.box[2];
  const double middle = label.box[1] + label.box[3] / 2.0;
  Placement out{(left + right) / 2.0 / w, (heightPx - middle) / w, 'c'};
  if (left >= label.anchor.x() - 1.0) {
    out = {left / w, out.y, 'l'};
  } else if (right <= label.anchor.x() + 1.0) {
    out = {right / w, out.y, 'r'};
  }
  return out;
}

// What a label's TeX may use beyond LaTeX's kernel (tex_subset.hpp): amsmath's \\text and
// \\boldsymbol, given plain meanings where the document has not loaded amsmath.
constexpr const char* kTexFallbacks =
    "  \\providecommand\\text[1]{\\mbox{#1}}%\n"
    "  \\providecommand\\boldsymbol[1]{\\mathbf{#1}}%\n";

std::string colored(const TexLabel& label) {
  return "\\color[rgb]{" + number(label.color.r) + "," + number(label.color.g) + "," +
         number(label.color.b) + "}" + label.tex;
}

}  // namespace

void addTexLabels(std::vector<TexLabel>& out, const Figure& figure,
                  const std::map<std::string, render::Anchor>& anchors,
                  const Eigen::Vector2d& offset) {
  for (const Label& label : figure.labels) {
    const auto at = anchors.find(label.name);
    if (at == anchors.end() || !at->second.textBox || !label.drawn) {
      continue;
    }
    Eigen::Vector4d box = *at->second.textBox;
    box.head<2>() += offset;
    out.push_back({at->second.tex, at->second.pixel + offset, box, label.color});
  }
}

Result<void> checkTexFileName(const std::string& flag, const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const auto bad = std::find_if(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) == 0 &&
           std::string_view("._-+").find(c) == std::string_view::npos;
  });
  if (bad != name.end()) {
    return withContext(
        flag, Error{excerpt(path) +
                    ": LaTeX reads this file's name, so it must be of letters, digits, '.', '_', "
                    "'-' and '+' only"});
  }
  return {};
}

std::vector<TexLabel> pageTexLabels(const std::vector<render::VectorPanel>& panels,
                                    const std::vector<render::VectorFigure>& figures,
                                    const std::vector<render::VectorTitle>& titles,
                                    const Eigen::Vector2d& shift) {
  std::vector<TexLabel> labels;
  for (std::size_t i = 0; i < panels.size() && i < figures.size(); ++i) {
    addTexLabels(labels, panels[i].figure, figures[i].anchors, panels[i].offset + shift);
  }
  for (const render::VectorTitle& t : titles) {
    const Eigen::Vector4d box(t.box[0] + shift.x(), t.box[1] + shift.y(), t.box[2], t.box[3]);
    labels.push_back({titleTex(t.text), box.head<2>() + 0.5 * box.tail<2>(), box, t.color});
  }
  return labels;
}

std::string pdfTexPicture(const std::string& pdfName, int widthPx, int heightPx, double widthBp,
                          const std::vector<TexLabel>& labels) {
  std::string out;
  out += std::string("%% Created by ") + kVersionName + ": the figure " + pdfName +
         " and its labels as LaTeX.\n";
  out += "%% Use: \\def\\svgwidth{\\columnwidth}\\input{" + pdfName + "_tex} (needs graphicx;\n";
  out += "%% color or xcolor for the labels' colours).\n";
  out += "\\begingroup%\n";
  out += "  \\makeatletter%\n";
  out += "  \\providecommand\\color[2][]{}%\n";
  out += kTexFallbacks;
  out += "  \\ifx\\svgwidth\\undefined%\n";
  out += "    \\setlength{\\unitlength}{" + number(widthBp) + "bp}%\n";
  out += "    \\ifx\\svgscale\\undefined\\relax\\else%\n";
  out += "      \\setlength{\\unitlength}{\\svgscale\\unitlength}%\n";
  out += "    \\fi%\n";
  out += "  \\else%\n";
  out += "    \\setlength{\\unitlength}{\\svgwidth}%\n";
  out += "  \\fi%\n";
  out += "  \\global\\let\\svgwidth\\undefined%\n";
  out += "  \\global\\let\\svgscale\\undefined%\n";
  out += "  \\makeatother%\n";
  out += "  \\begin{picture}(1," + number(static_cast<double>(heightPx) / widthPx) + ")%\n";
  out += "    \\put(0,0){\\includegraphics[width=\\unitlength]{" + pdfName + "}}%\n";
  for (const TexLabel& label : labels) {
    const Placement at = placement(label, widthPx, heightPx);
    out += "    \\put(" + number(at.x) + "," + number(at.y) + "){" + "\\makebox(0,0)" +
           (at.align == 'c' ? std::string() : std::string("[") + at.align + "]") + "{" +
           colored(label) + "}}%\n";
  }
  out += "  \\end{picture}%\n";
  out += "\\endgroup%\n";
  return out;
}

std::string tikzPicture(const std::string& imageName, const std::string& tikzName, int widthPx,
                        int heightPx, double widthBp, const std::vector<TexLabel>& labels) {
  std::string out;
  out += std::string("%% Created by ") + kVersionName + ": the image " + imageName +
         " and its labels as TikZ.\n";
  out += "%% Use: \\def\\svgwidth{\\columnwidth}\\input{" + tikzName + "} (needs tikz; without\n";
  out += "%% \\svgwidth the image's own width, " + number(widthBp) + "bp).\n";
  out += "\\begingroup%\n";
  out += "  \\ifx\\svgwidth\\undefined\\def\\svgwidth{" + number(widthBp) + "bp}\\fi%\n";
  out += kTexFallbacks;
  out += "  \\begin{tikzpicture}[x=\\svgwidth,y=\\svgwidth,inner sep=0pt,outer sep=0pt]%\n";
  out += "    \\path[use as bounding box] (0,0) rectangle (1," +
         number(static_cast<double>(heightPx) / widthPx) + ");%\n";
  out += "    \\node[anchor=south west] at (0,0) {\\includegraphics[width=\\svgwidth]{" +
         imageName + "}};%\n";
  for (const TexLabel& label : labels) {
    const Placement at = placement(label, widthPx, heightPx);
    const char* anchor = at.align == 'l' ? "west" : at.align == 'r' ? "east" : "center";
    out += "    \\node[anchor=" + std::string(anchor) + "] at (" + number(at.x) + "," +
           number(at.y) + ") {" + colored(label) + "};%\n";
  }
  out += "  \\end{tikzpicture}%\n";
  out += "  \\global\\let\\svgwidth\\undefined%\n";
  out += "\\endgroup%\n";
  return out;
}

}  // namespace rotviz

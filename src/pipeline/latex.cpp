#include "rotviz/pipeline/latex.hpp"

#include <cstdio>

namespace rotviz {
namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  return buffer;
}

}  // namespace

std::string pdfTexPicture(const std::string& pdfName, int widthPx, int heightPx, double widthBp,
                          const std::vector<TexLabel>& labels) {
  const double w = widthPx;
  std::string out;
  out += "%% Created by rotviz 0.1.0: the figure " + pdfName + " and its labels as LaTeX.\n";
  out += "%% Use: \\def\\svgwidth{\\columnwidth}\\input{" + pdfName + "_tex} (needs graphicx;\n";
  out += "%% color or xcolor for the labels' colours).\n";
  out += "\\begingroup%\n";
  out += "  \\makeatletter%\n";
  out += "  \\providecommand\\color[2][]{}%\n";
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
  out += "  \\begin{picture}(1," + number(heightPx / w) + ")%\n";
  out += "    \\put(0,0){\\includegraphics[width=\\unitlength]{" + pdfName + "}}%\n";
  for (const TexLabel& label : labels) {
    const double left = label.box[0];
    const double right = label.box[0] + label.box[2];
    const double middle = label.box[1] + label.box[3] / 2.0;
    char align = 'c';
    double x = (left + right) / 2.0;
    if (left >= label.anchor.x() - 1.0) {
      align = 'l';
      x = left;
    } else if (right <= label.anchor.x() + 1.0) {
      align = 'r';
      x = right;
    }
    out += "    \\put(" + number(x / w) + "," + number((heightPx - middle) / w) +
           "){\\color[rgb]{" + number(label.color.r) + "," + number(label.color.g) + "," +
           number(label.color.b) + "}\\makebox(0,0)" +
           (align == 'c' ? std::string() : std::string("[") + align + "]") + "{" + label.tex +
           "}}%\n";
  }
  out += "  \\end{picture}%\n";
  out += "\\endgroup%\n";
  return out;
}

}  // namespace rotviz

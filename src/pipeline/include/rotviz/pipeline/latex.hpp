// A figure's labels typeset by the document: the PDF+LaTeX convention of Inkscape's export, and
// a TikZ overlay for a PNG. The PDF (or PNG) holds the figure without its labels; `fig.pdf_tex`
// (`fig.tikz`) includes it and puts each label, as TeX, where rotviz placed it, so that
// `\def\svgwidth{\columnwidth}\input{fig.pdf_tex}` sets the labels in the document's own font
// and size.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "rotviz/render/layout.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz {

struct TexLabel {
  std::string tex;         // TeX math (labelTex of the label's markup, or the label's own tex)
  Eigen::Vector2d anchor;  // pixels (x right, y down) of the whole figure
  Eigen::Vector4d box;     // the box rotviz placed the label in: x, y, w, h in pixels
  Color color;
};

// Appends the labels of `figure`, drawn with `anchors`, as TeX for --latex or --overlay, in the
// pixels of the whole image (the figure's box at `offset`). Labels --no-labels keeps undrawn stay
// out.
void addTexLabels(std::vector<TexLabel>& out, const Figure& figure,
                  const std::map<std::string, render::Anchor>& anchors,
                  const Eigen::Vector2d& offset);

// The labels of a vector page's panels (drawn as `figures` say) and its titles, each title
// centred in its band, in the page's pixels: the figure's moved by `shift` (a crop's).
std::vector<TexLabel> pageTexLabels(const std::vector<render::VectorPanel>& panels,
                                    const std::vector<render::VectorFigure>& figures,
                                    const std::vector<render::VectorTitle>& titles,
                                    const Eigen::Vector2d& shift);

// The name of a file that a .pdf_tex or a TikZ picture names (\includegraphics{NAME}, and the
// comment that says how to \input it) must be one TeX reads as a name and nothing more: letters,
// digits, '.', '_', '-' and '+'. `flag` names the output in the message.
Result<void> checkTexFileName(const std::string& flag, const std::string& path);

// The picture for a figure of widthPx × heightPx pixels whose PDF is `pdfName` (as the
// document finds it: the file's name, beside the .pdf_tex) and is `widthBp` big points wide
// (its natural width, when \svgwidth is not defined). Each label goes at the side of its box
// that faces its anchor (left-aligned when the box is to the right of the anchor, right-aligned
// when to its left, centred otherwise), vertically centred in the box.
std::string pdfTexPicture(const std::string& pdfName, int widthPx, int heightPx, double widthBp,
                          const std::vector<TexLabel>& labels);

// The same for a PNG (--overlay): a TikZ picture, `\def\svgwidth{\columnwidth}\input{fig.tikz}`,
// that includes the image `imageName` and puts each label on it as a node, anchored as above.
// `tikzName` is the picture's own file name, for its usage line; without \svgwidth the picture
// is `widthBp` wide (the image's pixels at its dpi).
std::string tikzPicture(const std::string& imageName, const std::string& tikzName, int widthPx,
                        int heightPx, double widthBp, const std::vector<TexLabel>& labels);

}  // namespace rotviz

// --latex: a PDF figure without its labels, and a .pdf_tex picture that puts them
// back as LaTeX at the places rotviz chose, so that the document typesets them in its own font;
// for a still (render) and for each page of an animation's PDF frames (animate). Each is built
// by pdflatex as a document would use it, and pdftotext finds the labels in what TeX typeset.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../render/gl_environment.hpp"
#include "../support/process.hpp"
#include "../support/scenes.hpp"
#include "../support/tools.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/animate.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/sequence.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using test::meshStore;
using test::resolved;
using test::sceneOf;

fs::path workFolder() {
  static const fs::path folder = test::testFolder("rotviz-latex-test");
  return folder;
}

std::string run(const std::string& command) {
  return test::toolOutput(command);
}

void writeFile(const fs::path& path, const std::string& bytes) {
  test::writeBytes(path, bytes);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

// With --latex a title is the document's to typeset too: left out of the PDF, its place kept,
// and put in the .pdf_tex centred in its band, its words in \text with their spaces and its
// colon punctuation.
TEST(VectorLatex, TitlesAreTypesetByLatexToo) {
  const ResolvedScene scene = resolved(sceneOf(R"({"title": "Dubeau 6.1.4: T_1 then T_2"})"));
  Result<RenderedVector> pdf =
      renderSceneVector(scene, "titled.pdf", render::VectorFormat::Pdf, true);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  EXPECT_NE(pdf->tex.find("$\\text{Dubeau}\\ 6.1.4\\mathpunct{:}T_{1}\\ \\text{then}\\ T_{2}$"),
            std::string::npos)
      << pdf->tex;
  const fs::path file = workFolder() / "titled.pdf";
  writeFile(file, pdf->bytes);
  EXPECT_EQ(run("pdftotext '" + file.string() + "' -").find("Dubeau"), std::string::npos);
  // Without --latex the title is the PDF's own text.
  Result<RenderedVector> plain = renderSceneVector(scene, "titled.pdf", render::VectorFormat::Pdf);
  ASSERT_TRUE(plain.ok());
  writeFile(file, plain->bytes);
  EXPECT_NE(run("pdftotext '" + file.string() + "' -").find("Dubeau"), std::string::npos);
  // The title's place is kept (its line's box, a little taller than its glyphs' ink).
  EXPECT_GE(pdf->crop[3], plain->crop[3] - 2);
  EXPECT_LE(pdf->crop[3], plain->crop[3] + 24);
}

// --latex: the PDF without its labels and a .pdf_tex picture that puts them back as
// TeX; a two-column paper that inputs it at \columnwidth builds with pdflatex, and its text has
// the labels, typeset by TeX, while the figure's own PDF has none.
TEST(VectorLatex, APaperTypesetsTheLabels) {
  Overrides column;
  column.image.widthInches = 3.3;
  Result<ResolvedScene> scene = resolveScene(nullptr, column, meshStore());
  ASSERT_TRUE(scene.ok());
  Result<RenderedVector> pdf =
      renderSceneVector(*scene, "fig.pdf", render::VectorFormat::Pdf, true);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  const fs::path folder = workFolder() / "latex";
  fs::create_directories(folder);
  writeFile(folder / "fig.pdf", pdf->bytes);
  writeFile(folder / "fig.pdf_tex", pdf->tex);
  EXPECT_EQ(run("pdftotext '" + (folder / "fig.pdf").string() + "' -").find("125.26"),
            std::string::npos)
      << "the labels are left out of the PDF";
  // One label a \put, beside the picture's \includegraphics of the PDF.
  EXPECT_EQ(count(pdf->tex, "\\put("), 1u + 7u)
      << pdf->tex;  // the picture, x, y, z, v_i, v_f, p, θ
  EXPECT_NE(pdf->tex.find("\\includegraphics[width=\\unitlength]{fig.pdf}"), std::string::npos);
  EXPECT_NE(pdf->tex.find("$\\theta=125.26^{\\circ}$"), std::string::npos);
  writeFile(folder / "paper.tex", R"(\documentclass[twocolumn]{article}
\usepackage{graphicx}
\usepackage{color}
\begin{document}
\begin{figure}
  \centering
  \def\svgwidth{\columnwidth}\input{fig.pdf_tex}
  \caption{The rotation taking $v_i$ to $v_f$.}
\end{figure}
Body text.
\end{document}
)");
  run("cd '" + folder.string() +
      "' && pdflatex -interaction=nonstopmode -halt-on-error paper.tex > /dev/null");
  const std::string text = run("pdftotext '" + (folder / "paper.pdf").string() + "' -");
  EXPECT_NE(text.find("125.26"), std::string::npos) << text;
  EXPECT_NE(text.find("Figure 1"), std::string::npos) << text;
  // The page rasterises, with the figure's ink on it.
  run("pdftocairo -png -r 50 -singlefile '" + (folder / "paper.pdf").string() + "' '" +
      (folder / "paper").string() + "'");
  image::Image page;
  auto read117 = image::readPng((folder / "paper.png").string());
  ASSERT_TRUE(read117.ok());
  page = std::move(read117).value();
  long long ink = 0;
  for (std::size_t k = 0; k < page.rgba.size(); k += 4) {
    ink += page.rgba[k] < 200 ? 1 : 0;
  }
  EXPECT_GT(ink, 1000);
}

// Two rotviz figures side by side on one LaTeX page: pdfTeX keeps one included PDF's page
// group and warned for the other ("multiple pdfs with page group included in a single page");
// the pages carry none now, and both figures show on the page.
TEST(VectorLatex, TwoFiguresOnOnePageMakeNoPageGroupWarning) {
  const fs::path folder = workFolder() / "two-figures";
  fs::create_directories(folder);
  for (const char* name : {"a", "b"}) {
    Overrides overrides;
    overrides.image.widthInches = 2.0;
    Result<ResolvedScene> scene = resolveScene(nullptr, overrides, meshStore());
    ASSERT_TRUE(scene.ok());
    Result<RenderedVector> pdf =
        renderSceneVector(*scene, std::string(name) + ".pdf", render::VectorFormat::Pdf);
    ASSERT_TRUE(pdf.ok()) << pdf.error().message();
    writeFile(folder / (std::string(name) + ".pdf"), pdf->bytes);
  }
  writeFile(folder / "two.tex", R"(\documentclass{article}
\usepackage{graphicx}
\begin{document}
\includegraphics{a.pdf}\hfill\includegraphics{b.pdf}
\end{document}
)");
  run("cd '" + folder.string() +
      "' && pdflatex -interaction=nonstopmode -halt-on-error two.tex > /dev/null");
  // TeX breaks its log's lines at 79 characters, within words too: joined again.
  std::string log = test::readFile((folder / "two.log").string());
  std::erase(log, '\n');
  ASSERT_NE(log.find("Output written on two.pdf"), std::string::npos) << log;
  EXPECT_EQ(log.find("page group"), std::string::npos) << log;
  // Both figures are on the page, and it rasterises.
  EXPECT_NE(log.find("<a.pdf"), std::string::npos) << log;
  EXPECT_NE(log.find("<b.pdf"), std::string::npos) << log;
  run("pdftocairo -png -r 30 -singlefile '" + (folder / "two.pdf").string() + "' '" +
      (folder / "two").string() + "'");
  image::Image page;
  auto read160 = image::readPng((folder / "two.png").string());
  ASSERT_TRUE(read160.ok());
  page = std::move(read160).value();
}

// animate --latex: each PDF page leaves its labels and title out, and its NAME_tex puts them
// back; the last frame's angle label is the rotation's whole angle, and a document that inputs
// the first and last frames builds and has their labels in its text.
TEST(VectorLatex, EachAnimationPageHasItsPdfTex) {
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  ASSERT_NE(gl.renderer, nullptr);
  const ResolvedScene scene = resolved(sceneOf(R"({"title": "A turn"})"));
  AnimationOverrides five;
  five.frames = 5;
  Result<AnimationValues> values = resolveAnimation(SceneFile::Animation{}, five);
  ASSERT_TRUE(values.ok());
  Result<FrameLayout> laid = frameLayout(scene, *gl.renderer);
  ASSERT_TRUE(laid.ok()) << laid.error().message();
  FrameLayout layout = std::move(laid).value();
  ASSERT_TRUE(planParts(layout, scene, *values, *gl.renderer, {0, 4}).ok());
  const fs::path folder = workFolder() / "frames";
  fs::create_directories(folder);
  Result<FramePattern> pattern = FramePattern::parse((folder / "f_%d.pdf").string(), 5);
  ASSERT_TRUE(pattern.ok());
  const DrawnFrames pages = drawVectorFrames(FrameRun{layout, scene, *values, {0, 4}, *pattern},
                                             render::VectorFormat::Pdf, nullptr, true);
  ASSERT_TRUE(pages.outcome.ok()) << pages.outcome.error().message();
  EXPECT_EQ(pages.written, 2);
  for (const int k : {0, 4}) {
    SCOPED_TRACE(k);
    const std::string page = pattern->name(k);
    const std::string tex = test::readFile(page + "_tex");
    EXPECT_NE(tex.find("\\includegraphics[width=\\unitlength]{f_" + std::to_string(k) + ".pdf}"),
              std::string::npos)
        << tex;
    EXPECT_NE(tex.find("$\\text{A turn}$"), std::string::npos) << tex;
    const std::string text = run("pdftotext '" + page + "' -");
    EXPECT_EQ(text.find("turn"), std::string::npos) << text;
    EXPECT_EQ(text.find("x"), std::string::npos) << text;
  }
  const std::string last = test::readFile(pattern->name(4) + "_tex");
  EXPECT_NE(last.find("$\\theta=125.26^{\\circ}$"), std::string::npos) << last;
  // One \put for the page, one for each label: the axes' x, y, z, v_i, v_f, p, θ and the title.
  EXPECT_EQ(count(last, "\\put("), 1u + 8u) << last;
  writeFile(folder / "slides.tex", R"(\documentclass{article}
\usepackage{graphicx}
\usepackage{color}
\begin{document}
\def\svgwidth{4in}\input{f_0.pdf_tex}

\def\svgwidth{4in}\input{f_4.pdf_tex}
\end{document}
)");
  run("cd '" + folder.string() +
      "' && pdflatex -interaction=nonstopmode -halt-on-error slides.tex > /dev/null");
  const std::string text = run("pdftotext '" + (folder / "slides.pdf").string() + "' -");
  EXPECT_NE(text.find("125.26"), std::string::npos) << text;
  EXPECT_EQ(count(text, "A turn"), 2u) << text;
}

// animate's --latex is for PDF frames, and the manifest is not one of the frames' .pdf_tex
// files; both are refused before anything is drawn.
TEST(VectorLatex, AnimateRefusesWhatItCannotWrite) {
  const ResolvedScene scene = resolved(sceneOf("{}"));
  Result<AnimationValues> values = resolveAnimation(SceneFile::Animation{}, {});
  ASSERT_TRUE(values.ok());
  const fs::path folder = workFolder() / "refused";
  fs::create_directories(folder);
  AnimationFiles files;
  files.latex = true;
  for (const char* pattern : {"f_%d.png", "f_%d.svg"}) {
    files.output = (folder / pattern).string();
    Result<AnimationReport> report = writeAnimation(scene, *values, files);
    ASSERT_FALSE(report.ok());
    EXPECT_EQ(report.error().message().rfind("--latex: ", 0), 0u) << report.error().message();
  }
  files.output = (folder / "f_%d.pdf").string();
  ResolvedScene withManifest = scene;
  withManifest.manifest = (folder / "f_3.pdf_tex").string();
  Result<AnimationReport> report = writeAnimation(withManifest, *values, files);
  ASSERT_FALSE(report.ok());
  EXPECT_NE(report.error().message().find("--manifest: "), std::string::npos);
  EXPECT_NE(report.error().message().find("LaTeX labels of frame 3"), std::string::npos)
      << report.error().message();
  EXPECT_TRUE(fs::is_empty(folder));
}

}  // namespace
}  // namespace rotviz

// A still written to its files: the figure (a PNG, or a PDF or SVG drawn as vectors) and beside
// it what was asked for (the manifest, a PNG's TikZ overlay, a PDF's .pdf_tex), all or none.
// The checks made before anything is drawn, and the drawing and writing, for `rotviz render`,
// batch and any program that links rotviz::pipeline.
#pragma once

#include <cstddef>
#include <string>

#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"

namespace rotviz {

// What a still writes besides the manifest (ResolvedScene::manifest, when not empty).
struct StillFiles {
  std::string output;   // the figure: .png, .pdf or .svg
  std::string overlay;  // with a PNG: FILE.tikz, its labels as TeX over the image (else empty)
  bool latex = false;   // with a PDF: its labels as LaTeX, in OUTPUT_tex
};

// The checks made before drawing, each error naming the flag of what is wrong (-o, --latex,
// --overlay, --manifest, --scene, --mesh): the figure's name and folder, --latex with a PDF,
// --overlay a .tikz beside a PNG, and no output over an input or another output.
Result<void> checkStillFiles(const ResolvedScene& in, const StillFiles& files);

// A PDF written without --latex beside the OUTPUT_tex of an earlier --latex run: LaTeX would
// set that picture's labels over the PDF's own. The warning's text, else empty (the file is the
// user's to remove or remake; nothing is deleted).
std::string staleTexWarning(const StillFiles& files);

struct WrittenStill {
  std::size_t bytes = 0;     // the figure's file
  std::size_t polygons = 0;  // a PDF or SVG: its polygons and strokes
  int samples = 1;           // a PNG: samples per pixel as drawn
  int width = 0;             // a PNG: its pixels as written (after a crop to its figure)
  int height = 0;
};
// Draws the still and writes its files atomically, all or none. A PNG is drawn on `gl`, which
// must then have a context; a PDF or SVG draws a detailed body's raster layer on it when it has
// one (else on a context of its own). With `namesFlags` an error starts with the flag of the file
// that could not be written ("-o: ", "--manifest: ", "--overlay: "), else with the file.
Result<WrittenStill> writeStill(const ResolvedScene& in, const StillFiles& files, GlStack* gl,
                                bool namesFlags = true);

}  // namespace rotviz

// `rotviz render`: draws one figure of a rotation into a PNG (and, on request, a manifest).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "figure_flags.hpp"

namespace rotviz::cli {

std::function<int()> addRenderCommand(CLI::App& app);

// The still of a resolved scene (its panels, if it has them) with its PNG fingerprint, and the
// manifest's JSON naming `file`. Used by render and batch.
struct RenderedScene {
  image::Image image;
  std::string manifest;
  int samples = 1;  // samples per pixel as drawn (the fewest of the panels)
};

// A warning when fewer samples per pixel were drawn than asked (the context's MSAA and the
// pixel limit on supersampling cap them); empty when as asked.
std::string samplesWarning(int asked, int drawn, int width, int height);
Result<RenderedScene> renderScene(const FigureFlags::Resolved& in, render::Renderer& renderer,
                                  const render::GlContext& context, const std::string& file);

// The height of a title band over a figure or panel `cellHeight` pixels tall: a tenth of it,
// at least 12 pixels. The title's text is 0.6 of the band.
int titleBandHeight(int cellHeight);

}  // namespace rotviz::cli

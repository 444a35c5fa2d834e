// Planning a sequence (private to rotviz::render): the framing of every frame and one glyph
// atlas, from the figures alone and the limits of the context. GL-free.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/render/layout.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

// What planning needs to know of the context.
struct ContextLimits {
  int maxImageSize = 0;  // per side
  int maxSamples = 1;    // MSAA
  std::string backend;   // for messages
};

// Renderer::plan without a context: see there.
Result<SequencePlan> planSequence(const ContextLimits& context, int frameCount,
                                  const std::function<Figure(int)>& figureAt,
                                  const std::function<Camera(int)>& cameraAt,
                                  const RenderOptions& options, std::vector<int> drawn);

}  // namespace rotviz::render

#include "rotviz/scene/options.hpp"

#include <cmath>
#include <cstdio>

#include "rotviz/scene/animation.hpp"

namespace rotviz {

static_assert(option::kFrames.high == kMaxFrames && option::kHoldStart.high == kMaxFrames &&
              option::kHoldEnd.high == kMaxFrames);
static_assert(option::kFrames.fallback == Timeline{}.motionFrames &&
              option::kHoldStart.fallback == Timeline{}.holdStart &&
              option::kHoldEnd.fallback == Timeline{}.holdEnd);

const std::vector<NumericOption>& numericOptions() {
  static const std::vector<NumericOption> all = {
      option::kSamples, option::kMargin,  option::kFov,     option::kLineWidth, option::kFontScale,
      option::kDpi,     option::kColumns, option::kSpacing, option::kFrames,    option::kHoldStart,
      option::kHoldEnd, option::kFps,     option::kOrbit};
  return all;
}

Result<double> checkRange(const NumericOption& option, double value) {
  const bool whole = !option.integer || std::floor(value) == value;
  if (std::isfinite(value) && whole && value >= option.low && value <= option.high) {
    return value;
  }
  char text[96];
  std::snprintf(text, sizeof text, "must be %sbetween %g and %g, got %g",
                option.integer ? "a whole number " : "", option.low, option.high, value);
  return Error{text};
}

std::string flagHelp(const NumericOption& option) {
  char text[64];
  std::snprintf(text, sizeof text, " (default %g, %g..%g)", option.fallback, option.low,
                option.high);
  return std::string(option.help) + text;
}

}  // namespace rotviz

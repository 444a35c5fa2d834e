// The numeric options of a figure, each defined once: its key in a scene file, its flag, and
// its range. The scene reader and the flags check values against it (one message for both), and
// a test holds schemas/scene.schema.json to it, so the three cannot drift apart.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rotviz/core/result.hpp"

namespace rotviz {

struct NumericOption {
  std::string_view key;   // in a scene file: "image.samples"
  std::string_view flag;  // on the command line: "--samples" (empty: none)
  double low;             // the range, both ends included
  double high;
  bool integer;
};

namespace option {
inline constexpr NumericOption kSamples{"image.samples", "--samples", 1, 64, true};
inline constexpr NumericOption kMargin{"camera.margin", "", 0.0, 0.45, false};
inline constexpr NumericOption kFov{"camera.fov", "", 5.0, 120.0, false};
inline constexpr NumericOption kLineWidth{"style.line_width", "", 0.1, 10.0, false};
inline constexpr NumericOption kFontScale{"style.font_scale", "--font-scale", 0.05, 10.0, false};
inline constexpr NumericOption kColumns{"layout.columns", "", 1, 64, true};
inline constexpr NumericOption kSpacing{"layout.spacing", "", 0.0, 1000.0, false};
inline constexpr NumericOption kFrames{"animation.frames", "--frames", 1, 100000, true};
inline constexpr NumericOption kHoldStart{"animation.hold_start", "--hold-start", 0, 100000, true};
inline constexpr NumericOption kHoldEnd{"animation.hold_end", "--hold-end", 0, 100000, true};
// ffmpeg's time base fails below a thousandth of a frame per second.
inline constexpr NumericOption kFps{"animation.fps", "--fps", 0.001, 1000.0, false};
inline constexpr NumericOption kOrbit{"animation.orbit", "--orbit", -36000.0, 36000.0, false};
}  // namespace option

// Every option above, for the schema's test and the docs.
const std::vector<NumericOption>& numericOptions();

// "must be between LOW and HIGH, got VALUE" (numbers as %g) when `value` is outside the range
// (or not finite, or not whole for an integer option); without the flag's or key's name, which
// the caller puts first.
Result<double> checkRange(const NumericOption& option, double value);

}  // namespace rotviz

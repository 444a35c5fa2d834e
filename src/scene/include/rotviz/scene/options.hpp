// The numeric options of a figure, each defined once: its key in a scene file, its flag, its
// range, its default and the flag's help. The scene reader and the flags check values against
// it (one message for both), resolving takes its defaults, the flags' help is made from it, and
// tests hold schemas/scene.schema.json and docs/scene-format.md to it, so none can drift apart.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz {

struct NumericOption {
  std::string_view key;   // in a scene file: "image.samples"
  std::string_view flag;  // on the command line: "--samples" (empty: none)
  double low;             // the range, both ends included
  double high;
  bool integer;
  double fallback;        // the default, when neither a flag nor the scene gives one (NaN: none)
  std::string_view help;  // the flag's help, without the default and the range
};

namespace option {
inline constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
inline constexpr NumericOption kSamples{
    "image.samples",
    "--samples",
    1,
    64,
    true,
    4,
    "anti-aliasing samples per pixel (4: 4x MSAA; more supersamples: 16 is smooth, and 64 "
    "costs about 5 times 16's time for no visible change)"};
inline constexpr NumericOption kDpi{
    "image.dpi",
    "--dpi",
    10,
    9600,
    false,
    300,
    "pixels per inch: the PNG's pHYs and the PDF's page size; the pixel size with --width"};
inline constexpr NumericOption kMargin{"camera.margin", "", 0.0, 0.45, false, 0.05, ""};
inline constexpr NumericOption kFov{"camera.fov", "", 5.0, 120.0, false, 28.0, ""};
inline constexpr NumericOption kLineWidth{"style.line_width", "", 0.1, 10.0, false, 1.0, ""};
inline constexpr NumericOption kFontScale{
    "style.font_scale", "--font-scale", 0.05, 10.0, false, 1.0, "label size factor"};
inline constexpr NumericOption kMeshScale{
    "mesh.scale",
    "--mesh-scale",
    1e-6,
    1e6,
    false,
    1.0,
    "with --mesh-fit none: a factor on the mesh file's coordinates"};
inline constexpr NumericOption kColumns{"layout.columns", "", 1, 64, true, kNone, ""};  // all
inline constexpr NumericOption kSpacing{"layout.spacing", "", 0.0, 1000.0, false, 16.0, ""};
inline constexpr NumericOption kFrames{"animation.frames",    "--frames", 1, 100000, true, 60,
                                       "frames of the motion"};
inline constexpr NumericOption kHoldStart{"animation.hold_start",
                                          "--hold-start",
                                          0,
                                          100000,
                                          true,
                                          0,
                                          "extra frames of the identity pose first"};
inline constexpr NumericOption kHoldEnd{
    "animation.hold_end", "--hold-end", 0, 100000, true, 0, "extra frames of the final pose last"};
// ffmpeg's time base fails below a thousandth of a frame per second.
inline constexpr NumericOption kFps{"animation.fps",
                                    "--fps",
                                    0.001,
                                    1000.0,
                                    false,
                                    30.0,
                                    "frames per second, for the manifest and --video"};
inline constexpr NumericOption kOrbit{"animation.orbit",
                                      "--orbit",
                                      -36000.0,
                                      36000.0,
                                      false,
                                      0.0,
                                      "the camera turns by DEG over the sequence"};
}  // namespace option

namespace option {
// Lengths (image.width, image.height, style.font_size; --width, --height, --font-size): a
// number and its unit, in (inch), cm, mm, pt (TeX's, 1/72.27 in) or bp (PostScript's, 1/72 in).
inline constexpr double kMaxLengthInches = 200.0;
inline constexpr double kMinFontSizePt = 1.0;
inline constexpr double kMaxFontSizePt = 500.0;
inline constexpr double kTexPointsPerInch = 72.27;
// The labels' size when a physical width is given and no font size.
inline constexpr double kDocumentFontSizePt = 9.0;
// The margin round a cropped page (image.margin, --margin), in big points (1/72 in).
inline constexpr double kCropMarginBp = 4.0;
inline constexpr double kMaxCropMarginBp = 720.0;
}  // namespace option

// Every option above, for the schema's test and the docs.
const std::vector<NumericOption>& numericOptions();

// "must be between LOW and HIGH, got VALUE" (numbers as %g) when `value` is outside the range
// (or not finite, or not whole for an integer option); without the flag's or key's name, which
// the caller puts first.
Result<double> checkRange(const NumericOption& option, double value);

// The flag's help: "HELP (default D, LOW..HIGH)".
std::string flagHelp(const NumericOption& option);

}  // namespace rotviz

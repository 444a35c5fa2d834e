// Image comparisons as `rotviz diff` reports them: two PNG files (or two folders, file by file
// by relative path) compared within a tolerance, each pair's report with the rotviz
// fingerprints of both files (so that a changed scene can be told from a changed Mesa), as one
// summary line or as JSON.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/scene/json_writer.hpp"

namespace rotviz {

// At most N differing pixels and/or at most the ratio; with neither given, none at all.
struct Tolerance {
  std::optional<long long> maxDiffPixels;
  std::optional<double> maxDiffRatio;
};
bool withinTolerance(const image::DiffReport& report, const Tolerance& tolerance);

// A comparison's settings as a caller gives them (diff's flags, the Python module's keyword
// arguments), before they are checked.
struct DiffSettings {
  double threshold = 0.1;
  std::optional<long long> maxDiffPixels;
  std::optional<double> maxDiffRatio;
  bool includeAntialiased = false;
  bool ssim = false;
  bool diffMask = false;
  std::string blend = "checkerboard";  // or "white"
  std::vector<std::string> ignore;     // regions, each "X,Y,W,H" in pixels
};
// The options and tolerance the settings give; an error's `key` names the setting that is wrong
// (threshold, max_diff_pixels, max_diff_ratio, blend, ignore) and its message does not: the
// caller says it as its own input is named ("--max-diff-ratio: …").
struct CheckedDiffSettings {
  image::DiffOptions options;
  Tolerance tolerance;
};
Result<CheckedDiffSettings> checkDiffSettings(const DiffSettings& settings);

// rotviz's fingerprint in a PNG's text chunks (none for other PNGs).
struct PngFingerprint {
  std::string software;
  std::string stack;
  std::string inputs;
};
std::optional<PngFingerprint> fingerprintOf(const image::Image& image);

// One pair compared (the images themselves are not kept; the diff image is written, not kept).
struct Comparison {
  image::DiffReport report;
  bool equal = false;
  int widthA = 0;
  int heightA = 0;
  int widthB = 0;
  int heightB = 0;
  std::optional<PngFingerprint> fingerprintA;
  std::optional<PngFingerprint> fingerprintB;
};

// Compares two images (their fingerprints read from their text chunks); the diff image is kept
// in the report when options.makeDiffImage. A mask (options.mask, named `maskName` in messages)
// must have the images' size.
Result<Comparison> compareImagePair(const image::Image& a, const image::Image& b,
                                    const image::DiffOptions& options, const Tolerance& tolerance,
                                    const std::string& maskName);

// Reads and compares two PNGs; writes the diff image to `diffOut` unless it is empty. A mask
// (options.mask, named `maskName` in messages) must have the images' size.
Result<Comparison> compareFiles(const std::string& pathA, const std::string& pathB,
                                const image::DiffOptions& options, const Tolerance& tolerance,
                                const std::string& maskName, const std::string& diffOut);

// The PNGs under `root` by relative path. Symbolic links into the folder are followed, links out
// of it are not (a folder from elsewhere must not compare /etc's files); a subfolder that cannot
// be read is an error naming it.
Result<std::set<std::string>> pngsUnder(const std::string& root);

// Two folders, file by file: the pairs (by relative path), what is missing from `b` and what is
// only in it. With `diffOut` (a folder outside both, made when missing) each pair's diff image
// goes under its relative path, as NAME.diff.png.
struct FolderComparison {
  std::vector<std::pair<std::string, Comparison>> files;
  std::vector<std::string> missing;
  std::vector<std::string> extra;
  bool equal = false;
};
Result<FolderComparison> compareFolders(const std::string& a, const std::string& b,
                                        const image::DiffOptions& options,
                                        const Tolerance& tolerance, const std::string& maskName,
                                        const std::string& diffOut);

// The report's keys (equal, sizes, diff_pixels … fingerprints) into the object being written.
void writeComparisonJson(JsonWriter& json, const Comparison& comparison);
// "equal: N differing pixels (…) at threshold T, …", and when they differ and both carry a
// fingerprint, whether the inputs or the stack changed. Text from the files made terminalSafe.
std::string comparisonSummary(const Comparison& comparison, double threshold);

// What `rotviz diff` prints, each line ending in a newline: for two files, one JSON object
// (writeComparisonJson's keys) or the summary line; for two folders, one JSON object of "files"
// (each with its "path"), "missing", "extra" and "equal", or a line per file, per file missing
// from `b` and per file only in it, then "equal" or "different".
std::string comparisonReport(const Comparison& comparison, double threshold, bool json);
std::string folderReport(const FolderComparison& folders, const std::string& b, double threshold,
                         bool json);

}  // namespace rotviz

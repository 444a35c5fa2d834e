#include "diff_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "figure_flags.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/comparison.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::cli {
namespace {

namespace fs = std::filesystem;

struct DiffFlags {
  std::string a;
  std::string b;
  double threshold = 0.1;
  long long maxDiffPixels = 0;
  double maxDiffRatio = 0.0;
  bool includeAa = false;
  std::string diffOut;
  bool json = false;
  std::string mask;
  std::vector<std::string> ignore;
  bool ssim = false;
  std::string blend = "checkerboard";
  bool diffMask = false;
  CLI::Option* maxPixelsOption = nullptr;
  CLI::Option* maxRatioOption = nullptr;
};

int runDiff(const DiffFlags& flags) {
  DiffSettings settings;
  settings.threshold = flags.threshold;
  if (flags.maxPixelsOption->count() > 0) {
    settings.maxDiffPixels = flags.maxDiffPixels;
  }
  if (flags.maxRatioOption->count() > 0) {
    settings.maxDiffRatio = flags.maxDiffRatio;
  }
  settings.includeAntialiased = flags.includeAa;
  settings.ssim = flags.ssim;
  settings.diffMask = flags.diffMask;
  settings.blend = flags.blend;
  settings.ignore = flags.ignore;
  Result<CheckedDiffSettings> checked = checkDiffSettings(settings);
  if (!checked) {
    // The setting is named as its flag ("max_diff_pixels": --max-diff-pixels).
    Error error = checked.error();
    std::string flag = "--" + error.key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    error.key.clear();
    return fail(withContext(flag, error));
  }
  auto [options, tolerance] = std::move(checked).value();
  image::Image mask;
  if (!flags.mask.empty()) {
    Result<image::Image> read = image::readPng(flags.mask);
    if (!read) {
      return fail(withContext("--mask", read.error()));
    }
    mask = std::move(read).value();
    options.mask = &mask;
  }

  std::error_code error;
  const bool folderA = fs::is_directory(flags.a, error);
  const bool folderB = fs::is_directory(flags.b, error);
  if (folderA != folderB) {
    return fail(std::string(folderA ? flags.a : flags.b) +
                " is a folder and the other is not: compare two files or two folders");
  }
  if (!folderA) {
    if (!flags.diffOut.empty()) {
      if (const Result<void> name = image::checkImageFileName(flags.diffOut); !name) {
        return fail(withContext("--diff-out", name.error()));
      }
      for (const std::string& input : {flags.a, flags.b, flags.mask}) {
        if (!input.empty() && sameFile(flags.diffOut, input)) {
          return fail("--diff-out: " + flags.diffOut + " is " + input +
                      ", an input of the comparison: it would be overwritten; give another name");
        }
      }
    }
    Result<Comparison> outcome =
        compareFiles(flags.a, flags.b, options, tolerance, flags.mask, flags.diffOut);
    if (!outcome) {
      return fail(outcome.error());
    }
    std::cout << comparisonReport(*outcome, flags.threshold, flags.json);
    return outcome->equal ? 0 : 1;
  }

  // Two folders, file by file by relative path.
  Result<FolderComparison> folders =
      compareFolders(flags.a, flags.b, options, tolerance, flags.mask, flags.diffOut);
  if (!folders) {
    return fail(folders.error());
  }
  std::cout << folderReport(*folders, flags.b, flags.threshold, flags.json);
  return folders->equal ? 0 : 1;
}

// diff's options, on its subcommand and into its flags.
void addDiffFlags(CLI::App& diff, DiffFlags& flags) {
  const std::vector<CLI::Option*> added = addOptions(
      diff,
      {{"A", &flags.a, "the expected image (golden), or a folder"},
       {"B", &flags.b, "the actual image, or a folder"},
       {"--threshold", &flags.threshold,
        "per-pixel colour distance threshold, 0..1, on pixelmatch's scale (default 0.1)", "T"},
       {"--max-diff-pixels", &flags.maxDiffPixels,
        "pass with at most N differing pixels (default 0)", "N"},
       {"--max-diff-ratio", &flags.maxDiffRatio,
        "pass with at most this fraction of differing pixels", "R"},
       {"--include-aa", &flags.includeAa, "count anti-aliased pixels as differences"},
       {"--diff-out", &flags.diffOut,
        "write the diff image (a folder of them for folders): the first image in grey, "
        "differing pixels red, anti-aliased ones yellow",
        "FILE.png"},
       {"--diff-mask", &flags.diffMask,
        "with --diff-out: draw only the differing pixels, on transparent (pixelmatch's "
        "diffMask)"},
       {"--blend", &flags.blend,
        "what semi-transparent pixels are blended over before they are compared: "
        "checkerboard (pixelmatch 7, the default: an alpha change counts) or white "
        "(pixelmatch 6)",
        "checkerboard|white"},
       {"--json", &flags.json, "print the report as one JSON object"},
       {"--mask", &flags.mask,
        "leave out the pixels where this PNG (of the images' size) is not "
        "transparent and not black (alpha above 0 and any colour)",
        "FILE.png"},
       {"--ignore", &flags.ignore, "leave out a region, repeatable", "X,Y,W,H"},
       {"--ssim", &flags.ssim, "also compute the mean SSIM of the luminance"}});
  added[0]->required();
  added[1]->required();
  flags.maxPixelsOption = added[3];
  flags.maxRatioOption = added[4];
  added[11]->allow_extra_args(false)->take_all();
}

}  // namespace

std::function<int()> addDiffCommand(CLI::App& app) {
  return addCommand<DiffFlags>(
      app, "diff",
      "Compare two PNG files (or two folders file by file): exit 0 equal within "
      "tolerance, 1 different, 2 error",
      addDiffFlags, runDiff);
}

}  // namespace rotviz::cli

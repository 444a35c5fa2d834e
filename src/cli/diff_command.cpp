#include "diff_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "figure_flags.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/json_writer.hpp"
#include "rotviz/scene/values.hpp"
#include "terminal.hpp"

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

struct Failure {
  std::string message;  // one line naming the input
};

// Equal within the tolerance: at most N differing pixels and/or at most the ratio; with neither
// given, none at all.
bool withinTolerance(const image::DiffReport& report, const DiffFlags& flags) {
  if (report.sizeMismatch) {
    return false;
  }
  const bool byCount = flags.maxPixelsOption->count() > 0;
  const bool byRatio = flags.maxRatioOption->count() > 0;
  if (!byCount && !byRatio) {
    return report.diffPixels == 0;
  }
  return (!byCount || report.diffPixels <= flags.maxDiffPixels) &&
         (!byRatio || report.diffRatio <= flags.maxDiffRatio);
}

// rotviz's fingerprint in a PNG's text chunks, or none for other PNGs.
struct Fingerprint {
  std::string software;
  std::string stack;
  std::string inputs;
};
std::optional<Fingerprint> fingerprintOf(const image::Image& image) {
  Fingerprint f;
  for (const auto& [key, value] : image.text) {
    if (key == "Software") {
      f.software = value;
    } else if (key == "rotviz-stack") {
      f.stack = value;
    } else if (key == "rotviz-inputs") {
      f.inputs = value;
    }
  }
  if (f.stack.empty() && f.inputs.empty()) {
    return std::nullopt;
  }
  return f;
}

void writeFingerprint(JsonWriter& json, const std::optional<Fingerprint>& f) {
  if (!f) {
    json.null();
    return;
  }
  json.beginObject();
  json.key("software").string(f->software);
  json.key("stack").string(f->stack);
  json.key("inputs").string(f->inputs);
  json.endObject();
}

void writeReportJson(JsonWriter& json, const image::DiffReport& report, bool equal,
                     const image::Image& a, const image::Image& b) {
  json.key("equal").boolean(equal);
  json.key("width").integer(report.width);
  json.key("height").integer(report.height);
  if (report.sizeMismatch) {
    json.key("size_mismatch").boolean(true);
  }
  json.key("diff_pixels").integer(report.diffPixels);
  json.key("diff_ratio").number(report.diffRatio);
  json.key("aa_pixels").integer(report.aaPixels);
  json.key("max_delta").integer(report.maxDelta);
  json.key("mae").number(report.mae);
  json.key("rmse").number(report.rmse);
  json.key("psnr");
  if (report.psnr) {
    json.number(*report.psnr);
  } else {
    json.null();  // identical: infinite
  }
  if (report.ssim) {
    json.key("ssim").number(*report.ssim);
  }
  // The stack fingerprints from rotviz's tEXt chunks (null for PNGs from elsewhere).
  json.key("fingerprints").beginObject();
  json.key("a");
  writeFingerprint(json, fingerprintOf(a));
  json.key("b");
  writeFingerprint(json, fingerprintOf(b));
  json.endObject();
}

std::string summary(const image::DiffReport& report, const image::Image& a, const image::Image& b,
                    bool equal, double threshold) {
  char line[320];
  if (report.sizeMismatch) {
    std::snprintf(line, sizeof line, "different: sizes differ, %dx%d and %dx%d", a.width, a.height,
                  b.width, b.height);
    return line;
  }

  char psnr[32] = "inf";
  if (report.psnr) {
    std::snprintf(psnr, sizeof psnr, "%.2f", *report.psnr);
  }
  std::snprintf(line, sizeof line,
                "%s: %lld differing pixels (%.4f%%) at threshold %g, %lld anti-aliased; max delta "
                "%d, MAE %.4f, RMSE %.4f, PSNR %s dB",
                equal ? "equal" : "different", report.diffPixels, report.diffRatio * 100.0,
                threshold, report.aaPixels, report.maxDelta, report.mae, report.rmse, psnr);
  std::string text = line;
  if (report.ssim) {
    std::snprintf(line, sizeof line, ", SSIM %.5f", *report.ssim);
    text += line;
  }
  // When they differ, say whether the scene or the stack changed.
  const auto fa = fingerprintOf(a);
  const auto fb = fingerprintOf(b);
  if (!equal && fa && fb) {
    // The chunks' text is the file's: made safe before it joins the report's own lines.
    text += "\n  A: " + terminalSafe(fa->stack) + "; inputs " + terminalSafe(fa->inputs) +
            "\n  B: " + terminalSafe(fb->stack) + "; inputs " + terminalSafe(fb->inputs) +
            (fa->inputs != fb->inputs ? "\n  the inputs differ"
             : fa->stack != fb->stack ? "\n  same inputs, another stack"
                                      : "\n  same inputs and stack");
  }
  return text;
}

struct FileOutcome {
  image::DiffReport report;
  image::Image a;
  image::Image b;
  bool equal = false;
};

// Reads and compares one pair; writes the diff image when asked.
std::optional<Failure> compareFiles(const std::string& pathA, const std::string& pathB,
                                    const image::DiffOptions& options, const DiffFlags& flags,
                                    const std::string& diffOut, FileOutcome* out) {
  if (const image::Status s = image::readPng(pathA, &out->a); !s) {
    return Failure{s.error};
  }
  if (const image::Status s = image::readPng(pathB, &out->b); !s) {
    return Failure{s.error};
  }
  // A mask is made for the images it masks: another size is a mistake, not a partial mask.
  if (const image::Image* mask = options.mask;
      mask != nullptr && out->a.width == out->b.width && out->a.height == out->b.height &&
      (mask->width != out->a.width || mask->height != out->a.height)) {
    return Failure{"--mask: " + flags.mask + " is " + std::to_string(mask->width) + "x" +
                   std::to_string(mask->height) + ", the images are " +
                   std::to_string(out->a.width) + "x" + std::to_string(out->a.height) +
                   ": a mask must have the images' size"};
  }
  image::DiffOptions withImage = options;
  withImage.makeDiffImage = !diffOut.empty();
  out->report = image::compareImages(out->a, out->b, withImage);
  out->equal = withinTolerance(out->report, flags);
  if (!diffOut.empty() && !out->report.sizeMismatch) {
    if (const image::Status s = image::writePng(out->report.diffImage, diffOut); !s) {
      return Failure{"--diff-out: " + s.error};
    }
  }
  return std::nullopt;
}

// The PNGs under `root` by relative path. Symbolic links into the folder are followed, links
// out of it are not (a folder from elsewhere must not compare /etc's files); a subfolder that
// cannot be read is an error naming it.
Result<std::set<std::string>> pngsUnder(const fs::path& root) {
  std::set<std::string> files;
  std::error_code error;
  fs::recursive_directory_iterator it(root, error);
  const auto cannotRead = [&](const fs::path& folder) {
    return Error{folder.string() + ": cannot read the folder: " + error.message()};
  };
  if (error) {
    return cannotRead(root);
  }
  for (; it != fs::recursive_directory_iterator(); it.increment(error)) {
    const fs::directory_entry& entry = *it;
    if (entry.is_directory(error) && ::access(entry.path().c_str(), R_OK | X_OK) != 0) {
      error = std::error_code(errno, std::generic_category());
      return cannotRead(entry.path());
    }
    if (entry.is_symlink(error) && !checkInside(entry.path().string(), root.string())) {
      if (entry.is_directory(error)) {
        it.disable_recursion_pending();
      }
      continue;
    }
    if (entry.is_regular_file(error) && entry.path().extension() == ".png") {
      files.insert(entry.path().lexically_relative(root).generic_string());
    }
  }
  if (error) {
    return cannotRead(root);
  }
  return files;
}

int runDiff(const DiffFlags& flags) {
  if (!(flags.threshold >= 0.0 && flags.threshold <= 1.0)) {
    return fail("--threshold: must be within 0..1, got " + std::to_string(flags.threshold));
  }
  if (flags.maxDiffPixels < 0) {
    return fail("--max-diff-pixels: must not be negative");
  }
  if (!(flags.maxDiffRatio >= 0.0 && flags.maxDiffRatio <= 1.0)) {
    return fail("--max-diff-ratio: must be within 0..1");
  }
  image::DiffOptions options;
  options.threshold = flags.threshold;
  options.includeAntialiased = flags.includeAa;
  options.computeSsim = flags.ssim;
  options.diffMask = flags.diffMask;
  if (flags.blend == "white") {
    options.blend = image::Blend::White;
  } else if (flags.blend != "checkerboard") {
    return fail("--blend: expected checkerboard or white, got " + rotviz::quoted(flags.blend));
  }
  for (const std::string& text : flags.ignore) {
    Result<std::vector<double>> values = parseNumberList(text, 4);
    if (!values) {
      return fail("--ignore: " + values.error().message + " (x,y,w,h in pixels)");
    }
    const auto& v = *values;
    if (v[2] < 0 || v[3] < 0) {
      return fail("--ignore: width and height must not be negative, got " + rotviz::quoted(text));
    }
    options.ignore.push_back({static_cast<int>(v[0]), static_cast<int>(v[1]),
                              static_cast<int>(v[2]), static_cast<int>(v[3])});
  }
  image::Image mask;
  if (!flags.mask.empty()) {
    if (const image::Status s = image::readPng(flags.mask, &mask); !s) {
      return fail("--mask: " + s.error);
    }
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
      if (const image::Status name = image::checkImageFileName(flags.diffOut); !name) {
        return fail("--diff-out: " + name.error);
      }
      for (const std::string& input : {flags.a, flags.b, flags.mask}) {
        if (!input.empty() && sameFile(flags.diffOut, input)) {
          return fail("--diff-out: " + flags.diffOut + " is " + input +
                      ", an input of the comparison: it would be overwritten; give another name");
        }
      }
    }
    FileOutcome outcome;
    if (const auto failure =
            compareFiles(flags.a, flags.b, options, flags, flags.diffOut, &outcome)) {
      return fail(failure->message);
    }
    if (flags.json) {
      JsonWriter json;
      json.beginObject();
      writeReportJson(json, outcome.report, outcome.equal, outcome.a, outcome.b);
      json.endObject();
      std::cout << json.str() << "\n";
    } else {
      std::cout << summary(outcome.report, outcome.a, outcome.b, outcome.equal, flags.threshold)
                << "\n";
    }
    return outcome.equal ? 0 : 1;
  }

  // Two folders, file by file by relative path.
  Result<std::set<std::string>> listedA = pngsUnder(flags.a);
  if (!listedA) {
    return fail(listedA.error().message);
  }
  Result<std::set<std::string>> listedB = pngsUnder(flags.b);
  if (!listedB) {
    return fail(listedB.error().message);
  }
  const std::set<std::string>& inA = *listedA;
  const std::set<std::string>& inB = *listedB;
  std::vector<std::string> missing;
  std::vector<std::string> extra;
  std::set_difference(inA.begin(), inA.end(), inB.begin(), inB.end(), std::back_inserter(missing));
  std::set_difference(inB.begin(), inB.end(), inA.begin(), inA.end(), std::back_inserter(extra));
  if (!flags.diffOut.empty() && !fs::is_directory(flags.diffOut, error)) {
    return fail("--diff-out: " + flags.diffOut +
                " must be an existing folder when comparing folders");
  }
  bool allEqual = missing.empty() && extra.empty();
  JsonWriter json;
  json.beginObject();
  json.key("files").beginArray();
  std::string text;
  for (const std::string& path : inA) {
    if (inB.count(path) == 0) {
      continue;
    }
    std::string diffPath;
    if (!flags.diffOut.empty()) {
      // Under its relative path, so that a/x.png and b/x.png keep a diff each (issue 17.13).
      diffPath = (fs::path(flags.diffOut) / path).string();
      diffPath = diffPath.substr(0, diffPath.size() - 4) + ".diff.png";
      std::error_code made;
      fs::create_directories(fs::path(diffPath).parent_path(), made);
    }
    FileOutcome outcome;
    if (const auto failure =
            compareFiles((fs::path(flags.a) / path).string(), (fs::path(flags.b) / path).string(),
                         options, flags, diffPath, &outcome)) {
      return fail(failure->message);
    }
    allEqual = allEqual && outcome.equal;
    json.beginObject().key("path").string(path);
    writeReportJson(json, outcome.report, outcome.equal, outcome.a, outcome.b);
    json.endObject();
    text += terminalSafe(path) + ": " +
            summary(outcome.report, outcome.a, outcome.b, outcome.equal, flags.threshold) + "\n";
  }
  json.endArray();
  json.key("missing").beginArray();
  for (const std::string& path : missing) {
    json.string(path);
    text += terminalSafe(path) + ": missing from " + terminalSafe(flags.b) + "\n";
  }
  json.endArray();
  json.key("extra").beginArray();
  for (const std::string& path : extra) {
    json.string(path);
    text += terminalSafe(path) + ": only in " + terminalSafe(flags.b) + "\n";
  }
  json.endArray();
  json.key("equal").boolean(allEqual);
  json.endObject();
  std::cout << (flags.json ? json.str() + "\n" : text + (allEqual ? "equal\n" : "different\n"));
  return allEqual ? 0 : 1;
}

}  // namespace

std::function<int()> addDiffCommand(CLI::App& app) {
  auto flags = std::make_shared<DiffFlags>();
  CLI::App* diff =
      app.add_subcommand("diff",
                         "Compare two PNG files (or two folders file by file): exit 0 equal within "
                         "tolerance, 1 different, 2 error");
  diff->add_option("A", flags->a, "the expected image (golden), or a folder")->required();
  diff->add_option("B", flags->b, "the actual image, or a folder")->required();
  diff->add_option("--threshold", flags->threshold,
                   "per-pixel colour distance threshold, 0..1, on pixelmatch's scale (default 0.1)")
      ->type_name("T");
  flags->maxPixelsOption = diff->add_option("--max-diff-pixels", flags->maxDiffPixels,
                                            "pass with at most N differing pixels (default 0)")
                               ->type_name("N");
  flags->maxRatioOption = diff->add_option("--max-diff-ratio", flags->maxDiffRatio,
                                           "pass with at most this fraction of differing pixels")
                              ->type_name("R");
  diff->add_flag("--include-aa", flags->includeAa, "count anti-aliased pixels as differences");
  diff->add_option("--diff-out", flags->diffOut,
                   "write the diff image (a folder of them for folders): the first image in grey, "
                   "differing pixels red, anti-aliased ones yellow")
      ->type_name("FILE.png");
  diff->add_flag("--diff-mask", flags->diffMask,
                 "with --diff-out: draw only the differing pixels, on transparent (pixelmatch's "
                 "diffMask)");
  diff->add_option("--blend", flags->blend,
                   "what semi-transparent pixels are blended over before they are compared: "
                   "checkerboard (pixelmatch 7, the default: an alpha change counts) or white "
                   "(pixelmatch 6)")
      ->type_name("checkerboard|white");
  diff->add_flag("--json", flags->json, "print the report as one JSON object");
  diff->add_option("--mask", flags->mask,
                   "leave out the pixels where this PNG (of the images' size) is not "
                   "transparent and not black (alpha above 0 and any colour)")
      ->type_name("FILE.png");
  diff->add_option("--ignore", flags->ignore, "leave out a region, repeatable")
      ->type_name("X,Y,W,H")
      ->allow_extra_args(false)
      ->take_all();
  diff->add_flag("--ssim", flags->ssim, "also compute the mean SSIM of the luminance");
  return [flags, diff]() -> int {
    if (!diff->parsed()) {
      return -1;
    }
    return runDiff(*flags);
  };
}

}  // namespace rotviz::cli

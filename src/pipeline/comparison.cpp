#include "rotviz/pipeline/comparison.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <iterator>

#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/terminal.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;

void writeFingerprint(JsonWriter& json, const std::optional<PngFingerprint>& f) {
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

}  // namespace

bool withinTolerance(const image::DiffReport& report, const Tolerance& tolerance) {
  if (report.sizeMismatch) {
    return false;
  }
  if (!tolerance.maxDiffPixels && !tolerance.maxDiffRatio) {
    return report.diffPixels == 0;
  }
  return (!tolerance.maxDiffPixels || report.diffPixels <= *tolerance.maxDiffPixels) &&
         (!tolerance.maxDiffRatio || report.diffRatio <= *tolerance.maxDiffRatio);
}

std::optional<PngFingerprint> fingerprintOf(const image::Image& image) {
  PngFingerprint f;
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

Result<CheckedDiffSettings> checkDiffSettings(const DiffSettings& settings) {
  // The setting's name is the error's key: a caller says it as its flag or keyword.
  const auto wrong = [](const char* key, const std::string& what) {
    Error error(what);
    error.key = key;
    return error;
  };
  if (!(settings.threshold >= 0.0 && settings.threshold <= 1.0)) {
    return wrong("threshold", "must be within 0..1, got " + std::to_string(settings.threshold));
  }
  if (settings.maxDiffPixels && *settings.maxDiffPixels < 0) {
    return wrong("max_diff_pixels", "must not be negative");
  }
  if (settings.maxDiffRatio && !(*settings.maxDiffRatio >= 0.0 && *settings.maxDiffRatio <= 1.0)) {
    return wrong("max_diff_ratio", "must be within 0..1");
  }
  CheckedDiffSettings out;
  image::DiffOptions& options = out.options;
  options.threshold = settings.threshold;
  options.includeAntialiased = settings.includeAntialiased;
  options.computeSsim = settings.ssim;
  options.diffMask = settings.diffMask;
  if (settings.blend == "white") {
    options.blend = image::Blend::White;
  } else if (settings.blend != "checkerboard") {
    return wrong("blend", "expected checkerboard or white, got " + rotviz::quoted(settings.blend));
  }
  for (const std::string& text : settings.ignore) {
    Result<std::vector<double>> values = parseNumberList(text, 4);
    if (!values) {
      return wrong("ignore", values.error().message() + " (x,y,w,h in pixels)");
    }
    const auto& v = *values;
    if (v[2] < 0 || v[3] < 0) {
      return wrong("ignore", "width and height must not be negative, got " + rotviz::quoted(text));
    }
    options.ignore.push_back({static_cast<int>(v[0]), static_cast<int>(v[1]),
                              static_cast<int>(v[2]), static_cast<int>(v[3])});
  }
  out.tolerance = {settings.maxDiffPixels, settings.maxDiffRatio};
  return out;
}

Result<Comparison> compareImagePair(const image::Image& a, const image::Image& b,
                                    const image::DiffOptions& options, const Tolerance& tolerance,
                                    const std::string& maskName) {
  // A mask is made for the images it masks: another size is a mistake, not a partial mask.
  if (const image::Image* mask = options.mask;
      mask != nullptr && a.width == b.width && a.height == b.height &&
      (mask->width != a.width || mask->height != a.height)) {
    return withContext("--mask", Error{maskName + " is " + std::to_string(mask->width) + "x" +
                                       std::to_string(mask->height) + ", the images are " +
                                       std::to_string(a.width) + "x" + std::to_string(a.height) +
                                       ": a mask must have the images' size"});
  }
  Comparison out;
  out.report = image::compareImages(a, b, options);
  out.equal = withinTolerance(out.report, tolerance);
  out.widthA = a.width;
  out.heightA = a.height;
  out.widthB = b.width;
  out.heightB = b.height;
  out.fingerprintA = fingerprintOf(a);
  out.fingerprintB = fingerprintOf(b);
  return out;
}

Result<Comparison> compareFiles(const std::string& pathA, const std::string& pathB,
                                const image::DiffOptions& options, const Tolerance& tolerance,
                                const std::string& maskName, const std::string& diffOut) {
  ROTVIZ_TRY_ASSIGN(const image::Image a, image::readPng(pathA));
  ROTVIZ_TRY_ASSIGN(const image::Image b, image::readPng(pathB));
  image::DiffOptions withImage = options;
  withImage.makeDiffImage = !diffOut.empty();
  ROTVIZ_TRY_ASSIGN(Comparison out, compareImagePair(a, b, withImage, tolerance, maskName));
  if (!diffOut.empty() && !out.report.sizeMismatch) {
    if (const Result<void> s = image::writePng(out.report.diffImage, diffOut); !s) {
      return withContext("--diff-out", s.error());
    }
  }
  out.report.diffImage = image::Image{};  // written; a folder's pairs do not keep theirs
  return out;
}

Result<std::set<std::string>> pngsUnder(const std::string& rootName) {
  const fs::path root = rootName;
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

Result<FolderComparison> compareFolders(const std::string& a, const std::string& b,
                                        const image::DiffOptions& options,
                                        const Tolerance& tolerance, const std::string& maskName,
                                        const std::string& diffOut) {
  ROTVIZ_TRY_ASSIGN(std::set<std::string> listedA, pngsUnder(a));
  ROTVIZ_TRY_ASSIGN(std::set<std::string> listedB, pngsUnder(b));
  const std::set<std::string>& inA = listedA;
  const std::set<std::string>& inB = listedB;
  FolderComparison out;
  std::set_difference(inA.begin(), inA.end(), inB.begin(), inB.end(),
                      std::back_inserter(out.missing));
  std::set_difference(inB.begin(), inB.end(), inA.begin(), inA.end(),
                      std::back_inserter(out.extra));
  if (!diffOut.empty()) {
    // The diff images never land among what is compared: in A or B, a diff named as a compared
    // file would overwrite it, and the next run would compare the diffs.
    const auto within = [](const fs::path& path, const fs::path& folder) {
      std::error_code failed;
      const fs::path p = fs::weakly_canonical(fs::absolute(path), failed);
      const fs::path f = fs::weakly_canonical(fs::absolute(folder), failed);
      const auto [end, rest] = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
      return end == f.end() || (std::next(end) == f.end() && end->empty());
    };
    for (const auto& [name, folder] : {std::pair<const char*, std::string>{"A", a}, {"B", b}}) {
      if (within(diffOut, folder)) {
        return withContext("--diff-out", Error{diffOut + " is inside " + name + " (" + folder +
                                               "), which is compared: give a folder outside both"});
      }
    }
    std::error_code made;
    fs::create_directories(diffOut, made);
    if (!fs::is_directory(diffOut, made)) {
      return withContext("--diff-out", Error{diffOut + " is not a folder and cannot be made one"});
    }
  }
  out.equal = out.missing.empty() && out.extra.empty();
  for (const std::string& path : inA) {
    if (inB.count(path) == 0) {
      continue;
    }
    std::string diffPath;
    if (!diffOut.empty()) {
      // Under its relative path, so that a/x.png and b/x.png keep a diff each.
      diffPath = (fs::path(diffOut) / path).string();
      diffPath = diffPath.substr(0, diffPath.size() - 4) + ".diff.png";
      std::error_code made;
      fs::create_directories(fs::path(diffPath).parent_path(), made);
    }
    Result<Comparison> pair =
        compareFiles((fs::path(a) / path).string(), (fs::path(b) / path).string(), options,
                     tolerance, maskName, diffPath);
    if (!pair) {
      return pair.error();
    }
    out.equal = out.equal && pair->equal;
    out.files.emplace_back(path, std::move(pair).value());
  }
  return out;
}

void writeComparisonJson(JsonWriter& json, const Comparison& comparison) {
  const image::DiffReport& report = comparison.report;
  json.key("equal").boolean(comparison.equal);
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
  writeFingerprint(json, comparison.fingerprintA);
  json.key("b");
  writeFingerprint(json, comparison.fingerprintB);
  json.endObject();
}

std::string comparisonSummary(const Comparison& comparison, double threshold) {
  const image::DiffReport& report = comparison.report;
  char line[320];
  if (report.sizeMismatch) {
    std::snprintf(line, sizeof line, "different: sizes differ, %dx%d and %dx%d", comparison.widthA,
                  comparison.heightA, comparison.widthB, comparison.heightB);
    return line;
  }
  char psnr[32] = "inf";
  if (report.psnr) {
    std::snprintf(psnr, sizeof psnr, "%.2f", *report.psnr);
  }
  std::snprintf(line, sizeof line,
                "%s: %lld differing pixels (%.4f%%) at threshold %g, %lld anti-aliased; max delta "
                "%d, MAE %.4f, RMSE %.4f, PSNR %s dB",
                comparison.equal ? "equal" : "different", report.diffPixels,
                report.diffRatio * 100.0, threshold, report.aaPixels, report.maxDelta, report.mae,
                report.rmse, psnr);
  std::string text = line;
  if (report.ssim) {
    std::snprintf(line, sizeof line, ", SSIM %.5f", *report.ssim);
    text += line;
  }
  // When they differ, say whether the scene or the stack changed.
  const std::optional<PngFingerprint>& fa = comparison.fingerprintA;
  const std::optional<PngFingerprint>& fb = comparison.fingerprintB;
  if (!comparison.equal && fa && fb) {
    // The chunks' text is the file's: made safe before it joins the report's own lines.
    text += "\n  A: " + terminalSafe(fa->stack) + "; inputs " + terminalSafe(fa->inputs) +
            "\n  B: " + terminalSafe(fb->stack) + "; inputs " + terminalSafe(fb->inputs) +
            (fa->inputs != fb->inputs ? "\n  the inputs differ"
             : fa->stack != fb->stack ? "\n  same inputs, another stack"
                                      : "\n  same inputs and stack");
  }
  return text;
}

std::string comparisonReport(const Comparison& comparison, double threshold, bool json) {
  if (!json) {
    return comparisonSummary(comparison, threshold) + "\n";
  }
  JsonWriter writer;
  writer.beginObject();
  writeComparisonJson(writer, comparison);
  writer.endObject();
  return writer.str() + "\n";
}

std::string folderReport(const FolderComparison& folders, const std::string& b, double threshold,
                         bool json) {
  JsonWriter writer;
  writer.beginObject();
  writer.key("files").beginArray();
  std::string text;
  for (const auto& [path, outcome] : folders.files) {
    writer.beginObject().key("path").string(path);
    writeComparisonJson(writer, outcome);
    writer.endObject();
    text += terminalSafe(path) + ": " + comparisonSummary(outcome, threshold) + "\n";
  }
  writer.endArray();
  writer.key("missing").beginArray();
  for (const std::string& path : folders.missing) {
    writer.string(path);
    text += terminalSafe(path) + ": missing from " + terminalSafe(b) + "\n";
  }
  writer.endArray();
  writer.key("extra").beginArray();
  for (const std::string& path : folders.extra) {
    writer.string(path);
    text += terminalSafe(path) + ": only in " + terminalSafe(b) + "\n";
  }
  writer.endArray();
  writer.key("equal").boolean(folders.equal);
  writer.endObject();
  return json ? writer.str() + "\n" : text + (folders.equal ? "equal\n" : "different\n");
}

}  // namespace rotviz

#include "batch_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figure_flags.hpp"
#include "render_command.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/scene_file.hpp"
#include "rotviz/scene/values.hpp"
#include "terminal.hpp"

namespace rotviz::cli {
namespace {

namespace fs = std::filesystem;

struct BatchFlags {
  std::string input;
  std::string outDir;
  std::string confine;  // where scenes and their files must lie (default: each scene's folder)
  bool allowOutside = false;  // outputs anywhere
  bool quiet = false;
};

// One figure to make: the scene (loaded and validated, or why not) and where it goes.
struct Entry {
  std::string where;  // "list.jsonl:3" or the scene file, for messages
  Result<SceneFile> scene = Error{""};
  std::string output;
};

constexpr std::size_t kMaxBatchEntries = 100000;

// The folder a scene's files must lie in: --confine, else `own` (the scene's own folder).
std::string confinedTo(const BatchFlags& flags, const std::string& own) {
  const std::string folder = flags.confine.empty() ? own : flags.confine;
  return folder.empty() ? "." : folder;
}

// Where a list's output goes: relative to --out-dir, or else to the list's folder; a .png name
// that, without --allow-outside, is relative, has no "..", and stays inside that folder once the
// symbolic links of existing folders are followed (checked again once --out-dir exists).
Result<std::string> outputOf(const BatchFlags& flags, const std::string& where,
                             const std::string& output, const std::string& listFolder) {
  const std::string flag = where + ": output";
  if (const image::Status name = image::checkImageFileName(output); !name) {
    return Error{flag + ": " + name.error};
  }
  const fs::path given = output;
  const fs::path root = flags.outDir.empty() ? fs::path(listFolder) : fs::path(flags.outDir);
  if (flags.allowOutside) {
    return given.is_absolute() ? output : (root / given).string();
  }
  const std::string rootName =
      flags.outDir.empty()
          ? "the list's folder " + (root.empty() ? std::string(".") : root.string())
          : "--out-dir " + root.string();
  if (given.is_absolute()) {
    return Error{flag + ": " + output + " is an absolute path: outputs are relative to " +
                 rootName + " (--allow-outside lets a list write anywhere)"};
  }
  for (const fs::path& part : given) {
    if (part == "..") {
      return Error{flag + ": " + output + " goes up with \"..\": outputs stay inside " + rootName +
                   " (--allow-outside lets a list write anywhere)"};
    }
  }
  return (root / given).string();
}

Result<std::vector<Entry>> readEntries(const BatchFlags& flags) {
  std::vector<Entry> entries;
  std::error_code error;
  if (fs::is_directory(flags.input, error)) {
    std::vector<fs::path> scenes;
    for (const auto& item : fs::directory_iterator(flags.input, error)) {
      if (item.path().extension() == ".json") {
        scenes.push_back(item.path());
      }
    }
    std::sort(scenes.begin(), scenes.end());
    if (scenes.empty()) {
      return Error{flags.input + ": no .json scene files in the folder"};
    }
    for (const fs::path& path : scenes) {
      const fs::path folder = flags.outDir.empty() ? path.parent_path() : fs::path(flags.outDir);
      entries.push_back(Entry{path.string(),
                              loadSceneFile(path.string(), confinedTo(flags, flags.input)),
                              (folder / path.stem()).string() + ".png"});
    }
    return entries;
  }
  std::ifstream file(flags.input);
  if (!file) {
    return Error{flags.input + ": cannot open (a .jsonl file or a folder of scenes)"};
  }
  const fs::path base = fs::path(flags.input).parent_path();
  const std::string baseFolder = base.empty() ? "." : base.string();
  std::string line;
  int number = 0;
  while (std::getline(file, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    if (entries.size() >= kMaxBatchEntries) {
      return Error{flags.input + ": more than " + std::to_string(kMaxBatchEntries) +
                   " entries, the limit"};
    }
    const std::string where = flags.input + ":" + std::to_string(number);
    Entry entry{where, Error{""}, ""};
    nlohmann::json value;
    try {
      value = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      entry.scene = Error{where + ": not a JSON object"};
      entries.push_back(std::move(entry));
      continue;
    }
    if (!value.is_object() || !value.contains("scene") || !value.contains("output") ||
        !value["output"].is_string() || value.size() != 2) {
      entry.scene =
          Error{where + ": expected {\"scene\": FILE or {...}, \"output\": \"FILE.png\"}"};
      entries.push_back(std::move(entry));
      continue;
    }
    const std::string output = value["output"].get<std::string>();
    Result<std::string> placed = outputOf(flags, where, output, base.string());
    if (!placed) {
      entry.scene = placed.error();
      entries.push_back(std::move(entry));
      continue;
    }
    entry.output = *placed;
    if (value["scene"].is_string()) {
      const fs::path scene = value["scene"].get<std::string>();
      const std::string path = scene.is_absolute() ? scene.string() : (base / scene).string();
      // Inside the list's folder, and its files inside its own folder (or both in --confine).
      Result<bool> inside = checkInside(path, confinedTo(flags, baseFolder));
      entry.scene =
          inside ? loadSceneFile(path, confinedTo(flags, fs::path(path).parent_path().string()))
                 : Result<SceneFile>(inside.error());
      if (!entry.scene) {
        entry.scene = Error{where + ": " + entry.scene.error().message};
      }
    } else {
      entry.scene = parseScene(value["scene"].dump(), where + ": scene", base.string(),
                               confinedTo(flags, baseFolder));
    }
    entries.push_back(std::move(entry));
  }
  if (entries.empty()) {
    return Error{flags.input + ": no entries"};
  }
  return entries;
}

int runBatch(const BatchFlags& flags) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code ignored;
  if (!flags.outDir.empty() && fs::exists(flags.outDir, ignored) &&
      !fs::is_directory(flags.outDir, ignored)) {
    return fail("--out-dir: " + flags.outDir + ": not a folder");
  }
  if (!flags.confine.empty() && !fs::is_directory(flags.confine, ignored)) {
    return fail("--confine: " + flags.confine + ": not a folder");
  }
  Result<std::vector<Entry>> read = readEntries(flags);
  if (!read) {
    return fail(read.error().message);
  }
  std::vector<Entry> entries = std::move(read).value();
  if (!flags.outDir.empty()) {
    // Made when missing, as other tools make their output folders; after the input was read,
    // so that a wrong input leaves no empty folder behind.
    std::error_code error;
    fs::create_directories(flags.outDir, error);
    if (!fs::is_directory(flags.outDir)) {
      return fail("--out-dir: " + flags.outDir + ": cannot make the folder: " + error.message());
    }
  }
  // Two entries with one output: the later would silently win (issue 17.12). Each later one is
  // refused by its line, before anything renders; so is an output whose folder is missing, not
  // writable, or (through a symbolic link) outside where the outputs go.
  const bool list = !fs::is_directory(flags.input, ignored);
  const std::string listFolder = fs::path(flags.input).parent_path().string();
  const std::string root = !flags.outDir.empty() ? flags.outDir
                           : listFolder.empty()  ? std::string(".")
                                                 : listFolder;
  std::map<std::string, std::string> outputs;  // normal absolute path -> the entry that has it
  for (Entry& entry : entries) {
    if (!entry.scene || entry.output.empty()) {
      continue;
    }
    if (Result<bool> ok = checkImageOutput(entry.where + ": output", entry.output); !ok) {
      entry.scene = ok.error();
      continue;
    }
    if (list && !flags.allowOutside) {
      if (Result<bool> inside = checkInside(entry.output, root); !inside) {
        entry.scene = Error{entry.where + ": output: " + inside.error().message +
                            " (--allow-outside lets a list write anywhere)"};
        continue;
      }
    }
    std::error_code error;
    const std::string key = fs::weakly_canonical(fs::absolute(entry.output), error).string();
    const auto [at, fresh] = outputs.emplace(key, entry.where);
    if (!fresh) {
      entry.scene =
          Error{entry.where + ": output: " + entry.output + " is also the output of " + at->second};
    }
  }
  Result<GlStack> gl = createGlStack();
  if (!gl) {
    return fail(gl.error().message);
  }
  int failed = 0;
  for (const Entry& entry : entries) {
    const auto problem = [&](const std::string& message) {
      std::cerr << "rotviz: " << terminalSafe(message) << "\n";
      ++failed;
    };
    if (!entry.scene) {
      problem(entry.scene.error().message);
      continue;
    }
    CLI::App app;
    FigureFlags figureFlags;
    figureFlags.addTo(app, "1600x1200");
    app.parse(std::vector<std::string>{});
    Result<ResolvedScene> resolved = figureFlags.resolve(&*entry.scene);
    if (!resolved) {
      problem(entry.where + ": " + resolved.error().message);
      continue;
    }
    Result<RenderedScene> rendered =
        renderScene(*resolved, *gl->renderer, *gl->context, entry.output);
    if (!rendered) {
      problem(entry.where + ": " + rendered.error().message);
      continue;
    }
    if (const std::string warning = samplesWarning(resolved->render.samples, rendered->samples,
                                                   resolved->render.width, resolved->render.height);
        !warning.empty()) {
      std::cerr << terminalSafe(entry.where) << ": " << warning << "\n";
    }
    if (const image::Status status =
            image::writePng(rendered->image, entry.output, resolved->compression);
        !status) {
      problem(entry.where + ": " + status.error);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int total = static_cast<int>(entries.size());
  if (!flags.quiet || failed > 0) {
    std::fprintf(stderr, "rotviz: batch: %d of %d figures rendered in %.2f s%s\n", total - failed,
                 total, seconds,
                 failed > 0 ? (", " + std::to_string(failed) + " failed").c_str() : "");
  }
  return failed > 0 ? 2 : 0;
}

}  // namespace

std::function<int()> addBatchCommand(CLI::App& app) {
  auto flags = std::make_shared<BatchFlags>();
  CLI::App* batch = app.add_subcommand(
      "batch",
      "Render many figures in one process: a .jsonl file of {\"scene\": FILE or {...}, "
      "\"output\": \"FILE.png\"} lines (outputs relative to --out-dir or the list's folder), "
      "or a folder of scene files");
  batch->add_option("input", flags->input, "the .jsonl file or the folder of scenes")
      ->required()
      ->type_name("FILE.jsonl|FOLDER");
  batch
      ->add_option("--out-dir", flags->outDir,
                   "where the PNGs go, made if missing (default: as given, or "
                   "beside the scenes of a folder)")
      ->type_name("DIR");
  batch
      ->add_option("--confine", flags->confine,
                   "scenes and the files they name must lie inside DIR (default: a list's "
                   "scenes inside its folder, each scene's files inside the scene's folder; "
                   "symbolic links followed)")
      ->type_name("DIR");
  batch->add_flag("--allow-outside", flags->allowOutside,
                  "let a list's outputs be absolute, contain .. or leave --out-dir (or the "
                  "list's folder)");
  batch->add_flag("--quiet", flags->quiet, "no summary line unless something failed");
  return [flags, batch]() -> int {
    if (!batch->parsed()) {
      return -1;
    }
    return runBatch(*flags);
  };
}

}  // namespace rotviz::cli

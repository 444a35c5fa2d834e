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
#include "terminal.hpp"

namespace rotviz::cli {
namespace {

namespace fs = std::filesystem;

struct BatchFlags {
  std::string input;
  std::string outDir;
  bool quiet = false;
};

// One figure to make: the scene (loaded and validated, or why not) and where it goes.
struct Entry {
  std::string where;  // "list.jsonl:3" or the scene file, for messages
  Result<SceneFile> scene = Error{""};
  std::string output;
};

constexpr std::size_t kMaxBatchEntries = 100000;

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
      entries.push_back(Entry{path.string(), loadSceneFile(path.string()),
                              (folder / path.stem()).string() + ".png"});
    }
    return entries;
  }
  std::ifstream file(flags.input);
  if (!file) {
    return Error{flags.input + ": cannot open (a .jsonl file or a folder of scenes)"};
  }
  const fs::path base = fs::path(flags.input).parent_path();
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
    entry.output = flags.outDir.empty() ? output : (fs::path(flags.outDir) / output).string();
    if (value["scene"].is_string()) {
      const fs::path scene = value["scene"].get<std::string>();
      entry.scene = loadSceneFile(scene.is_absolute() ? scene.string() : (base / scene).string());
      if (!entry.scene) {
        entry.scene = Error{where + ": " + entry.scene.error().message};
      }
    } else {
      entry.scene = parseScene(value["scene"].dump(), where + ": scene", base.string());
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
  // refused by its line, before anything renders.
  std::map<std::string, std::string> outputs;  // normal absolute path -> the entry that has it
  for (Entry& entry : entries) {
    if (!entry.scene || entry.output.empty()) {
      continue;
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
    if (Result<bool> ok = checkImageOutput(entry.where + ": output", entry.output); !ok) {
      problem(ok.error().message);
      continue;
    }
    CLI::App app;
    FigureFlags figureFlags;
    figureFlags.addTo(app, "1600x1200");
    app.parse(std::vector<std::string>{});
    Result<FigureFlags::Resolved> resolved = figureFlags.resolve(&*entry.scene);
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
      "\"output\": \"FILE.png\"} lines, or a folder of scene files");
  batch->add_option("input", flags->input, "the .jsonl file or the folder of scenes")
      ->required()
      ->type_name("FILE.jsonl|FOLDER");
  batch
      ->add_option("--out-dir", flags->outDir,
                   "where the PNGs go, made if missing (default: as given, or "
                   "beside the scenes of a folder)")
      ->type_name("DIR");
  batch->add_flag("--quiet", flags->quiet, "no summary line unless something failed");
  return [flags, batch]() -> int {
    if (!batch->parsed()) {
      return -1;
    }
    return runBatch(*flags);
  };
}

}  // namespace rotviz::cli

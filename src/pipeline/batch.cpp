#include "rotviz/pipeline/batch.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/latex.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;

// The folder a scene's files must lie in: --confine, else `own` (the scene's own folder).
std::string confinedTo(const BatchOptions& flags, const std::string& own) {
  const std::string folder = flags.confine.empty() ? own : flags.confine;
  return folder.empty() ? "." : folder;
}

// Where a list's output goes: relative to --out-dir, or else to the list's folder; a figure's name
// that, without --allow-outside, is relative, has no "..", and stays inside that folder once the
// symbolic links of existing folders are followed (checked again once --out-dir exists).
Result<std::string> outputOf(const BatchOptions& flags, const std::string& where,
                             const std::string& output, const std::string& listFolder) {
  const std::string flag = where + ": output";
  ROTVIZ_TRY(checkFigureName(flag, output));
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
    return withContext(flag, Error{output + " is an absolute path: outputs are relative to " +
                                   rootName + " (--allow-outside lets a list write anywhere)"});
  }
  for (const fs::path& part : given) {
    if (part == "..") {
      return withContext(flag, Error{output + " goes up with \"..\": outputs stay inside " +
                                     rootName + " (--allow-outside lets a list write anywhere)"});
    }
  }
  return (root / given).string();
}

// The next line of `in`, without its end, read a byte at a time so that no line costs more than
// `limit` bytes of memory: nullopt at the end of the input; `tooLong` when the line was longer
// (the rest of it is read past).
std::optional<std::string> nextLine(std::istream& in, std::size_t limit, bool& tooLong) {
  std::string line;
  tooLong = false;
  std::streambuf& buffer = *in.rdbuf();
  for (int c = buffer.sbumpc();; c = buffer.sbumpc()) {
    if (c == std::char_traits<char>::eof()) {
      return line.empty() && !tooLong ? std::nullopt : std::optional<std::string>(line);
    }
    if (c == '\n') {
      return line;
    }
    if (line.size() < limit) {
      line.push_back(static_cast<char>(c));
    } else {
      tooLong = true;
      line.clear();
      line.shrink_to_fit();
      limit = 0;
    }
  }
}

// The entries of a folder of scenes: each .json file, in name order, written beside it (or
// into --out-dir) as a PNG.
Result<std::vector<BatchEntry>> folderEntries(const BatchOptions& flags) {
  std::vector<BatchEntry> entries;
  std::error_code error;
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
    BatchEntry entry{path.string(), loadSceneFile(path.string(), {confinedTo(flags, flags.input)}),
                     (folder / path.stem()).string() + ".png"};
    entry.inputs = {{path.string(), "the scene " + path.string()}};
    entries.push_back(std::move(entry));
  }
  return entries;
}

// The entry of a list's line `where` (not blank): its scene, read or parsed (its error
// otherwise), and its output placed. `base` is the list's folder.
BatchEntry lineEntry(const BatchOptions& flags, const std::string& where, const std::string& line,
                     const fs::path& base, const std::string& baseFolder) {
  BatchEntry entry{where, Error{""}, "", false};
  // The scene's own depth and the line's object around it, before the parser and the
  // serialiser walk it (a line 100,000 deep overflowed the serialiser's stack).
  if (jsonNestingDepth(line) > kMaxSceneDepth + 1) {
    entry.scene = Error{where + ": nested more than " + std::to_string(kMaxSceneDepth) +
                        " levels deep in its scene, the limit"};
    return entry;
  }
  if (const std::optional<std::string> twice = duplicateJsonKey(line)) {
    entry.scene = errorAt(where, *twice, "given twice (a JSON object takes each key once)");
    return entry;
  }
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    entry.scene = Error{where + ": not a JSON object"};
    return entry;
  }
  const bool hasLatex = value.is_object() && value.contains("latex");
  if (!value.is_object() || !value.contains("scene") || !value.contains("output") ||
      !value["output"].is_string() || value.size() != (hasLatex ? 3u : 2u)) {
    entry.scene = Error{where +
                        ": expected {\"scene\": FILE or {...}, \"output\": \"FILE.png\"} "
                        "(and \"latex\": true with a .pdf)"};
    return entry;
  }
  const std::string output = value["output"].get<std::string>();
  if (hasLatex) {
    if (!value["latex"].is_boolean()) {
      entry.scene = Error{where + ": latex: expected true or false, got " + value["latex"].dump()};
      return entry;
    }
    entry.latex = value["latex"].get<bool>();
    if (entry.latex && render::vectorFormatOf(output) != render::VectorFormat::Pdf) {
      entry.scene = Error{where +
                          ": latex: writes the labels as LaTeX beside a PDF: the output "
                          "must be a .pdf file, not " +
                          output};
      return entry;
    }
    if (Result<void> ok = checkTexFileName(where + ": output", output); entry.latex && !ok) {
      entry.scene = ok.error();
      return entry;
    }
  }
  Result<std::string> placed = outputOf(flags, where, output, base.string());
  if (!placed) {
    entry.scene = placed.error();
    return entry;
  }
  entry.output = *placed;
  if (value["scene"].is_string()) {
    const fs::path scene = value["scene"].get<std::string>();
    const std::string path = scene.is_absolute() ? scene.string() : (base / scene).string();
    // Inside the list's folder, and its files inside its own folder (or both in --confine).
    Result<void> inside = checkInside(path, confinedTo(flags, baseFolder));
    entry.scene =
        inside ? loadSceneFile(path, {confinedTo(flags, fs::path(path).parent_path().string())})
               : Result<SceneFile>(inside.error());
    if (!entry.scene) {
      entry.scene = withContext(where, entry.scene.error());
    }
    entry.inputs.emplace_back(path, "the scene of " + where);
  } else {
    entry.scene = parseScene(value["scene"].dump(), where + ": scene", base.string(),
                             {confinedTo(flags, baseFolder)});
  }
  if (entry.scene) {
    for (const std::string& named : filesNamed(*entry.scene)) {
      entry.inputs.emplace_back(named, "a file the scene of " + where + " reads");
    }
  }
  return entry;
}

Result<std::vector<BatchEntry>> readEntries(const BatchOptions& flags) {
  std::error_code error;
  if (fs::is_directory(flags.input, error)) {
    return folderEntries(flags);
  }
  std::vector<BatchEntry> entries;
  // A regular file of bounded size: a FIFO or a device would block or never end.
  ROTVIZ_TRY(checkInputFile(flags.input, kMaxBatchListBytes, "batch list"));
  std::ifstream file(flags.input, std::ios::binary);
  if (!file) {
    return Error{flags.input + ": cannot open (a .jsonl file or a folder of scenes)"};
  }
  const fs::path base = fs::path(flags.input).parent_path();
  const std::string baseFolder = base.empty() ? "." : base.string();
  int number = 0;
  bool tooLong = false;
  for (std::optional<std::string> next; (next = nextLine(file, kMaxBatchLineBytes, tooLong));) {
    const std::string& line = *next;
    ++number;
    if (tooLong) {
      entries.push_back(BatchEntry{
          flags.input + ":" + std::to_string(number),
          Error{flags.input + ":" + std::to_string(number) + ": longer than the limit of " +
                std::to_string(kMaxBatchLineBytes) + " bytes"},
          "", false});
      continue;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    if (entries.size() >= kMaxBatchEntries) {
      return Error{flags.input + ": more than " + std::to_string(kMaxBatchEntries) +
                   " entries, the limit"};
    }
    entries.push_back(
        lineEntry(flags, flags.input + ":" + std::to_string(number), line, base, baseFolder));
  }
  if (entries.empty()) {
    return Error{flags.input + ": no entries"};
  }
  return entries;
}

// The files an entry writes: its output, and its .pdf_tex with "latex".
std::vector<std::string> filesOf(const BatchEntry& entry) {
  std::vector<std::string> files = {entry.output};
  if (entry.latex) {
    files.push_back(entry.output + "_tex");
  }
  return files;
}

}  // namespace

Result<std::vector<BatchEntry>> readBatch(const BatchOptions& options) {
  std::error_code ignored;
  if (!options.outDir.empty() && fs::exists(options.outDir, ignored) &&
      !fs::is_directory(options.outDir, ignored)) {
    return withContext("--out-dir", Error{options.outDir + ": not a folder"});
  }
  if (!options.confine.empty() && !fs::is_directory(options.confine, ignored)) {
    return withContext("--confine", Error{options.confine + ": not a folder"});
  }
  Result<std::vector<BatchEntry>> read = readEntries(options);
  if (!read) {
    return read.error();
  }
  std::vector<BatchEntry> entries = std::move(read).value();
  if (!options.outDir.empty()) {
    // Made when missing, as other tools make their output folders; after the input was read,
    // so that a wrong input leaves no empty folder behind.
    std::error_code error;
    fs::create_directories(options.outDir, error);
    if (!fs::is_directory(options.outDir)) {
      return withContext("--out-dir",
                         Error{options.outDir + ": cannot make the folder: " + error.message()});
    }
  }
  // Two entries with one output: the later would silently win. Each later one is
  // refused by its line, before anything renders; so is an output whose folder is missing, not
  // writable, or (through a symbolic link) outside where the outputs go.
  const bool list = !fs::is_directory(options.input, ignored);
  const std::string listFolder = fs::path(options.input).parent_path().string();
  const std::string root = !options.outDir.empty() ? options.outDir
                           : listFolder.empty()    ? std::string(".")
                                                   : listFolder;
  // No output over an input of the command: the list, or any line's scene file or its files.
  FileSet inputs;
  if (list) {
    inputs.add(options.input, "the list");
  }
  for (const BatchEntry& entry : entries) {
    for (const auto& [input, what] : entry.inputs) {
      inputs.add(input, what);
    }
  }
  std::map<std::string, std::string> outputs;  // normal absolute path -> the entry that has it
  for (BatchEntry& entry : entries) {
    if (!entry.scene || entry.output.empty()) {
      continue;
    }
    if (Result<void> ok = checkFigureOutput(entry.where + ": output", entry.output); !ok) {
      entry.scene = ok.error();
      continue;
    }
    if (list && !options.allowOutside) {
      if (Result<void> inside = checkInside(entry.output, root); !inside) {
        Error error = withContext(entry.where, withContext("output", inside.error()));
        error.what += " (--allow-outside lets a list write anywhere)";
        entry.scene = error;
        continue;
      }
      entry.root = root;
      entry.contained = fs::path(entry.output).lexically_relative(root).string();
    }
    for (const std::string& file : filesOf(entry)) {
      if (const std::string* input = inputs.find(file)) {
        entry.scene = Error{entry.where + ": output: " + file + " is " + *input +
                            ": it would be overwritten; give another name"};
        break;
      }
      std::error_code error;
      const std::string key = fs::weakly_canonical(fs::absolute(file), error).string();
      const auto [at, fresh] = outputs.emplace(key, entry.where);
      if (!fresh) {
        entry.scene =
            Error{entry.where + ": output: " + file + " is also the output of " + at->second};
        break;
      }
    }
  }
  return entries;
}

std::vector<BatchEntry> entriesOfShard(std::vector<BatchEntry> entries, long long index,
                                       long long count) {
  std::vector<BatchEntry> out;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (static_cast<long long>(k) % count == index) {
      out.push_back(std::move(entries[k]));
    }
  }
  return out;
}

bool entryIsMade(const BatchEntry& entry, const std::string& list) {
  if (!entry.scene) {
    return false;
  }
  std::error_code error;
  const auto timeOf = [&](const std::string& path) {
    return std::filesystem::last_write_time(path, error);
  };
  // The newest of what it reads: a list's lines are read from it, a folder's scenes are their
  // own files (the folder changes with every output written beside them).
  std::filesystem::file_time_type newest = std::filesystem::file_time_type::min();
  if (!std::filesystem::is_directory(list, error)) {
    newest = timeOf(list);
  }
  if (error) {
    return false;
  }
  for (const auto& [path, what] : entry.inputs) {
    const std::filesystem::file_time_type t = timeOf(path);
    if (error) {
      return false;
    }
    newest = std::max(newest, t);
  }
  const std::vector<std::string> outputs = filesOf(entry);
  return std::all_of(outputs.begin(), outputs.end(), [&](const std::string& output) {
    const std::filesystem::file_time_type t = timeOf(output);
    return !error && std::filesystem::is_regular_file(output, error) && !error && t >= newest;
  });
}

}  // namespace rotviz

// Many figures in one process: a .jsonl list of {"scene": FILE or {...}, "output": "FILE.png"}
// lines, or a folder of scene files. Reading a list confines what it names: its scenes to the
// list's folder and each scene's files to the scene's own (or all to `confine`), its outputs to
// `outDir` or the list's folder (unless `allowOutside`), symbolic links followed.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/scene_file.hpp"

namespace rotviz {

inline constexpr std::size_t kMaxBatchEntries = 100000;
// A list is a regular file of at most kMaxBatchListBytes, each line at most kMaxBatchLineBytes
// (a scene file's limit and room for its output's name), read a line at a time.
inline constexpr std::uintmax_t kMaxBatchListBytes = 256u << 20;
inline constexpr std::size_t kMaxBatchLineBytes = kMaxSceneFileBytes + (64u << 10);

struct BatchOptions {
  std::string input;    // the .jsonl file or the folder of scenes
  std::string outDir;   // where outputs go (made when missing); empty: as described above
  std::string confine;  // where scenes and their files must lie; empty: as described above
  bool allowOutside = false;
};

// One figure to make: the scene (read and validated, or why not: the error names the line) and
// where it goes.
struct BatchEntry {
  std::string where;  // "list.jsonl:3" or the scene file, for messages
  Result<SceneFile> scene = Error{""};
  std::string output;
  bool latex = false;  // "latex": true: a PDF's labels as LaTeX, in OUTPUT_tex (render --latex)
  // The files it reads, each with what it is to the entry: its scene's file (when it is one)
  // and the files the scene names.
  std::vector<std::pair<std::string, std::string>> inputs{};
  // When the output must stay inside where outputs go (a list without --allow-outside): that
  // folder, and the output relative to it, for HeldFolder (the write goes through the folder
  // opened then, not through the path checked before anything rendered).
  std::string root{};
  std::string contained{};
};

// Every entry, each checked before anything renders: its scene read, its output a writable
// .png inside where outputs go, no other entry's output and none of the command's inputs (the
// list, any entry's scene file or the files it names). An entry that fails carries its error; the
// whole fails only when the input cannot be read at all (the error names the option or input).
// Makes outDir when it is missing, once the input was read.
Result<std::vector<BatchEntry>> readBatch(const BatchOptions& options);

// The entries of one shard of the list (frames.hpp's Shard): the k-th entry (from 0, in the
// list's order, or the folder's sorted) when k % count == index. Every shard of one count reads
// the same list, so together they render each entry once.
std::vector<BatchEntry> entriesOfShard(std::vector<BatchEntry> entries, long long index,
                                       long long count);

// Whether an entry is made already, for batch --resume: its output (and its .pdf_tex with
// "latex") exists and is no older than `list` (the input: a list, or a folder of scenes, which
// counts for nothing) and every file the entry reads. Outputs are
// written whole (a temporary renamed over the name), so one that exists is complete; one older
// than an input was made from other inputs.
bool entryIsMade(const BatchEntry& entry, const std::string& list);

}  // namespace rotviz

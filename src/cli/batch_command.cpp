#include "batch_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "environment.hpp"
#include "figure_flags.hpp"
#include "rotviz/pipeline/animate.hpp"
#include "rotviz/pipeline/batch.hpp"
#include "rotviz/pipeline/frames.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/still.hpp"
#include "rotviz/pipeline/terminal.hpp"
#include "rotviz/render/vector.hpp"

namespace rotviz::cli {
namespace {

struct BatchFlags {
  std::string input;
  std::string outDir;
  std::string confine;  // where scenes and their files must lie (default: each scene's folder)
  bool allowOutside = false;  // outputs anywhere
  bool quiet = false;
  std::string backend;  // --backend
  std::string shard;    // --shard
  bool resume = false;  // --resume
};

int runBatch(const BatchFlags& flags) {
  const auto start = std::chrono::steady_clock::now();
  Result<render::Backend> backend = chooseBackend(flags.backend);
  if (!backend) {
    return fail(backend.error());
  }
  const Result<std::optional<long long>> creationTime = creationTimeFromEnvironment();
  if (!creationTime) {
    return fail(creationTime.error());
  }
  const Result<Shard> shard = parseShard(flags.shard, processEnvironment);
  if (!shard) {
    return fail(shard.error());
  }
  Result<std::vector<BatchEntry>> read =
      readBatch(BatchOptions{flags.input, flags.outDir, flags.confine, flags.allowOutside});
  if (!read) {
    return fail(read.error());
  }
  const std::size_t listed = read->size();
  std::vector<BatchEntry> entries =
      entriesOfShard(std::move(read).value(), shard->index, shard->count);
  std::size_t madeAlready = 0;
  if (flags.resume) {
    madeAlready = static_cast<std::size_t>(std::erase_if(
        entries, [&](const BatchEntry& entry) { return entryIsMade(entry, flags.input); }));
  }
  // PDF, SVG, HTML and glTF figures are drawn without GL: a list of only those needs no context.
  const bool anyPng = std::any_of(entries.begin(), entries.end(), [](const BatchEntry& entry) {
    return drawsWithGl(entry.output);
  });
  Result<GlStack> made = anyPng ? createGlStack(*backend) : Result<GlStack>(GlStack{});
  if (!made) {
    return fail(made.error());
  }
  GlStack gl = std::move(made).value();
  if (gl.context && !gl.context->fallback().empty()) {
    std::cerr << "rotviz: warning: " << terminalSafe(gl.context->fallback()) << "\n";
  }
  MeshStore meshes(meshLimitsFromEnvironment());  // a mesh that many entries name is read once
  int failed = 0;
  for (const BatchEntry& entry : entries) {
    const auto problem = [&](const Error& error) {
      std::cerr << "rotviz: " << terminalSafe(error.message()) << "\n";
      ++failed;
    };
    if (!entry.scene) {
      problem(entry.scene.error());
      continue;
    }
    Result<ResolvedScene> resolving = resolveScene(&*entry.scene, Overrides{}, meshes);
    if (!resolving) {
      // A scene given in the line is named by the line already (withContext names it once).
      problem(withContext(entry.where, resolving.error()));
      continue;
    }
    ResolvedScene scene = std::move(resolving).value();
    scene.creationTime = *creationTime;
    std::vector<std::string> warnings = figureWarnings(scene);
    if (std::string stale = staleTexWarning(StillFiles{entry.output, "", entry.latex});
        !stale.empty()) {
      warnings.push_back(std::move(stale));
    }
    for (const std::string& warning : warnings) {
      std::cerr << terminalSafe(entry.where) << ": rotviz: warning: " << terminalSafe(warning)
                << "\n";
    }
    // An output that must stay inside where outputs go is written through its folder opened
    // now, one folder at a time without following a symbolic link: a folder swapped for a link
    // while earlier lines rendered cannot take the write elsewhere.
    std::string output = entry.output;
    std::optional<HeldFolder> held;
    if (!entry.contained.empty()) {
      const std::filesystem::path relative(entry.contained);
      Result<HeldFolder> opened =
          HeldFolder::open(entry.where + ": output", entry.root, relative.parent_path().string());
      if (!opened) {
        problem(opened.error());
        continue;
      }
      held.emplace(std::move(opened).value());
      output = held->path() + "/" + relative.filename().string();
    }
    // A PDF's or SVG's raster layer is drawn on the batch's context when it has one (a context
    // made for it would leave the batch's no longer current).
    Result<WrittenStill> written =
        writeStill(scene, StillFiles{output, "", entry.latex}, &gl, false);
    if (!written) {
      problem(withContext(entry.where, held ? held->shown(written.error()) : written.error()));
      continue;
    }
    if (const std::string warning = samplesWarning(scene.render.samples, written->samples,
                                                   scene.render.width, scene.render.height);
        drawsWithGl(entry.output) && !warning.empty()) {
      std::cerr << terminalSafe(entry.where) << ": " << warning << "\n";
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int total = static_cast<int>(entries.size());
  if (!flags.quiet || failed > 0) {
    std::string of;  // what the run left to others, or found made
    if (shard->count > 1) {
      of += " (shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) +
            " of the " + std::to_string(listed) + " figures listed)";
    }
    if (flags.resume) {
      of += ", " + std::to_string(madeAlready) + " made already";
    }
    std::fprintf(stderr, "rotviz: batch: %d of %d figures rendered in %.2f s%s%s\n", total - failed,
                 total, seconds, of.c_str(),
                 failed > 0 ? (", " + std::to_string(failed) + " failed").c_str() : "");
  }
  return failed > 0 ? 2 : 0;
}

// batch's options, on its subcommand and into its flags.
void addBatchFlags(CLI::App& batch, BatchFlags& flags) {
  addOptions(
      batch,
      {{"input", &flags.input, "the .jsonl file or the folder of scenes", "FILE.jsonl|FOLDER"},
       {"--out-dir", &flags.outDir,
        "where the PNGs go, made if missing (default: as given, or "
        "beside the scenes of a folder)",
        "DIR"},
       {"--confine", &flags.confine,
        "scenes and the files they name must lie inside DIR (default: a list's "
        "scenes inside its folder, each scene's files inside the scene's folder; "
        "symbolic links followed)",
        "DIR"},
       {"--allow-outside", &flags.allowOutside,
        "let a list's outputs be absolute, contain .. or leave --out-dir (or the "
        "list's folder)"},
       {"--quiet", &flags.quiet, "no summary line unless something failed"},
       {"--shard", &flags.shard,
        "render only every N-th figure of the list from I (the list's k-th when k % N "
        "== I); auto: I and N from a Slurm job array (SLURM_ARRAY_TASK_ID, "
        "SLURM_ARRAY_TASK_COUNT); auto/N: I from it or from a Kubernetes Indexed Job "
        "(JOB_COMPLETION_INDEX)",
        "I/N|auto|auto/N"},
       {"--resume", &flags.resume,
        "skip the figures already made: each whose output (and .pdf_tex) exists and is "
        "no older than the list and every file it reads (a stopped run goes on)"}})
      .front()
      ->required();
  addBackendFlag(batch, flags.backend);
}

}  // namespace

std::function<int()> addBatchCommand(CLI::App& app) {
  return addCommand<BatchFlags>(
      app, "batch",
      "Render many figures in one process: a .jsonl file of {\"scene\": FILE or {...}, "
      "\"output\": \"FILE.png|.pdf|.svg\"} lines (outputs relative to --out-dir or the list's "
      "folder), "
      "or a folder of scene files",
      addBatchFlags, runBatch);
}

}  // namespace rotviz::cli

#include "animate_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "figure_flags.hpp"
#include "render_command.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/image/temporaries.hpp"
#include "rotviz/pipeline/frames.hpp"
#include "rotviz/pipeline/json_writer.hpp"
#include "rotviz/pipeline/panels.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/values.hpp"
#include "terminal.hpp"

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX, for posix_spawn

namespace rotviz::cli {
namespace {

struct AnimateFlags {
  FigureFlags figure;
  std::string output;
  int frames = 60;
  double fps = 30.0;
  int holdStart = 0;
  int holdEnd = 0;
  std::string easing = "linear";
  bool loop = false;
  double orbitDeg = 0.0;
  std::string range;
  std::string shard;
  std::string video;
  bool quiet = false;
  bool resume = false;
  CLI::Option* framesOption = nullptr;
  CLI::Option* fpsOption = nullptr;
  CLI::Option* holdStartOption = nullptr;
  CLI::Option* holdEndOption = nullptr;
  CLI::Option* easingOption = nullptr;
  CLI::Option* loopOption = nullptr;
  CLI::Option* orbitOption = nullptr;
};

// The animation's values: a flag given, else the scene file's, else the default.
struct AnimationValues {
  Timeline timeline;
  double fps = 30.0;
  double orbitDeg = 0.0;
};

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Frames rendered on this thread are encoded and written on worker threads while the next one
// renders. Image buffers go round between the two (fresh pages are slow to touch): at most
// `buffers` frames are in flight. The first write error stops the run.
class FrameWriter {
 public:
  FrameWriter(int workers, int buffers, image::PngCompression compression)
      : compression_(compression) {
    for (int k = 0; k < buffers; ++k) {
      free_.push_back(std::make_unique<render::RenderedImage>());
    }
    for (int k = 0; k < workers; ++k) {
      threads_.emplace_back([this] { work(); });
    }
  }
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  ~FrameWriter() { finish(); }

  // A buffer to render into; waits while all are in flight.
  std::unique_ptr<render::RenderedImage> take() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !free_.empty(); });
    std::unique_ptr<render::RenderedImage> buffer = std::move(free_.back());
    free_.pop_back();
    return buffer;
  }

  void write(int index, std::unique_ptr<render::RenderedImage> frame, std::string path) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(Job{index, std::move(frame), std::move(path)});
    }
    changed_.notify_all();
  }

  // Waits for the frames queued so far to be written, then stops the workers.
  void finish() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    for (std::thread& t : threads_) {
      if (t.joinable()) {
        t.join();
      }
    }
  }

  [[nodiscard]] int written() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return written_;
  }
  [[nodiscard]] std::string error() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 private:
  struct Job {
    int index = 0;
    std::unique_ptr<render::RenderedImage> frame;
    std::string path;
  };

  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) {
          return;
        }
        job = std::move(jobs_.front());
        jobs_.pop_front();
        if (!error_.empty() && job.index > errorIndex_) {
          free_.push_back(std::move(job.frame));  // after a failure, nothing more is written
          changed_.notify_all();
          continue;
        }
      }
      const image::Status status = image::writePng(job.frame->image, job.path, compression_);
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        // The first frame in order that failed (workers finish out of order).
        if (!status && (error_.empty() || job.index < errorIndex_)) {
          error_ = "frame " + std::to_string(job.index) + ": " + status.error;
          errorIndex_ = job.index;
        } else if (status) {
          ++written_;
        }
        free_.push_back(std::move(job.frame));
      }
      changed_.notify_all();
    }
  }

  image::PngCompression compression_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::unique_ptr<render::RenderedImage>> free_;
  std::deque<Job> jobs_;
  std::vector<std::thread> threads_;
  bool stopping_ = false;
  int written_ = 0;
  std::string error_;
  int errorIndex_ = 0;
};

// The progress line on a terminal: frames done/total, frames per second, time left.
class Progress {
 public:
  Progress(bool enabled, int total) : enabled_(enabled), total_(total), start_(Clock::now()) {}

  void update(int done) {
    if (!enabled_) {
      return;
    }
    const auto now = Clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) {
      return;
    }
    last_ = now;
    const double elapsed = secondsSince(start_);
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double left = rate > 0.0 ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\rrotviz: frame %d/%d  %.1f frames/s  %.1f s left   ", done, total_, rate,
                 left);
    std::fflush(stderr);
    shown_ = true;
  }
  void end() {
    if (shown_) {
      std::fputc('\n', stderr);
    }
  }

 private:
  bool enabled_;
  int total_;
  Clock::time_point start_;
  Clock::time_point last_{};
  bool shown_ = false;
};

// The ffmpeg executable on PATH, or empty.
std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string list = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t colon = std::min(list.find(':', start), list.size());
    const std::string folder = list.substr(start, colon - start);
    std::string candidate = (folder.empty() ? "." : folder) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = colon + 1;
  }
  return {};
}

struct VideoFormat {
  std::string muxer;
  std::vector<std::string> codec;
};

Result<VideoFormat> videoFormat(const std::string& file) {
  const std::string ext = std::filesystem::path(file).extension().string();
  // yuv420p (what ordinary players open) needs even sides: pad by one pixel when odd.
  const std::string even = "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  if (ext == ".mp4") {
    return VideoFormat{"mp4",
                       {"-vf", even, "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18",
                        "-movflags", "+faststart"}};
  }
  if (ext == ".webm") {
    return VideoFormat{
        "webm",
        {"-vf", even, "-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-b:v", "0", "-crf", "30"}};
  }
  if (ext == ".gif") {
    return VideoFormat{"gif", {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"}};
  }
  return Error{"--video: " + file + ": expected a .mp4, .webm or .gif file"};
}

// Runs ffmpeg on the written frames into a temporary file beside `file`, renamed when complete.
Result<bool> assembleVideo(const std::string& ffmpeg, const FramePattern& pattern, double fps,
                           const std::string& file) {
  Result<VideoFormat> format = videoFormat(file);
  if (!format) {
    return format.error();
  }
  // Beside the video, its name cut short where it would pass the 255-byte limit of a name.
  const std::filesystem::path target = file;
  const std::string suffix = ".tmp-" + std::to_string(::getpid());
  const std::string name = target.filename().string();
  const std::string temporary =
      (target.parent_path() / (name.substr(0, std::min(name.size(), 255 - suffix.size())) + suffix))
          .string();
  char fpsText[32];
  std::snprintf(fpsText, sizeof fpsText, "%.17g", fps);
  std::vector<std::string> args = {
      ffmpeg,       "-hide_banner", "-loglevel",     "error", "-nostdin", "-y",
      "-framerate", fpsText,        "-start_number", "0",     "-i",       pattern.ffmpegPattern()};
  args.insert(args.end(), format->codec.begin(), format->codec.end());
  args.insert(args.end(), {"-f", format->muxer, temporary});
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  // ffmpeg's messages come through a pipe: at -loglevel error any message is an error (a full
  // disk is reported, yet ffmpeg may exit 0 and leave a broken file).
  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0) {
    return Error{"--video: cannot run " + ffmpeg + ": " + std::strerror(errno)};
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDERR_FILENO);
  // ffmpeg gets the signals rotviz's threads block (its signal thread takes them).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  image::addTemporary(temporary);
  pid_t pid = 0;
  const int spawned =
      posix_spawn(&pid, ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(pipeFds[1]);
  if (spawned != 0) {
    ::close(pipeFds[0]);
    image::dropTemporary(temporary);
    return Error{"--video: cannot run " + ffmpeg};
  }
  image::addChild(pid);
  std::string said;
  char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(pipeFds[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) {
      continue;
    }
    if (got <= 0) {
      break;
    }
    if (said.size() < 65536) {
      said.append(buffer, static_cast<std::size_t>(got));
    }
  }
  ::close(pipeFds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  image::dropChild(pid);
  std::error_code sized;
  const bool written = std::filesystem::file_size(temporary, sized) > 0 && !sized;
  const bool exited = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!exited || !said.empty() || !written) {
    std::filesystem::remove(temporary, sized);
    image::dropTemporary(temporary);
    const std::string first = said.substr(0, said.find('\n'));
    const std::string why =
        !first.empty() ? "ffmpeg: " + std::string(leadingCharacters(first, 200))
        : !exited
            ? "ffmpeg failed (" +
                  (WIFSIGNALED(status) ? std::string(strsignal(WTERMSIG(status)))
                                       : "exit status " + std::to_string(WEXITSTATUS(status))) +
                  ")"
            : "ffmpeg wrote no video";
    return Error{"--video: " + file + ": " + why + "; no video was written"};
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, sized);
  }
  image::dropTemporary(temporary);
  if (error) {
    return Error{"--video: " + file +
                 ": cannot rename the finished file into place: " + error.message()};
  }
  return true;
}

// One figure of a frame: the whole frame, or a panel of a multi-panel scene.
struct FramePart {
  ResolvedScene in;     // sized to `box`
  Eigen::Vector4i box;  // where it goes in the frame: x, y, w, h
  std::optional<render::SequencePlan> plan;
};

// How the frames are put together: one part filling the frame (drawn straight into it), or
// parts pasted into a backdrop that holds the background and the titles (a titled scene: the
// title's band over the figure, as `rotviz render` draws it; a multi-panel scene: its grid).
struct FrameLayout {
  std::vector<FramePart> parts;
  image::Image backdrop;          // empty: one part fills the frame
  int titleHeight = 0;            // a titled single figure's band
  std::optional<PanelGrid> grid;  // a multi-panel scene's (none for one figure)
};

struct ManifestPart {
  Eigen::Matrix4d view;
  Eigen::Matrix4d projection;
  std::map<std::string, render::Anchor> anchors;  // in the whole frame's pixels
};

struct ManifestFrame {
  int index;
  double t;
  std::string file;
  std::vector<ManifestPart> parts;
};

std::string manifestJson(const AnimateFlags& flags, const ResolvedScene& in,
                         const AnimationValues& values, const FrameLayout& layout,
                         const std::vector<ManifestFrame>& frames) {
  const Timeline& timeline = values.timeline;
  JsonWriter json;
  json.beginObject();
  json.key("pattern").string(flags.output);
  json.key("width").integer(in.render.width);
  json.key("height").integer(in.render.height);
  json.key("fps").number(values.fps);
  json.key("frame_count").integer(timeline.totalFrames());
  json.key("motion_frames").integer(timeline.motionFrames);
  json.key("hold_start").integer(timeline.holdStart);
  json.key("hold_end").integer(timeline.holdEnd);
  json.key("easing").string(timeline.easing == Easing::Smooth ? "smooth" : "linear");
  json.key("loop").boolean(timeline.loop);
  json.key("orbit_deg").number(values.orbitDeg);
  if (layout.grid) {
    writeGridTitle(json, in, *layout.grid);
    json.key("panels").beginArray();
    for (std::size_t i = 0; i < layout.parts.size(); ++i) {
      json.beginObject();
      json.key("index").integer(static_cast<long long>(i));
      json.key("title").string(in.scene->panels[i].title);
      json.key("box").vector(layout.parts[i].box.cast<double>());
      json.endObject();
    }
    json.endArray();
  } else {
    if (layout.titleHeight > 0) {
      // view and projection map onto the figure's box; anchors are in the whole frame's pixels.
      json.key("title").string(in.scene->title);
      json.key("title_box").vector(Eigen::Vector4d(0, 0, in.render.width, layout.titleHeight));
      json.key("figure_box").vector(layout.parts.front().box.cast<double>());
    }
    // The first frame's camera (every frame's, unless the camera orbits).
    json.key("view").matrixRows(frames.front().parts.front().view);
    json.key("projection").matrixRows(frames.front().parts.front().projection);
  }
  json.key("frames").beginArray();
  for (const ManifestFrame& f : frames) {
    json.beginObject();
    json.key("index").integer(f.index);
    json.key("t").number(f.t);
    json.key("file").string(f.file);
    const auto writePart = [&json](const ManifestPart& part) {
      json.key("view").matrixRows(part.view);
      json.key("projection").matrixRows(part.projection);
      json.key("anchors");
      writeAnchors(json, part.anchors);
    };
    if (layout.grid) {
      json.key("panels").beginArray();
      for (std::size_t i = 0; i < f.parts.size(); ++i) {
        json.beginObject();
        json.key("index").integer(static_cast<long long>(i));
        writePart(f.parts[i]);
        json.endObject();
      }
      json.endArray();
    } else {
      writePart(f.parts.front());
    }
    json.endObject();
  }
  json.endArray();
  json.endObject();
  return json.str() + "\n";
}

// The parts of the frames and the backdrop they go into (see FrameLayout).
Result<FrameLayout> frameLayout(const ResolvedScene& in, render::Renderer& renderer) {
  FrameLayout layout;
  const int width = in.render.width;
  const int height = in.render.height;
  if (in.scene && !in.scene->panels.empty()) {
    Result<PanelFigure> prepared = preparePanels(in, renderer);
    if (!prepared) {
      return prepared.error();
    }
    PanelFigure figure = std::move(prepared).value();
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
      layout.parts.push_back(
          FramePart{std::move(figure.panels[i]), figure.grid.figureBox(static_cast<int>(i)), {}});
    }
    layout.backdrop = std::move(figure.backdrop);
    layout.grid = figure.grid;
    return layout;
  }
  FramePart whole{in, {0, 0, width, height}, {}};
  if (in.scene && !in.scene->title.empty()) {
    const int band = titleBandHeight(height);
    if (height - band < 32) {
      return Error{"--size: " + std::to_string(width) + "x" + std::to_string(height) +
                   " leaves no room for the figure under its title (it needs at least " +
                   std::to_string(band + 32) + " rows)"};
    }
    Result<image::Image> text =
        renderer.renderText(in.scene->title, width, band, 0.6 * band,
                            paletteFor(in.figure.theme).arc, in.render.background);
    if (!text) {
      return Error{"--scene: " + in.scene->name + ": title: " + text.error().message};
    }
    // The band over the figure's box; the box is drawn over in every frame.
    layout.backdrop = image::Image(width, height);
    paste(layout.backdrop, *text, 0, 0);
    layout.titleHeight = band;
    whole.box = {0, band, width, height - band};
    whole.in.render.height = height - band;
  }
  layout.parts.push_back(std::move(whole));
  return layout;
}

const char* getEnvironment(const char* name) {
  return std::getenv(name);
}

int runAnimate(const AnimateFlags& flags) {
  const auto start = Clock::now();
  Result<ResolvedScene> resolved = flags.figure.resolve();
  if (!resolved) {
    return fail(resolved.error().message);
  }
  ResolvedScene in = std::move(resolved).value();
  if (!in.compressionGiven) {
    in.compression = image::PngCompression::Fast;  // encoding competes with rendering
  }
  const SceneFile::Animation fromFile = in.scene ? in.scene->animation : SceneFile::Animation{};
  const auto given = [](const CLI::Option* option) { return option->count() > 0; };
  AnimationValues values;
  Timeline& timeline = values.timeline;
  timeline.motionFrames =
      given(flags.framesOption) ? flags.frames : fromFile.frames.value_or(flags.frames);
  timeline.holdStart =
      given(flags.holdStartOption) ? flags.holdStart : fromFile.holdStart.value_or(flags.holdStart);
  timeline.holdEnd =
      given(flags.holdEndOption) ? flags.holdEnd : fromFile.holdEnd.value_or(flags.holdEnd);
  timeline.loop = given(flags.loopOption) ? flags.loop : fromFile.loop.value_or(flags.loop);
  values.fps = given(flags.fpsOption) ? flags.fps : fromFile.fps.value_or(flags.fps);
  values.orbitDeg =
      given(flags.orbitOption) ? flags.orbitDeg : fromFile.orbitDeg.value_or(flags.orbitDeg);
  for (const auto& [option, value] : {std::pair{option::kFrames, timeline.motionFrames},
                                      std::pair{option::kHoldStart, timeline.holdStart},
                                      std::pair{option::kHoldEnd, timeline.holdEnd}}) {
    if (Result<double> ok = checkRange(option, value); !ok) {
      return fail(std::string(option.flag) + ": " + ok.error().message);
    }
  }
  if (Result<bool> ok = timeline.validate(); !ok) {
    return fail("--frames: " + ok.error().message);
  }
  if (given(flags.easingOption) || !fromFile.easing) {
    Result<Easing> easing = parseEasing(flags.easing);
    if (!easing) {
      return fail("--easing: " + easing.error().message);
    }
    timeline.easing = *easing;
  } else {
    timeline.easing = *fromFile.easing;
  }
  for (const auto& [option, value] :
       {std::pair{option::kFps, values.fps}, std::pair{option::kOrbit, values.orbitDeg}}) {
    if (Result<double> ok = checkRange(option, value); !ok) {
      return fail(std::string(option.flag) + ": " + ok.error().message);
    }
  }
  if (flags.figure.printScene) {
    SceneFile::Animation printed;
    printed.frames = timeline.motionFrames;
    printed.fps = values.fps;
    printed.holdStart = timeline.holdStart;
    printed.holdEnd = timeline.holdEnd;
    printed.easing = timeline.easing;
    printed.loop = timeline.loop;
    printed.orbitDeg = values.orbitDeg;
    Result<std::string> text = printScene(in, printed);
    if (!text) {
      return fail(text.error().message);
    }
    std::cout << *text;
    return 0;
  }
  if (flags.output.empty()) {
    return fail("-o: a frame file pattern is required, e.g. -o 'out/frame_%04d.png'");
  }
  const int total = timeline.totalFrames();
  Result<FramePattern> pattern = FramePattern::parse(flags.output, total);
  if (!pattern) {
    return fail("-o: " + pattern.error().message);
  }
  if (Result<bool> ok = checkImageOutput("-o", pattern->name(0)); !ok) {
    return fail(ok.error().message);
  }
  Result<FrameSelection> selection = selectFrames(total, flags.range, flags.shard, getEnvironment);
  if (!selection) {
    return fail(selection.error().message);
  }
  // Outputs never overwrite inputs or frames (17.12): the manifest and the video are neither a
  // frame of the sequence, nor the scene or the mesh, nor each other.
  const auto normal = [](const std::string& path) {
    return std::filesystem::absolute(path).lexically_normal();
  };
  for (const auto& [flag, output] :
       {std::pair<std::string, std::string>{"--manifest", in.manifest}, {"--video", flags.video}}) {
    if (output.empty()) {
      continue;
    }
    const std::filesystem::path target = normal(output);
    for (int k = 0; k < total; ++k) {
      if (normal(pattern->name(k)) == target || sameFile(output, pattern->name(k))) {
        return fail(flag + ": " + output + " is frame " + std::to_string(k) +
                    " of -o: it would be overwritten; give another name");
      }
    }
    for (const auto& [inFlag, input] :
         {std::pair<std::string, std::string>{"--scene", in.scene ? in.scene->name : ""},
          {"--mesh", in.figure.mesh ? in.figure.mesh->source : ""}}) {
      if (Result<bool> ok = checkNotSame(flag, output, inFlag, input); !ok) {
        return fail(ok.error().message);
      }
    }
  }
  if (Result<bool> ok = checkNotSame("--video", flags.video, "--manifest", in.manifest); !ok) {
    return fail(ok.error().message);
  }
  std::string ffmpeg;
  if (!flags.video.empty()) {
    if (!selection->whole) {
      return fail("--video: needs the whole sequence; assemble the shards' frames afterwards");
    }
    if (Result<VideoFormat> format = videoFormat(flags.video); !format) {
      return fail(format.error().message);
    }
    if (Result<bool> ok = checkOutputFolder("--video", flags.video); !ok) {
      return fail(ok.error().message);
    }
    ffmpeg = findOnPath("ffmpeg");
  }

  if (flags.resume && !in.manifest.empty()) {
    return fail(
        "--resume: not with --manifest, which needs every frame drawn; make the "
        "manifest with a run of its own");
  }
  // One run at a time writes these frames; what a killed run left half-written goes first.
  Result<PatternLock> lock = PatternLock::take(*pattern, *selection);
  if (!lock) {
    return fail(lock.error().message);
  }
  removeStaleTemporaries(*pattern, *selection);

  Result<std::string> inputs = inputsHash(in);
  if (!inputs) {
    return fail(inputs.error().message);
  }
  Result<GlStack> gl = createGlStack();
  if (!gl) {
    return fail(gl.error().message);
  }
  render::GlContext& context = *gl->context;
  render::Renderer& renderer = *gl->renderer;
  Result<FrameLayout> framed = frameLayout(in, renderer);
  if (!framed) {
    return fail(framed.error().message);
  }
  FrameLayout layout = std::move(framed).value();
  // What a frame's PNG says of how it was made: the stack, the inputs, the frame.
  const auto fingerprintOf = [&](int k) {
    char extra[160];
    std::snprintf(extra, sizeof extra, "frame %d of %d, t %.17g, orbit %.17g", k, total,
                  timeline.parameter(k), values.orbitDeg);
    return stackFingerprint(context, *inputs, extra);
  };
  std::vector<int> frames = selection->frames;
  if (flags.resume) {
    const int width = layout.backdrop.rgba.empty() ? in.render.width : layout.backdrop.width;
    const int height = layout.backdrop.rgba.empty() ? in.render.height : layout.backdrop.height;
    std::erase_if(frames, [&](int k) {
      image::Image done;
      return image::readPng(pattern->name(k), &done).ok() && done.width == width &&
             done.height == height && done.text == fingerprintOf(k);
    });
  }

  // Each part's figures and cameras: each depends only on the frame's index and the inputs.
  const auto figureAt = [&](const FramePart& part, int k) {
    return sceneFrame(part.in, timeline.parameter(k));
  };
  const auto cameraAt = [&](const FramePart& part, int k) {
    render::Camera camera = part.in.render.camera;
    const double orbit = values.orbitDeg * timeline.progress(k);
    camera.azimuthDeg += orbit;
    if (camera.eye) {
      // An explicit camera orbits about the vertical through its target.
      const Eigen::Vector3d offset = *camera.eye - camera.target;
      camera.eye =
          camera.target +
          Eigen::AngleAxisd(orbit * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()) * offset;
    }
    return camera;
  };
  for (std::size_t i = 0; i < layout.parts.size(); ++i) {
    FramePart& part = layout.parts[i];
    Result<render::SequencePlan> plan = renderer.plan(
        total, [&](int k) { return figureAt(part, k); }, [&](int k) { return cameraAt(part, k); },
        part.in.render, frames.empty() ? selection->frames : frames);
    if (!plan) {
      return fail(layout.grid ? "--scene: " + in.scene->name + ": panels[" + std::to_string(i) +
                                    "]: " + plan.error().message
                              : plan.error().message);
    }
    part.plan = std::move(plan).value();
  }
  const double planned = secondsSince(start);
  for (const FramePart& part : layout.parts) {
    if (const std::string warning = samplesWarning(part.in.render.samples, part.plan->samples(),
                                                   part.in.render.width, part.in.render.height);
        !warning.empty()) {
      std::cerr << warning << "\n";
      break;
    }
  }

  const int count = static_cast<int>(frames.size());
  const int workers = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1,
                                 std::max(1, std::min(8, count)));
  FrameWriter writer(workers, workers + 2, in.compression);
  Progress progress(!flags.quiet && ::isatty(STDERR_FILENO) != 0, count);
  std::vector<ManifestFrame> manifest;
  std::string error;
  render::RenderedImage drawn;  // a part's picture, before it is pasted into the frame
  for (const int k : frames) {
    if (std::string failed = writer.error(); !failed.empty()) {
      break;
    }
    std::unique_ptr<render::RenderedImage> frame = writer.take();
    const double t = timeline.parameter(k);
    ManifestFrame entry{k, t, pattern->name(k), {}};
    if (!layout.backdrop.rgba.empty()) {
      frame->image.width = layout.backdrop.width;
      frame->image.height = layout.backdrop.height;
      frame->image.rgba = layout.backdrop.rgba;  // reuses the buffer's memory once it is sized
    }
    for (std::size_t i = 0; i < layout.parts.size(); ++i) {
      const FramePart& part = layout.parts[i];
      render::RenderedImage& target = layout.backdrop.rgba.empty() ? *frame : drawn;
      if (Result<bool> ok = renderer.renderFrame(*part.plan, k, figureAt(part, k), target); !ok) {
        error = "frame " + std::to_string(k) +
                (layout.grid ? ", panel " + std::to_string(i) : std::string()) + ": " +
                ok.error().message;
        break;
      }
      if (&target == &drawn) {
        paste(frame->image, drawn.image, part.box[0], part.box[1]);
      }
      if (!in.manifest.empty()) {
        entry.parts.push_back(ManifestPart{target.view, target.projection,
                                           movedAnchors(target.anchors, part.box[0], part.box[1])});
      }
    }
    if (!error.empty()) {
      break;
    }
    frame->image.text = fingerprintOf(k);
    if (!in.manifest.empty()) {
      manifest.push_back(std::move(entry));
    }
    writer.write(k, std::move(frame), pattern->name(k));
    progress.update(writer.written());
  }
  writer.finish();
  progress.update(writer.written());
  progress.end();
  if (error.empty()) {
    error = writer.error();
  }
  if (!error.empty()) {
    const int written = writer.written();
    return fail("-o: " + error +
                (written == 0 ? std::string(" (no frame was written)")
                              : " (the " + std::to_string(written) +
                                    " frames written before it are complete)"));
  }
  if (!in.manifest.empty()) {
    const std::string json = manifestJson(flags, in, values, layout, manifest);
    if (const image::Status status =
            image::writeFileAtomically(in.manifest, json.data(), json.size());
        !status) {
      return fail("--manifest: " + status.error);
    }
  }
  const double seconds = secondsSince(start);
  if (!flags.quiet) {
    const int kept = static_cast<int>(selection->frames.size()) - count;
    std::fprintf(stderr, "rotviz: wrote %d frame%s (%dx%d) to %s in %.2f s (%.1f frames/s)%s\n",
                 count, count == 1 ? "" : "s", in.render.width, in.render.height,
                 terminalSafe(flags.output).c_str(), seconds,
                 count / std::max(seconds - planned, 1e-9),
                 kept > 0 ? (", " + std::to_string(kept) + " already written").c_str() : "");
  }
  if (flags.figure.verbose) {
    std::fprintf(stderr, "rotviz: context, shaders and plan %.1f ms, frames %.1f ms\n",
                 planned * 1e3, (seconds - planned) * 1e3);
  }
  if (!flags.video.empty()) {
    if (ffmpeg.empty()) {
      return fail("--video: ffmpeg is not on PATH, so " + flags.video +
                  " was not made (the PNG frames were written); install it, e.g. "
                  "`sudo apt-get install ffmpeg` on Debian, and run again");
    }
    if (Result<bool> ok = assembleVideo(ffmpeg, *pattern, values.fps, flags.video); !ok) {
      return fail(ok.error().message);
    }
    if (!flags.quiet) {
      std::fprintf(stderr, "rotviz: wrote %s\n", terminalSafe(flags.video).c_str());
    }
  }
  return 0;
}

// --video without -o: the frames go to a private folder beside nothing of the user's (under
// TMPDIR), removed once the video is made or the run fails; without ffmpeg nothing is rendered.
int runAnimateOrVideo(const AnimateFlags& flags) {
  if (!flags.output.empty() || flags.video.empty() || flags.figure.printScene) {
    return runAnimate(flags);
  }
  if (findOnPath("ffmpeg").empty()) {
    return fail("--video: ffmpeg is not on PATH, so " + flags.video +
                " cannot be made; install it, e.g. `sudo apt-get install ffmpeg` on Debian (or "
                "give -o to write the PNG frames alone)");
  }
  const char* tmp = std::getenv("TMPDIR");
  std::string folder =
      std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/rotviz-frames-XXXXXX";
  if (::mkdtemp(folder.data()) == nullptr) {
    return fail("--video: cannot make a temporary folder for the frames in " +
                std::filesystem::path(folder).parent_path().string() + ": " + std::strerror(errno));
  }
  image::addTemporary(folder);  // removed on SIGTERM and SIGINT too
  AnimateFlags withFrames = flags;
  withFrames.output = folder + "/frame_%06d.png";
  const int status = runAnimate(withFrames);
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  image::dropTemporary(folder);
  return status;
}

}  // namespace

std::function<int()> addAnimateCommand(CLI::App& app) {
  auto flags = std::make_shared<AnimateFlags>();
  CLI::App* animate = app.add_subcommand(
      "animate",
      "Write the motion from the identity to the rotation as a PNG sequence (and a video)");
  animate
      ->add_option("-o,--output", flags->output,
                   "frame file pattern: %04d (printf) or #### (Blender) for the frame number "
                   "(without it, --video alone makes the video from frames in a temporary folder)")
      ->type_name("PATTERN");
  flags->framesOption =
      animate->add_option("--frames", flags->frames, "frames of the motion (default 60)")
          ->type_name("N");
  flags->fpsOption =
      animate
          ->add_option("--fps", flags->fps,
                       "frames per second, for the manifest and --video (default 30)")
          ->type_name("FPS");
  flags->holdStartOption =
      animate
          ->add_option("--hold-start", flags->holdStart, "extra frames of the identity pose first")
          ->type_name("K");
  flags->holdEndOption =
      animate->add_option("--hold-end", flags->holdEnd, "extra frames of the final pose last")
          ->type_name("K");
  flags->easingOption =
      animate->add_option("--easing", flags->easing, "linear (default) or smooth")->type_name("E");
  flags->loopOption = animate->add_flag(
      "--loop", flags->loop, "leave out the last pose, which repeats the first in a full turn");
  flags->orbitOption =
      animate->add_option("--orbit", flags->orbitDeg, "the camera turns by DEG over the sequence")
          ->type_name("DEG");
  animate->add_option("--range", flags->range, "render only frames A..B-1")->type_name("A:B");
  animate
      ->add_option("--shard", flags->shard,
                   "render only every N-th frame from I; auto: from SLURM_ARRAY_TASK_ID and "
                   "SLURM_ARRAY_TASK_COUNT")
      ->type_name("I/N|auto");
  animate->add_option("--video", flags->video, "also assemble the frames with ffmpeg")
      ->type_name("FILE.mp4|.webm|.gif");
  animate->add_flag("--quiet", flags->quiet, "no progress and no summary on stderr");
  animate->add_flag("--resume", flags->resume,
                    "skip the frames already written by a run of the same inputs (each must "
                    "decode and carry this run's fingerprint): a stopped run goes on");
  flags->figure.addTo(*animate, "1280x720");
  return [flags, animate]() -> int {
    if (!animate->parsed()) {
      return -1;
    }
    return runAnimateOrVideo(*flags);
  };
}

}  // namespace rotviz::cli

// `rotviz render` run as a user runs it (CTest label `gl`): the default figure from any folder,
// the manifest contract, --watch (a process: it runs until a signal stops it), and bad input
// (exit 2, one line naming the input, nothing written).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/backend.hpp"
#include "../support/cli_fixture.hpp"
#include "../support/manifest.hpp"
#include "../support/paths.hpp"
#include "rotviz/image/image.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using rotviz::test::ProcessResult;
using rotviz::test::readFile;
using rotviz::test::rotvizIn;

using RenderCli = rotviz::test::CliTest;

std::pair<int, int> pngSize(const std::string& bytes) {
  // The IHDR chunk: width and height big-endian at offsets 16 and 20.
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) {
    return {0, 0};
  }
  return {be32(16), be32(20)};
}

// `rotviz render --scene scene.json --watch -o fig.png` started in `folder`, its stderr to `err`:
// the process, which runs until a signal stops it.
pid_t startWatching(const fs::path& folder, const fs::path& err) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0 || freopen(err.c_str(), "w", stderr) == nullptr) {
      _exit(127);
    }
    execl(rotviz::test::rotvizExe(), rotviz::test::rotvizExe(), "render", "--scene", "scene.json",
          "--watch", "-o", "fig.png", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// A mesh saved broken fails the render, and the repaired mesh is still watched and renders again
// (the broken save stopped the watch on the mesh, so the repair was never seen).
TEST_F(RenderCli, WatchSeesAMeshRepairedAfterABadSave) {
  const auto writeMesh = [&](const std::string& text) {
    std::ofstream(folder_ / "body.tmp") << text;
    fs::rename(folder_ / "body.tmp", folder_ / "body.obj");
  };
  const std::string good = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\n";
  writeMesh(good);
  std::ofstream(folder_ / "scene.json") << R"({"mesh": "body.obj", "image": {"size": [160, 120]}})";
  const fs::path err = folder_ / "stderr.txt";
  const pid_t pid = startWatching(folder_, err);
  ASSERT_GT(pid, 0);
  // Stopped however the test ends, so that a failure leaves no watcher running.
  struct Stop {
    pid_t pid;
    ~Stop() {
      kill(pid, SIGTERM);
      int status = 0;
      waitpid(pid, &status, 0);
    }
  } stop{pid};
  const auto says = [&](const std::string& text, int times) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string log = readFile(err);
      int found = 0;
      for (std::size_t at = log.find(text); at != std::string::npos; at = log.find(text, at + 1)) {
        ++found;
      }
      if (found >= times) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  };
  ASSERT_TRUE(says("rotviz: wrote fig.png; watching 2 files", 1)) << readFile(err);
  writeMesh("v 0 0 0\nf 1 2 3\n");  // an index past the vertices: refused
  ASSERT_TRUE(says("did not write fig.png; watching 2 files", 1)) << readFile(err);
  writeMesh(good);
  EXPECT_TRUE(says("rotviz: wrote fig.png; watching 2 files", 2)) << readFile(err);
}

// --watch renders, then renders again when the scene file changes (here saved by renaming a
// new file over it, as editors do); a broken scene is reported and the output kept; SIGTERM
// stops it, leaving the output whole and no temporary.
TEST_F(RenderCli, WatchRendersAgainWhenTheSceneChanges) {
  const auto writeScene = [&](const std::string& text) {
    std::ofstream(folder_ / "scene.tmp") << text;
    fs::rename(folder_ / "scene.tmp", folder_ / "scene.json");
  };
  writeScene(R"({"image": {"size": [160, 120]}})");
  const fs::path err = folder_ / "stderr.txt";
  const pid_t pid = startWatching(folder_, err);
  ASSERT_GT(pid, 0);
  // Waits until stderr has `lines` lines (each render ends in one): false after 60 s.
  const auto linesReach = [&](int lines) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string text = readFile(err);
      if (std::count(text.begin(), text.end(), '\n') >= lines) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  };
  ASSERT_TRUE(linesReach(1)) << readFile(err);
  EXPECT_EQ(pngSize(readFile(folder_ / "fig.png")), (std::pair{160, 120}));
  writeScene(R"({"image": {"size": [200, 100]}})");
  ASSERT_TRUE(linesReach(3)) << readFile(err);  // "changed", then the render's line
  EXPECT_EQ(pngSize(readFile(folder_ / "fig.png")), (std::pair{200, 100}));
  writeScene(R"({"image": {"size": [200, 100]}, "colour": 1})");
  ASSERT_TRUE(linesReach(6)) << readFile(err);  // "changed", the error, "did not write"
  EXPECT_EQ(pngSize(readFile(folder_ / "fig.png")), (std::pair{200, 100}));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  const std::string log = readFile(err);
  EXPECT_NE(log.find("rotviz: wrote fig.png; watching 1 file for changes"), std::string::npos)
      << log;
  EXPECT_NE(log.find("scene.json changed"), std::string::npos) << log;
  EXPECT_NE(log.find("colour"), std::string::npos) << log;  // the error names the key
  EXPECT_NE(log.find("did not write fig.png"), std::string::npos) << log;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
        << entry.path() << " was left behind";
  }
  // Nothing to watch, or --print-scene: exit 2 at once.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", "--watch", "-o", "x.png"},
        std::vector<std::string>{"render", "--scene", "scene.json", "--watch", "--print-scene"}}) {
    const ProcessResult run = rotvizIn(folder_, args);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_NE(run.err.find("--watch: "), std::string::npos) << run.err;
  }
}

TEST_F(RenderCli, DefaultFigureFromAnyFolder) {
  const ProcessResult run = rotvizIn(folder_, {"render"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.out.empty());
  const std::string png = readFile(folder_ / "rotviz.png");
  EXPECT_EQ(pngSize(png), std::make_pair(1600, 1200));
  EXPECT_EQ(files(), std::vector<std::string>{"rotviz.png"});  // no temporary left behind
}

// Every PNG carries the stack fingerprint; the same inputs give the same bytes, other inputs
// another inputs hash, and rotviz diff tells which changed.
TEST_F(RenderCli, FingerprintInTextChunks) {
  ASSERT_EQ(rotvizIn(folder_, {"render", "--size", "96x72", "-o", "a.png"}).exitCode, 0);
  ASSERT_EQ(rotvizIn(folder_, {"render", "--size", "96x72", "-o", "b.png"}).exitCode, 0);
  ASSERT_EQ(
      rotvizIn(folder_, {"render", "--size", "96x72", "--view", "-100,25", "-o", "c.png"}).exitCode,
      0);
  const std::string a = readFile(folder_ / "a.png");
  EXPECT_EQ(a, readFile(folder_ / "b.png"));
  EXPECT_NE(a.find("tEXtrotviz-stack"), std::string::npos);
  EXPECT_NE(a.find(rotviz::test::expectedBackend()), std::string::npos);
  const ProcessResult diff = rotvizIn(folder_, {"diff", "a.png", "c.png"});
  EXPECT_EQ(diff.exitCode, 1);
  EXPECT_NE(diff.out.find("the inputs differ"), std::string::npos) << diff.out;
}

// The rotviz-inputs value of a PNG written by rotviz ("" when it has none).
std::string inputsOf(const fs::path& png) {
  const rotviz::Result<rotviz::image::Image> image = rotviz::image::readPng(png.string());
  if (!image.ok()) {
    return "";
  }
  for (const auto& [key, value] : image->text) {
    if (key == "rotviz-inputs") {
      return value;
    }
  }
  return "";
}

// Regression: the hash left out the theme, objects, line widths, the camera's eye,
// fov and margin, the panels and more, so images from other inputs were "same inputs". It is
// now the hash of the printed scene: each key changed in turn gives a new hash, and the same
// scene from another folder (its mesh copied along) the same one.
TEST_F(RenderCli, InputsHashChangesWithEveryKey) {
  const std::string base = R"("image": {"size": [160, 120]})";
  const std::vector<std::string> variants = {
      "",
      R"("style": {"theme": "print"})",
      R"("style": {"theme": "dark"})",
      R"("style": {"line_width": 2})",
      R"("style": {"font_scale": 1.5})",
      R"("objects": [{"type": "vector", "to": [1, 0, 0.3]}])",
      R"("objects": [{"type": "vector", "to": [1, 0, 0.3], "label": "a"}])",
      R"("objects": [{"type": "vector", "to": [1, 0, 0.3], "line_width": 2}])",
      R"("objects": [{"type": "vector", "to": [1, 0, 0.3], "transform": "T"}])",
      R"("objects": [{"type": "point", "at": [1, 0, 0.3], "color": "red"}])",
      R"("camera": {"eye": [3, -4, 2]})",
      R"("camera": {"fov": 40})",
      R"("camera": {"margin": 0.2})",
      R"("camera": {"view": [-100, 25]})",
      R"("camera": {"projection": "orthographic"})",
      R"("panels": [{}, {}])",
      R"("panels": [{}, {"rotation": "axis=0,0,1;angle=90"}])",
      R"("panels": [{"title": "one"}, {}])",
      R"("title": "A title")",
      R"("labels": false)",
      R"("mesh": false)",
      R"("mesh": "box.obj")",
      R"("rotation": "axis=0,0,1;angle=90", "vector": [1, 0, 0.5])",
      R"("figure": "none")",
      R"("rotation": "axis=0,0,1;angle=90")",
      R"("rotation": {"axis": [0, 0, 1], "angle": 90, "improper": true})",
      R"("image": {"size": [160, 120], "background": "#eeeeee"}, "x": 0)",
      R"("image": {"size": [160, 120], "samples": 2}, "x": 0)",
      R"("image": {"size": [162, 120]}, "x": 0)",
  };
  std::ofstream(folder_ / "box.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                        "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  std::map<std::string, std::string> seen;  // hash -> variant
  for (std::size_t i = 0; i < variants.size(); ++i) {
    std::string body = variants[i];
    // The three image variants replace the base's image key ("x" is dropped again below).
    const bool ownImage = body.find("\"image\"") != std::string::npos;
    if (ownImage) {
      body = body.substr(0, body.find(", \"x\": 0"));
    }
    const std::string scene =
        "{" + (ownImage ? body : base + (body.empty() ? "" : ", " + body)) + "}";
    const std::string name = "v" + std::to_string(i);
    std::ofstream(folder_ / (name + ".json")) << scene;
    const ProcessResult run =
        rotvizIn(folder_, {"render", "--scene", name + ".json", "-o", name + ".png"});
    ASSERT_EQ(run.exitCode, 0) << scene << ": " << run.err;
    const std::string hash = inputsOf(folder_ / (name + ".png"));
    ASSERT_EQ(hash.size(), 16u) << scene;
    EXPECT_EQ(seen.count(hash), 0u) << scene << " has the hash of " << seen[hash];
    seen[hash] = scene;
  }
  // Flags are inputs too: --theme print beside the default.
  ASSERT_EQ(rotvizIn(folder_, {"render", "--scene", "v0.json", "--theme", "print", "-o", "t.png"})
                .exitCode,
            0);
  EXPECT_EQ(inputsOf(folder_ / "t.png"), inputsOf(folder_ / "v1.png"));
  // The same scene and mesh in another folder: the same inputs.
  fs::create_directories(folder_ / "elsewhere");
  fs::copy_file(folder_ / "box.obj", folder_ / "elsewhere" / "box.obj");
  fs::copy_file(folder_ / "v21.json", folder_ / "elsewhere" / "v21.json");
  ASSERT_EQ(
      rotvizIn(folder_ / "elsewhere", {"render", "--scene", "v21.json", "-o", "m.png"}).exitCode,
      0);
  EXPECT_EQ(inputsOf(folder_ / "elsewhere" / "m.png"), inputsOf(folder_ / "v21.png"));
}

TEST_F(RenderCli, VerbosePrintsTheBackend) {
  const ProcessResult run = rotvizIn(folder_, {"render", "--verbose", "--size", "64x48"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.err.find("rotviz: " + rotviz::test::expectedBackend()), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("GL_RENDERER"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("GL_VERSION"), std::string::npos) << run.err;
}

// The warning reaches the user, and the figure is still written.
TEST_F(RenderCli, AFigureThatShowsNoTurnSaysSo) {
  const ProcessResult run =
      rotvizIn(folder_, {"render", "--axis", "0,0,1", "--angle", "90", "--vector", "0,0,1",
                         "--size", "64x48", "-o", "along.png"});
  EXPECT_EQ(run.exitCode, 0);
  EXPECT_EQ(run.err.rfind("rotviz: warning: v_i lies along the rotation axis", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_TRUE(fs::exists(folder_ / "along.png"));
}

// --- The GL backend: --backend and ROTVIZ_BACKEND choose it, on every command that draws. ---

// rotviz with environment variables set (VAR=value…), through env(1).
ProcessResult rotvizWith(const fs::path& folder, const std::vector<std::string>& variables,
                         const std::vector<std::string>& args) {
  std::vector<std::string> all = variables;
  all.emplace_back(rotviz::test::rotvizExe());
  all.insert(all.end(), args.begin(), args.end());
  return rotviz::test::runIn(folder, "/usr/bin/env", all);
}

std::string stackOf(const fs::path& png) {
  rotviz::image::Image image;
  auto read316 = rotviz::image::readPng(png.string());
  EXPECT_TRUE(read316.ok()) << png;
  if (read316.ok()) {
    image = std::move(read316).value();
  }
  for (const auto& [key, value] : image.text) {
    if (key == "rotviz-stack") {
      return value;
    }
  }
  return {};
}

// Both backends draw the default figure alike (on llvmpipe the same pixels; at most the
// goldens' 0.25 % where EGL found a GPU), and the PNG's stack names each.
TEST_F(RenderCli, BothBackendsDrawTheSameFigure) {
  if (!rotviz::test::osmesaLoads() || !rotviz::test::eglLoads()) {
    GTEST_SKIP() << "needs both libOSMesa.so.8 and libEGL.so.1";
  }
  const ProcessResult osmesa =
      rotvizIn(folder_, {"render", "--backend", "osmesa", "--size", "320x240", "-o", "o.png"});
  ASSERT_EQ(osmesa.exitCode, 0) << osmesa.err;
  const ProcessResult egl = rotvizWith(folder_, {"ROTVIZ_BACKEND=osmesa"},
                                       {"render", "--backend", "egl", "--size", "320x240", "-o",
                                        "e.png"});  // the flag wins over the variable
  ASSERT_EQ(egl.exitCode, 0) << egl.err;
  EXPECT_EQ(stackOf(folder_ / "o.png").rfind("OSMesa; ", 0), 0U) << stackOf(folder_ / "o.png");
  EXPECT_EQ(stackOf(folder_ / "e.png").rfind("EGL ", 0), 0U) << stackOf(folder_ / "e.png");
  const ProcessResult diff =
      rotvizIn(folder_, {"diff", "o.png", "e.png", "--max-diff-ratio", "0.0025", "--json"});
  EXPECT_EQ(diff.exitCode, 0) << diff.out << diff.err;
}

// auto: OSMesa where it loads, EGL where it does not; neither is one line naming both
// libraries and the packages, and writes nothing.
TEST_F(RenderCli, AutoFallsBackToEglAndNeitherIsOneLine) {
  if (!rotviz::test::eglLoads()) {
    GTEST_SKIP() << "needs libEGL.so.1";
  }
  const std::string noOsmesa = "ROTVIZ_OSMESA_LIBRARY=" + (folder_ / "libOSMesa.so.8").string();
  const ProcessResult fallback = rotvizWith(folder_, {noOsmesa, "ROTVIZ_BACKEND="},
                                            {"render", "--verbose", "--size", "64x48"});
  ASSERT_EQ(fallback.exitCode, 0) << fallback.err;
  EXPECT_EQ(fallback.err.rfind("rotviz: EGL ", 0), 0U) << fallback.err;
  // The library the user named is said not to load (it was passed over silently).
  EXPECT_NE(fallback.err.find("rotviz: warning: OSMesa: cannot load " +
                              (folder_ / "libOSMesa.so.8").string()),
            std::string::npos)
      << fallback.err;
  EXPECT_NE(fallback.err.find("; drawing through EGL instead"), std::string::npos) << fallback.err;
  // A FIFO named as the library is refused, not opened (dlopen blocked on it).
  ASSERT_EQ(::mkfifo((folder_ / "fifo.so").c_str(), 0600), 0);
  const ProcessResult fifo =
      rotvizWith(folder_, {"ROTVIZ_OSMESA_LIBRARY=" + (folder_ / "fifo.so").string()},
                 {"render", "--backend", "osmesa", "-o", "f.png"});
  EXPECT_EQ(fifo.exitCode, 2);
  EXPECT_NE(fifo.err.find("fifo.so: not a regular file"), std::string::npos) << fifo.err;
  const ProcessResult asked = rotvizWith(folder_, {noOsmesa}, {"render", "--backend", "osmesa"});
  EXPECT_EQ(asked.exitCode, 2);
  EXPECT_NE(asked.err.find("OSMesa: cannot load"), std::string::npos) << asked.err;
  EXPECT_NE(asked.err.find("apt-get install libosmesa6"), std::string::npos) << asked.err;
  const ProcessResult neither =
      rotvizWith(folder_, {noOsmesa, "ROTVIZ_EGL_LIBRARY=" + (folder_ / "libEGL.so.1").string()},
                 {"render", "-o", "none.png"});
  EXPECT_EQ(neither.exitCode, 2);
  EXPECT_EQ(std::count(neither.err.begin(), neither.err.end(), '\n'), 1) << neither.err;
  for (const char* part : {"no OpenGL backend", "libOSMesa.so.8", "libEGL.so.1", "libosmesa6",
                           "libegl1", "libegl-mesa0"}) {
    EXPECT_NE(neither.err.find(part), std::string::npos) << part << ": " << neither.err;
  }
  EXPECT_FALSE(fs::exists(folder_ / "none.png"));
}

TEST_F(RenderCli, WrongBackendsAreRefusedByEveryCommandThatDraws) {
  std::ofstream(folder_ / "list.jsonl") << R"({"scene": {}, "output": "b.png"})"
                                        << "\n";
  const std::vector<std::vector<std::string>> commands = {
      {"render", "-o", "r.png"},
      {"animate", "--frames", "2", "-o", "a_%d.png"},
      {"batch", "list.jsonl"}};
  for (const std::vector<std::string>& command : commands) {
    std::vector<std::string> flagged = command;
    flagged.insert(flagged.begin() + 1, {"--backend", "vulkan"});
    const ProcessResult flag = rotvizIn(folder_, flagged);
    EXPECT_EQ(flag.exitCode, 2) << command[0];
    EXPECT_EQ(flag.err, "rotviz: --backend: vulkan: not a backend (auto, osmesa or egl)\n")
        << command[0];
    const ProcessResult variable = rotvizWith(folder_, {"ROTVIZ_BACKEND=vulkan"}, command);
    EXPECT_EQ(variable.exitCode, 2) << command[0];
    EXPECT_EQ(variable.err, "rotviz: ROTVIZ_BACKEND=vulkan: not a backend (auto, osmesa or egl)\n")
        << command[0];
  }
  EXPECT_EQ(files(), std::vector<std::string>{"list.jsonl"});
  // And each takes a good one.
  for (const std::vector<std::string>& command : commands) {
    std::vector<std::string> flagged = command;
    flagged.insert(flagged.begin() + 1, {"--backend", "auto"});
    const ProcessResult run = rotvizIn(folder_, flagged);
    EXPECT_EQ(run.exitCode, 0) << command[0] << ": " << run.err;
  }
}

// SOURCE_DATE_EPOCH is read by the program (the libraries take the date as an option): the
// same date gives the same PDF at every run, still or frames, a later one another file, and a
// value that is not a date is refused, naming the variable, with nothing written.
TEST_F(RenderCli, SourceDateEpochDatesThePdfsOrIsRefused) {
  const auto pdf = [&](const std::string& epoch, const std::vector<std::string>& args,
                       const std::string& file) {
    const ProcessResult run = rotvizWith(folder_, {"SOURCE_DATE_EPOCH=" + epoch}, args);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return readFile(folder_ / file);
  };
  const std::vector<std::string> still = {"render", "--size", "160x120", "-o", "d.pdf"};
  const std::string first = pdf("1765843200", still, "d.pdf");
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(pdf("1765843200", still, "d.pdf"), first);
  EXPECT_NE(pdf("1765843201", still, "d.pdf"), first);
  const std::vector<std::string> frames = {"animate", "--size", "160x120", "--frames",
                                           "2",       "-o",     "f_%d.pdf"};
  const std::string frame = pdf("1765843200", frames, "f_1.pdf");
  EXPECT_EQ(pdf("1765843200", frames, "f_1.pdf"), frame);
  EXPECT_NE(pdf("86400", frames, "f_1.pdf"), frame);

  for (const std::string wrong : {"yesterday", "-1", "12.5", "99999999999999999999"}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"render", "-o", "w.pdf"},
          std::vector<std::string>{"animate", "--frames", "2", "-o", "w_%d.pdf"}}) {
      const ProcessResult run = rotvizWith(folder_, {"SOURCE_DATE_EPOCH=" + wrong}, args);
      EXPECT_EQ(run.exitCode, 2) << wrong;
      EXPECT_EQ(run.err.rfind("rotviz: SOURCE_DATE_EPOCH=" + wrong +
                                  ": not a whole number of "
                                  "seconds since 1970",
                              0),
                0U)
          << run.err;
    }
    EXPECT_FALSE(fs::exists(folder_ / "w.pdf")) << wrong;
    EXPECT_FALSE(fs::exists(folder_ / "w_0.pdf")) << wrong;
  }
}

TEST_F(RenderCli, EglDeviceChoice) {
  if (!rotviz::test::eglLoads()) {
    GTEST_SKIP() << "needs libEGL.so.1";
  }
  const ProcessResult wrong =
      rotvizWith(folder_, {"ROTVIZ_EGL_DEVICE=x"}, {"render", "--backend", "egl", "-o", "w.png"});
  EXPECT_EQ(wrong.exitCode, 2);
  EXPECT_NE(wrong.err.find("ROTVIZ_EGL_DEVICE=x: not \"surfaceless\" nor the number of an EGL "
                           "device (devices: "),
            std::string::npos)
      << wrong.err;
  EXPECT_FALSE(fs::exists(folder_ / "w.png"));
  const ProcessResult surfaceless =
      rotvizWith(folder_, {"ROTVIZ_EGL_DEVICE=surfaceless"},
                 {"render", "--backend", "egl", "--verbose", "--size", "64x48", "-o", "s.png"});
  ASSERT_EQ(surfaceless.exitCode, 0) << surfaceless.err;
  EXPECT_EQ(surfaceless.err.rfind("rotviz: EGL surfaceless: GL_RENDERER ", 0), 0U)
      << surfaceless.err;
}

// Within a backend the same inputs give the same bytes, and shards put together equal a full
// run: on EGL as on OSMesa (whose runs the animate tests check).
TEST_F(RenderCli, EglRerunsAndShardsAreByteIdentical) {
  if (!rotviz::test::eglLoads()) {
    GTEST_SKIP() << "needs libEGL.so.1";
  }
  const std::vector<std::string> egl = {"ROTVIZ_BACKEND=egl"};
  for (const char* name : {"a.png", "b.png"}) {
    ASSERT_EQ(rotvizWith(folder_, egl, {"render", "--size", "160x120", "-o", name}).exitCode, 0);
  }
  EXPECT_EQ(readFile(folder_ / "a.png"), readFile(folder_ / "b.png"));
  EXPECT_EQ(stackOf(folder_ / "a.png").rfind("EGL ", 0), 0U);
  const std::vector<std::string> animate = {"animate", "--frames", "6",
                                            "--size",  "120x90",   "--quiet"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> all = animate;
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };
  fs::create_directories(folder_ / "full");
  fs::create_directories(folder_ / "shards");
  ASSERT_EQ(rotvizWith(folder_, egl, with({"-o", "full/f%d.png"})).exitCode, 0);
  for (const char* shard : {"0/2", "1/2"}) {
    ASSERT_EQ(rotvizWith(folder_, egl, with({"-o", "shards/f%d.png", "--shard", shard})).exitCode,
              0)
        << shard;
  }
  EXPECT_EQ(files("full").size(), 6U);
  ASSERT_EQ(files("shards"), files("full"));
  for (const std::string& name : files("full")) {
    EXPECT_EQ(readFile(folder_ / "shards" / name), readFile(folder_ / "full" / name)) << name;
  }
}

// solve draws nothing and loads no GL library (LD_DEBUG lists what the loader opens); render
// loads the one it draws through.
TEST_F(RenderCli, SolveLoadsNoGlLibrary) {
  const ProcessResult solve = rotvizWith(folder_, {"LD_DEBUG=files"}, {"solve"});
  ASSERT_EQ(solve.exitCode, 0) << solve.err;
  EXPECT_NE(solve.err.find("file="), std::string::npos) << "LD_DEBUG printed nothing";
  EXPECT_EQ(solve.err.find("libOSMesa"), std::string::npos);
  EXPECT_EQ(solve.err.find("libEGL"), std::string::npos);
  EXPECT_EQ(solve.err.find("libLLVM"), std::string::npos);
  const ProcessResult render =
      rotvizWith(folder_, {"LD_DEBUG=files"}, {"render", "--size", "64x48", "-o", "r.png"});
  ASSERT_EQ(render.exitCode, 0);
  EXPECT_NE(render.err.find(rotviz::test::expectedBackend() == "EGL" ? "libEGL" : "libOSMesa"),
            std::string::npos);
}

TEST_F(RenderCli, ManifestContract) {
  const ProcessResult run =
      rotvizIn(folder_, {"render", "--size", "400x300", "-o", "fig.png", "--manifest", "fig.json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json m = json::parse(readFile(folder_ / "fig.json"));
  EXPECT_EQ(m["width"], 400);
  EXPECT_EQ(m["height"], 300);
  ASSERT_EQ(m["view"].size(), 4u);
  ASSERT_EQ(m["projection"].size(), 4u);
  ASSERT_EQ(m["projection"][0].size(), 4u);
  for (const char* name : {"origin", "vi_tip", "vf_tip", "axis_tip", "label:v_i", "label:v_f",
                           "label:axis", "label:theta"}) {
    ASSERT_TRUE(m["anchors"].contains(name)) << name;
    const json& a = m["anchors"][name];
    EXPECT_EQ(a["world"].size(), 3u);
    EXPECT_EQ(a["pixel"].size(), 2u);
    EXPECT_TRUE(a["visible"].is_boolean());
    const Eigen::Vector2d pixel = rotviz::test::pixelOf(rotviz::test::matrixOf(m["view"]),
                                                        rotviz::test::matrixOf(m["projection"]),
                                                        rotviz::test::worldOf(a), 400.0, 300.0);
    EXPECT_NEAR(a["pixel"][0].get<double>(), pixel.x(), 1e-6) << name;
    EXPECT_NEAR(a["pixel"][1].get<double>(), pixel.y(), 1e-6) << name;
  }
  EXPECT_NEAR(m["anchors"]["vf_tip"]["world"][2].get<double>(), -1.0, 1e-15);
}

// The web page and the glTF file as the commands write them: render draws them without loading
// a GL library, writes the one file and nothing else; batch writes them by their extension,
// byte for byte as render does; what they cannot carry (a manifest, panels, frames) is refused
// with nothing written.
TEST_F(RenderCli, WebPageAndGltfFromRenderAndBatch) {
  const ProcessResult page =
      rotvizWith(folder_, {"LD_DEBUG=files"}, {"render", "--size", "320x240", "-o", "fig.html"});
  ASSERT_EQ(page.exitCode, 0) << page.err;
  EXPECT_EQ(page.err.find("libOSMesa"), std::string::npos);
  EXPECT_EQ(page.err.find("libEGL"), std::string::npos);
  const ProcessResult glb = rotvizIn(folder_, {"render", "--size", "320x240", "-o", "fig.glb"});
  ASSERT_EQ(glb.exitCode, 0) << glb.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"fig.glb", "fig.html"}));
  const std::string html = readFile(folder_ / "fig.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0U);
  EXPECT_NE(html.find("<title>fig.html</title>"), std::string::npos);
  EXPECT_EQ(readFile(folder_ / "fig.glb").substr(0, 4), "glTF");

  fs::create_directories(folder_ / "listed");
  std::ofstream(folder_ / "listed" / "list.jsonl")
      << R"({"scene": {"image": {"size": "320x240"}}, "output": "fig.html"})"
         "\n"
      << R"({"scene": {"image": {"size": "320x240"}}, "output": "fig.glb"})"
         "\n";
  const ProcessResult batch = rotvizIn(folder_ / "listed", {"batch", "list.jsonl", "--quiet"});
  ASSERT_EQ(batch.exitCode, 0) << batch.err;
  EXPECT_EQ(readFile(folder_ / "listed" / "fig.html"), html);
  EXPECT_EQ(readFile(folder_ / "listed" / "fig.glb"), readFile(folder_ / "fig.glb"));

  std::ofstream(folder_ / "panels.json")
      << R"({"panels": [{"rotation": "axis=0,0,1;angle=30"}, {"rotation": "axis=1,0,0;angle=30"}]})";
  const auto before = files();
  const std::vector<std::pair<std::vector<std::string>, std::string>> refused = {
      {{"render", "-o", "m.html", "--manifest", "m.json"}, "--manifest"},
      {{"render", "-o", "m.glb", "--overlay", "m.tex"}, "--overlay"},
      {{"render", "-o", "m.html", "--latex"}, "--latex"},
      {{"render", "--scene", "panels.json", "-o", "m.html"}, "panels"},
      {{"animate", "--frames", "3", "-o", "f_%d.html"}, "f_%d.html"},
  };
  for (const auto& [args, mustSay] : refused) {
    const ProcessResult run = rotvizIn(folder_, args);
    EXPECT_EQ(run.exitCode, 2) << args[2] << ": " << run.err;
    EXPECT_NE(run.err.find(mustSay), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_EQ(files(), before) << run.err;
  }
}

struct BadRender {
  std::vector<std::string> args;
  std::string mustSay;
};

TEST_F(RenderCli, BadInputWritesNothing) {
  std::ofstream(folder_ / "garbage.obj", std::ios::binary)
      << std::string("\x01\x02\xff\xfe garbage \x7f", 14);
  std::ofstream(folder_ / "empty.stl");
  {
    // A binary STL with one triangle whose vertex is NaN (assimp's OBJ parser reads "nan" as 0).
    std::ofstream stl(folder_ / "nan.stl", std::ios::binary);
    stl << std::string(80, ' ');
    const std::uint32_t count = 1;
    stl.write(reinterpret_cast<const char*>(&count), 4);
    const float values[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, std::nanf(""), 1, 0};
    stl.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attributes = 0;
    stl.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  std::ofstream(folder_ / "points.obj") << "v 0 0 0\nv 1 0 0\n";
  const std::vector<BadRender> cases = {
      {{"--size", "0x10"}, "--size"},
      {{"--size", "abc"}, "--size"},
      {{"--size", "-5x10"}, "--size"},
      {{"--size", "20000x100"}, "16384"},
      {{"--background", "blu"}, "--background"},
      {{"--samples", "0"}, "--samples"},
      {{"--view", "30"}, "--view"},
      {{"--vector", "0,0,0"}, "--vector"},
      {{"--mesh", "missing.obj"}, "missing.obj"},
      {{"--mesh", "garbage.obj"}, "garbage.obj"},
      {{"--mesh", "empty.stl"}, "empty.stl"},
      {{"--mesh", "nan.stl"}, "non-finite"},
      {{"--mesh", "points.obj"}, "points.obj"},
      {{"-o", "/proc/version/fig.png"}, "/proc/version is not a folder"},
      {{"--manifest", "/proc/version/fig.json"}, "/proc/version is not a folder"},
      {{"--axis", "0,0,1"}, "--axis"},
  };
  const auto before = files();
  for (const BadRender& bad : cases) {
    std::vector<std::string> args = {"render"};
    args.insert(args.end(), bad.args.begin(), bad.args.end());
    for (const auto& [flag, value] : {std::pair<std::string, std::string>{"--size", "64x48"},
                                      std::pair<std::string, std::string>{"-o", "out.png"}}) {
      if (std::find(bad.args.begin(), bad.args.end(), flag) == bad.args.end()) {
        args.push_back(flag);
        args.push_back(value);
      }
    }
    const ProcessResult run = rotvizIn(folder_, args);
    const std::string what = bad.args[0] + " " + (bad.args.size() > 1 ? bad.args[1] : "");
    EXPECT_EQ(run.exitCode, 2) << what << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << what;
    ASSERT_FALSE(run.err.empty()) << what;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << what << ": " << run.err;
    EXPECT_NE(run.err.find(bad.mustSay), std::string::npos) << what << ": " << run.err;
    EXPECT_EQ(files(), before) << what << ": something was written";
  }
}

}  // namespace

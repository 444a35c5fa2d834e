// `rotviz animate` run as a user runs it (CTest label `gl-cli`): the motion's ends and its
// mirror path through the manifest, file names (printf and Blender patterns, --range, --loop,
// holds), shards that put together equal one full run byte for byte, Slurm's variables, ffmpeg,
// and bad input (exit 2, one line naming the input, nothing written).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "../support/cli_fixture.hpp"
#include "../support/manifest.hpp"
#include "../support/paths.hpp"
#include "../support/tools.hpp"
#include "rotviz/image/image.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using rotviz::test::ProcessResult;
using rotviz::test::readFile;
using rotviz::test::rotvizIn;

// Small frames: what is tested here does not need pixels.
const std::vector<std::string> kSmall = {"animate", "--size", "160x120", "--quiet"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

using AnimateCli = rotviz::test::CliTest;

Eigen::Vector3d world(const json& anchor) {
  return rotviz::test::worldOf(anchor);
}

TEST_F(AnimateCli, FromTheIdentityToT) {
  const ProcessResult run = rotvizIn(
      folder_, with(kSmall, {"-o", "f_%02d.png", "--frames", "5", "--manifest", "m.json"}));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.out.empty());
  EXPECT_EQ(files(), (std::vector<std::string>{"f_00.png", "f_01.png", "f_02.png", "f_03.png",
                                               "f_04.png", "m.json"}));
  const json m = json::parse(readFile(folder_ / "m.json"));
  ASSERT_EQ(m["frames"].size(), 5u);
  EXPECT_EQ(m["frame_count"], 5);
  EXPECT_EQ(m["width"], 160);
  const Eigen::Vector3d vi = Eigen::Vector3d(1, -1, 1) / std::sqrt(3.0);
  const json& first = m["frames"][0];
  const json& last = m["frames"][4];
  EXPECT_EQ(first["index"], 0);
  EXPECT_EQ(first["t"], 0.0);
  EXPECT_EQ(first["file"], "f_00.png");
  EXPECT_LT((world(first["anchors"]["v_tip"]) - vi).norm(), 1e-15);
  EXPECT_EQ(last["t"], 1.0);
  // T v_i = (0, 0, −1) for the default example.
  EXPECT_LT((world(last["anchors"]["v_tip"]) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  EXPECT_EQ(m["frames"][2]["t"], 0.5);
  // The framing is fixed: every frame has the first one's camera.
  for (const json& f : m["frames"]) {
    EXPECT_EQ(f["view"], m["view"]);
    EXPECT_EQ(f["projection"], m["projection"]);
  }
}

// PDF and SVG frames: one page per frame, each the whole frame at the dpi (every page one size),
// its labels text; the manifest names the pages and gives each frame's camera as for PNGs.
TEST_F(AnimateCli, PdfAndSvgFramesArePagesOfOneSize) {
  const ProcessResult run =
      rotvizIn(folder_, with(kSmall, {"-o", "f_%d.pdf", "--frames", "3", "--manifest", "m.json"}));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"f_0.pdf", "f_1.pdf", "f_2.pdf", "m.json"}));
  for (const char* page : {"f_0.pdf", "f_2.pdf"}) {
    const std::string bytes = readFile(folder_ / page);
    EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u) << page;
    // 160x120 pixels at 96 dpi: 120 x 90 points, as a PDF reader reads the page (Cairo writes
    // its MediaBox differently from one version to the next).
    const std::string info =
        rotviz::test::toolOutput("pdfinfo '" + (folder_ / page).string() + "'");
    const std::size_t at = info.find("Page size:");
    ASSERT_NE(at, std::string::npos) << info;
    double width = 0.0;
    double height = 0.0;
    ASSERT_EQ(std::sscanf(info.c_str() + at, "Page size: %lf x %lf pts", &width, &height), 2)
        << info;
    EXPECT_DOUBLE_EQ(width, 120.0) << page;
    EXPECT_DOUBLE_EQ(height, 90.0) << page;
  }
  const json m = json::parse(readFile(folder_ / "m.json"));
  ASSERT_EQ(m["frames"].size(), 3u);
  EXPECT_EQ(m["frames"][1]["file"], "f_1.pdf");
  EXPECT_LT((world(m["frames"][2]["anchors"]["v_tip"]) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  const ProcessResult svg = rotvizIn(folder_, with(kSmall, {"-o", "s_%d.svg", "--frames", "2"}));
  ASSERT_EQ(svg.exitCode, 0) << svg.err;
  EXPECT_NE(readFile(folder_ / "s_1.svg").find("<svg"), std::string::npos);
}

// A titled scene: every frame has the title band `rotviz render` draws over the still (the same
// pixels), the figure below it; the manifest's anchors are in the whole frame's pixels, the
// camera maps onto the figure's box.
// The folders an output names are made, as docs/documents.md's recipe needs
// (animate -o 'anim/f_%d.pdf' exited 2: "the folder anim does not exist").
TEST_F(AnimateCli, MakesTheFoldersItsFramesName) {
  const ProcessResult run = rotvizIn(
      folder_,
      with(kSmall, {"-o", "anim/deeper/f_%d.pdf", "--frames", "2", "--manifest", "meta/m.json"}));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(fs::exists(folder_ / "anim/deeper/f_1.pdf"));
  EXPECT_TRUE(fs::exists(folder_ / "meta/m.json"));
}

TEST_F(AnimateCli, TitledSceneDrawsItsTitleOverEveryFrame) {
  std::ofstream(folder_ / "t.json") << R"({"title": "A quarter turn", "rotation":
      "axis=0,0,1;angle=90", "image": {"size": [320, 240]}, "animation": {"frames": 3}})";
  const ProcessResult run = rotvizIn(folder_, {"animate", "--scene", "t.json", "-o", "f%d.png",
                                               "--manifest", "m.json", "--quiet"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  ASSERT_EQ(rotvizIn(folder_, {"render", "--scene", "t.json", "-o", "still.png"}).exitCode, 0);
  const json m = json::parse(readFile(folder_ / "m.json"));
  EXPECT_EQ(m["title"], "A quarter turn");
  EXPECT_EQ(m["title_box"], json::parse("[0, 0, 320, 24]"));  // a tenth of the height
  EXPECT_EQ(m["figure_box"], json::parse("[0, 24, 320, 216]"));
  rotviz::image::Image still;
  auto read140 = rotviz::image::readPng((folder_ / "still.png").string());
  ASSERT_TRUE(read140.ok());
  still = std::move(read140).value();
  const std::size_t band = 320u * 24u * 4u;
  std::vector<rotviz::image::Image> frames(3);
  for (int k = 0; k < 3; ++k) {
    const std::string name = "f" + std::to_string(k) + ".png";
    auto read145 = rotviz::image::readPng((folder_ / name).string());
    ASSERT_TRUE(read145.ok()) << name;
    frames[k] = std::move(read145).value();
    ASSERT_EQ(frames[k].width, 320);
    ASSERT_EQ(frames[k].height, 240);
    EXPECT_TRUE(
        std::equal(frames[k].rgba.begin(), frames[k].rgba.begin() + band, still.rgba.begin()))
        << name << ": the title band differs from the still's";
  }
  EXPECT_FALSE(std::equal(frames[0].rgba.begin() + band, frames[0].rgba.end(),
                          frames[2].rgba.begin() + band));  // the figure moves below it
  // pixel = figure box origin + ((ndc.x + 1)/2 · w, (1 − ndc.y)/2 · h).
  const json& last = m["frames"][2];
  const Eigen::Vector3d tip = world(last["anchors"]["v_tip"]);
  const Eigen::Vector2d pixel = rotviz::test::pixelOf(
      rotviz::test::matrixOf(last["view"]), rotviz::test::matrixOf(last["projection"]), tip, 320.0,
      216.0, Eigen::Vector2d(0.0, 24.0));
  EXPECT_NEAR(last["anchors"]["v_tip"]["pixel"][0].get<double>(), pixel.x(), 1e-6);
  EXPECT_NEAR(last["anchors"]["v_tip"]["pixel"][1].get<double>(), pixel.y(), 1e-6);
}

// A multi-panel scene animates every panel at once, in the grid `rotviz render` draws: the
// titles as in the still, each panel's vector going from v_i to its own T v_i, the anchors in
// the whole frame's pixels inside the panel's box; a shard's frames equal the full run's.
TEST_F(AnimateCli, PanelsAnimateSideBySide) {
  std::ofstream(folder_ / "p.json") << R"({"title": "Two orders", "image": {"size": [480, 240]},
      "vector": [1, -1, 1],
      "panels": [
        {"rotation": [{"axis": [1, 0, 0], "angle": 90}, {"axis": [0, 0, 1], "angle": 90}],
         "title": "T_2T_1"},
        {"rotation": [{"axis": [0, 0, 1], "angle": 90}, {"axis": [1, 0, 0], "angle": 90}],
         "title": "T_1T_2"}],
      "layout": {"spacing": 8}, "animation": {"frames": 4}})";
  const ProcessResult run = rotvizIn(folder_, {"animate", "--scene", "p.json", "-o", "f%d.png",
                                               "--manifest", "m.json", "--quiet"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json m = json::parse(readFile(folder_ / "m.json"));
  EXPECT_EQ(m["title"], "Two orders");
  ASSERT_EQ(m["panels"].size(), 2u);
  ASSERT_EQ(m["frames"].size(), 4u);
  const Eigen::Vector3d vi(1, -1, 1);
  // T_2T_1 v_i and T_1T_2 v_i for quarter turns T_1 about x and T_2 about z (v_i happens to be
  // fixed by T_1T_2, a turn of 120° about it).
  const Eigen::Vector3d ends[2] = {Eigen::Vector3d(1, 1, -1), Eigen::Vector3d(1, -1, 1)};
  for (int i = 0; i < 2; ++i) {
    const json& box = m["panels"][i]["box"];
    const json& first = m["frames"][0]["panels"][i];
    const json& last = m["frames"][3]["panels"][i];
    EXPECT_LT((world(first["anchors"]["v_tip"]) - vi).norm(), 1e-12) << i;
    EXPECT_LT((world(last["anchors"]["v_tip"]) - ends[i]).norm(), 1e-12) << i;
    const double x = last["anchors"]["v_tip"]["pixel"][0].get<double>();
    const double y = last["anchors"]["v_tip"]["pixel"][1].get<double>();
    EXPECT_GE(x, box[0].get<double>()) << i;
    EXPECT_LE(x, box[0].get<double>() + box[2].get<double>()) << i;
    EXPECT_GE(y, box[1].get<double>()) << i;
    EXPECT_LE(y, box[1].get<double>() + box[3].get<double>()) << i;
  }
  // The titles are the still's, pixel for pixel: every row above the panels' boxes.
  ASSERT_EQ(rotvizIn(folder_, {"render", "--scene", "p.json", "-o", "still.png"}).exitCode, 0);
  rotviz::image::Image still;
  rotviz::image::Image frame;
  auto read204 = rotviz::image::readPng((folder_ / "still.png").string());
  ASSERT_TRUE(read204.ok());
  still = std::move(read204).value();
  auto read205 = rotviz::image::readPng((folder_ / "f3.png").string());
  ASSERT_TRUE(read205.ok());
  frame = std::move(read205).value();
  const auto titleRows = static_cast<std::size_t>(m["panels"][0]["box"][1].get<int>());
  ASSERT_GT(titleRows, 0u);
  EXPECT_TRUE(
      std::equal(frame.rgba.begin(), frame.rgba.begin() + titleRows * 480 * 4, still.rgba.begin()));
  // A shard draws its frames as the full run does.
  fs::create_directories(folder_ / "shard");
  ASSERT_EQ(rotvizIn(folder_, {"animate", "--scene", "p.json", "-o", "shard/f%d.png", "--shard",
                               "1/2", "--quiet"})
                .exitCode,
            0);
  for (const std::string name : {"f1.png", "f3.png"}) {
    EXPECT_EQ(readFile(folder_ / "shard" / name), readFile(folder_ / name)) << name;
  }
}

TEST_F(AnimateCli, ImproperPassesThroughTheMirrorPlaneHalfWay) {
  const ProcessResult run =
      rotvizIn(folder_, with(kSmall, {"--axis", "0,0,1", "--angle", "90", "--improper", "-o",
                                      "f_#.png", "--frames", "3", "--manifest", "m.json"}));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json m = json::parse(readFile(folder_ / "m.json"));
  ASSERT_EQ(m["frames"].size(), 3u);
  EXPECT_EQ(m["frames"][1]["t"], 0.5);
  // Half-way along the mirror path the moving vector lies in the mirror plane z = 0.
  EXPECT_LT(std::abs(world(m["frames"][1]["anchors"]["v_tip"]).z()), 1e-15);
  // …and ends as the mirror image: T v_i = R(z, 90°)(I − 2 e_z e_zᵀ) v_i.
  const Eigen::Vector3d end = world(m["frames"][2]["anchors"]["v_tip"]);
  const double s = 1.0 / std::sqrt(3.0);
  EXPECT_LT((end - Eigen::Vector3d(s, s, -s)).norm(), 1e-15);
  EXPECT_EQ(files(), (std::vector<std::string>{"f_0.png", "f_1.png", "f_2.png", "m.json"}));
}

TEST_F(AnimateCli, ShardsPutTogetherEqualTheFullRunByteForByte) {
  fs::create_directories(folder_ / "full");
  fs::create_directories(folder_ / "shards");
  const std::vector<std::string> args = with(kSmall, {"--frames", "7", "--orbit", "40"});
  ASSERT_EQ(rotvizIn(folder_, with(args, {"-o", "full/f_%03d.png"})).exitCode, 0);
  for (const char* shard : {"0/3", "1/3", "2/3"}) {
    const ProcessResult run =
        rotvizIn(folder_, with(args, {"-o", "shards/f_%03d.png", "--shard", shard}));
    ASSERT_EQ(run.exitCode, 0) << shard << ": " << run.err;
  }
  const std::vector<std::string> names = files("full");
  ASSERT_EQ(names.size(), 7u);
  EXPECT_EQ(files("shards"), names);
  for (const std::string& name : names) {
    EXPECT_EQ(readFile(folder_ / "full" / name), readFile(folder_ / "shards" / name)) << name;
  }
}

TEST_F(AnimateCli, RangeLoopAndHoldsNameTheRightFrames) {
  ASSERT_EQ(rotvizIn(folder_, with(kSmall, {"--frames", "8", "--range", "2:5", "-o", "r_####.png"}))
                .exitCode,
            0);
  EXPECT_EQ(files(), (std::vector<std::string>{"r_0002.png", "r_0003.png", "r_0004.png"}));
  fs::remove_all(folder_);
  fs::create_directories(folder_);
  ASSERT_EQ(rotvizIn(folder_, with(kSmall, {"--frames", "4", "--loop", "--axis", "0,0,1", "--angle",
                                            "360", "-o", "l%d.png", "--manifest", "m.json"}))
                .exitCode,
            0);
  const json loop = json::parse(readFile(folder_ / "m.json"));
  ASSERT_EQ(loop["frames"].size(), 4u);  // no repeat of the first pose at the end
  EXPECT_EQ(loop["frames"][3]["t"], 0.75);
  EXPECT_EQ(loop["frames"][3]["file"], "l3.png");
  fs::remove_all(folder_);
  fs::create_directories(folder_);
  ASSERT_EQ(rotvizIn(folder_, with(kSmall, {"--frames", "3", "--hold-start", "2", "--hold-end", "1",
                                            "-o", "h%02d.png", "--manifest", "m.json"}))
                .exitCode,
            0);
  const json holds = json::parse(readFile(folder_ / "m.json"));
  ASSERT_EQ(holds["frames"].size(), 6u);
  const double expected[] = {0.0, 0.0, 0.0, 0.5, 1.0, 1.0};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(holds["frames"][k]["t"], expected[k]) << k;
  }
}

TEST_F(AnimateCli, SlurmArrayShards) {
  // --array=1-2: task IDs 1 and 2, counted from SLURM_ARRAY_TASK_MIN.
  for (const char* id : {"1", "2"}) {
    const ProcessResult run = rotviz::test::runIn(
        folder_, "env",
        with({std::string("SLURM_ARRAY_TASK_ID=") + id, "SLURM_ARRAY_TASK_COUNT=2",
              "SLURM_ARRAY_TASK_MIN=1", rotviz::test::rotvizExe()},
             with(kSmall, {"--frames", "5", "--shard", "auto", "-o", "s_%d.png"})));
    ASSERT_EQ(run.exitCode, 0) << run.err;
  }
  EXPECT_EQ(files(),
            (std::vector<std::string>{"s_0.png", "s_1.png", "s_2.png", "s_3.png", "s_4.png"}));
  const ProcessResult missing = rotviz::test::runIn(
      folder_, "env",
      with({"-u", "SLURM_ARRAY_TASK_ID", rotviz::test::rotvizExe()},
           with(kSmall, {"--frames", "5", "--shard", "auto", "-o", "t_%d.png"})));
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << missing.err;
}

TEST_F(AnimateCli, SummaryLineWhenNotATerminal) {
  const ProcessResult run =
      rotvizIn(folder_, {"animate", "--size", "64x48", "--frames", "2", "-o", "f%d.png"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.err.find("wrote 2 frames"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_EQ(run.err.find('\r'), std::string::npos) << "no progress bar off a terminal";
}

TEST_F(AnimateCli, VideoWithFfmpegOrAClearMessage) {
  const bool haveFfmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
  const ProcessResult run =
      rotvizIn(folder_, with(kSmall, {"--frames", "4", "-o", "f%d.png", "--video", "a.mp4"}));
  if (haveFfmpeg) {
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_GT(fs::file_size(folder_ / "a.mp4"), 0u);
    for (const char* name : {"f0.png", "f1.png", "f2.png", "f3.png"}) {
      EXPECT_TRUE(fs::exists(folder_ / name)) << name;
    }
  } else {
    // Said before any frame is drawn (it was said after the last).
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("apt-get install ffmpeg"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(folder_ / "f0.png"));
  }
}

// Regression: --video without -o had no frames to assemble. The frames now go to
// a temporary folder (under TMPDIR) that is removed once the video is made; without ffmpeg
// nothing is rendered. A stand-in ffmpeg on PATH checks the frames and writes the video.
TEST_F(AnimateCli, VideoAloneUsesATemporaryFolder) {
  fs::create_directories(folder_ / "bin");
  fs::create_directories(folder_ / "tmp");
  const fs::path fake = folder_ / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "for a; do last=$a; done\n"
                         "while [ $# -gt 0 ]; do [ \"$1\" = -i ] && pattern=$2; shift; done\n"
                         "dir=$(dirname \"$pattern\")\n"
                         "ls \"$dir\" > \"$PWD/frames.txt\"\n"
                         "echo \"$dir\" > \"$PWD/folder.txt\"\n"
                         "echo video > \"$last\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  const std::string tmp = "TMPDIR=" + (folder_ / "tmp").string();
  std::vector<std::string> args = {"PATH=" + (folder_ / "bin").string() + ":/usr/bin:/bin", tmp,
                                   rotviz::test::rotvizExe()};
  args = with(args, with(kSmall, {"--frames", "3", "--video", "v.mp4", "--quiet"}));
  const ProcessResult run = rotviz::test::runIn(folder_, "env", args);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(readFile(folder_ / "v.mp4"), "video\n");
  EXPECT_EQ(readFile(folder_ / "frames.txt"),
            "frame_000000.png\nframe_000001.png\nframe_000002.png\n");
  std::string folder = readFile(folder_ / "folder.txt");
  folder.pop_back();
  EXPECT_EQ(fs::path(folder).parent_path(), folder_ / "tmp");
  EXPECT_FALSE(fs::exists(folder)) << "the frames' folder was left behind";
  EXPECT_TRUE(fs::is_empty(folder_ / "tmp"));
  // No ffmpeg: exit 2 before anything is rendered, no folder made.
  fs::remove(fake);
  fs::remove(folder_ / "v.mp4");
  args[0] = "PATH=" + (folder_ / "bin").string();
  const ProcessResult none = rotviz::test::runIn(folder_, "env", args);
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.err.find("ffmpeg is not on PATH"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(folder_ / "v.mp4"));
  EXPECT_TRUE(fs::is_empty(folder_ / "tmp"));
}

// On a full disk ffmpeg said "No space left on device", exited 0, and rotviz
// renamed the broken video into place. Any message from ffmpeg (at -loglevel error), a failed
// exit or an empty file is an error naming the video, and no file is left.
TEST_F(AnimateCli, VideoThatFfmpegCouldNotWriteIsAnError) {
  fs::create_directories(folder_ / "bin");
  const fs::path fake = folder_ / "bin" / "ffmpeg";
  const std::vector<std::pair<std::string, std::string>> ffmpegs = {
      {"for a; do last=$a; done\nprintf 'partial' > \"$last\"\n"
       "echo 'v.mp4: No space left on device' >&2\nexit 0\n",
       "--video: v.mp4: ffmpeg: v.mp4: No space left on device; no video was written"},
      {"exit 0\n", "--video: v.mp4: ffmpeg wrote no video; no video was written"},
      {"for a; do last=$a; done\nprintf 'partial' > \"$last\"\nexit 3\n",
       "--video: v.mp4: ffmpeg failed (exit status 3); no video was written"},
  };
  for (const auto& [script, said] : ffmpegs) {
    std::ofstream(fake) << "#!/bin/sh\n" << script;
    fs::permissions(fake, fs::perms::owner_all);
    std::vector<std::string> args = {"PATH=" + (folder_ / "bin").string() + ":/usr/bin:/bin",
                                     rotviz::test::rotvizExe()};
    args =
        with(args, with(kSmall, {"--frames", "3", "-o", "f%d.png", "--video", "v.mp4", "--quiet"}));
    const ProcessResult run = rotviz::test::runIn(folder_, "env", args);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_NE(run.err.find(said), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(folder_ / "v.mp4"));
    for (const auto& item : fs::directory_iterator(folder_)) {
      EXPECT_EQ(item.path().filename().string().find(".tmp"), std::string::npos)
          << item.path() << " was left behind";
    }
  }
}

struct BadAnimate {
  std::vector<std::string> args;
  std::string mention;  // what the message must name
};

TEST_F(AnimateCli, BadInputExitsTwoNamingItAndWritesNothing) {
  const std::vector<BadAnimate> cases = {
      {{"--frames", "0", "-o", "f%d.png"}, "--frames"},
      {{"--frames", "-3", "-o", "f%d.png"}, "--frames"},
      {{"--frames", "3", "-o", "same.png"}, "overwrite"},
      {{"--frames", "3", "-o", "f%d_%d.png"}, "more than one"},
      {{"--frames", "3", "-o", "f%5d.png"}, "%04d"},
      {{"--frames", "3", "-o", "f%d.png", "--range", "2:9"}, "--range"},
      {{"--frames", "3", "-o", "f%d.png", "--range", "2:2"}, "--range"},
      {{"--frames", "3", "-o", "f%d.png", "--range", "a:b"}, "--range"},
      {{"--frames", "3", "-o", "f%d.png", "--shard", "3/3"}, "--shard"},
      {{"--frames", "3", "-o", "f%d.png", "--shard", "1"}, "--shard"},
      {{"--frames", "3", "-o", "/proc/version/f%d.png"}, "is not a folder"},
      {{"--frames", "3", "-o", "f%d.png", "--easing", "bouncy"}, "--easing"},
      {{"--frames", "3", "-o", "f%d.png", "--hold-end", "-1"}, "--hold-end"},
      {{"--frames", "3", "-o", "f%d.png", "--fps", "0"}, "--fps"},
      {{"--frames", "3", "-o", "f%d.png", "--fps", "1e-9"}, "--fps: must be between 0.001"},
      {{"--frames", "3", "-o", "f%d.png", "--fps", "1e300"}, "got 1e+300"},
      {{"--frames", "3", "-o", "f%d.png", "--video", "a.avi"}, ".mp4"},
      {{"--frames", "3", "-o", "f%d.png", "--video", "a.mp4", "--shard", "0/2"}, "whole sequence"},
      {{"--frames", "200000", "-o", "f%d.png"},
       "--frames: must be a whole number between 1 and 100000"},
      {{"--frames", "3", "-o", "f%d.png", "--size", "0x10"}, "--size"},
      {{"--frames", "3", "-o", "f%d.png", "--axis", "0,0,0", "--angle", "3"}, "axis"},
      {{"--frames", "3", "-o", "f%d.eps"}, ".png, .pdf and .svg"},
      {{"--frames", "3", "-o", "f%d.pdf", "--video", "a.mp4"}, "--video: needs PNG frames"},
      {{"--frames", "3", "-o", "f%d.svg", "--resume"}, "--resume: PNG frames only"},
  };
  for (const BadAnimate& c : cases) {
    const ProcessResult run = rotvizIn(folder_, with({"animate", "--quiet"}, c.args));
    std::string joined;
    for (const std::string& a : c.args) {
      joined += a + " ";
    }
    EXPECT_EQ(run.exitCode, 2) << joined << run.err;
    EXPECT_TRUE(run.out.empty()) << joined;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << joined << run.err;
    EXPECT_NE(run.err.find(c.mention), std::string::npos) << joined << run.err;
    EXPECT_TRUE(files().empty()) << joined;
  }
}

// A folder that cannot be written: exit 2 naming the frame, no temporary left behind.
TEST_F(AnimateCli, UnwritableFolder) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "root writes into read-only folders";
  }
  fs::create_directories(folder_ / "ro");
  fs::permissions(folder_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const ProcessResult run = rotvizIn(folder_, with(kSmall, {"--frames", "3", "-o", "ro/f%d.png"}));
  fs::permissions(folder_ / "ro", fs::perms::owner_all);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("ro/f0.png"), std::string::npos) << run.err;
  EXPECT_TRUE(files("ro").empty());
}

// A full disk: the file size limit (RLIMIT_FSIZE, with SIGXFSZ ignored so that write fails
// with EFBIG as on a full disk) makes every frame's write fail. Exit 2 naming the frame, no
// temporary left behind, and the frames an earlier run wrote stay intact.
TEST_F(AnimateCli, WriteFailureNamesTheFrameAndKeepsEarlierFrames) {
  const std::vector<std::string> args = {"animate",  "--size", "320x240", "--quiet",
                                         "--frames", "5",      "-o",      "f%d.png"};
  ASSERT_EQ(rotvizIn(folder_, with(args, {"--range", "0:2"})).exitCode, 0);
  const std::string before = readFile(folder_ / "f0.png");
  const ProcessResult run = rotviz::test::runIn(
      folder_, "sh",
      with({"-c", "trap '' XFSZ; ulimit -f 4; exec \"$0\" \"$@\"", rotviz::test::rotvizExe()},
           with(args, {"--range", "2:5"})));
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_NE(run.err.find("f2.png"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("File too large"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"f0.png", "f1.png"}));
  EXPECT_EQ(readFile(folder_ / "f0.png"), before);
}

// Starts `rotviz animate ARGS` in `folder` and returns its pid once `firstFrame` is there (once
// any PNG is, for an empty name), or after a minute.
pid_t startAnimate(const fs::path& folder, const std::vector<std::string>& args,
                   const std::string& firstFrame) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0) {
      _exit(127);
    }
    std::vector<std::string> all = {rotviz::test::rotvizExe(), "animate"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) {
      argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    execv(rotviz::test::rotvizExe(), argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto there = [&] {
    if (!firstFrame.empty()) {
      return fs::exists(folder / firstFrame);
    }
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".png") {
        return true;
      }
    }
    return false;
  };
  while (!there() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pid;
}

// A run of 320x240 frames named f%03d.png; the frame count goes last.
const std::vector<std::string> kFrameRun = {"--size", "320x240",   "--quiet",
                                            "-o",     "f%03d.png", "--frames"};

// Killed at any moment (SIGKILL: no handler runs), a run leaves only complete PNGs under their
// final names: each one decodes in full. Each round is killed after its first frame appears
// (plus a random delay) and before its last, so every round checks some complete frames and
// a run cut short (the test once passed with no frame written at all).
TEST_F(AnimateCli, KilledRunsLeaveOnlyCompletePngs) {
  constexpr int kFrames = 400;
  std::mt19937 random(12345);
  std::uniform_int_distribution<int> delayMs(0, 150);
  for (int round = 0; round < 6; ++round) {
    const fs::path sub = folder_ / std::to_string(round);
    fs::create_directories(sub);
    const pid_t pid = startAnimate(sub, with(kFrameRun, {std::to_string(kFrames)}), "");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs(random)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "round " << round << ": the run ended before it was killed (status " << status << ")";
    int complete = 0;
    for (const auto& entry : fs::directory_iterator(sub)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".png") {
        // After SIGKILL: temporaries, and the pattern's lock file (the next run removes both).
        EXPECT_TRUE(name.find(".tmp-") != std::string::npos || name == ".f%03d.png.rotviz-lock")
            << "only temporaries besides PNGs: " << name;
        continue;
      }
      const rotviz::Result<rotviz::image::Image> image =
          rotviz::image::readPng(entry.path().string());
      EXPECT_TRUE(image.ok()) << image.error().message();
      EXPECT_EQ(image.ok() ? image->width : 0, 320) << name;
      complete += image.ok() && image->width == 320 ? 1 : 0;
    }
    EXPECT_GE(complete, 1) << "round " << round << ": no complete frame to check";
    EXPECT_LT(complete, kFrames) << "round " << round << ": not cut short";
  }
}

// SIGTERM (what `timeout` sends) and SIGINT (Ctrl-C) left *.tmp-XXXXXX files; now
// the run removes its temporaries and dies of the signal, leaving only complete PNGs.
TEST_F(AnimateCli, StoppedRunsLeaveNoTemporaries) {
  for (const int signal : {SIGTERM, SIGINT, SIGTERM, SIGINT}) {
    const fs::path sub =
        folder_ / ("stopped-" + std::to_string(signal) + "-" + std::to_string(std::rand()));
    fs::create_directories(sub);
    const pid_t pid = startAnimate(sub, with(kFrameRun, {"400"}), "");
    ASSERT_GT(pid, 0);
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal)
        << "the run did not die of signal " << signal << " (status " << status << ")";
    int frames = 0;
    for (const auto& entry : fs::directory_iterator(sub)) {
      const std::string name = entry.path().filename().string();
      EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name << " was left behind";
      rotviz::image::Image image;
      auto read585 = rotviz::image::readPng(entry.path().string());
      EXPECT_TRUE(read585.ok()) << name;
      if (read585.ok()) {
        image = std::move(read585).value();
      }
      ++frames;
    }
    EXPECT_GE(frames, 1);
    EXPECT_LT(frames, 400) << "not cut short";
  }
}

// The frames' folder of --video without -o, the video being written and ffmpeg itself go too.
TEST_F(AnimateCli, StoppedVideoLeavesNothing) {
  fs::create_directories(folder_ / "bin");
  fs::create_directories(folder_ / "tmp");
  const fs::path fake = folder_ / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "for a; do last=$a; done\n"
                         "echo partial > \"$last\"\n"
                         "echo $$ > \"$PWD/ffmpeg.pid\"\n"
                         "exec sleep 60\n";
  fs::permissions(fake, fs::perms::owner_all);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(folder_.c_str()) != 0) {
      _exit(127);
    }
    const std::string path = "PATH=" + (folder_ / "bin").string() + ":/usr/bin:/bin";
    const std::string tmp = "TMPDIR=" + (folder_ / "tmp").string();
    execl("/usr/bin/env", "env", path.c_str(), tmp.c_str(), rotviz::test::rotvizExe(), "animate",
          "--size", "64x48", "--frames", "3", "--video", "v.mp4", "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(folder_ / "ffmpeg.pid") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  pid_t ffmpeg = 0;
  std::ifstream(folder_ / "ffmpeg.pid") >> ffmpeg;
  ASSERT_GT(ffmpeg, 0) << "ffmpeg never started";
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_TRUE(fs::is_empty(folder_ / "tmp")) << "the frames' folder was left behind";
  for (const auto& entry : fs::directory_iterator(folder_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find("v.mp4"), std::string::npos) << name << " was left behind";
  }
  EXPECT_NE(::kill(ffmpeg, 0), 0) << "ffmpeg outlived the run";
  if (::kill(ffmpeg, 0) == 0) {
    ::kill(ffmpeg, SIGKILL);
  }
}

// Two runs writing one pattern's frames mixed them silently. A second run whose
// frames overlap is refused while the first runs; the shards of one count run side by side;
// after a SIGKILL, --resume removes the dead run's temporaries and renders only what is missing.
TEST_F(AnimateCli, OneRunAtATimeWritesAPatternsFrames) {
  const std::vector<std::string> many = {"--size", "320x240", "--quiet",  "--frames",
                                         "400",    "-o",      "f%03d.png"};
  const pid_t first = startAnimate(folder_, many, "f000.png");
  ASSERT_GT(first, 0);
  // Stopped, it holds its lock for as long as the checks take, however loaded the machine is
  // (a run that finished its frames first made this test fail under ASan on a busy machine).
  kill(first, SIGSTOP);
  const ProcessResult second =
      rotvizIn(folder_, with(kSmall, {"--frames", "400", "--range", "390:400", "-o", "f%03d.png"}));
  EXPECT_EQ(second.exitCode, 2);
  EXPECT_NE(second.err.find("-o: f%03d.png: another rotviz animate is writing these frames now"),
            std::string::npos)
      << second.err;
  EXPECT_EQ(rotvizIn(folder_, with(kSmall, {"--frames", "3", "-o", "g%d.png"})).exitCode, 0);
  kill(first, SIGKILL);
  int status = 0;
  waitpid(first, &status, 0);
  std::ofstream(folder_ / "f399.png.tmp-AbCdEf") << "half a frame";
  std::ofstream(folder_ / "g9.png.tmp-AbCdEf") << "not ours";

  const ProcessResult resumed = rotvizIn(
      folder_, {"animate", "--size", "320x240", "--frames", "400", "-o", "f%03d.png", "--resume"});
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("already written"), std::string::npos) << resumed.err;
  int frames = 0;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("f")) {
      EXPECT_EQ(entry.path().extension(), ".png") << name << " was left behind";
      frames += 1;
    }
  }
  EXPECT_EQ(frames, 400);
  EXPECT_TRUE(fs::exists(folder_ / "g9.png.tmp-AbCdEf")) << "another pattern's file went";
  EXPECT_FALSE(fs::exists(folder_ / ".f%03d.png.rotviz-lock"));
  const ProcessResult again = rotvizIn(
      folder_, {"animate", "--size", "320x240", "--frames", "400", "-o", "f%03d.png", "--resume"});
  EXPECT_NE(again.err.find("wrote 0 frames"), std::string::npos) << again.err;

  // Shards of one count side by side; the same shard twice is refused.
  const std::vector<std::string> shard0 = {"--size", "320x240",   "--quiet", "--frames", "400",
                                           "-o",     "s%03d.png", "--shard", "0/2"};
  const pid_t even = startAnimate(folder_, shard0, "s000.png");
  ASSERT_GT(even, 0);
  kill(even, SIGSTOP);
  const ProcessResult odd = rotvizIn(folder_, with(kSmall, {"--frames", "400", "-o", "s%03d.png",
                                                            "--shard", "1/2", "--range", "0:20"}));
  EXPECT_EQ(odd.exitCode, 0) << odd.err;
  const ProcessResult twice =
      rotvizIn(folder_, with(kSmall, {"--frames", "400", "-o", "s%03d.png", "--shard", "0/2"}));
  EXPECT_EQ(twice.exitCode, 2) << twice.err;
  kill(even, SIGKILL);
  waitpid(even, &status, 0);
}

}  // namespace

// Scene files through the command line: --print-scene loads again to the same image (byte for
// byte), flags given beside --scene win, animate takes the scene's animation values.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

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

// Renders `scene` in `folder` and prints it resolved; the printed scene must render to the same
// bytes and print the same again. Returns what was printed (null when a step failed).
json printedSceneRoundTrips(const fs::path& folder, const std::string& scene) {
  const ProcessResult still = rotvizIn(folder, {"render", "--scene", scene, "-o", "first.png"});
  EXPECT_EQ(still.exitCode, 0) << still.err;
  const ProcessResult printed = rotvizIn(folder, {"render", "--scene", scene, "--print-scene"});
  EXPECT_EQ(printed.exitCode, 0) << printed.err;
  if (still.exitCode != 0 || printed.exitCode != 0) {
    return nullptr;
  }
  std::ofstream(folder / "printed.json") << printed.out;
  const ProcessResult again =
      rotvizIn(folder, {"render", "--scene", "printed.json", "-o", "again.png"});
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(readFile(folder / "first.png"), readFile(folder / "again.png"))
      << scene << ": the printed scene draws another picture";
  EXPECT_EQ(rotvizIn(folder, {"render", "--scene", "printed.json", "--print-scene"}).out,
            printed.out)
      << scene << ": printing the printed scene gives another text";
  return json::parse(printed.out);
}

class SceneCli : public rotviz::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    std::ofstream(folder_ / "fig.json") << R"({
      "rotation": [{"axis": [1, 2, 3], "angle": 140, "improper": true}, "axis=0,0,1;angle=40"],
      "image": {"size": [240, 180], "background": "#f4f0e8"},
      "camera": {"view": [-100, 20]},
      "style": {"theme": "print", "font_scale": 1.2},
      "animation": {"frames": 4, "hold_end": 1, "easing": "smooth"}
    })";
  }
};

TEST_F(SceneCli, PrintedSceneRendersTheSameBytes) {
  const json resolved = printedSceneRoundTrips(folder_, "fig.json");
  ASSERT_FALSE(resolved.is_null());
  EXPECT_EQ(resolved["image"]["size"], "240x180");
  EXPECT_EQ(resolved["style"]["theme"], "print");
  EXPECT_EQ(resolved["rotation"].size(), 2u);
  EXPECT_EQ(resolved["rotation"][0]["sigma"], -1);
}

TEST_F(SceneCli, FlagsBesideTheSceneWin) {
  const ProcessResult printed =
      rotvizIn(folder_, {"render", "--scene", "fig.json", "--size", "320x200", "--theme", "dark",
                         "--axis", "0,0,1", "--angle", "90", "--print-scene"});
  ASSERT_EQ(printed.exitCode, 0) << printed.err;
  const json resolved = json::parse(printed.out);
  EXPECT_EQ(resolved["image"]["size"], "320x200");
  EXPECT_EQ(resolved["style"]["theme"], "dark");
  ASSERT_EQ(resolved["rotation"].size(), 1u);
  EXPECT_EQ(resolved["rotation"][0]["sigma"], 1);
  EXPECT_EQ(resolved["camera"]["view"][0], -100);  // from the scene: not given as a flag
}

TEST_F(SceneCli, AnimateTakesTheScenesAnimation) {
  const ProcessResult run = rotvizIn(folder_, {"animate", "--scene", "fig.json", "-o", "f%d.png",
                                               "--quiet", "--manifest", "m.json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json m = json::parse(readFile(folder_ / "m.json"));
  EXPECT_EQ(m["frame_count"], 5);  // 4 frames and a hold of 1
  EXPECT_EQ(m["easing"], "smooth");
  EXPECT_EQ(m["width"], 240);
  const ProcessResult shorter =
      rotvizIn(folder_, {"animate", "--scene", "fig.json", "--frames", "2", "--print-scene"});
  EXPECT_EQ(json::parse(shorter.out)["animation"]["frames"], 2);
}

// Panels are laid out and drawn in the library (tests/pipeline); here, what only the process
// shows: a grid that does not fit is exit 2 with nothing written.
TEST_F(SceneCli, PanelsThatDoNotFitWriteNothing) {
  std::ofstream(folder_ / "tight.json")
      << R"({"image": {"size": [100, 100]}, "panels": [{}, {}, {}, {}]})";
  const ProcessResult tight = rotvizIn(folder_, {"render", "--scene", "tight.json", "-o", "t.png"});
  EXPECT_EQ(tight.exitCode, 2);
  EXPECT_NE(tight.err.find("do not fit"), std::string::npos) << tight.err;
  EXPECT_FALSE(fs::exists(folder_ / "t.png"));
}

// rotviz batch: every good entry rendered (the same bytes as rotviz render of that scene), a bad
// one reported with its line while the others still render, exit 2; a folder of scenes too.
TEST_F(SceneCli, BatchRendersEveryGoodEntry) {
  std::ofstream(folder_ / "list.jsonl")
      << R"({"scene": "fig.json", "output": "one.png"})"
         "\n"
      << R"({"scene": {"image": {"background": "blu"}}, "output": "bad.png"})"
         "\n"
      << "\n"
      << R"({"scene": {"rotation": "axis=0,0,1;angle=30", "image": {"size": "120x90"}}, "output": "two.png"})"
      << "\n";
  const ProcessResult run = rotvizIn(folder_, {"batch", "list.jsonl"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("list.jsonl:2: scene: image.background"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("2 of 3 figures rendered"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder_ / "bad.png"));
  ASSERT_EQ(rotvizIn(folder_, {"render", "--scene", "fig.json", "-o", "ref.png"}).exitCode, 0);
  EXPECT_EQ(readFile(folder_ / "one.png"), readFile(folder_ / "ref.png"));
  EXPECT_TRUE(fs::exists(folder_ / "two.png"));
  fs::create_directories(folder_ / "scenes");
  fs::copy_file(folder_ / "fig.json", folder_ / "scenes" / "a.json");
  std::ofstream(folder_ / "scenes" / "b.json")
      << R"({"style": {"theme": "dark"}, "image": {"size": [100, 80]}})";
  const ProcessResult folder = rotvizIn(folder_, {"batch", "scenes", "--quiet"});
  EXPECT_EQ(folder.exitCode, 0) << folder.err;
  EXPECT_TRUE(folder.err.empty()) << folder.err;
  EXPECT_EQ(readFile(folder_ / "scenes" / "a.png"), readFile(folder_ / "ref.png"));
  EXPECT_TRUE(fs::exists(folder_ / "scenes" / "b.png"));
}

// The files of a folder, name to bytes.
std::map<std::string, std::string> contentsOf(const fs::path& folder) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::directory_iterator(folder)) {
    out[entry.path().filename().string()] = readFile(entry.path());
  }
  return out;
}

// batch --shard: the shards of one list, each given its part as I/N, by a Slurm job array's
// variables or by a Kubernetes Indexed Job's index, make together the files one run makes, byte
// for byte (PNG, PDF with its .pdf_tex, SVG). --resume then makes only what is missing or older
// than what it reads; a run killed (SIGKILL) midway leaves only whole files, and --resume
// finishes it to the same bytes.
TEST_F(SceneCli, BatchShardsAddUpToOneRunAndResumeFinishesAStoppedOne) {
  std::ofstream list(folder_ / "list.jsonl");
  for (int k = 0; k < 10; ++k) {
    const std::string output = "f" + std::to_string(k) +
                               (k == 3   ? ".pdf"
                                : k == 6 ? ".svg"
                                         : ".png");
    list << json{{"scene", k == 5
                               ? json("fig.json")
                               : json{{"rotation", {{"axis", {1, 2, 3}}, {"angle", 10 + 17 * k}}},
                                      {"image", {{"size", {200, 150}}}}}},
                 {"output", output},
                 {"latex", k == 3}}
                .dump()
         << "\n";
  }
  list.close();
  const auto batch = [&](const std::vector<std::string>& variables,
                         const std::vector<std::string>& args) {
    std::vector<std::string> all = {"SOURCE_DATE_EPOCH=1"};
    all.insert(all.end(), variables.begin(), variables.end());
    all.push_back(rotviz::test::rotvizExe());
    all.push_back("batch");
    all.push_back("list.jsonl");
    all.insert(all.end(), args.begin(), args.end());
    return rotviz::test::runIn(folder_, "env", all);
  };
  const ProcessResult whole = batch({}, {"--out-dir", "whole"});
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const std::map<std::string, std::string> expected = contentsOf(folder_ / "whole");
  ASSERT_EQ(expected.size(), 11u);  // ten figures and one .pdf_tex
  const std::vector<std::pair<std::vector<std::string>, std::string>> shards = {
      {{}, "0/4"},
      {{"SLURM_ARRAY_TASK_ID=2", "SLURM_ARRAY_TASK_COUNT=4", "SLURM_ARRAY_TASK_MIN=1"}, "auto"},
      {{"JOB_COMPLETION_INDEX=2"}, "auto/4"},
      {{}, "3/4"}};
  for (const auto& [variables, shard] : shards) {
    const ProcessResult part = batch(variables, {"--out-dir", "sharded", "--shard", shard});
    ASSERT_EQ(part.exitCode, 0) << shard << ": " << part.err;
    EXPECT_NE(part.err.find("of the 10 figures listed"), std::string::npos) << part.err;
  }
  EXPECT_EQ(contentsOf(folder_ / "sharded"), expected);

  // Two outputs gone, and a scene file made newer than its output: those three again.
  fs::remove(folder_ / "sharded" / "f2.png");
  fs::remove(folder_ / "sharded" / "f3.pdf_tex");
  fs::last_write_time(folder_ / "fig.json", fs::last_write_time(folder_ / "sharded" / "f5.png") +
                                                std::chrono::seconds(5));
  const fs::file_time_type untouched = fs::last_write_time(folder_ / "sharded" / "f0.png");
  const ProcessResult resumed = batch({}, {"--out-dir", "sharded", "--resume"});
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("3 of 3 figures rendered"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("7 made already"), std::string::npos) << resumed.err;
  EXPECT_EQ(fs::last_write_time(folder_ / "sharded" / "f0.png"), untouched);
  EXPECT_EQ(contentsOf(folder_ / "sharded"), expected);

  // Killed once its first figure is written.
  fs::create_directories(folder_ / "killed");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(folder_.c_str()) != 0) {
      _exit(127);
    }
    setenv("SOURCE_DATE_EPOCH", "1", 1);
    execl(rotviz::test::rotvizExe(), rotviz::test::rotvizExe(), "batch", "list.jsonl", "--out-dir",
          "killed", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(folder_ / "killed" / "f0.png") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  std::size_t kept = 0;
  for (const auto& [name, bytes] : contentsOf(folder_ / "killed")) {
    if (name.find(".tmp-") != std::string::npos) {
      continue;  // a temporary the kill left (the next run that writes that file removes it)
    }
    ASSERT_TRUE(expected.count(name)) << name;
    EXPECT_EQ(bytes, expected.at(name)) << name << " is not whole";
    ++kept;
  }
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, expected.size()) << "not cut short";
  const ProcessResult finished = batch({}, {"--out-dir", "killed", "--resume"});
  ASSERT_EQ(finished.exitCode, 0) << finished.err;
  std::map<std::string, std::string> after = contentsOf(folder_ / "killed");
  std::erase_if(after,
                [](const auto& file) { return file.first.find(".tmp-") != std::string::npos; });
  EXPECT_EQ(after, expected);
}

// A list's outputs are written through the folder opened for them, as /proc/self/fd/N. Where
// /proc is not mounted (a chroot) that was a plain path: batch made it and wrote the figures
// under it, exit 0. Now each line is refused, saying why. Run with a tmpfs over /proc in a mount
// namespace of its own (root, util-linux's unshare).
TEST_F(SceneCli, BatchWithoutProcRefusesRatherThanWritingElsewhere) {
  if (geteuid() != 0) {
    GTEST_SKIP() << "needs root, to mount over /proc in a mount namespace of its own";
  }
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "LeakSanitizer needs /proc at exit: the release build runs this";
#endif
  std::ofstream(folder_ / "list.jsonl") << R"({"scene": "fig.json", "output": "out/a.png"})"
                                        << "\n";
  const ProcessResult run =
      rotviz::test::runIn(folder_, "unshare",
                          {"--mount", "--propagation", "private", "sh", "-c",
                           std::string("mount -t tmpfs none /proc && exec ") +
                               rotviz::test::rotvizExe() + " batch list.jsonl"});
  if (run.exitCode != 2 && run.err.find("rotviz") == std::string::npos) {
    GTEST_SKIP() << "no mount namespace here: " << run.err;
  }
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_NE(run.err.find("list.jsonl:1: output: cannot write inside"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("/proc is not mounted"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder_ / "out" / "a.png"));
  EXPECT_FALSE(fs::exists(folder_ / "proc"));
}

// Regression: batch crashed (exit 139) on any scene with a title or panels, and
// refused an --out-dir that did not exist yet. Every gallery scene (titles, panels, animations'
// stills) through one batch gives the bytes `render --scene` gives for it; the folder is made.
TEST_F(SceneCli, BatchOfTheGalleryEqualsRenderOfEachScene) {
  const fs::path gallery = rotviz::test::galleryDir();
  const ProcessResult run =
      rotvizIn(folder_, {"batch", gallery.string(), "--out-dir", "made/here", "--quiet"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(gallery)) {
    if (entry.path().extension() != ".json") {
      continue;
    }
    const std::string name = entry.path().stem().string();
    ASSERT_EQ(rotvizIn(folder_, {"render", "--scene", entry.path().string(), "-o", name + ".png"})
                  .exitCode,
              0)
        << name;
    const std::string batched = readFile(folder_ / "made" / "here" / (name + ".png"));
    EXPECT_FALSE(batched.empty()) << name;
    EXPECT_TRUE(batched == readFile(folder_ / (name + ".png"))) << name << ": batch differs";
    ++compared;
  }
  EXPECT_GE(compared, 10);
  std::ofstream(folder_ / "titled.jsonl") << R"({"scene": {"title": "hi"}, "output": "t.png"})"
                                          << "\n";
  const ProcessResult titled = rotvizIn(folder_, {"batch", "titled.jsonl", "--quiet"});
  EXPECT_EQ(titled.exitCode, 0) << titled.err;
  EXPECT_TRUE(fs::exists(folder_ / "t.png"));
}

// A list from elsewhere writes only .png files inside --out-dir (or its own
// folder), reads scenes only from its folder and meshes only from each scene's folder; each
// attempt is refused by its line before anything renders, and nothing is written outside.
// A batch checked that each output stays inside where outputs go once, before rendering: a
// folder swapped for a symbolic link while an earlier line rendered took the later line's write
// out (to victim/evil.png). The write goes through the output's folder opened from there one
// folder at a time, so the swapped link is refused by the line, nothing lands where it points,
// and folders that did not exist are made (new/deeper/x.svg).
TEST_F(SceneCli, BatchWritesThroughTheFolderItOpensNotAPathSwappedLater) {
  const fs::path out = folder_ / "race";
  fs::create_directories(out / "sub");
  fs::create_directories(out / "victim");
  std::ofstream(out / "list.jsonl")
      << R"({"scene": {"image": {"size": [64, 48]}}, "output": "first.png"}
{"scene": {"image": {"size": [2000, 1500], "samples": 16}}, "output": "slow.png"}
{"scene": {"image": {"size": [64, 48]}}, "output": "sub/evil.png"}
{"scene": {"image": {"size": [64, 48]}}, "output": "new/deeper/x.svg"}
)";
  const fs::path err = folder_ / "race-stderr.txt";
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(out.c_str()) != 0 || freopen(err.c_str(), "w", stderr) == nullptr) {
      _exit(127);
    }
    execl(rotviz::test::rotvizExe(), rotviz::test::rotvizExe(), "batch", "list.jsonl",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  // Once the first line is written, every line has been checked: swap sub while slow renders.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "first.png") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  fs::rename(out / "sub", out / "sub-moved");
  fs::create_directory_symlink("victim", out / "sub");
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string said = readFile(err);
  EXPECT_NE(said.find("list.jsonl:3: output: ./sub is not a folder (a symbolic link, or a file) "
                      "now: outputs stay inside ."),
            std::string::npos)
      << said;
  EXPECT_TRUE(fs::is_empty(out / "victim"));
  EXPECT_TRUE(fs::is_empty(out / "sub-moved"));
  EXPECT_TRUE(fs::exists(out / "slow.png"));
  EXPECT_TRUE(fs::exists(out / "new" / "deeper" / "x.svg"));
  EXPECT_NE(said.find("3 of 4 figures rendered"), std::string::npos) << said;
}

TEST_F(SceneCli, BatchListsStayInsideTheirFolders) {
  const fs::path list = folder_ / "list";
  const fs::path out = folder_ / "out";
  const fs::path elsewhere = folder_ / "elsewhere";
  for (const fs::path& f : {list, out, elsewhere}) {
    fs::create_directories(f);
  }
  fs::create_directory_symlink(elsewhere, out / "link");
  std::ofstream(elsewhere / "secret.json") << R"({"image": {"size": [64, 48]}})";
  std::ofstream(elsewhere / "body.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  fs::create_symlink(elsewhere / "body.obj", list / "body.obj");
  std::ofstream(list / "ok.json") << R"({"image": {"size": [64, 48]}})";
  std::ofstream(list / "linked.json") << R"({"mesh": "body.obj", "image": {"size": [64, 48]}})";
  const std::string lines = R"({"scene": "ok.json", "output": "../list.jsonl"}
{"scene": "ok.json", "output": "/tmp/rotviz-absolute.png"}
{"scene": "ok.json", "output": "../up.png"}
{"scene": "ok.json", "output": "link/through.png"}
{"scene": "../elsewhere/secret.json", "output": "s.png"}
{"scene": "linked.json", "output": "m.png"}
{"scene": {"mesh": "../elsewhere/body.obj"}, "output": "i.png"}
{"scene": "ok.json", "output": "fine.png"}
)";
  std::ofstream(list / "list.jsonl") << lines;
  const ProcessResult run = rotvizIn(folder_, {"batch", "list/list.jsonl", "--out-dir", "out"});
  EXPECT_EQ(run.exitCode, 2);
  for (const char* said :
       {"list.jsonl:1: output: ../list.jsonl: is a .jsonl file",
        "list.jsonl:2: output: /tmp/rotviz-absolute.png is an absolute path",
        "list.jsonl:3: output: ../up.png goes up with \"..\"",
        "list.jsonl:4: output: out/link/through.png: outside the folder out",
        "list.jsonl:5: list/../elsewhere/secret.json: outside the folder list",
        "list.jsonl:6: list/linked.json: mesh: list/body.obj: outside the folder list",
        "list.jsonl:7: scene: mesh: list/../elsewhere/body.obj: outside the folder list",
        "7 failed"}) {
    EXPECT_NE(run.err.find(said), std::string::npos) << said << "\n" << run.err;
  }
  EXPECT_EQ(readFile(list / "list.jsonl"), lines);
  EXPECT_FALSE(fs::exists("/tmp/rotviz-absolute.png"));
  EXPECT_FALSE(fs::exists(folder_ / "up.png"));
  EXPECT_FALSE(fs::exists(elsewhere / "through.png"));
  EXPECT_TRUE(fs::exists(out / "fine.png"));

  // Outputs are relative to the list's folder without --out-dir; --allow-outside lifts the rule
  // for outputs, --confine widens where scenes and meshes may be.
  std::ofstream(list / "wide.jsonl") << R"({"scene": "linked.json", "output": "../up.png"})"
                                     << "\n";
  const ProcessResult wide =
      rotvizIn(folder_, {"batch", "list/wide.jsonl", "--allow-outside", "--confine", "."});
  EXPECT_EQ(wide.exitCode, 0) << wide.err;
  EXPECT_TRUE(fs::exists(folder_ / "up.png"));
}

// An explicit camera is used as given: the manifest's view matrix takes the eye to the origin
// and the target onto the view axis (−z).
TEST_F(SceneCli, ExplicitCameraIsUsedAsGiven) {
  std::ofstream(folder_ / "eye.json")
      << R"({"camera": {"eye": [3, -4, 2], "target": [0, 0, 0.5]}, "image": {"size": [200, 150]}})";
  const ProcessResult run =
      rotvizIn(folder_, {"render", "--scene", "eye.json", "-o", "e.png", "--manifest", "e.json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json m = json::parse(readFile(folder_ / "e.json"));
  const Eigen::Matrix4d view = rotviz::test::matrixOf(m["view"]);
  const auto apply = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d((view * p.homogeneous()).head<3>());
  };
  EXPECT_LT(apply(Eigen::Vector3d(3, -4, 2)).norm(), 1e-12);
  const Eigen::Vector3d target = apply(Eigen::Vector3d(0, 0, 0.5));
  EXPECT_LT(std::hypot(target.x(), target.y()), 1e-12);
  EXPECT_LT(target.z(), 0.0);
}

}  // namespace

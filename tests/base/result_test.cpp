// rotviz::Error: what is wrong kept apart from where, formatted into one line once
// (Error::message); withContext names a place before all the error names, once.
#include "rotviz/base/result.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace rotviz {
namespace {

TEST(Error, TheLineNamesThePlacesTheFileAndTheKeyBeforeWhat) {
  EXPECT_EQ(Error("not a number").message(), "not a number");
  EXPECT_EQ(errorAt("fig.json", "", "not valid JSON").message(), "fig.json: not valid JSON");
  EXPECT_EQ(errorAt("fig.json", "objects[2].fit", "not one of fill, contain").message(),
            "fig.json: objects[2].fit: not one of fill, contain");
  Error keyOnly("must be within 0..1");
  keyOnly.key = "threshold";
  EXPECT_EQ(keyOnly.message(), "threshold: must be within 0..1");
  const Error placed = withContext("--scene", errorAt("fig.json", "mesh", "no such file"));
  EXPECT_EQ(placed.message(), "--scene: fig.json: mesh: no such file");
  // The parts stay apart: where, the file and the key are the input's, what is the fault's.
  EXPECT_EQ(placed.where, std::vector<std::string>{"--scene"});
  EXPECT_EQ(placed.file, "fig.json");
  EXPECT_EQ(placed.key, "mesh");
  EXPECT_EQ(placed.what, "no such file");
}

TEST(Error, APlaceNamedFirstAlreadyIsNotNamedAgain) {
  const Error flag = withContext("--manifest", Error("cannot write"));
  EXPECT_EQ(withContext("--manifest", flag).message(), "--manifest: cannot write");
  EXPECT_EQ(withContext("-o", flag).message(), "-o: --manifest: cannot write");
  // A file named first is a place too: a list's line whose scene is that line.
  const Error inLine = errorAt("list.jsonl:3", "angle", "not a number");
  EXPECT_EQ(withContext("list.jsonl:3", inLine).message(), "list.jsonl:3: angle: not a number");
  EXPECT_EQ(withContext("list.jsonl:4", inLine).message(),
            "list.jsonl:4: list.jsonl:3: angle: not a number");
}

// Seeded errors of every shape: a place is put first exactly when the line does not begin with
// it already, the rest of the line unchanged, and what always ends it.
TEST(Error, WithContextOverSeededErrors) {
  std::mt19937 random(20261225);
  const std::vector<std::string> names = {"--scene", "-o",        "fig.json", "list.jsonl:3",
                                          "frame 4", "panels[1]", "mesh"};
  const auto pick = [&] { return names[random() % names.size()]; };
  for (int i = 0; i < 500; ++i) {
    Error error("what " + std::to_string(i));
    for (int k = static_cast<int>(random() % 3); k > 0; --k) {
      error.where.push_back(pick());
    }
    error.file = random() % 2 == 0 ? pick() : "";
    error.key = random() % 2 == 0 ? "objects[" + std::to_string(i % 4) + "]" : "";
    const std::string place = pick();
    const std::string before = error.message();
    const Error after = withContext(place, error);
    const bool namedFirst = before.rfind(place + ": ", 0) == 0;
    EXPECT_EQ(after.message(), namedFirst ? before : place + ": " + before) << before;
    EXPECT_EQ(after.outermost(), place) << before;
    EXPECT_EQ(after.what, error.what);
    EXPECT_EQ(after.file, error.file);
    EXPECT_EQ(after.key, error.key);
    EXPECT_TRUE(after.message().ends_with(": " + error.what) || after.message() == error.what);
  }
}

Result<int> parsed(const std::string& text) {
  if (text.empty()) {
    return errorAt("fig.json", "angle", "empty");
  }
  return static_cast<int>(text.size());
}

Result<int> doubled(const std::string& text) {
  ROTVIZ_TRY_ASSIGN(const int n, parsed(text));
  return 2 * n;
}

TEST(Error, TryPassesTheErrorOnWhole) {
  EXPECT_EQ(*doubled("abc"), 6);
  const Result<int> failed = doubled("");
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().file, "fig.json");
  EXPECT_EQ(failed.error().key, "angle");
  EXPECT_EQ(failed.error().message(), "fig.json: angle: empty");
}

}  // namespace
}  // namespace rotviz

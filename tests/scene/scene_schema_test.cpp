// The scene format's three descriptions agree: the loader's keys (sceneKeys), the JSON Schema
// (schemas/scene.schema.json) and the documentation (docs/scene-format.md) name the same keys;
// every example scene (examples/scenes/, examples/gallery/ and the examples in the
// documentation) loads; the loader refuses every document of tests/scene/schema_cases.json.
// That the schema accepts the same examples and refuses the same documents is checked with a
// real JSON Schema validator (python3-jsonschema) by check_schema.py, the ctest
// scene.schema_validates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../support/paths.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/scene_file.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readText(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The docs' table row of a key: "| `image.samples` | … | `4` |".
std::string docsRow(const std::string& key) {
  static const std::string doc =
      readText(fs::path(rotviz::test::sourceDir()) / "docs/scene-format.md");
  const std::size_t at = doc.find("| `" + key + "` |");
  return at == std::string::npos ? std::string() : doc.substr(at, doc.find('\n', at) - at);
}

const json& schema() {
  static const json s =
      json::parse(readText(fs::path(rotviz::test::sourceDir()) / "schemas/scene.schema.json"));
  return s;
}

const json& resolve(const json& node) {
  if (node.contains("$ref")) {
    const std::string ref = node["$ref"];  // "#/$defs/name"
    return schema()["$defs"][ref.substr(ref.rfind('/') + 1)];
  }
  return node;
}

// The dotted keys the schema names: top-level properties, and the properties of the objects
// they hold (directly, through anyOf, array items or $ref).
void collectKeys(const json& rule, const std::string& prefix, std::set<std::string>& keys,
                 int depth) {
  const json& r = resolve(rule);
  if (r.contains("anyOf")) {
    for (const json& option : r["anyOf"]) {
      collectKeys(option, prefix, keys, depth);
    }
  }
  if (r.contains("items") && r["items"].is_object()) {
    collectKeys(r["items"], prefix, keys, depth);
  }
  if (r.contains("properties") && depth < 2) {
    for (const auto& [key, sub] : r["properties"].items()) {
      const std::string name = prefix.empty() ? key : prefix + "." + key;
      keys.insert(name);
      collectKeys(sub, name, keys, depth + 1);
    }
  }
}

std::set<std::string> documentedKeys() {
  std::set<std::string> keys;
  const std::string doc = readText(fs::path(rotviz::test::sourceDir()) / "docs/scene-format.md");
  const std::regex row(R"(^\| `([a-z_.]+)` \|)");
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) {
      keys.insert(m[1]);
    }
  }
  return keys;
}

TEST(SceneSchema, LoaderSchemaAndDocsNameTheSameKeys) {
  const std::set<std::string> loader(sceneKeys().begin(), sceneKeys().end());
  std::set<std::string> fromSchema;
  collectKeys(schema(), "", fromSchema, 0);
  EXPECT_EQ(fromSchema, loader);
  EXPECT_EQ(documentedKeys(), loader);
}

std::vector<std::pair<std::string, std::string>> exampleScenes() {
  std::vector<std::pair<std::string, std::string>> scenes;
  for (const char* folder : {"examples/scenes", "examples/gallery"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(rotviz::test::sourceDir()) / folder)) {
      if (entry.path().extension() == ".json") {
        scenes.emplace_back(entry.path().string(), readText(entry.path()));
      }
    }
  }
  // The documentation's own examples (```json blocks).
  const std::string doc = readText(fs::path(rotviz::test::sourceDir()) / "docs/scene-format.md");
  std::size_t at = 0;
  while ((at = doc.find("```json\n", at)) != std::string::npos) {
    const std::size_t end = doc.find("```", at + 8);
    scenes.emplace_back("docs/scene-format.md block at " + std::to_string(at),
                        doc.substr(at + 8, end - at - 8));
    at = end + 3;
  }
  return scenes;
}

// Each numeric option's range is the schema's (the table in options.hpp is what the reader
// and the flags check against), and the reader takes the ends and refuses just beyond them.
TEST(SceneSchema, NumericRangesAreTheSchemas) {
  const json& root = schema();
  for (const NumericOption& option : numericOptions()) {
    const std::string key(option.key);
    const json* node = &root;
    for (std::size_t at = 0; at != std::string::npos;) {
      const std::size_t dot = key.find('.', at);
      node = &node->at("properties")
                  .at(key.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
      at = dot == std::string::npos ? dot : dot + 1;
    }
    ASSERT_TRUE(node->contains("minimum") && node->contains("maximum")) << key;
    EXPECT_EQ(node->at("minimum").get<double>(), option.low) << key;
    EXPECT_EQ(node->at("maximum").get<double>(), option.high) << key;
    EXPECT_EQ(node->at("type"), option.integer ? "integer" : "number") << key;
    // The default: the schema's, and the docs' table's last column, are the table's.
    if (std::isnan(option.fallback)) {
      EXPECT_FALSE(node->contains("default")) << key;
    } else {
      ASSERT_TRUE(node->contains("default")) << key;
      EXPECT_EQ(node->at("default").get<double>(), option.fallback) << key;
      char fallback[32];
      std::snprintf(fallback, sizeof fallback, "`%g` |", option.fallback);
      const std::string row = docsRow(key);
      EXPECT_NE(row.find(fallback), std::string::npos) << key << ": " << row;
      char range[48];
      std::snprintf(range, sizeof range, "%g..%g", option.low, option.high);
      if (option.high < 100000) {  // the docs leave out the frame counts' far limit
        EXPECT_NE(row.find(range), std::string::npos) << key << ": " << row;
      }
    }
    const std::string section = key.substr(0, key.find('.'));
    const std::string leaf = key.substr(key.find('.') + 1);
    const auto sceneWith = [&](double value) {
      json scene = json::object();
      scene[section][leaf] = value;
      if (option.integer) {
        scene[section][leaf] = static_cast<long long>(value);
      }
      return parseScene(scene.dump(), "fig.json", "");
    };
    EXPECT_TRUE(sceneWith(option.low).ok()) << key;
    EXPECT_TRUE(sceneWith(option.high).ok()) << key;
    const double step = option.integer ? 1.0 : 1e-6 * std::max(1.0, std::abs(option.high));
    EXPECT_FALSE(sceneWith(option.high + step).ok()) << key;
    EXPECT_FALSE(sceneWith(option.low - step).ok()) << key;
    EXPECT_FALSE(checkRange(option, option.high + step).ok()) << key;
    EXPECT_TRUE(checkRange(option, option.low).ok()) << key;
  }
}

TEST(SceneSchema, ExamplesLoad) {
  const auto scenes = exampleScenes();
  ASSERT_GE(scenes.size(), 6u);
  for (const auto& [name, text] : scenes) {
    const Result<SceneFile> scene = parseScene(text, name, fs::path(name).parent_path().string());
    EXPECT_TRUE(scene.ok()) << name << ": " << (scene.ok() ? "" : scene.error().message());
  }
}

TEST(SceneSchema, LoaderRefusesWhatTheSchemaRefuses) {
  const json cases =
      json::parse(readText(fs::path(rotviz::test::sourceDir()) / "tests/scene/schema_cases.json"));
  ASSERT_GE(cases["invalid"].size(), 20u);
  for (const json& bad : cases["invalid"]) {
    EXPECT_FALSE(parseScene(bad.dump(), "bad.json", "").ok()) << bad.dump();
  }
}

}  // namespace
}  // namespace rotviz

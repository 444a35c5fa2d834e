// The scene format's three descriptions agree: the loader's keys (sceneKeys), the JSON Schema
// (schemas/scene.schema.json) and the documentation (docs/scene-format.md) name the same keys;
// every example scene (examples/scenes/, and the examples in the documentation) validates
// against the schema and loads; documents the loader refuses are refused by the schema too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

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

const json& schema() {
  static const json s =
      json::parse(readText(fs::path(ROTVIZ_SOURCE_DIR) / "schemas/scene.schema.json"));
  return s;
}

const json& resolve(const json& node) {
  if (node.contains("$ref")) {
    const std::string ref = node["$ref"];  // "#/$defs/name"
    return schema()["$defs"][ref.substr(ref.rfind('/') + 1)];
  }
  return node;
}

// The subset of JSON Schema the file uses: type, enum, properties, additionalProperties,
// required, items, minItems/maxItems, minimum/maximum, minLength/maxLength, pattern, anyOf,
// $ref.
bool valid(const json& value, const json& rule) {
  const json& r = resolve(rule);
  if (r.contains("anyOf")) {
    return std::any_of(r["anyOf"].begin(), r["anyOf"].end(),
                       [&](const json& option) { return valid(value, option); });
  }
  if (r.contains("enum") &&
      std::find(r["enum"].begin(), r["enum"].end(), value) == r["enum"].end()) {
    return false;
  }
  if (r.contains("type")) {
    const std::string type = r["type"];
    const bool ok =
        (type == "object" && value.is_object()) || (type == "array" && value.is_array()) ||
        (type == "string" && value.is_string()) || (type == "number" && value.is_number()) ||
        (type == "integer" && value.is_number_integer()) ||
        (type == "boolean" && value.is_boolean());
    if (!ok) {
      return false;
    }
  }
  if (value.is_number()) {
    if (r.contains("minimum") && value.get<double>() < r["minimum"].get<double>()) {
      return false;
    }
    if (r.contains("maximum") && value.get<double>() > r["maximum"].get<double>()) {
      return false;
    }
  }
  if (value.is_string()) {
    if (r.contains("minLength") &&
        value.get<std::string>().size() < r["minLength"].get<std::size_t>()) {
      return false;
    }
    if (r.contains("pattern") &&
        !std::regex_search(value.get<std::string>(), std::regex(r["pattern"].get<std::string>()))) {
      return false;
    }
  }
  if (value.is_array()) {
    if (r.contains("minItems") && value.size() < r["minItems"].get<std::size_t>()) {
      return false;
    }
    if (r.contains("maxItems") && value.size() > r["maxItems"].get<std::size_t>()) {
      return false;
    }
    if (r.contains("items")) {
      for (const json& item : value) {
        if (!valid(item, r["items"])) {
          return false;
        }
      }
    }
  }
  if (value.is_object() && r.contains("required")) {
    for (const json& key : r["required"]) {
      if (!value.contains(key.get<std::string>())) {
        return false;
      }
    }
  }
  if (value.is_string() && r.contains("maxLength") &&
      value.get<std::string>().size() > r["maxLength"].get<std::size_t>()) {
    return false;
  }
  if (value.is_object() && r.contains("properties")) {
    for (const auto& [key, item] : value.items()) {
      if (!r["properties"].contains(key)) {
        if (r.value("additionalProperties", true) == false) {
          return false;
        }
        continue;
      }
      if (!valid(item, r["properties"][key])) {
        return false;
      }
    }
  }
  return true;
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
  const std::string doc = readText(fs::path(ROTVIZ_SOURCE_DIR) / "docs/scene-format.md");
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
  for (const auto& entry :
       fs::directory_iterator(fs::path(ROTVIZ_SOURCE_DIR) / "examples/scenes")) {
    scenes.emplace_back(entry.path().string(), readText(entry.path()));
  }
  // The documentation's own examples (```json blocks).
  const std::string doc = readText(fs::path(ROTVIZ_SOURCE_DIR) / "docs/scene-format.md");
  std::size_t at = 0;
  while ((at = doc.find("```json\n", at)) != std::string::npos) {
    const std::size_t end = doc.find("```", at + 8);
    scenes.emplace_back("docs/scene-format.md block at " + std::to_string(at),
                        doc.substr(at + 8, end - at - 8));
    at = end + 3;
  }
  return scenes;
}

TEST(SceneSchema, ExamplesValidateAndLoad) {
  const auto scenes = exampleScenes();
  ASSERT_GE(scenes.size(), 6u);
  for (const auto& [name, text] : scenes) {
    EXPECT_TRUE(valid(json::parse(text), schema())) << name;
    const Result<SceneFile> scene = parseScene(text, name, "");
    EXPECT_TRUE(scene.ok()) << name << ": " << (scene.ok() ? "" : scene.error().message);
  }
}

TEST(SceneSchema, WhatTheLoaderRefusesTheSchemaRefuses) {
  for (const char* bad : {R"({"camera": {"veiw": [1, 2]}})", R"({"image": {"samples": 0}})",
                          R"({"style": {"theme": "neon"}})", R"({"animation": {"frames": 0}})",
                          R"({"rotation": {"axsi": [1, 0, 0]}})", R"({"image": {"size": "wide"}})",
                          R"({"labels": "yes"})", R"({"mesh": true})", R"({"rotation": []})",
                          R"({"objects": [{"to": [1, 0, 0]}]})",
                          R"({"objects": [{"type": "arrow"}]})", R"({"figure": "all"})"}) {
    EXPECT_FALSE(parseScene(bad, "bad.json", "").ok()) << bad;
    EXPECT_FALSE(valid(json::parse(bad), schema())) << bad;
  }
}

}  // namespace
}  // namespace rotviz

// The settings groups' field tables (private to rotviz::scene): for each key of "image",
// "camera", "style", "animation" and the body's "mesh" object, its name in the scene file, the flag
// that sets it, how it is read into its group (from the scene file, and from the flag's text) and
// how it is written out of it. One table per group drives the reader (readGroup), the flags that
// set a group's keys (readSettingFlag, rotviz/scene/setting_flags.hpp), the printed scene
// (writeGroup, rotviz/scene/settings_json.hpp) and the key lists (sceneKeys and its suggestions,
// the schema test); a key is added by adding a row.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/settings.hpp"
#include "scene_reader.hpp"

namespace rotviz::scene_reader {

template <typename Group>
struct Field {
  std::string key;   // in the scene file's group: "samples"
  std::string flag;  // on the command line: "--samples" (empty: none)
  // Reads the key's node into the group.
  std::function<Result<void>(const Reader&, const Node&, Group&)> read;
  // Writes the key and its value where the group gives it.
  std::function<void(JsonWriter&, const Group&)> write;
  // Reads the flag's text into the group, with the key's checks; a switch's text is ignored.
  // The error does not name the flag. Empty: the command line reads the flag itself (--size,
  // --crop), or there is none.
  std::function<Result<void>(const std::string&, Group&)> parse;
};

template <typename Group>
struct GroupFields {
  std::string name;                  // "image"
  std::vector<Field<Group>> fields;  // in the order the printed scene writes them
  // What the keys say of one another, checked once they are read (empty: nothing).
  std::function<Result<void>(const Reader&, const Node&, const Group&)> check;

  [[nodiscard]] std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const Field<Group>& field : fields) {
      out.push_back(field.key);
    }
    return out;
  }
};

const GroupFields<Settings::Image>& imageFields();
const GroupFields<Settings::Camera>& cameraFields();
const GroupFields<Settings::Style>& styleFields();
const GroupFields<Settings::Animation>& animationFields();
// The body's keys in the object form of "mesh" (besides "file", which is read with the scene
// file's folder): how it is fitted. They are top-level values of Settings.
const GroupFields<Settings>& bodyFields();
// Every key of the object form of "mesh": "file", then bodyFields'.
const std::vector<std::string>& meshKeys();

// The group's node read into `out`: every key must be the table's, each is read by its row.
template <typename Group>
Result<void> readGroup(const Reader& r, const Node& node, const GroupFields<Group>& group,
                       Group& out) {
  ROTVIZ_TRY(r.keysOf(node, group.keys()));
  for (const Field<Group>& field : group.fields) {
    if (node.value.contains(field.key)) {
      ROTVIZ_TRY(field.read(r, Reader::child(node, field.key), out));
    }
  }
  return group.check ? group.check(r, node, out) : Result<void>{};
}

}  // namespace rotviz::scene_reader

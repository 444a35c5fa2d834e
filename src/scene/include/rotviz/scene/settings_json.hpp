// The settings groups as a scene file gives them: `"image": {…}` with the keys the group sets,
// in the format's order (docs/scene-format.md). --print-scene writes its groups with these, and
// the scene reader reads the same keys back.
#pragma once

#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/settings.hpp"

namespace rotviz {

void writeGroup(JsonWriter& json, const Settings::Image& image);
void writeGroup(JsonWriter& json, const Settings::Camera& camera);
void writeGroup(JsonWriter& json, const Settings::Style& style);
void writeGroup(JsonWriter& json, const Settings::Animation& animation);

}  // namespace rotviz

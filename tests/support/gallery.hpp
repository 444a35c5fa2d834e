// The scenes the figure-quality tests measure: the default figure (an empty path) and every
// scene of examples/gallery/ but the contact sheet (a grid of the others), sorted.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace rotviz::test {

inline std::vector<std::string> galleryScenes(const std::string& folder) {
  std::vector<std::string> scenes = {""};
  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".json" &&
        entry.path().filename().string() != "contact_sheet.json") {
      scenes.push_back(entry.path().string());
    }
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

}  // namespace rotviz::test

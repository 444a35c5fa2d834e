// The settings groups' field table (src/scene/setting_fields.cpp) on seeded random groups: what
// writeGroup writes, the scene reader reads back to the same values, key by key. A row whose
// writer or reader drops its value, or writes what the reader refuses, fails it.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "rotviz/base/limits.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/scene_file.hpp"
#include "rotviz/scene/settings_json.hpp"

namespace rotviz {
namespace {

using Rng = std::mt19937;

bool coin(Rng& rng) {
  return rng() % 2 == 0;
}
double within(Rng& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}
double within(Rng& rng, const NumericOption& option) {
  return within(rng, option.low, option.high);
}
int wholeWithin(Rng& rng, long long low, long long high) {
  return static_cast<int>(std::uniform_int_distribution<long long>(low, high)(rng));
}
int wholeWithin(Rng& rng, const NumericOption& option) {
  return wholeWithin(rng, static_cast<long long>(option.low), static_cast<long long>(option.high));
}
Eigen::Vector3d point(Rng& rng) {
  return Eigen::Vector3d(within(rng, -9, 9), within(rng, -9, 9), within(rng, -9, 9));
}

// A valid group: each key given or not, by a coin.
Settings::Image randomImage(Rng& rng) {
  Settings::Image image;
  if (coin(rng)) {
    image.width = wholeWithin(rng, 1, kMaxImageSide);
    image.height = wholeWithin(rng, 1, kMaxImageSide);
  } else if (coin(rng)) {
    image.widthInches = within(rng, 0.01, option::kMaxLengthInches);
    if (coin(rng)) {
      image.heightInches = within(rng, 0.01, option::kMaxLengthInches);
    }
  }
  if (coin(rng)) {
    image.dpi = within(rng, option::kDpi);
  }
  if (coin(rng)) {
    image.samples = wholeWithin(rng, option::kSamples);
  }
  if (coin(rng)) {
    const auto part = [&] { return static_cast<float>(rng() % 256) / 255.0f; };
    image.background = Color{part(), part(), part(), part()};
  }
  if (coin(rng)) {
    image.compression = std::vector<std::string>{"fast", "default", "small"}[rng() % 3];
  }
  if (coin(rng)) {
    image.crop = coin(rng);
  }
  if (coin(rng)) {
    image.cropMarginPt = wholeWithin(rng, 0, static_cast<long long>(option::kMaxCropMarginBp));
  }
  return image;
}

Settings::Camera randomCamera(Rng& rng) {
  Settings::Camera camera;
  if (coin(rng)) {
    camera.azimuthDeg = within(rng, -720, 720);
    camera.elevationDeg = within(rng, -90, 90);
  } else if (coin(rng)) {
    camera.eye = point(rng);
    if (coin(rng)) {
      camera.target = point(rng);
    }
    if (coin(rng)) {
      camera.up = point(rng);
    }
  }
  if (coin(rng)) {
    camera.orthographic = coin(rng);
  }
  if (coin(rng)) {
    camera.margin = within(rng, option::kMargin);
  }
  if (coin(rng)) {
    camera.fovDeg = within(rng, option::kFov);
  }
  return camera;
}

Settings::Style randomStyle(Rng& rng) {
  Settings::Style style;
  if (coin(rng)) {
    style.theme = static_cast<Theme>(rng() % 3);
  }
  if (coin(rng)) {
    style.fontScale = within(rng, option::kFontScale);
  }
  if (coin(rng)) {
    style.fontSizePt = within(rng, option::kMinFontSizePt, option::kMaxFontSizePt);
  }
  if (coin(rng)) {
    style.lineWidth = within(rng, option::kLineWidth);
  }
  if (coin(rng)) {
    style.casing = coin(rng);
  }
  return style;
}

Settings::Animation randomAnimation(Rng& rng) {
  Settings::Animation animation;
  if (coin(rng)) {
    animation.frames = wholeWithin(rng, option::kFrames);
  }
  if (coin(rng)) {
    animation.fps = within(rng, option::kFps);
  }
  if (coin(rng)) {
    animation.holdStart = wholeWithin(rng, option::kHoldStart);
  }
  if (coin(rng)) {
    animation.holdEnd = wholeWithin(rng, option::kHoldEnd);
  }
  if (coin(rng)) {
    animation.easing = coin(rng) ? Easing::Linear : Easing::Smooth;
  }
  if (coin(rng)) {
    animation.loop = coin(rng);
  }
  if (coin(rng)) {
    animation.orbitDeg = within(rng, option::kOrbit);
  }
  return animation;
}

// The four groups written as one scene file, and read back.
SceneFile writtenAndRead(const Settings& settings) {
  JsonWriter json;
  json.beginObject();
  writeGroup(json, settings.image);
  writeGroup(json, settings.camera);
  writeGroup(json, settings.style);
  writeGroup(json, settings.animation);
  json.endObject();
  Result<SceneFile> read = parseScene(json.str(), "written.json", "");
  EXPECT_TRUE(read) << (read ? "" : read.error().message) << "\n" << json.str();
  return read ? *read : SceneFile{};
}

TEST(SettingFields, WrittenGroupsReadBackKeyByKey) {
  Rng rng(20261225);
  for (int trial = 0; trial < 2000; ++trial) {
    Settings given;
    given.image = randomImage(rng);
    given.camera = randomCamera(rng);
    given.style = randomStyle(rng);
    given.animation = randomAnimation(rng);
    if (given.camera.eye && given.camera.target == given.camera.eye) {
      continue;  // an eye at its target is refused, rightly
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    SceneFile read = writtenAndRead(given);
    // The crop margin goes through inches (a length's unit): equal to rounding.
    ASSERT_EQ(read.image.cropMarginPt.has_value(), given.image.cropMarginPt.has_value());
    if (given.image.cropMarginPt) {
      EXPECT_NEAR(*read.image.cropMarginPt, *given.image.cropMarginPt, 1e-9);
      read.image.cropMarginPt = given.image.cropMarginPt;
    }
    EXPECT_TRUE(read.image.size() == given.image.size());
    EXPECT_TRUE(read.image.values() == given.image.values());
    EXPECT_TRUE(read.camera.pose() == given.camera.pose());
    EXPECT_TRUE(read.camera.values() == given.camera.values());
    EXPECT_TRUE(read.style.values() == given.style.values());
    EXPECT_TRUE(read.animation.values() == given.animation.values());
  }
}

TEST(SettingFields, AnEmptyGroupIsWrittenEmpty) {
  JsonWriter json;
  json.beginObject();
  writeGroup(json, Settings::Image{});
  writeGroup(json, Settings::Animation{});
  json.endObject();
  EXPECT_EQ(json.str(), "{\"image\": {}, \"animation\": {}}");
}

}  // namespace
}  // namespace rotviz

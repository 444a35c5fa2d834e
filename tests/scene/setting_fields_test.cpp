// The settings groups' field table (src/scene/setting_fields.cpp) on seeded random groups: what
// writeGroup writes, the scene reader reads back to the same values, key by key. A row whose
// writer or reader drops its value, or writes what the reader refuses, fails it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "rotviz/base/limits.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/scene_file.hpp"
#include "rotviz/scene/setting_flags.hpp"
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
  EXPECT_TRUE(read) << (read ? "" : read.error().message()) << "\n" << json.str();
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

// A flag and the scene file's key it sets are read by one row: seeded random texts, in range
// and out of it, with good and bad units and names, are taken by both or refused by both, and
// give the same value; the body's flags and the keys of the object form of "mesh" too. (--view
// and --ortho take other forms than their keys: "AZ,EL" and a switch, so they are left to the
// flags' own tests.)
TEST(SettingFields, AFlagAndItsKeyAreCheckedAlike) {
  struct Pair {
    std::string flag;
    std::string group;
    std::string key;
    bool quoted;  // the key's value is a string (a length, a name), else a number
    std::vector<std::string> words;  // what a text is drawn from, when not a number
  };
  const std::vector<std::string> units{"in", "cm", "mm", "pt", "bp", "px", "", " in"};
  const std::vector<Pair> pairs{
      {"--dpi", "image", "dpi", false, {}},
      {"--samples", "image", "samples", false, {}},
      {"--font-scale", "style", "font_scale", false, {}},
      {"--width", "image", "width", true, {}},
      {"--margin", "image", "margin", true, {}},
      {"--font-size", "style", "font_size", true, {}},
      {"--theme", "style", "theme", true, {"document", "dark", "print", "neon", "", "Dark"}},
      {"--compression", "image", "compression", true, {"fast", "default", "small", "max", ""}},
      {"--mesh-scale", "mesh", "scale", false, {}},
      {"--mesh-fit", "mesh", "fit", true, {"uniform", "stretch", "none", "Stretch", "", "fit"}},
      {"--mesh-up", "mesh", "up", true, {"x", "y", "z", "w", "", "xy", "Z"}},
      {"--background",
       "image",
       "background",
       true,
       {"red", "#102030", "#10203080", "transparent", "#zzz", "nope", "#1020"}}};
  Rng rng(1225);
  int taken = 0;
  int refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Pair& pair = pairs[static_cast<std::size_t>(trial) % pairs.size()];
    std::string text;
    if (!pair.words.empty()) {
      text = pair.words[rng() % pair.words.size()];
    } else {
      // Whole numbers as JSON writes them (a JSON 1e1 or 10.0 is not whole, whatever its
      // value), others with a half.
      char number[64];
      const double whole = std::round((coin(rng) ? 1.0 : -0.2) * std::pow(10.0, within(rng, 0, 4)));
      if (coin(rng)) {
        std::snprintf(number, sizeof number, "%.0f", whole);
      } else {
        std::snprintf(number, sizeof number, "%.1f", whole + 0.5);
      }
      text = number;
      if (pair.quoted) {
        text += units[rng() % units.size()];
      }
    }
    SCOPED_TRACE(pair.flag + " " + text);
    Settings byFlag;
    const std::optional<Result<void>> flagged = readSettingFlag(pair.flag, text, byFlag);
    ASSERT_TRUE(flagged.has_value()) << "no row reads " << pair.flag;
    const std::string value = pair.quoted ? "\"" + text + "\"" : text;
    const Result<SceneFile> byKey = parseScene(
        "{\"" + pair.group + "\": {\"" + pair.key + "\": " + value + "}}", "key.json", "");
    ASSERT_EQ(flagged->ok(), byKey.ok())
        << (flagged->ok() ? byKey.error().message() : flagged->error().message());
    if (!byKey.ok()) {
      ++refused;
      continue;
    }
    ++taken;
    SceneFile read = *byKey;
    EXPECT_TRUE(byFlag.image.size() == read.image.size());
    EXPECT_TRUE(byFlag.image.values() == read.image.values());
    EXPECT_TRUE(byFlag.style.values() == read.style.values());
    // The body's fit (the key's object also says which body: the wedge).
    EXPECT_EQ(byFlag.meshFit, read.meshFit);
    EXPECT_EQ(byFlag.meshUp, read.meshUp);
    EXPECT_EQ(byFlag.meshScale, read.meshScale);
  }
  // Both kinds drawn often.
  EXPECT_GT(taken, 600);
  EXPECT_GT(refused, 600);
}

// --size and --crop are the command line's own (their rows read no text); a flag of no row is
// read by none.
TEST(SettingFields, FlagsNoRowReads) {
  Settings into;
  EXPECT_FALSE(readSettingFlag("--size", "10x10", into).has_value());
  EXPECT_FALSE(readSettingFlag("--crop", "", into).has_value());
  EXPECT_FALSE(readSettingFlag("--nope", "10", into).has_value());
  const std::optional<Result<void>> frames = readSettingFlag("--frames", "12", into);
  ASSERT_TRUE(frames.has_value() && frames->ok());
  EXPECT_EQ(into.animation.frames, 12);
}

}  // namespace
}  // namespace rotviz

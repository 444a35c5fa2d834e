// The table of flags that set a scene's values: each flag's text parsed into the Overrides the
// CLI passes on, the errors naming the flag.
#include "rotviz/pipeline/override_flags.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

namespace rotviz {
namespace {

TEST(OverrideFlags, EachFlagSetsItsOverride) {
  Overrides out;
  const std::map<std::string, std::string> given = {
      {"--width", "3.3in"},        {"--height", "72.27pt"}, {"--dpi", "600"},
      {"--font-size", "9pt"},      {"--margin", "2mm"},     {"--samples", "9"},
      {"--background", "#102030"}, {"--theme", "print"},    {"--view", "-30,10"},
      {"--ortho", "true"},         {"--mesh", "duck.dae"},  {"--no-mesh", "true"},
      {"--mesh-fit", "stretch"},   {"--mesh-up", "y"},      {"--mesh-scale", "0.5"},
      {"--no-labels", "true"},     {"--steps", "factors"},  {"--vector", "0,1,0"},
      {"--manifest", "m.json"},    {"--font-scale", "1.5"}, {"--compression", "small"}};
  std::set<std::string> names;
  for (const OverrideFlag& flag : overrideFlags()) {
    names.insert(flag.name);
    EXPECT_FALSE(flag.help.empty()) << flag.name;
    ASSERT_TRUE(given.count(flag.name)) << flag.name << " is not tried here";
    const Result<void> ok = applyOverrideFlag(out, flag.name, given.at(flag.name));
    EXPECT_TRUE(ok.ok()) << flag.name << ": " << (ok ? "" : ok.error().message());
  }
  EXPECT_EQ(names.size(), given.size());
  EXPECT_DOUBLE_EQ(*out.image.widthInches, 3.3);
  EXPECT_DOUBLE_EQ(*out.image.heightInches, 1.0);  // TeX points, 72.27 to the inch
  EXPECT_EQ(*out.image.dpi, 600.0);
  EXPECT_DOUBLE_EQ(*out.style.fontSizePt, 9.0);
  EXPECT_NEAR(*out.image.cropMarginPt, 2.0 / 25.4 * 72.0, 1e-12);
  EXPECT_EQ(*out.image.samples, 9);
  EXPECT_EQ(*out.style.theme, Theme::Print);
  EXPECT_EQ(*out.camera.azimuthDeg, -30);
  EXPECT_EQ(*out.camera.elevationDeg, 10);
  EXPECT_TRUE(*out.camera.orthographic);
  EXPECT_EQ(*out.meshFile, "duck.dae");
  EXPECT_FALSE(*out.showMesh);
  EXPECT_EQ(*out.meshFit, MeshFit::Stretch);
  EXPECT_EQ(*out.meshUp, 'y');
  EXPECT_EQ(*out.meshScale, 0.5);
  EXPECT_FALSE(*out.showLabels);
  EXPECT_EQ(*out.steps, StepsMode::Factors);
  EXPECT_EQ(*out.vector, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(out.manifest, "m.json");
  EXPECT_EQ(*out.style.fontScale, 1.5);
  EXPECT_EQ(*out.image.compression, "small");
}

TEST(OverrideFlags, ErrorsNameTheFlag) {
  const auto error = [](const std::string& flag, const std::string& text) {
    Overrides out;
    const Result<void> ok = applyOverrideFlag(out, flag, text);
    return ok ? std::string() : ok.error().message();
  };
  EXPECT_EQ(error("--samples", "abc"), "--samples: \"abc\" is not a number");
  EXPECT_EQ(error("--samples", "4.5"),
            "--samples: must be a whole number between 1 and 64, got 4.5");
  EXPECT_EQ(error("--dpi", "0"), "--dpi: must be between 10 and 9600, got 0");
  EXPECT_EQ(error("--vector", "0,0,0"), "--vector: the zero vector cannot be drawn as v_i");
  EXPECT_EQ(error("--font-size", "900pt"),
            "--font-size: 900pt: expected a font size of 1pt to 500pt");
  EXPECT_EQ(error("--margin", "20in"), "--margin: 20in: expected a margin of at most 10in");
  EXPECT_EQ(
      error("--manifest", "/proc/version/m.json").rfind("--manifest: /proc/version/m.json", 0), 0u);
  EXPECT_EQ(error("--theme", "neon"), "--theme: expected document, dark or print, got \"neon\"");
  EXPECT_EQ(error("--width", "3x").rfind("--width: 3x: expected a length", 0), 0u);
  EXPECT_EQ(error("--colour", "red"), "--colour: not a flag of a figure");
}

}  // namespace
}  // namespace rotviz

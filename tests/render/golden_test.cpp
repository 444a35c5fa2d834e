// Golden images of the renderer. Each case renders a figure and compares it with
// tests/golden/<case>.png: a pixel differs at kPixelThreshold (rotviz diff's test), and the case
// fails when more than kImageTolerance of the pixels differ.
// On failure the actual image and a diff image (differing pixels red on a faded copy) are
// written into the build tree and their paths printed. ROTVIZ_UPDATE_GOLDENS=1 rewrites the
// goldens instead (do it only after a change that is meant to change the pictures, and look at
// them before committing). A negative control checks that a figure turned by one degree fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "../support/paths.hpp"
#include "gl_environment.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {
namespace {

// Whether the goldens are to be rewritten: ROTVIZ_UPDATE_GOLDENS=1 and nothing else, the rule
// cmake/RotvizImageTestRun.cmake keeps too ("0" used to rewrite them here, as any value did).
bool updateGoldensAsked(const char* value) {
  return value != nullptr && std::string(value) == "1";
}
bool updateGoldens() {
  return updateGoldensAsked(std::getenv("ROTVIZ_UPDATE_GOLDENS"));
}

TEST(GoldenUpdate, OnlyTheValue1RewritesGoldens) {
  EXPECT_TRUE(updateGoldensAsked("1"));
  for (const char* value : {"0", "", "no", "false", "OFF"}) {
    EXPECT_FALSE(updateGoldensAsked(value)) << value;
  }
  EXPECT_FALSE(updateGoldensAsked(nullptr));
}

// The comparison is rotviz diff's (pixelmatch's test): a pixel differs when its YIQ colour
// distance exceeds the threshold and it is not anti-aliasing. Another Mesa version or CPU moves
// edge pixels (judged anti-aliased) and shading by a few levels; 0.1, pixelmatch's default,
// ignores that and still sees any misplaced or recoloured object.
constexpr double kPixelThreshold = 0.1;
// At 480x360 the figure covers ~25% of the image; 0.25% of the pixels is ~430, a fraction of
// one arrow's outline. The one-degree negative control differs in about 1%.
constexpr double kImageTolerance = 0.0025;

struct Comparison {
  long long differing = 0;
  double ratio = 0.0;
  image::Image diff;
};

Comparison compare(const image::Image& actual, const image::Image& golden) {
  image::DiffOptions options;
  options.threshold = kPixelThreshold;
  options.makeDiffImage = true;
  image::DiffReport report = image::compareImages(golden, actual, options);
  return Comparison{report.diffPixels, report.diffRatio, std::move(report.diffImage)};
}

class GoldenTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::glEnvironment().renderer) << "no GL context"; }

  static image::Image render(const std::vector<std::string>& specs,
                             const FigureOptions& figureOptions, const RenderOptions& options) {
    const Figure figure = buildRotationFigure(test::rotationOf(specs), figureOptions);
    Result<RenderedImage> rendered = test::glEnvironment().renderer->render(figure, options);
    EXPECT_TRUE(rendered.ok()) << rendered.error().message();
    return rendered->image;
  }

  static RenderOptions goldenSize() {
    RenderOptions options;
    options.width = 480;
    options.height = 360;
    return options;
  }

  // Compares with the golden (or rewrites it); returns the comparison for negative controls.
 public:
  static Comparison check(const std::string& name, const image::Image& actual,
                          bool expectEqual = true) {
    const std::string golden = std::string(rotviz::test::goldenDir()) + "/" + name + ".png";
    if (expectEqual && updateGoldens()) {
      EXPECT_TRUE(image::writePng(actual, golden).ok());
      return {};
    }
    const Result<image::Image> read = image::readPng(golden);
    EXPECT_TRUE(read.ok()) << read.error().message()
                           << " (run with ROTVIZ_UPDATE_GOLDENS=1 to create it)";
    if (!read.ok()) {
      return {};
    }
    const image::Image& expected = *read;
    EXPECT_EQ(actual.width, expected.width);
    EXPECT_EQ(actual.height, expected.height);
    if (actual.width != expected.width || actual.height != expected.height) {
      return {};
    }
    Comparison c = compare(actual, expected);
    if (expectEqual && c.ratio > kImageTolerance) {
      std::filesystem::create_directories(rotviz::test::testOutputDir());
      // Each backend's run its own files (CTest runs both at once).
      const char* backend = std::getenv("ROTVIZ_BACKEND");
      const std::string base =
          std::string(rotviz::test::testOutputDir()) + "/" +
          (backend != nullptr && *backend != '\0' ? std::string(backend) + "-" : "") + name;
      (void)image::writePng(actual, base + ".actual.png");
      (void)image::writePng(c.diff, base + ".diff.png");
      ADD_FAILURE() << name << ": " << c.differing << " pixels (" << c.ratio * 100
                    << "%) differ at threshold " << kPixelThreshold << " from " << golden
                    << "; actual: " << base << ".actual.png, diff: " << base << ".diff.png";
    }
    return c;
  }
};

TEST_F(GoldenTest, DefaultFigure) {
  check("default", render({}, {}, goldenSize()));
}

TEST_F(GoldenTest, ImproperRotation) {
  check("improper", render({"axis=1,2,3;angle=140;improper"}, {}, goldenSize()));
}

TEST_F(GoldenTest, Composition) {
  check("composition", render({"axis=0,0,1;angle=90", "axis=1,0,0;angle=60"}, {}, goldenSize()));
}

TEST_F(GoldenTest, TransparentBackground) {
  RenderOptions options = goldenSize();
  options.background = Color{1, 1, 1, 0};
  check("transparent", render({}, {}, options));
}

TEST_F(GoldenTest, OrthographicView) {
  RenderOptions options = goldenSize();
  options.camera.orthographic = true;
  options.camera.azimuthDeg = -60.0;
  options.camera.elevationDeg = 30.0;
  check("ortho", render({}, {}, options));
}

TEST_F(GoldenTest, CustomMesh) {
  Result<std::shared_ptr<const MeshData>> mesh =
      loadMesh(std::string(rotviz::test::testDataDir()) + "/meshes/box.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  FigureOptions options;
  options.mesh = *mesh;
  check("custom_mesh", render({}, options, goldenSize()));
}

// Frames of animations, rendered as `rotviz animate` renders them (one plan for the sequence,
// so one framing), each compared with its golden at the same tolerance as the stills: the
// default example at t = 0, ¼, ½, ¾, 1, and the improper one's mirror path at t = 0, ½ (flat), 1.
void checkSequence(const std::string& name, const std::vector<std::string>& specs, int frames) {
  const Composition rotation = test::rotationOf(specs);
  Timeline timeline;
  timeline.motionFrames = frames;
  RenderOptions options;
  options.width = 480;
  options.height = 360;
  const auto figureAt = [&](int k) {
    return buildAnimationFrame(rotation, FigureOptions{}, timeline.parameter(k));
  };
  Renderer& renderer = *test::glEnvironment().renderer;
  Result<SequencePlan> plan = renderer.plan(
      frames, figureAt, [&](int) { return options.camera; }, options);
  ASSERT_TRUE(plan.ok()) << plan.error().message();
  for (int k = 0; k < frames; ++k) {
    RenderedImage frame;
    Result<void> drawn = renderer.renderFrame(*plan, k, figureAt(k), frame);
    ASSERT_TRUE(drawn.ok()) << drawn.error().message();
    GoldenTest::check(name + "_" + std::to_string(k), frame.image);
  }
}

TEST_F(GoldenTest, AnimationFrames) {
  checkSequence("animation", {}, 5);
}

TEST_F(GoldenTest, ImproperAnimationFrames) {
  checkSequence("animation_improper", {"axis=1,2,3;angle=140;improper"}, 3);
}

// The negative control: Tseng's rotation with its angle off by one degree must not pass.
TEST_F(GoldenTest, OneDegreeOffFails) {
  const double theta = std::acos(-1.0 / std::sqrt(3.0)) * 180.0 / 3.141592653589793 + 1.0;
  FigureOptions options;
  options.vector = Eigen::Vector3d(1, -1, 1) / std::sqrt(3.0);
  const image::Image turned =
      render({"axis=1,1,0;angle=" + std::to_string(theta) + "deg"}, options, goldenSize());
  if (updateGoldens()) {
    GTEST_SKIP() << "goldens being rewritten";
  }
  const Comparison c = check("default", turned, false);
  EXPECT_GT(c.ratio, kImageTolerance)
      << "a one-degree change went unnoticed: " << c.differing << " differing pixels";
  RecordProperty("negative_control_ratio", std::to_string(c.ratio));
}

}  // namespace
}  // namespace rotviz::render

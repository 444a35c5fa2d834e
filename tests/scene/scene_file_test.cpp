// Scene files: every key read into its value, and every class of error naming the file, the
// JSON path and what was expected (with a suggestion for a misspelt key); the limits.
#include "rotviz/scene/scene_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

Result<SceneFile> parse(const std::string& text) {
  return parseScene(text, "fig.json", "/scenes");
}

std::string errorOf(const std::string& text) {
  const Result<SceneFile> scene = parse(text);
  EXPECT_FALSE(scene.ok()) << text;
  return scene.ok() ? std::string() : scene.error().message();
}

TEST(SceneFile, EveryKey) {
  const Result<SceneFile> scene = parse(R"({
    "rotation": [{"axis": [0, 0, 1], "angle": 90}, "axis=1,0,0;angle=0.5rad",
                 {"matrix": [[1, 0, 0], [0, 0, -1], [0, 1, 0]]}],
    "vector": "1,0,0", "mesh": "bunny.ply", "labels": false,
    "image": {"size": "640x480", "samples": 9, "background": "#102030", "compression": "small"},
    "camera": {"view": [-60, 30], "projection": "orthographic", "margin": 0.1, "fov": 35},
    "style": {"theme": "print", "font_scale": 1.5},
    "animation": {"frames": 12, "fps": 24, "hold_start": 2, "hold_end": 3, "easing": "smooth",
                  "loop": true, "orbit": 45}
  })");
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  ASSERT_EQ(scene->rotations.size(), 3u);
  const Result<Composition> c = resolveComposition(scene->rotations);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->steps[0].transform.angleRad(), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(c->steps[1].transform.angleRad(), 0.5, 1e-15);
  EXPECT_NEAR(c->steps[2].transform.angleRad(), std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(*scene->vector, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(*scene->meshFile, "/scenes/bunny.ply");  // relative to the scene's folder
  EXPECT_FALSE(*scene->showLabels);
  EXPECT_EQ(*scene->image.width, 640);
  EXPECT_EQ(*scene->image.height, 480);
  EXPECT_EQ(*scene->image.samples, 9);
  EXPECT_NEAR(scene->image.background->g, 0x20 / 255.0, 1e-6);
  EXPECT_EQ(*scene->image.compression, "small");
  EXPECT_EQ(*scene->camera.azimuthDeg, -60.0);
  EXPECT_EQ(*scene->camera.elevationDeg, 30.0);
  EXPECT_TRUE(*scene->camera.orthographic);
  EXPECT_EQ(*scene->camera.margin, 0.1);
  EXPECT_EQ(*scene->camera.fovDeg, 35.0);
  EXPECT_EQ(*scene->style.theme, Theme::Print);
  EXPECT_EQ(*scene->style.fontScale, 1.5);
  EXPECT_EQ(*scene->animation.frames, 12);
  EXPECT_EQ(*scene->animation.fps, 24.0);
  EXPECT_EQ(*scene->animation.holdStart, 2);
  EXPECT_EQ(*scene->animation.holdEnd, 3);
  EXPECT_EQ(*scene->animation.easing, Easing::Smooth);
  EXPECT_TRUE(*scene->animation.loop);
  EXPECT_EQ(*scene->animation.orbitDeg, 45.0);
}

TEST(SceneFile, ExplicitCameraAndLineWidth) {
  const Result<SceneFile> scene = parse(
      R"({"camera": {"eye": [3, -4, 2], "target": "0,0,0.5", "up": [0, 0, 1]},
          "style": {"line_width": 2.5}})");
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_EQ(*scene->camera.eye, Eigen::Vector3d(3, -4, 2));
  EXPECT_EQ(*scene->camera.target, Eigen::Vector3d(0, 0, 0.5));
  EXPECT_EQ(*scene->style.lineWidth, 2.5);
  EXPECT_EQ(errorOf(R"({"camera": {"target": [0, 0, 0]}})"),
            "fig.json: camera: target and up go with eye (an explicit camera)");
  EXPECT_EQ(errorOf(R"({"camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}})"),
            "fig.json: camera.eye: the eye is at the target");
  EXPECT_EQ(errorOf(R"({"camera": {"eye": [0, 0, 5], "up": [0, 0, 1]}})"),
            "fig.json: camera: up is along the line of sight");
  EXPECT_EQ(errorOf(R"({"camera": {"eye": [3, 3, 3], "view": [0, 10]}})"),
            "fig.json: camera.view: conflicts with eye: give one of them");
}

// Objects of each kind with their keys; a key another kind takes is refused, naming the kind.
TEST(SceneFile, ObjectsAndTheirLineWidths) {
  const Result<SceneFile> scene = parse(R"({"objects": [
      {"type": "vector", "to": [0, 1, 0], "label": "a", "line_width": 2},
      {"type": "arc", "start": [1, 0, 0], "angle": 90, "line_width": 0.5, "transform": "T"},
      {"type": "triad", "at": [1, 1, 1], "size": 0.5, "line_width": 3, "color": "#ff0000"},
      {"type": "point", "at": [0, 0, 1]}]})");
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  ASSERT_EQ(scene->objects.size(), 4u);
  const auto* vector = std::get_if<SceneObject::Vector>(&scene->objects[0].shape);
  const auto* arc = std::get_if<SceneObject::Arc>(&scene->objects[1].shape);
  const auto* triad = std::get_if<SceneObject::Triad>(&scene->objects[2].shape);
  const auto* point = std::get_if<SceneObject::Point>(&scene->objects[3].shape);
  ASSERT_TRUE(vector && arc && triad && point);
  EXPECT_EQ(vector->to, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(vector->label, "a");
  EXPECT_EQ(vector->lineWidth, 2.0);
  EXPECT_NEAR(arc->angleRad, std::numbers::pi / 2, 1e-15);
  EXPECT_TRUE(scene->objects[1].transformed);
  EXPECT_EQ(arc->lineWidth, 0.5);
  EXPECT_EQ(triad->lineWidth, 3.0);
  EXPECT_EQ(triad->size, 0.5);
  EXPECT_EQ(point->at, Eigen::Vector3d(0, 0, 1));

  // Each line is as thick as the object says: the vector's shaft twice the default, the
  // triad's arrows three times, the arc's tube half.
  Figure plain;
  Figure styled;
  const SceneObject defaults[] = {scene->objects[0], scene->objects[1], scene->objects[2]};
  std::vector<SceneObject> unstyled(std::begin(defaults), std::end(defaults));
  std::get<SceneObject::Vector>(unstyled[0].shape).lineWidth = 1.0;
  std::get<SceneObject::Arc>(unstyled[1].shape).lineWidth = 1.0;
  std::get<SceneObject::Triad>(unstyled[2].shape).lineWidth = 1.0;
  Composition identity;
  identity.result = Orthogonal::fromTrustedMatrix(Eigen::Matrix3d::Identity());
  addSceneObjects(plain, unstyled, identity, {}, 1.0, 1.0, FigureKind::Still);
  addSceneObjects(styled, scene->objects, identity, {}, 1.0, 1.0, FigureKind::Still);
  ASSERT_EQ(plain.arrows.size(), 4u);  // the vector and the triad's three
  ASSERT_EQ(styled.arrows.size(), 4u);
  EXPECT_DOUBLE_EQ(styled.arrows[0].shaftRadius, 2.0 * plain.arrows[0].shaftRadius);
  for (int k = 1; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(styled.arrows[k].shaftRadius, 3.0 * plain.arrows[k].shaftRadius);
  }
  ASSERT_EQ(styled.arcs.size(), 1u);
  EXPECT_DOUBLE_EQ(styled.arcs[0].tubeRadius, 0.5 * plain.arcs[0].tubeRadius);

  EXPECT_EQ(errorOf(R"({"objects": [{"type": "point", "line_width": 2}]})"),
            "fig.json: objects[0].line_width: not a key of a point (it takes at, size, label, "
            "tex, color, transform)");
  EXPECT_EQ(errorOf(R"({"objects": [{"type": "vector", "to": [1, 0, 0], "line_width": 20}]})"),
            "fig.json: objects[0].line_width: expected a number within 0.1..10, got 20");
}

TEST(SceneFile, EmptyObjectMeansDefaults) {
  const Result<SceneFile> scene = parse("{}");
  ASSERT_TRUE(scene.ok());
  EXPECT_TRUE(scene->rotations.empty());
  EXPECT_FALSE(scene->image.width.has_value());
}

TEST(SceneFile, FigureStepsSayHowACompositionIsDrawn) {
  EXPECT_FALSE(parse("{}")->steps.has_value());
  EXPECT_EQ(parse(R"({"figure": {"steps": "factors"}})")->steps, StepsMode::Factors);
  EXPECT_TRUE(parse(R"({"figure": {}})")->rotationFigure);
  const Result<SceneFile> panels =
      parse(R"({"panels": [{"figure": {"steps": "net"}}, {"figure": "none"}]})");
  ASSERT_TRUE(panels.ok());
  EXPECT_EQ(panels->panels[0].steps, StepsMode::Net);
  EXPECT_FALSE(panels->panels[1].rotationFigure);
  EXPECT_EQ(errorOf(R"({"figure": {"steps": "all"}})"),
            "fig.json: figure.steps: expected \"auto\", \"factors\", \"net\" or \"both\", got "
            "\"all\"");
  EXPECT_EQ(errorOf(R"({"figure": {"step": "net"}})"),
            "fig.json: figure.step: unknown key (did you mean \"steps\"?)");
}

TEST(SceneFile, ErrorsNameFilePathAndExpectation) {
  EXPECT_EQ(errorOf(R"({"image": {"background": "blu"}})"),
            "fig.json: image.background: expected a colour name or \"#RRGGBB\" (or "
            "\"transparent\"), got \"blu\"");
  EXPECT_EQ(errorOf(R"({"camera": {"veiw": [1, 2]}})"),
            "fig.json: camera.veiw: unknown key (did you mean \"view\"?)");
  EXPECT_EQ(errorOf(R"({"rotaton": "axis=1,0,0;angle=3"})"),
            "fig.json: rotaton: unknown key (did you mean \"rotation\"?)");
  EXPECT_EQ(errorOf(R"({"camera": {"view": [0, 95]}})"),
            "fig.json: camera.view[1]: expected a number within -90..90, got 95");
  EXPECT_EQ(errorOf(R"({"animation": {"frames": 0}})"),
            "fig.json: animation.frames: expected a whole number within 1..100000, got 0");
  EXPECT_EQ(errorOf(R"({"image": {"size": "wide"}})"),
            "fig.json: image.size: expected \"WxH\" or [W, H], got \"wide\"");
  EXPECT_EQ(errorOf(R"([1, 2])"), "fig.json: the scene: expected an object, got [1,2]");
  const std::string rotation = errorOf(R"({"rotation": [{"axis": [0, 0, 0], "angle": 3}]})");
  EXPECT_NE(rotation.find("fig.json: rotation[0].axis"), std::string::npos) << rotation;
  const std::string unknown = errorOf(R"({"rotation": {"axsi": [1, 0, 0], "angle": 3}})");
  EXPECT_EQ(unknown, "fig.json: rotation.axsi: unknown key (did you mean \"axis\"?)");
  const std::string syntax = errorOf("{\n  \"image\": {\"size\": [3, }\n}");
  EXPECT_NE(syntax.find("fig.json: line 2, column"), std::string::npos) << syntax;
  EXPECT_NE(errorOf(R"({"style": {"theme": "neon"}})").find("\"document\", \"dark\" or"),
            std::string::npos);
}

// An error carries where the input lies besides its message: the file, the value's JSON path,
// or the line and column where the text stops being JSON; a prefix kept them.
TEST(SceneFile, ErrorsCarryTheirLocation) {
  const auto errorFor = [](const std::string& text) {
    const Result<SceneFile> scene = parseScene(text, "fig.json", "/scenes");
    return scene.ok() ? Error("") : scene.error();
  };
  const Error key = errorFor(R"({"objects": [{"type": "mesh", "file": "a.obj", "fit": "fill"}]})");
  EXPECT_EQ(key.file, "fig.json");
  EXPECT_EQ(key.key, "objects[0].fit");
  EXPECT_EQ(key.line, 0);
  const Error whole = errorFor("[1, 2]");
  EXPECT_EQ(whole.file, "fig.json");
  EXPECT_EQ(whole.key, "");
  const Error syntax = errorFor("{\n  \"image\": {\"size\": [3, }\n}");
  EXPECT_EQ(syntax.file, "fig.json");
  EXPECT_EQ(syntax.line, 2);
  EXPECT_EQ(syntax.column, 25);  // the "}" where a value was wanted
  EXPECT_EQ(syntax.message().rfind("fig.json: line 2, column 25: not valid JSON", 0), 0u)
      << syntax.message();
  const Error flagged = withContext("--scene", key);
  EXPECT_EQ(flagged.message(), "--scene: " + key.message());
  EXPECT_EQ(flagged.key, "objects[0].fit");
}

// checkInside follows symbolic links as far as the path exists; `..` and links that leave the
// folder are outside, a loop is named as one (17.2, 17.16).
TEST(SceneFile, ConfinementFollowsLinks) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / ("confine-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "scenes" / "sub");
  fs::create_directories(root / "private");
  std::ofstream(root / "private" / "key.obj") << "v 0 0 0\n";
  fs::create_symlink(root / "private" / "key.obj", root / "scenes" / "key.obj");
  fs::create_symlink(root / "scenes" / "loop-b", root / "scenes" / "loop-a");
  fs::create_symlink(root / "scenes" / "loop-a", root / "scenes" / "loop-b");
  const std::string scenes = (root / "scenes").string();
  EXPECT_TRUE(checkInside(scenes + "/sub/not-yet.obj", scenes).ok());
  EXPECT_TRUE(checkInside(scenes + "/sub/../x.obj", scenes).ok());
  for (const std::string& outside :
       {scenes + "/../private/key.obj", scenes + "/key.obj", std::string("/etc/passwd")}) {
    const Result<void> inside = checkInside(outside, scenes);
    ASSERT_FALSE(inside.ok()) << outside;
    EXPECT_NE(inside.error().message().find(": outside the folder " + scenes), std::string::npos)
        << inside.error().message();
  }
  EXPECT_FALSE(checkInside(scenes + "/loop-a", scenes).ok());
  const Result<std::uintmax_t> loop = checkInputFile(scenes + "/loop-a", 100, "mesh file");
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.error().message().find("a loop of symbolic links"), std::string::npos)
      << loop.error().message();

  // A confined scene names no file outside, by path or by link; unconfined, it may.
  const auto confined = [&](const std::string& text) {
    return parseScene(text, "fig.json", scenes, {scenes});
  };
  for (const char* text : {R"({"mesh": "../private/key.obj"})", R"({"mesh": "key.obj"})",
                           R"({"objects": [{"type": "mesh", "file": "/etc/passwd"}]})"}) {
    const Result<SceneFile> scene = confined(text);
    ASSERT_FALSE(scene.ok()) << text;
    EXPECT_NE(scene.error().message().find("outside the folder"), std::string::npos)
        << scene.error().message();
  }
  EXPECT_TRUE(confined(R"({"mesh": "sub/later.obj"})").ok());
  EXPECT_TRUE(parseScene(R"({"mesh": "../private/key.obj"})", "fig.json", scenes).ok());
  fs::remove_all(root);
}

// A file that is not JSON is never quoted, and values are quoted as short excerpts (17.2).
TEST(SceneFile, MessagesQuoteNoFileContent) {
  const std::string notJson = errorOf("root:x:0:0:sk-FAKE");
  EXPECT_NE(notJson.find("fig.json: line 1, column 1: not valid JSON"), std::string::npos)
      << notJson;
  EXPECT_EQ(notJson.find("'r'"), std::string::npos) << notJson;
  EXPECT_EQ(notJson.find("root"), std::string::npos) << notJson;
  const std::string value = errorOf(R"({"image": {"background": "sk-FAKE-api-key-0123456789"}})");
  EXPECT_NE(value.find("got \"sk-FAKE-api-key\u2026 (28 characters)"), std::string::npos) << value;
  EXPECT_EQ(value.find("0123456789"), std::string::npos) << value;
  EXPECT_NE(errorOf(R"({"image": {"background": "reed"}})").find("got \"reed\""),
            std::string::npos);
}

// fuzz/scene_fuzz found that a number beyond the range of double made the JSON parser throw an
// exception other than a parse error, which went uncaught.
TEST(SceneFuzzRegressions, HugeNumberIsAnError) {
  const std::string message = errorOf("3333333e33888");
  EXPECT_NE(message.find("fig.json: not valid JSON"), std::string::npos) << message;
  EXPECT_NE(errorOf(R"({"camera": {"fov": 1e999}})").find("fig.json"), std::string::npos);
}

// A key given twice in one object is refused at its path; the parser kept the last silently.
TEST(SceneFile, DuplicateKeysAreRefused) {
  EXPECT_EQ(errorOf(R"({"vector": "1,0,0", "vector": "0,1,0"})"),
            "fig.json: vector: given twice (a JSON object takes each key once)");
  EXPECT_EQ(errorOf(R"({"camera": {"fov": 30, "view": [1, 2], "fov": 40}})"),
            "fig.json: camera.fov: given twice (a JSON object takes each key once)");
  EXPECT_EQ(
      errorOf(
          R"({"objects": [{"type": "point"}, {"type": "point", "at": [0, 0, 0], "at": [1, 0, 0]}]})"),
      "fig.json: objects[1].at: given twice (a JSON object takes each key once)");
  EXPECT_FALSE(duplicateJsonKey(R"({"a": {"b": 1}, "c": {"b": 2}, "b": [{"b": 3}]})"));
}

// The depth is found in one pass over the text, strings skipped, before any parser walks it.
TEST(SceneFile, NestingDepthIsCountedOutsideStrings) {
  EXPECT_EQ(jsonNestingDepth("3"), 0);
  EXPECT_EQ(jsonNestingDepth("{}"), 1);
  EXPECT_EQ(jsonNestingDepth(R"({"a": [[1], {"b": []}]})"), 4);
  EXPECT_EQ(jsonNestingDepth(R"({"a": "[[[{{{\"[[["})"), 1);
  EXPECT_EQ(jsonNestingDepth("[[[[ not json"), 4);
}

// Refusing 300,000 empty objects took 14 to 27 s (nlohmann's parser with a depth callback is
// quadratic in the values; 55 s here): it is one pass now. Bounded by CPU time, 60 times the
// time it takes, so that only the old behaviour fails.
TEST(SceneFile, ManyValuesAreRefusedInLinearTime) {
  std::string objects = "{\"objects\": [";
  for (int i = 0; i < 300000; ++i) {
    objects += i == 0 ? "{}" : ",{}";
  }
  objects += "]}";
  const std::clock_t start = std::clock();
  const std::string message = errorOf(objects);
  const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  EXPECT_NE(message.find("300000 objects (panels included), more than the limit of 10000"),
            std::string::npos)
      << message;
  EXPECT_LT(seconds, 5.0);
}

TEST(SceneFile, Limits) {
  std::string deep;
  for (int i = 0; i < kMaxSceneDepth + 2; ++i) {
    deep += "[";
  }
  const std::string nested = errorOf("{\"camera\": " + deep + "}");
  EXPECT_NE(nested.find("nested more than 32 levels deep"), std::string::npos) << nested;
  const std::string big(kMaxSceneFileBytes + 1, ' ');
  const std::string size = errorOf(big);
  EXPECT_NE(size.find("more than the scene file limit of " + std::to_string(kMaxSceneFileBytes)),
            std::string::npos)
      << size;
  // Objects are counted over the top level and every panel, before any is read.
  std::string points;
  for (std::size_t i = 0; i < kMaxSceneObjects / 2 + 1; ++i) {
    points += std::string(i == 0 ? "" : ",") + "{\"type\": \"point\"}";
  }
  const std::string half = "\"objects\": [" + points + "]";
  EXPECT_TRUE(parse("{" + half + "}").ok());
  const std::string many = errorOf("{" + half + ", \"panels\": [{" + half + "}]}");
  EXPECT_NE(many.find("fig.json: the scene: " + std::to_string(2 * (kMaxSceneObjects / 2 + 1)) +
                      " objects (panels included), more than the limit of 10000"),
            std::string::npos)
      << many;
  // Titles count characters, not bytes: 200 × é (400 bytes) is within the limit.
  std::string accents;
  for (std::size_t i = 0; i < kMaxLabelLength; ++i) {
    accents += "\u00e9";
  }
  EXPECT_TRUE(parse("{\"title\": \"" + accents + "\"}").ok());
  const std::string title = errorOf("{\"title\": \"" + accents + "e\"}");
  EXPECT_NE(title.find("longer than the limit of 200 characters"), std::string::npos) << title;
}

// "labels" as an object: each built-in label renamed or off, θ's format; bad values named.
TEST(SceneFile, BuiltInLabelsByName) {
  const Result<SceneFile> scene = parse(R"({"labels": {
      "v_i": "a", "v_f": false, "axis": "\\hat{n}", "angle_format": "pi",
      "angle_decimals": 0, "axes": false}})");
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_EQ(scene->showLabels, true);
  ASSERT_TRUE(scene->labels);
  EXPECT_EQ(scene->labels->vi, "a");
  EXPECT_EQ(scene->labels->vf, "");  // off
  EXPECT_EQ(scene->labels->axis, "\\hat{n}");
  EXPECT_FALSE(scene->labels->angle);  // the default
  EXPECT_EQ(scene->labels->angleFormat, AngleFormat::Pi);
  EXPECT_EQ(scene->labels->angleDecimals, 0);
  EXPECT_FALSE(scene->labels->axes);
  EXPECT_EQ(errorOf(R"({"labels": {"v_j": "a"}})"),
            "fig.json: labels.v_j: unknown key (did you mean \"v_i\"?)");
  EXPECT_EQ(errorOf(R"({"labels": {"angle_format": "grad"}})"),
            "fig.json: labels.angle_format: expected \"degrees\", \"radians\", \"pi\" or "
            "\"none\", got \"grad\"");
  EXPECT_EQ(errorOf(R"({"labels": {"angle_decimals": 11}})"),
            "fig.json: labels.angle_decimals: expected a whole number within 0..10, got 11");
  EXPECT_EQ(errorOf(R"({"labels": {"v_i": ""}})"),
            "fig.json: labels.v_i: expected the label's text, {\"text\": …, \"tex\": …}, or "
            "false for none, got \"\"");
  EXPECT_EQ(errorOf(R"({"labels": "no"})"),
            "fig.json: labels: expected true, false or an object naming the built-in labels, "
            "got \"no\"");
  EXPECT_NE(errorOf("{\"labels\": {\"angle\": \"" + std::string(201, 'x') + "\"}}")
                .find("labels.angle: longer than the limit of 200 characters"),
            std::string::npos);
  // A panel without labels takes the figure's, object and all; one with its own keeps it.
  const Result<SceneFile> panels =
      parse(R"({"labels": {"v_i": "a"}, "panels": [{}, {"labels": false}]})");
  ASSERT_TRUE(panels.ok()) << panels.error().message();
  EXPECT_EQ(panelScene(*panels, 0).labels->vi, "a");
  EXPECT_EQ(panelScene(*panels, 1).showLabels, false);
}

// θ's value as the label gives it: degrees with its decimals, radians, a fraction of π when θ is
// one (within 1e-12, denominators up to 12), or the name alone.
TEST(AngleLabel, Formats) {
  constexpr double kPi = std::numbers::pi;
  const std::string theta = "\\theta";
  EXPECT_EQ(angleLabelText(kPi / 2, theta, AngleFormat::Degrees, 2), "\\theta = 90.00\\deg");
  EXPECT_EQ(angleLabelText(2.186276035465284, theta, AngleFormat::Degrees, 0),
            "\\theta = 125\\deg");
  EXPECT_EQ(angleLabelText(2.186276035465284, theta, AngleFormat::Radians, 4),
            "\\theta = 2.1863 rad");
  EXPECT_EQ(angleLabelText(2 * kPi / 3, theta, AngleFormat::Pi, 2), "\\theta = 2\\pi/3");
  EXPECT_EQ(angleLabelText(kPi, theta, AngleFormat::Pi, 2), "\\theta = \\pi");
  EXPECT_EQ(angleLabelText(kPi / 12, theta, AngleFormat::Pi, 2), "\\theta = \\pi/12");
  EXPECT_EQ(angleLabelText(5 * kPi / 6, theta, AngleFormat::Pi, 2), "\\theta = 5\\pi/6");
  EXPECT_EQ(angleLabelText(0.0, theta, AngleFormat::Pi, 2), "\\theta = 0");
  // Not a fraction of π with q <= 12 (π/13, or 2π/3 off by 1e-9): degrees.
  EXPECT_EQ(angleLabelText(kPi / 13, theta, AngleFormat::Pi, 2), "\\theta = 13.85\\deg");
  EXPECT_EQ(angleLabelText(2 * kPi / 3 + 1e-9, theta, AngleFormat::Pi, 2), "\\theta = 120.00\\deg");
  EXPECT_EQ(angleLabelText(1.0, "\\theta_1", AngleFormat::None, 2), "\\theta_1");
}

// Round angles print without decimals unless angle_decimals asks for them: 90° (and 90.004°,
// which prints as 90.00 at 2), not 90.01° or 125.26°; in radians 1 rad; the decimals given win.
TEST(AngleLabel, RoundAnglesHaveNoDecimalsUnlessAskedFor) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  BuiltInLabels labels;
  EXPECT_EQ(angleDecimalsFor(90.0 * kDeg, labels), 0);
  EXPECT_EQ(angleDecimalsFor(-120.0 * kDeg, labels), 0);
  EXPECT_EQ(angleDecimalsFor(90.004 * kDeg, labels), 0);
  EXPECT_EQ(angleDecimalsFor(90.006 * kDeg, labels), 2);
  EXPECT_EQ(angleDecimalsFor(2.186276035465284, labels), 2);
  EXPECT_EQ(angleDecimalsFor(0.0, labels), 0);
  labels.angleFormat = AngleFormat::Radians;
  EXPECT_EQ(angleDecimalsFor(1.0, labels), 0);
  EXPECT_EQ(angleDecimalsFor(90.0 * kDeg, labels), 2);
  labels.angleFormat = AngleFormat::Degrees;
  labels.angleDecimals = 2;
  EXPECT_EQ(angleDecimalsFor(90.0 * kDeg, labels), 2);
}

TEST(SceneFile, KeysListEveryLevel) {
  const std::vector<std::string>& keys = sceneKeys();
  for (const char* key : {"rotation", "rotation.axis", "image.size", "camera.view", "style.theme",
                          "animation.orbit"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
}

// A label's TeX for --latex beside its text; TeX alone is drawn in the image too where the
// markup can; markup the image cannot draw is an error naming the key.
TEST(SceneFile, LabelsTakeTexBesideTheirText) {
  const Result<SceneFile> scene = parse(R"({"objects": [
    {"type": "vector", "to": [1, 0, 0], "label": "v", "tex": "\\mathbf{v}"},
    {"type": "label", "at": [0, 1, 0], "tex": "\\hat{\\mathbf{n}}"}]})");
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  ASSERT_EQ(scene->objects.size(), 2u);
  const auto& vector = std::get<SceneObject::Vector>(scene->objects[0].shape);
  EXPECT_EQ(vector.label, "v");
  EXPECT_EQ(vector.tex, "\\mathbf{v}");
  EXPECT_EQ(std::get<SceneObject::Label>(scene->objects[1].shape).label, "\\hat{\\mathbf{n}}");

  EXPECT_EQ(errorOf(R"({"objects": [{"type": "label", "tex": "\\frac{1}{2}"}]})"),
            "fig.json: objects[0].tex: unknown command \\frac (labels know Greek letters, "
            "\\mathbf, \\mathrm, \\text, \\hat, \\vec, \\bar, \\sqrt, \\deg, \\cdot, "
            "\\times and a few signs) in the image's labels: give the image's text as \"label\" "
            "beside it");
  // With a text of its own the TeX may be any of the subset's (tex_subset_test.cpp), braces
  // matched.
  EXPECT_TRUE(
      parse(R"({"objects": [{"type": "label", "label": "1/2", "tex": "\\frac{1}{2}"}]})").ok());
  EXPECT_EQ(errorOf(R"({"objects": [{"type": "label", "label": "x", "tex": "\\frac{1}{2"}]})"),
            "fig.json: objects[0].tex: a { without its }");
  EXPECT_EQ(errorOf(R"({"objects": [{"type": "point", "label": "\\aspin"}]})").substr(0, 53),
            "fig.json: objects[0].label: unknown command \\aspin (l");
  EXPECT_EQ(errorOf(R"({"title": "v_{i"})"), "fig.json: title: a { without its }");
  EXPECT_EQ(errorOf(R"({"labels": {"v_i": "v_"}})"),
            "fig.json: labels.v_i: _ with nothing after it");
}

}  // namespace
}  // namespace rotviz

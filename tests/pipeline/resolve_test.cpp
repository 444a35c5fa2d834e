// The pipeline without a GL context: a scene file resolved with overrides (what wins, what
// panels inherit), the printed scene loading again to the same resolved scene, the inputs
// fingerprint, panel grids, frame names and selections, and the checks on outputs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <tuple>

#include "../support/paths.hpp"
#include "../support/scenes.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/batch.hpp"
#include "rotviz/pipeline/comparison.hpp"
#include "rotviz/pipeline/frames.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/panels.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/pipeline/sequence.hpp"
#include "rotviz/pipeline/still.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::meshStore;
using test::resolved;
using test::sceneOf;

const char* const kFigure = R"({
  "rotation": [{"axis": [1, 2, 3], "angle": 140, "improper": true}, "axis=0,0,1;angle=40"],
  "image": {"size": [240, 180], "background": "#f4f0e8", "samples": 9},
  "camera": {"view": [-100, 20]},
  "style": {"theme": "print", "font_scale": 1.2},
  "animation": {"frames": 4, "hold_end": 1, "easing": "smooth"}
})";

const char* const kGrid = R"({
  "title": "T_2T_1 \u2260 T_1T_2",
  "image": {"size": [480, 260], "samples": 2, "background": "#102030"},
  "vector": [1, -1, 1], "style": {"theme": "print"},
  "panels": [
    {"rotation": [{"axis": [1, 0, 0], "angle": 90}, {"axis": [0, 0, 1], "angle": 90}],
     "title": "T_2T_1"},
    {"rotation": [{"axis": [0, 0, 1], "angle": 90}, {"axis": [1, 0, 0], "angle": 90}],
     "vector": [0, 1, 0], "style": {"theme": "document"}, "camera": {"view": [-60, 30]}}
  ],
  "layout": {"spacing": 8}
})";

TEST(Resolve, NoFileIsTheDefaultExample) {
  const Result<ResolvedScene> scene = resolveScene(nullptr, Overrides{}, meshStore());
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_TRUE(scene->rotation.isDefaultExample);
  EXPECT_EQ(scene->render.width, 1600);
  EXPECT_EQ(scene->render.height, 1200);
  EXPECT_EQ(scene->render.samples, 4);
  EXPECT_EQ(scene->figure.theme, Theme::Document);
  // The defaults are the options table's, and the renderer's own RenderOptions{} agree with it.
  const render::RenderOptions bare;
  EXPECT_EQ(bare.samples, option::kSamples.fallback);
  EXPECT_EQ(bare.margin, option::kMargin.fallback);
  EXPECT_EQ(bare.camera.fovYDeg, option::kFov.fallback);
  EXPECT_EQ(bare.fontScale, option::kFontScale.fallback);
  EXPECT_EQ(scene->render.margin, option::kMargin.fallback);
  // Tseng's example: θ = 125.26°.
  EXPECT_NEAR(scene->rotation.composition.result.angleRad() * 180.0 / M_PI, 125.26, 0.005);
}

TEST(Resolve, OverridesWinAndTheRestComesFromTheFile) {
  const SceneFile file = sceneOf(kFigure);
  const ResolvedScene plain = resolved(file);
  EXPECT_EQ(plain.render.width, 240);
  EXPECT_EQ(plain.render.samples, 9);
  EXPECT_EQ(plain.figure.theme, Theme::Print);
  EXPECT_EQ(plain.render.camera.azimuthDeg, -100.0);
  EXPECT_EQ(plain.rotation.composition.steps.size(), 2u);
  EXPECT_TRUE(plain.rotation.isComposition);

  Overrides overrides;
  overrides.image.width = 320;
  overrides.image.height = 200;
  overrides.style.theme = Theme::Dark;
  overrides.rotation.specs = {*parseRotationSpec("axis=0,0,1;angle=90", "test")};
  const ResolvedScene over = resolved(file, overrides);
  EXPECT_EQ(over.render.width, 320);
  EXPECT_EQ(over.render.height, 200);
  EXPECT_EQ(over.figure.theme, Theme::Dark);
  EXPECT_EQ(over.rotation.composition.steps.size(), 1u);
  EXPECT_FALSE(over.rotation.isComposition);
  EXPECT_EQ(over.render.samples, 9);                 // not overridden: the file's
  EXPECT_EQ(over.render.camera.azimuthDeg, -100.0);  // likewise
  EXPECT_NEAR(over.render.fontScale, 1.2, 1e-15);    // likewise
  // A background given wins over the theme's and the file's.
  overrides.image.background = Color{0.0f, 0.0f, 0.0f, 0.0f};
  EXPECT_EQ(resolved(file, overrides).render.background.a, 0.0f);
}

// Sizes in a document's units: a width at a dpi gives the pixels, the height follows
// the default aspect unless given, and the labels are 9 pt unless a font size is given.
TEST(Resolve, PhysicalSizesGiveThePixelsAndTheFontSize) {
  Overrides overrides;
  overrides.image.widthInches = 3.3;
  overrides.image.dpi = 600.0;
  const ResolvedScene column = resolved(sceneOf("{}"), overrides);
  EXPECT_EQ(column.render.width, 1980);
  EXPECT_EQ(column.render.height, 1485);
  EXPECT_EQ(column.render.dpi, 600.0);
  EXPECT_EQ(column.render.fontSizePt, 9.0);
  const ResolvedScene file = resolved(
      sceneOf(R"({"image": {"width": "8cm", "height": "5cm"}, "style": {"font_size": "10pt"}})"));
  EXPECT_EQ(file.render.dpi, 300.0);  // the default
  EXPECT_EQ(file.render.width, 945);  // 8 cm at 300 dpi
  EXPECT_EQ(file.render.height, 591);
  EXPECT_EQ(file.render.fontSizePt, 10.0);
  // A pixel size given wins over the file's width; no dpi anywhere: no physical size at all.
  Overrides pixels;
  pixels.image.width = 400;
  pixels.image.height = 300;
  EXPECT_EQ(resolved(sceneOf(R"({"image": {"width": "8cm"}})"), pixels).render.width, 400);
  const ResolvedScene plain = resolved(sceneOf("{}"));
  EXPECT_EQ(plain.render.dpi, 0.0);
  EXPECT_EQ(plain.render.fontSizePt, 0.0);
  // Too many pixels: the message names the flag and says what helps.
  Overrides huge;
  huge.image.widthInches = 100.0;
  huge.image.dpi = 600.0;
  const Result<ResolvedScene> refused = resolveScene(nullptr, huge, meshStore());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("--width"), std::string::npos)
      << refused.error().message();
  EXPECT_NE(refused.error().message().find("--dpi"), std::string::npos)
      << refused.error().message();
  // The file's errors name the key.
  for (const auto& [text, key] :
       {std::pair<const char*, const char*>{R"({"image": {"width": "3"}})", "image.width"},
        {R"({"image": {"width": "3in", "size": [10, 10]}})", "image.width"},
        {R"({"image": {"height": "3in"}})", "image.height"},
        {R"({"image": {"dpi": 5}})", "image.dpi"},
        {R"({"style": {"font_size": "900pt"}})", "style.font_size"}}) {
    const Result<SceneFile> bad = parseScene(text, "fig.json", "/scenes");
    ASSERT_FALSE(bad.ok()) << text;
    EXPECT_NE(bad.error().message().find(key), std::string::npos) << bad.error().message();
  }
}

TEST(Resolve, ErrorsNameTheOverrideOrTheFile) {
  Overrides overrides;
  overrides.meshFile = "/nonexistent/body.obj";
  Result<ResolvedScene> scene = resolveScene(nullptr, overrides, meshStore());
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message().rfind("--mesh: ", 0), 0u) << scene.error().message();
  overrides.showMesh = false;
  scene = resolveScene(nullptr, overrides, meshStore());
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message(), "--mesh: conflicts with --no-mesh");

  const SceneFile file = sceneOf(R"({"mesh": "absent.obj"})", fs::temp_directory_path());
  scene = resolveScene(&file, Overrides{}, meshStore());
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message().rfind("fig.json: mesh: ", 0), 0u) << scene.error().message();
  const SceneFile objects =
      sceneOf(R"({"panels": [{}, {"objects": [{"type": "mesh", "file": "absent.obj"}]}]})",
              fs::temp_directory_path());
  scene = resolveScene(&objects, Overrides{}, meshStore());
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message().rfind("fig.json: panels[1].objects[0].file: ", 0), 0u)
      << scene.error().message();
  // A panel's body: the file, then the key's path in it (the panel's, as its objects' are).
  const SceneFile body =
      sceneOf(R"({"panels": [{}, {"mesh": "absent.obj"}]})", fs::temp_directory_path());
  scene = resolveScene(&body, Overrides{}, meshStore());
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message().rfind("fig.json: panels[1].mesh: ", 0), 0u)
      << scene.error().message();
  EXPECT_EQ(scene.error().message().find("fig.json", 1), std::string::npos)
      << scene.error().message();
  EXPECT_EQ(scene.error().file, "fig.json");
  EXPECT_EQ(scene.error().key, "panels[1].mesh");
}

TEST(Resolve, PanelsInheritWhatTheyDoNotGive) {
  const ResolvedScene grid = resolved(sceneOf(kGrid));
  ASSERT_EQ(grid.panels.size(), 2u);
  const ResolvedScene* first = &grid.panels[0];
  const ResolvedScene* second = &grid.panels[1];
  EXPECT_EQ(first->figure.vector, Eigen::Vector3d(1, -1, 1));  // the top level's
  EXPECT_EQ(first->figure.theme, Theme::Print);
  EXPECT_EQ(first->render.camera.azimuthDeg, -120.0);          // the default view
  EXPECT_EQ(second->figure.vector, Eigen::Vector3d(0, 1, 0));  // its own
  EXPECT_EQ(second->figure.theme, Theme::Document);
  EXPECT_EQ(second->render.camera.azimuthDeg, -60.0);
  for (const ResolvedScene* p : {first, second}) {  // the whole figure's, always
    EXPECT_EQ(p->render.samples, 2);
    EXPECT_NEAR(p->render.background.b, 0x30 / 255.0, 1e-6);
  }
  // An override goes over every panel, over a panel's own value too (a flag over a panel's, a
  // panel's over the top level's).
  Overrides dark;
  dark.style.theme = Theme::Dark;
  const ResolvedScene darkGrid = resolved(sceneOf(kGrid), dark);
  EXPECT_EQ(darkGrid.panels[0].figure.theme, Theme::Dark);
  EXPECT_EQ(darkGrid.panels[1].figure.theme, Theme::Dark);
}

// The flags reach every panel: the view, the projection, the labels, the body, the vector and
// the rotation, each over what the panels and the top level give.
TEST(Resolve, OverridesReachEveryPanel) {
  const fs::path folder = fs::temp_directory_path() / "rotviz-overrides-reach-panels";
  fs::create_directories(folder);
  std::ofstream(folder / "box.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n";
  const SceneFile file = sceneOf(kGrid, folder);
  Overrides flags;
  flags.camera.azimuthDeg = -100;
  flags.camera.elevationDeg = 21;
  flags.camera.orthographic = true;
  flags.showLabels = false;
  flags.meshFile = (folder / "box.obj").string();
  flags.vector = Eigen::Vector3d(0, 0, 1);
  flags.rotation.specs = {*parseRotationSpec("axis=0,1,0;angle=40", "--rotation")};
  const ResolvedScene grid = resolved(file, flags);
  ASSERT_EQ(grid.panels.size(), 2u);
  for (const ResolvedScene& p : grid.panels) {
    EXPECT_EQ(p.render.camera.azimuthDeg, -100.0);
    EXPECT_EQ(p.render.camera.elevationDeg, 21.0);
    EXPECT_TRUE(p.render.camera.orthographic);
    EXPECT_FALSE(p.figure.showLabels);
    ASSERT_TRUE(p.figure.mesh);
    EXPECT_EQ(p.figure.mesh->source, *flags.meshFile);
    EXPECT_EQ(p.figure.vector, Eigen::Vector3d(0, 0, 1));
    EXPECT_NEAR(p.rotation.composition.result.angleRad(), 40.0 * std::numbers::pi / 180.0, 1e-12);
  }
  fs::remove_all(folder);
}

// style.casing: false draws the arrows and arcs without their rim, in a panel too, and a panel
// may turn it back on; the printed scene says it only where it is off.
TEST(Resolve, CasingOffDrawsNoRim) {
  EXPECT_GT(sceneFigure(resolved(sceneOf("{}"))).casing.a, 0.0f);
  const ResolvedScene scene = resolved(
      sceneOf(R"({"style": {"casing": false}, "panels": [{}, {"style": {"casing": true}}]})"));
  ASSERT_EQ(scene.panels.size(), 2u);
  EXPECT_EQ(sceneFigure(scene.panels[0]).casing.a, 0.0f);
  EXPECT_GT(sceneFigure(scene.panels[1]).casing.a, 0.0f);
  const ResolvedScene alone = resolved(sceneOf(R"({"style": {"casing": false}})"));
  EXPECT_EQ(sceneFigure(alone).casing.a, 0.0f);
  Result<std::string> printed = printScene(alone, {});
  ASSERT_TRUE(printed);
  EXPECT_NE(printed->find("\"casing\": false"), std::string::npos);
  Result<std::string> plain = printScene(resolved(sceneOf("{}")), {});
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->find("casing"), std::string::npos);
}

// A panel takes each key it does not give from the top level; where the eye is (a view, or an
// eye with its target and up) is one unit, and so are the built-in labels' object. A "mesh"
// object without a file is the wedge, and a panel's file shows over a top level's false.
TEST(Resolve, PanelsInheritKeyByKey) {
  const fs::path folder = fs::temp_directory_path() / "rotviz-panels-key-by-key";
  fs::create_directories(folder);
  std::ofstream(folder / "box.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n";
  const SceneFile file = sceneOf(R"({
    "camera": {"eye": [4, 4, 3], "projection": "orthographic", "fov": 40},
    "mesh": {"file": "box.obj", "fit": "stretch", "scale": 2},
    "labels": {"v_i": "a"},
    "panels": [
      {"camera": {"margin": 0.2}},
      {"camera": {"view": [-30, 10]}, "mesh": {"fit": "none"}, "labels": false},
      {"mesh": false},
      {"mesh": "box.obj", "labels": {"v_f": "b"}}
    ]})",
                                 folder);
  const ResolvedScene scene = resolved(file);
  ASSERT_EQ(scene.panels.size(), 4u);
  const ResolvedScene& first = scene.panels[0];
  ASSERT_TRUE(first.render.camera.eye);  // the top level's eye, with its own margin
  EXPECT_EQ(*first.render.camera.eye, Eigen::Vector3d(4, 4, 3));
  EXPECT_TRUE(first.render.camera.orthographic);
  EXPECT_EQ(first.render.camera.fovYDeg, 40.0);
  EXPECT_EQ(first.render.margin, 0.2);
  ASSERT_TRUE(first.figure.mesh);
  EXPECT_EQ(first.figure.body.fit, MeshFit::Stretch);
  EXPECT_EQ(first.figure.labels.vi, "a");
  const ResolvedScene& second = scene.panels[1];
  EXPECT_FALSE(second.render.camera.eye);  // its view replaces the eye
  EXPECT_EQ(second.render.camera.azimuthDeg, -30.0);
  EXPECT_TRUE(second.render.camera.orthographic);  // the rest key by key
  EXPECT_EQ(second.render.camera.fovYDeg, 40.0);
  EXPECT_FALSE(second.figure.mesh);  // the wedge: no file in its "mesh"
  EXPECT_TRUE(second.figure.showMesh);
  EXPECT_EQ(second.figure.body.fit, MeshFit::None);
  EXPECT_EQ(second.figure.body.scale, 2.0);  // the top level's scale
  EXPECT_FALSE(second.figure.showLabels);
  EXPECT_FALSE(scene.panels[2].figure.showMesh);
  const ResolvedScene& fourth = scene.panels[3];
  ASSERT_TRUE(fourth.figure.mesh);
  EXPECT_FALSE(fourth.figure.labels.vi);  // the labels' object replaced whole
  EXPECT_EQ(fourth.figure.labels.vf, "b");
  fs::remove_all(folder);
}

// Objects carried by partial products of a composition ("transform": "T1", "T2 T1", "T1 T2"):
// a quarter turn about x, then one about z, carrying a = (1, 1, 0). By hand: T₁a = (1, 0, 1),
// T₂T₁a = (0, 1, 1), T₂a = (−1, 1, 0), T₁T₂a = (−1, 0, 1).
TEST(SceneFigure, ObjectsAreCarriedByPartialProducts) {
  const std::string text = R"({
    "rotation": ["axis=1,0,0;angle=90", "axis=0,0,1;angle=90"],
    "objects": [
      {"type": "vector", "to": [1, 1, 0], "transform": "T1"},
      {"type": "vector", "to": [1, 1, 0], "transform": "T2 T1"},
      {"type": "vector", "to": [1, 1, 0], "transform": "T_2"},
      {"type": "vector", "to": [1, 1, 0], "transform": "T1T2"},
      {"type": "vector", "to": [1, 1, 0], "transform": "T"}]})";
  const ResolvedScene scene = resolved(sceneOf(text));
  const Figure still = sceneFigure(scene);
  const Eigen::Vector3d expected[] = {{1, 0, 1}, {0, 1, 1}, {-1, 1, 0}, {-1, 0, 1}, {0, 1, 1}};
  for (int i = 0; i < 5; ++i) {
    const std::string tip = "object" + std::to_string(i) + "_tip";
    EXPECT_LT((still.anchors.at(tip) - expected[i]).norm(), 1e-15) << tip;
  }
  // In frames: T₁ moves with the pose while T₁ plays, then stays at T₁a; T moves all along;
  // T₁T₂ plays its own factors, T₂ first, over the whole motion.
  const double s = std::sqrt(0.5);
  const Figure quarter = sceneFrame(scene, 0.25);  // T₁ half played: a turned 45° about x
  EXPECT_LT((quarter.anchors.at("object0_tip") - Eigen::Vector3d(1, s, s)).norm(), 1e-12);
  const Figure threeQuarters = sceneFrame(scene, 0.75);  // T₂ half played
  EXPECT_LT((threeQuarters.anchors.at("object0_tip") - Eigen::Vector3d(1, 0, 1)).norm(), 1e-15);
  EXPECT_LT((threeQuarters.anchors.at("object4_tip") - Eigen::Vector3d(s, s, 1)).norm(), 1e-12);
  const Figure half = sceneFrame(scene, 0.5);  // T₁T₂ half-way: T₂ done, T₁ not begun
  EXPECT_LT((half.anchors.at("object3_tip") - Eigen::Vector3d(-1, 1, 0)).norm(), 1e-12);
  EXPECT_LT((sceneFrame(scene, 1.0).anchors.at("object3_tip") - expected[3]).norm(), 1e-15);

  // The printed scene names the products as they are written, and reads back.
  const json printed = json::parse(printScene(scene, {}).value());
  EXPECT_EQ(printed["objects"][1]["transform"], "T2 T1");
  EXPECT_EQ(printed["objects"][2]["transform"], "T2");
  EXPECT_EQ(printed["objects"][4]["transform"], "T");

  // A factor the rotation does not have, and a transform that is no product.
  const Result<ResolvedScene> three = resolveScene(&static_cast<const SceneFile&>(sceneOf(R"({
        "rotation": ["axis=1,0,0;angle=90", "axis=0,0,1;angle=90"],
        "objects": [{"type": "point", "at": [1, 0, 0], "transform": "T3 T1"}]})")),
                                                   {}, meshStore());
  ASSERT_FALSE(three.ok());
  EXPECT_EQ(three.error().message(),
            "fig.json: objects[0].transform: \"T3 T1\" names T3, but the rotation has 2 factors");
  const Result<SceneFile> bad =
      parseScene(R"({"objects": [{"type": "point", "transform": "R1"}]})", "fig.json", "/");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(),
            "fig.json: objects[0].transform: expected \"none\", \"T\" (drawn as the scene's "
            "rotation carries it) or a product of its factors (\"T1\", \"T2 T1\"), got \"R1\"");
}

// A scene's own label for an angle stands instead of the built-in one: "\theta = …" replaces
// θ's label, "\theta_1" a composition's θ₁ (θ₂ and the net θ stay).
TEST(SceneFigure, AnOwnAngleLabelReplacesTheBuiltInOne) {
  const auto names = [](const Figure& figure) {
    std::vector<std::string> out;
    for (const Label& label : figure.labels) {
      out.push_back(label.name);
    }
    return out;
  };
  const auto has = [](const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
  };
  const std::vector<std::string> plain = names(sceneFigure(resolved(sceneOf("{}"))));
  EXPECT_TRUE(has(plain, "label:theta"));
  const std::vector<std::string> own = names(sceneFigure(resolved(sceneOf(
      R"({"objects": [{"type": "label", "at": [0.5, 0.5, 0], "label": "\\theta = 2.19 rad"}]})"))));
  EXPECT_FALSE(has(own, "label:theta"));
  EXPECT_TRUE(has(own, "label:object0"));
  const std::vector<std::string> steps = names(sceneFigure(resolved(sceneOf(R"({
    "rotation": ["axis=1,0,0;angle=90", "axis=0,0,1;angle=90"],
    "objects": [{"type": "label", "at": [1, 0, 0], "label": "\\theta_1"}]})"))));
  EXPECT_FALSE(has(steps, "label:theta_1"));
  EXPECT_TRUE(has(steps, "label:theta_2"));
  EXPECT_TRUE(has(steps, "label:theta"));
}

// The printed scene is a scene file: read and resolved again, it prints the same text.
TEST(PrintScene, LoadsAgainToTheSameScene) {
  for (const char* text : {kFigure, kGrid, R"({"title": "A quarter turn",
                                             "rotation": "axis=0,0,1;angle=90"})",
                           R"({"image": {"width": "3.3in", "dpi": 600, "crop": false,
                                         "margin": "2mm"}})",
                           R"({"rotation": ["axis=1,0,0;angle=90", "axis=0,0,1;angle=90"],
                               "figure": {"steps": "net"}})",
                           "{}"}) {
    const ResolvedScene scene = resolved(sceneOf(text));
    const Result<std::string> printed = printScene(scene, scene.scene->animation);
    ASSERT_TRUE(printed.ok()) << printed.error().message();
    const ResolvedScene again = resolved(sceneOf(*printed));
    const Result<std::string> reprinted = printScene(again, again.scene->animation);
    ASSERT_TRUE(reprinted.ok());
    EXPECT_EQ(*reprinted, *printed) << text;
    EXPECT_EQ(inputsHash(again).value(), inputsHash(scene).value()) << text;
  }
  // A composition prints the way it is drawn (auto: both for two factors); a single rotation
  // has one way.
  const ResolvedScene two =
      resolved(sceneOf(R"({"rotation": ["axis=1,0,0;angle=90", "axis=0,0,1;angle=90"]})"));
  EXPECT_EQ(json::parse(printScene(two, {}).value())["figure"], json({{"steps", "both"}}));
  Overrides factors;
  factors.steps = StepsMode::Factors;
  const ResolvedScene flagged =
      resolved(sceneOf(R"({"rotation": ["axis=1,0,0;angle=90", "axis=0,0,1;angle=90"]})"), factors);
  EXPECT_EQ(json::parse(printScene(flagged, {}).value())["figure"], json({{"steps", "factors"}}));
  EXPECT_EQ(json::parse(printScene(resolved(sceneOf("{}")), {}).value())["figure"], "rotation");
  const ResolvedScene grid = resolved(sceneOf(kGrid));
  const json printed = json::parse(printScene(grid, {}).value());
  ASSERT_EQ(printed["panels"].size(), 2u);
  EXPECT_EQ(printed["panels"][0]["title"], "T_2T_1");
  EXPECT_FALSE(printed["panels"][1].contains("title"));
  EXPECT_EQ(printed["title"], "T_2T_1 \u2260 T_1T_2");
  // A physical width prints as one, with the crop and its margin.
  const ResolvedScene paper =
      resolved(sceneOf(R"({"image": {"width": "3.3in", "crop": true, "margin": "2mm"}})"));
  const json image = json::parse(printScene(paper, {}).value())["image"];
  EXPECT_EQ(image["width"], "3.3in");
  EXPECT_EQ(image["crop"], true);
  EXPECT_NEAR(*parseLength(image["margin"].get<std::string>()), 2.0 / 25.4, 1e-12);
  EXPECT_TRUE(resolved(sceneOf(printScene(paper, {}).value())).physicalWidth);
}

// "labels": false (or --no-labels) turns off the drawing of the built-in labels only: they are
// still laid out, their places kept and reported in the manifest, but not drawn. The scene's
// own label objects and the labels it gives its objects are drawn.
TEST(SceneFigure, LabelsOffKeepsTheScenesOwnLabels) {
  const char* const text = R"({
    "labels": false,
    "objects": [{"type": "label", "at": [0, 0, 1], "label": "note"},
                {"type": "vector", "to": [1, 0, 0], "label": "a"}]})";
  const auto drawnTexts = [](const Figure& figure) {
    std::vector<std::string> texts;
    for (const Label& label : figure.labels) {
      if (label.drawn) {
        texts.push_back(label.text);
      }
    }
    return texts;
  };
  const Figure off = sceneFigure(resolved(sceneOf(text)));
  EXPECT_EQ(drawnTexts(off), (std::vector<std::string>{"note", "a"}));
  EXPECT_GT(off.labels.size(), 2u + 4u) << "v_i, v_f, p, theta and the axes, kept undrawn";
  // With labels on, the built-in ones are drawn too.
  Overrides on;
  on.showLabels = true;
  const Figure all = sceneFigure(resolved(sceneOf(text), on));
  EXPECT_EQ(all.labels.size(), off.labels.size());
  EXPECT_GT(drawnTexts(all).size(), 2u + 4u);
  Overrides flag;
  flag.showLabels = false;
  EXPECT_EQ(drawnTexts(sceneFigure(resolved(sceneOf(text), flag))).size(), 2u);
}

// Renamed built-in labels reach the still and the animation's frames, and print back.
TEST(SceneFigure, BuiltInLabelsRenamedOrOff) {
  const char* const text = R"({"rotation": "axis=0,0,1;angle=120", "vector": [1, 0, 0.5],
    "labels": {"v_i": "a", "v_f": "Ta", "axis": false, "angle_format": "pi", "axes": false}})";
  const ResolvedScene scene = resolved(sceneOf(text));
  const auto texts = [](const Figure& figure) {
    std::map<std::string, std::string> out;  // name -> text
    for (const Label& label : figure.labels) {
      out[label.name] = label.text;
    }
    return out;
  };
  EXPECT_EQ(texts(sceneFigure(scene)),
            (std::map<std::string, std::string>{
                {"label:v_i", "a"}, {"label:v_f", "Ta"}, {"label:theta", "\\theta = 2\\pi/3"}}));
  const std::map<std::string, std::string> last = texts(sceneFrame(scene, 1.0));
  EXPECT_EQ(last.at("label:v"), "Ta");
  EXPECT_EQ(last.at("label:v_i"), "a");
  EXPECT_EQ(last.count("label:axis"), 0u);
  EXPECT_EQ(last.count("label:x"), 0u);
  // Half-way, the angle swept so far in the same format.
  EXPECT_EQ(texts(sceneFrame(scene, 0.5)).at("label:theta"), "\\theta = \\pi/3");
  // The printed scene gives them back; the default prints as true.
  const std::string printed = printScene(scene, {}).value();
  const ResolvedScene again = resolved(sceneOf(printed));
  EXPECT_EQ(again.figure.labels, scene.figure.labels);
  EXPECT_EQ(json::parse(printed)["labels"]["axis"], false);
  EXPECT_EQ(json::parse(printScene(resolved(SceneFile{}), {}).value())["labels"], true);
  // A text for the angle replaces the built-in one rather than standing beside it.
  const Figure replaced = sceneFigure(
      resolved(sceneOf(R"({"rotation": "axis=0,0,1;angle=90", "labels": {"angle": "\\phi"}})")));
  EXPECT_EQ(texts(replaced).at("label:theta"), "\\phi");
}

// A built-in label can have TeX of its own for --latex and --overlay: {"text", "tex"}, its text
// the default's when left out; the figure's label carries it (the drawn text stays the
// markup), an animation's moving v takes v_f's once it is v_f, and the printed scene gives it
// back. A label without one keeps its text's TeX (Label::tex empty).
TEST(Resolve, BuiltInLabelsTakeTheirOwnTex) {
  const char* const text = R"({"labels": {"v_i": {"tex": "\\boldsymbol{v}_i"},
      "v_f": {"text": "w", "tex": "\\vec{w}"}, "angle": {"text": "\\theta", "tex": "\\vartheta"}}})";
  const ResolvedScene scene = resolved(sceneOf(text));
  std::map<std::string, std::pair<std::string, std::string>> labels;  // name -> text, tex
  for (const Label& label : sceneFigure(scene).labels) {
    labels[label.name] = {label.text, label.tex};
  }
  EXPECT_EQ(labels.at("label:v_i"),
            (std::pair<std::string, std::string>{"v_i", "\\boldsymbol{v}_i"}));
  EXPECT_EQ(labels.at("label:v_f"), (std::pair<std::string, std::string>{"w", "\\vec{w}"}));
  EXPECT_EQ(labels.at("label:theta"),
            (std::pair<std::string, std::string>{"\\theta", "\\vartheta"}));
  EXPECT_EQ(labels.at("label:axis").second, "");
  EXPECT_EQ(labels.at("label:x").second, "");
  for (const Label& label : sceneFrame(scene, 0.5).labels) {
    EXPECT_TRUE(label.name != "label:v" || label.tex.empty()) << label.text;
  }
  bool finished = false;
  for (const Label& label : sceneFrame(scene, 1.0).labels) {
    if (label.name == "label:v") {
      EXPECT_EQ(label.tex, "\\vec{w}");
      finished = true;
    }
  }
  EXPECT_TRUE(finished);
  const std::string printed = printScene(scene, {}).value();
  EXPECT_EQ(json::parse(printed)["labels"]["v_i"], json::parse(R"({"tex": "\\boldsymbol{v}_i"})"));
  EXPECT_EQ(resolved(sceneOf(printed)).figure.labels, scene.figure.labels);
  // What is wrong is named.
  for (const auto& [bad, says] : std::vector<std::pair<std::string, std::string>>{
           {R"({"labels": {"v_i": {}}})", "labels.v_i: expected an object with \"text\""},
           {R"({"labels": {"axis": {"tex": 3}}})", "labels.axis.tex: expected the label's TeX"},
           {R"({"labels": {"angle": {"tex": "\\frac{1}{2"}}})", "labels.angle.tex"},
           {R"({"labels": {"v_f": {"txt": "w"}}})", "txt"}}) {
    Result<SceneFile> file = parseScene(bad, "fig.json", "/scenes");
    ASSERT_FALSE(file.ok()) << bad;
    EXPECT_NE(file.error().message().find(says), std::string::npos) << file.error().message();
  }
}

// A figure that cannot show its turn says so: v_i along the axis, the identity, v_i along an
// improper rotation's axis; the default figure and a vector off the axis say nothing.
TEST(SceneWarnings, SayWhatTheFigureCannotShow) {
  EXPECT_TRUE(sceneWarnings(resolved(SceneFile{})).empty());
  const auto warnings = [](const std::string& text) {
    return sceneWarnings(resolved(sceneOf(text)));
  };
  EXPECT_TRUE(warnings(R"({"rotation": "axis=0,0,1;angle=90", "vector": [1, 0, 1]})").empty());
  const std::vector<std::string> along =
      warnings(R"({"rotation": "axis=0,0,1;angle=90", "vector": [0, 0, 2]})");
  ASSERT_EQ(along.size(), 1u);
  EXPECT_EQ(along[0].rfind("v_i lies along the rotation axis, so T leaves it in place", 0), 0u)
      << along[0];
  EXPECT_NE(along[0].find("--vector X,Y,Z"), std::string::npos);
  const std::vector<std::string> identity = warnings(R"({"rotation": "axis=0,0,1;angle=0"})");
  ASSERT_EQ(identity.size(), 1u);
  EXPECT_EQ(identity[0].rfind("the rotation is the identity", 0), 0u) << identity[0];
  const std::vector<std::string> mirrored =
      warnings(R"({"rotation": "axis=0,0,1;angle=90;improper", "vector": [0, 0, 1]})");
  ASSERT_EQ(mirrored.size(), 1u);
  EXPECT_NE(mirrored[0].find("T only mirrors it"), std::string::npos) << mirrored[0];
  // Without the rotation's figure there is nothing to warn about.
  EXPECT_TRUE(warnings(R"({"rotation": "axis=0,0,1;angle=0", "figure": "none"})").empty());
  // Panels by their index: T_1T_2 of Dubeau 6.3.1 has (1, -1, 1) for its axis. Drawn step by
  // step (the default) the figure shows each factor turning v; drawn as the product alone, it
  // shows nothing turn.
  const char* const dubeau = R"({"vector": [1, -1, 1], "figure": {"steps": "STEPS"}, "panels": [
      {"rotation": [{"axis": [1, 0, 0], "angle": 90}, {"axis": [0, 0, 1], "angle": 90}]},
      {"rotation": [{"axis": [0, 0, 1], "angle": 90}, {"axis": [1, 0, 0], "angle": 90}]}]})";
  const auto withSteps = [&](const std::string& mode) {
    std::string text = dubeau;
    text.replace(text.find("STEPS"), 5, mode);
    return warnings(text);
  };
  EXPECT_TRUE(withSteps("auto").empty());
  const std::vector<std::string> panels = withSteps("net");
  ASSERT_EQ(panels.size(), 1u);
  EXPECT_EQ(panels[0].rfind("panels[1]: v_i lies along the rotation axis", 0), 0u) << panels[0];
}

// Every value that decides the picture is in the fingerprint, and nothing else: the animation's
// values are not (a frame adds its own), and a mesh counts by its content, not its path.
TEST(InputsHash, ChangesWithThePictureOnly) {
  const SceneFile file = sceneOf(kFigure);
  const std::string base = inputsHash(resolved(file)).value();
  EXPECT_EQ(base.size(), 16u);
  Overrides view;
  view.camera.azimuthDeg = -100;
  view.camera.elevationDeg = 21;
  EXPECT_NE(inputsHash(resolved(file, view)).value(), base);
  Overrides labels;
  labels.showLabels = false;
  EXPECT_NE(inputsHash(resolved(file, labels)).value(), base);
  SceneFile longer = file;
  longer.animation.frames = 90;
  EXPECT_EQ(inputsHash(resolved(longer)).value(), base);

  const fs::path folder = fs::temp_directory_path() / ("rotviz-hash-" + std::to_string(::getpid()));
  fs::create_directories(folder / "elsewhere");
  const fs::path box = fs::path(rotviz::test::testDataDir()) / "meshes" / "box.obj";
  fs::copy_file(box, folder / "box.obj", fs::copy_options::overwrite_existing);
  fs::copy_file(box, folder / "elsewhere" / "other.obj", fs::copy_options::overwrite_existing);
  Overrides here;
  here.meshFile = (folder / "box.obj").string();
  Overrides there;
  there.meshFile = (folder / "elsewhere" / "other.obj").string();
  const std::string meshHash = inputsHash(resolved(file, here)).value();
  EXPECT_EQ(inputsHash(resolved(file, there)).value(), meshHash);
  EXPECT_NE(meshHash, base);
  fs::remove_all(folder);
}

TEST(PanelGrid, CellsAreEvenlySpacedUnderTheTitles) {
  const ResolvedScene two = resolved(sceneOf(R"({
    "image": {"size": [640, 300]},
    "panels": [{"title": "a"}, {"title": "b"}], "layout": {"columns": 2, "spacing": 10}})"));
  const Result<PanelGrid> grid = panelGrid(two);
  ASSERT_TRUE(grid.ok()) << grid.error().message();
  // 10 px around and between two cells of (640 - 30) / 2 = 305 px.
  EXPECT_EQ(grid->figureBox(0)[0], 10);
  EXPECT_EQ(grid->figureBox(1)[0], 325);
  EXPECT_EQ(grid->figureBox(0)[2], 305);
  EXPECT_EQ(grid->titleH, titleBandHeight(grid->cellH));
  EXPECT_EQ(grid->figureBox(0)[1], 10 + grid->titleH);  // below its title band
  EXPECT_EQ(grid->headH, 0);                            // no figure title
  const Result<std::vector<ResolvedScene>> panels = resolvePanels(two, *grid);
  ASSERT_TRUE(panels.ok());
  EXPECT_EQ((*panels)[1].render.width, 305);
  EXPECT_EQ((*panels)[1].render.height, grid->figureBox(1)[3]);

  const ResolvedScene titled = resolved(sceneOf(kGrid));
  const Result<PanelGrid> withHead = panelGrid(titled);
  ASSERT_TRUE(withHead.ok());
  EXPECT_GT(withHead->headH, 0);
  EXPECT_GT(withHead->figureBox(0)[1], withHead->headY + withHead->headH);
  EXPECT_GT(withHead->figureBox(1)[1], withHead->headY + withHead->headH);

  const Result<PanelGrid> tight = panelGrid(
      resolved(sceneOf(R"({"image": {"size": [100, 100]}, "panels": [{}, {}, {}, {}]})")));
  ASSERT_FALSE(tight.ok());
  EXPECT_NE(tight.error().message().find("do not fit"), std::string::npos)
      << tight.error().message();
}

TEST(Frames, PatternsNameEachFrame) {
  EXPECT_EQ(FramePattern::parse("f%04d.png", 10)->name(7), "f0007.png");
  EXPECT_EQ(FramePattern::parse("f####.png", 10)->name(12), "f0012.png");
  EXPECT_EQ(FramePattern::parse("f%d.png", 10)->name(3), "f3.png");
  EXPECT_EQ(FramePattern::parse("f####.png", 10)->ffmpegPattern(), "f%04d.png");
  EXPECT_EQ(FramePattern::parse("one.png", 1)->name(0), "one.png");
  EXPECT_FALSE(FramePattern::parse("one.png", 2).ok());  // every frame would overwrite the last
}

TEST(Frames, RangesAndShardsSelectFrames) {
  const auto none = [](const char*) -> const char* { return nullptr; };
  const Result<FrameSelection> range = selectFrames(10, "2:5", "", none);
  ASSERT_TRUE(range.ok()) << range.error().message();
  EXPECT_EQ(range->frames, (std::vector<int>{2, 3, 4}));
  EXPECT_FALSE(range->whole);
  // Two shards of one count cover every frame once.
  std::vector<int> covered;
  for (const char* shard : {"0/2", "1/2"}) {
    const Result<FrameSelection> part = selectFrames(7, "", shard, none);
    ASSERT_TRUE(part.ok()) << part.error().message();
    covered.insert(covered.end(), part->frames.begin(), part->frames.end());
  }
  std::sort(covered.begin(), covered.end());
  EXPECT_EQ(covered, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_FALSE(selectFrames(10, "5:2", "", none).ok());
  EXPECT_FALSE(selectFrames(10, "", "2/2", none).ok());
}

// The environment a scheduler gives a task, for parseShard.
const std::map<std::string, std::string>* schedulerVariables = nullptr;
const char* scheduler(const char* name) {
  const auto found = schedulerVariables->find(name);
  return found == schedulerVariables->end() ? nullptr : found->second.c_str();
}

// --shard auto and auto/N from a Slurm job array's variables (counted from its first index) or
// a Kubernetes Indexed Job's index; each wrong or missing value refused with one line that
// names the variable.
TEST(Frames, ShardsFromTheScheduler) {
  struct Case {
    std::map<std::string, std::string> variables;
    std::string shard;
    long long index;  // < 0: refused, the message naming `says`
    long long count;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{}, "", 0, 1, ""},
      {{}, "3/8", 3, 8, ""},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, "auto", 2, 4, ""},
      {{{"SLURM_ARRAY_TASK_ID", "3"},
        {"SLURM_ARRAY_TASK_COUNT", "8"},
        {"SLURM_ARRAY_TASK_MIN", "1"}},
       "auto",
       2,
       8,
       ""},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, "auto/4", 2, 4, ""},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}},
       "auto/5",
       -1,
       0,
       "SLURM_ARRAY_TASK_COUNT"},
      {{{"SLURM_ARRAY_TASK_ID", "1"}}, "auto/3", 1, 3, ""},
      {{{"SLURM_ARRAY_TASK_ID", "1"}}, "auto", -1, 0, "SLURM_ARRAY_TASK_COUNT"},
      {{{"JOB_COMPLETION_INDEX", "5"}}, "auto/6", 5, 6, ""},
      {{{"JOB_COMPLETION_INDEX", "6"}}, "auto/6", -1, 0, "JOB_COMPLETION_INDEX"},
      {{{"JOB_COMPLETION_INDEX", "5"}}, "auto", -1, 0, "auto/N"},
      {{{"JOB_COMPLETION_INDEX", "x"}}, "auto/6", -1, 0, "JOB_COMPLETION_INDEX"},
      {{}, "auto", -1, 0, "SLURM_ARRAY_TASK_ID"},
      {{}, "auto/4", -1, 0, "JOB_COMPLETION_INDEX"},
      {{}, "4/4", -1, 0, "0 <= I < N"},
      {{}, "1", -1, 0, "I/N"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "0"}}, "auto", -1, 0, "0 <= I"},
  };
  for (const Case& c : cases) {
    schedulerVariables = &c.variables;
    const Result<Shard> shard = parseShard(c.shard, scheduler);
    if (c.index < 0) {
      ASSERT_FALSE(shard.ok()) << c.shard;
      EXPECT_NE(shard.error().message().find(c.says), std::string::npos) << shard.error().message();
      EXPECT_EQ(shard.error().message().find('\n'), std::string::npos);
      continue;
    }
    ASSERT_TRUE(shard.ok()) << c.shard << ": " << shard.error().message();
    EXPECT_EQ(shard->index, c.index) << c.shard;
    EXPECT_EQ(shard->count, c.count) << c.shard;
  }
  schedulerVariables = nullptr;
}

TEST(Outputs, CheckedBeforeAnythingRenders) {
  const fs::path folder = fs::temp_directory_path() / ("rotviz-out-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  // A missing folder is made when the file is written; a file in the way of one is refused.
  EXPECT_TRUE(checkOutputFolder("-o", (folder / "absent" / "deeper" / "a.png").string()).ok());
  std::ofstream(folder / "file.txt") << "x";
  const Result<void> blocked = checkOutputFolder("-o", (folder / "file.txt" / "a.png").string());
  ASSERT_FALSE(blocked.ok());
  EXPECT_NE(blocked.error().message().find("file.txt is not a folder"), std::string::npos)
      << blocked.error().message();
  EXPECT_FALSE(checkOutputFolder("-o", folder.string()).ok());  // a folder, not a file name
  EXPECT_TRUE(checkOutputFolder("-o", (folder / "a.png").string()).ok());
  EXPECT_FALSE(checkImageOutput("-o", (folder / "a.jpg").string()).ok());
  std::ofstream(folder / "scene.json") << "{}";
  fs::create_symlink(folder / "scene.json", folder / "link.json");
  EXPECT_TRUE(sameFile((folder / "link.json").string(), (folder / "scene.json").string()));
  const Result<void> same = checkNotSame("-o", (folder / "link.json").string(), "--scene",
                                         (folder / "scene.json").string());
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.error().message().find("would be overwritten"), std::string::npos);
  fs::remove_all(folder);
}

// A list's entries are each checked before anything renders: an output of another format, an
// output two entries share, one outside where outputs go, a scene or a mesh outside its folder,
// "latex" that is not true or false or is given for a PNG.
// Each fails alone, by its line; the others stay good.
TEST(Batch, EntriesAreCheckedBeforeAnythingRenders) {
  const fs::path root = fs::temp_directory_path() / ("rotviz-batch-" + std::to_string(::getpid()));
  const fs::path list = root / "list";
  const fs::path out = root / "out";
  const fs::path elsewhere = root / "elsewhere";
  for (const fs::path& f : {list, elsewhere}) {
    fs::create_directories(f);
  }
  std::ofstream(elsewhere / "secret.json") << R"({"image": {"size": [64, 48]}})";
  std::ofstream(elsewhere / "body.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  fs::create_symlink(elsewhere / "body.obj", list / "body.obj");
  std::ofstream(list / "ok.json") << R"({"image": {"size": [64, 48]}})";
  std::ofstream(list / "linked.json") << R"({"mesh": "body.obj"})";
  std::ofstream(list / "list.jsonl") << R"({"scene": "ok.json", "output": "fig.eps"}
{"scene": "ok.json", "output": "same.png"}
{"scene": {"image": {"size": [80, 60]}}, "output": "./same.png"}
{"scene": "ok.json", "output": "/tmp/rotviz-absolute.png"}
{"scene": "ok.json", "output": "../up.png"}
{"scene": "../elsewhere/secret.json", "output": "s.png"}
{"scene": "linked.json", "output": "m.png"}
{"scene": {"mesh": "../elsewhere/body.obj"}, "output": "i.png"}
not json

{"scene": "ok.json"}
{"scene": "ok.json", "output": "t.pdf", "latex": true}
{"scene": "ok.json", "output": "t.png", "latex": true}
{"scene": "ok.json", "output": "u.pdf", "latex": "yes"}
)";
  BatchOptions options;
  options.input = (list / "list.jsonl").string();
  options.outDir = out.string();
  EXPECT_FALSE(fs::exists(out));
  const Result<std::vector<BatchEntry>> entries = readBatch(options);
  ASSERT_TRUE(entries.ok()) << entries.error().message();
  EXPECT_TRUE(fs::is_directory(out));  // made, once the list was read
  ASSERT_EQ(entries->size(), 13u);     // the blank line is no entry
  const std::vector<std::string> said = {
      "list.jsonl:1: output: fig.eps: is a .eps file",
      "",
      "list.jsonl:3: output: " + (out / "./same.png").string() + " is also the output of " +
          options.input + ":2",
      "list.jsonl:4: output: /tmp/rotviz-absolute.png is an absolute path",
      "list.jsonl:5: output: ../up.png goes up with \"..\"",
      "secret.json: outside the folder",
      "linked.json: mesh: ",
      "list.jsonl:8: scene: mesh: ",
      "list.jsonl:9: not a JSON object",
      "list.jsonl:11: expected {\"scene\": FILE or {...}, \"output\": \"FILE.png\"}",
      "",
      "list.jsonl:13: latex: writes the labels as LaTeX beside a PDF: the output must be a .pdf",
      "list.jsonl:14: latex: expected true or false, got \"yes\""};
  for (std::size_t i = 0; i < said.size(); ++i) {
    const BatchEntry& entry = (*entries)[i];
    if (said[i].empty()) {
      EXPECT_TRUE(entry.scene.ok()) << i << ": " << entry.scene.error().message();
      EXPECT_EQ(entry.output, (out / (i == 1 ? "same.png" : "t.pdf")).string());
      EXPECT_EQ(entry.latex, i != 1);  // "latex": true, for a PDF
      continue;
    }
    ASSERT_FALSE(entry.scene.ok()) << "entry " << i;
    EXPECT_NE(entry.scene.error().message().find(said[i]), std::string::npos)
        << said[i] << "\n"
        << entry.scene.error().message();
  }
  // --allow-outside lifts the rule for outputs, --confine widens where scenes and meshes may be.
  options.allowOutside = true;
  options.confine = root.string();
  const Result<std::vector<BatchEntry>> wide = readBatch(options);
  ASSERT_TRUE(wide.ok());
  for (const std::size_t i : {3u, 4u, 5u, 6u}) {
    EXPECT_TRUE((*wide)[i].scene.ok()) << i << ": " << (*wide)[i].scene.error().message();
  }
  options.input = (root / "absent.jsonl").string();
  const Result<std::vector<BatchEntry>> absent = readBatch(options);
  ASSERT_FALSE(absent.ok());
  EXPECT_NE(absent.error().message().find("absent.jsonl: no such file"), std::string::npos);
  fs::remove_all(root);
}

// No output of a list over an input of the command, whatever name reaches it: the list itself,
// a line's scene file (its own line's or another's), a mesh a scene reads (through a hard link
// too), nor a line's .pdf_tex over one. Before, each was overwritten with exit 0.
// A shard takes every count-th entry from its index, so the shards of one count take each entry
// once; an entry is made when its outputs (a PDF's .pdf_tex too) exist and none is older than
// the list or a file it reads.
TEST(Batch, ShardsAndWhatIsMadeAlready) {
  const fs::path root = fs::temp_directory_path() / ("rotviz-made-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "s.json") << R"({"image": {"size": [64, 48]}})";
  std::ofstream(root / "list.jsonl") << R"({"scene": "s.json", "output": "a.png"}
{"scene": {"image": {"size": [64, 48]}}, "output": "b.pdf", "latex": true}
{"scene": "s.json", "output": "c.svg"}
{"scene": "s.json", "output": "d.png"}
{"scene": "s.json", "output": "e.png"}
)";
  BatchOptions options;
  options.input = (root / "list.jsonl").string();
  const Result<std::vector<BatchEntry>> read = readBatch(options);
  ASSERT_TRUE(read.ok()) << read.error().message();
  std::vector<std::string> outputs;
  for (long long index = 0; index < 3; ++index) {
    for (const BatchEntry& entry : entriesOfShard(*read, index, 3)) {
      outputs.push_back(fs::path(entry.output).filename().string());
    }
  }
  EXPECT_EQ(outputs, (std::vector<std::string>{"a.png", "d.png", "b.pdf", "e.png", "c.svg"}));

  const std::vector<BatchEntry>& entries = *read;
  const auto age = [&](const std::string& name, int seconds) {
    fs::last_write_time(root / name,
                        fs::last_write_time(root / "list.jsonl") + std::chrono::seconds(seconds));
  };
  for (const BatchEntry& entry : entries) {
    EXPECT_FALSE(entryIsMade(entry, options.input)) << entry.output;  // nothing written yet
  }
  for (const char* name : {"a.png", "b.pdf", "b.pdf_tex", "c.svg", "d.png"}) {
    std::ofstream(root / name) << "x";
    age(name, 10);
  }
  fs::remove(root / "b.pdf_tex");
  age("s.json", 20);  // newer than c.svg, which is made newer again below
  age("c.svg", 30);
  fs::create_directories(root / "e.png");                // a folder is no output
  EXPECT_FALSE(entryIsMade(entries[0], options.input));  // older than its scene file
  EXPECT_FALSE(entryIsMade(entries[1], options.input));  // its .pdf_tex is missing
  EXPECT_TRUE(entryIsMade(entries[2], options.input));
  EXPECT_FALSE(entryIsMade(entries[3], options.input));
  EXPECT_FALSE(entryIsMade(entries[4], options.input));
  std::ofstream(root / "b.pdf_tex") << "x";
  age("b.pdf_tex", 10);
  EXPECT_TRUE(entryIsMade(entries[1], options.input));
  // A folder of scenes is no input of its own, though every output written into it changes it.
  fs::last_write_time(root, fs::last_write_time(root / "c.svg") + std::chrono::seconds(5));
  EXPECT_TRUE(entryIsMade(entries[2], root.string()));
  age("list.jsonl", 40);  // the list itself changed: nothing is made
  for (const BatchEntry& entry : entries) {
    EXPECT_FALSE(entryIsMade(entry, options.input)) << entry.output;
  }
  fs::remove_all(root);
}

TEST(Batch, AnOutputIsNeverAnInput) {
  const fs::path root =
      fs::temp_directory_path() / ("rotviz-batch-inputs-" + std::to_string(::getpid()));
  fs::create_directories(root);
  std::ofstream(root / "s.png") << "{}";
  std::ofstream(root / "other.json") << "{}";
  std::ofstream(root / "a.pdf_tex") << "{}";
  std::ofstream(root / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  fs::create_hard_link(root / "t.obj", root / "t2.png");
  std::ofstream(root / "l.png") << R"({"scene": "s.png", "output": "s.png"}
{"scene": {}, "output": "l.png"}
{"scene": {"mesh": "t2.png"}, "output": "t2.png"}
{"scene": {"mesh": "t.obj"}, "output": "./t2.png"}
{"scene": {}, "output": "a.pdf", "latex": true}
{"scene": "a.pdf_tex", "output": "b.png"}
{"scene": "other.json", "output": "fine.png"}
)";
  BatchOptions options;
  options.input = (root / "l.png").string();
  const Result<std::vector<BatchEntry>> entries = readBatch(options);
  ASSERT_TRUE(entries.ok()) << entries.error().message();
  ASSERT_EQ(entries->size(), 7u);
  const std::vector<std::string> said = {"s.png is the scene of " + options.input + ":1",
                                         "l.png is the list",
                                         "t2.png is a file the scene of " + options.input + ":3",
                                         "t2.png is a file the scene of " + options.input + ":3",
                                         "a.pdf_tex is the scene of " + options.input + ":6",
                                         "",
                                         ""};
  for (std::size_t i = 0; i < said.size(); ++i) {
    const BatchEntry& entry = (*entries)[i];
    if (said[i].empty()) {
      EXPECT_TRUE(entry.scene.ok()) << i << ": " << entry.scene.error().message();
      continue;
    }
    ASSERT_FALSE(entry.scene.ok()) << "entry " << i;
    EXPECT_NE(entry.scene.error().message().find(said[i]), std::string::npos)
        << said[i] << "\n"
        << entry.scene.error().message();
  }
  fs::remove_all(root);
}

// No frame of an animation over its scene or a file the scene reads: `animate --scene s.svg -o
// s.svg`, or s%d.svg over s2.svg, overwrote the scene with exit 0.
TEST(Outputs, NoFrameIsTheSceneOrItsFiles) {
  const fs::path root =
      fs::temp_directory_path() / ("rotviz-frames-inputs-" + std::to_string(::getpid()));
  fs::create_directories(root);
  std::ofstream(root / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(root / "s2.svg") << R"({"objects": [{"type": "mesh", "file": "t.obj"}]})";
  Result<SceneFile> file = loadSceneFile((root / "s2.svg").string());
  ASSERT_TRUE(file.ok()) << file.error().message();
  const ResolvedScene scene = resolved(*file);
  for (const auto& [pattern, count, said] :
       {std::tuple<std::string, int, std::string>{"s%d.svg", 3, "frame 2, "},
        {"s2.svg", 1, "frame 0, "},
        {"f%d.svg", 3, ""}}) {
    Result<FramePattern> frames = FramePattern::parse((root / pattern).string(), count);
    ASSERT_TRUE(frames.ok()) << frames.error().message();
    const Result<void> ok = checkSequenceOutputs(scene, *frames, count, "", false);
    if (said.empty()) {
      EXPECT_TRUE(ok.ok()) << pattern << ": " << ok.error().message();
      continue;
    }
    ASSERT_FALSE(ok.ok()) << pattern;
    EXPECT_NE(
        ok.error().message().find(said + (root / "s2.svg").string() + ", is the file of --scene"),
        std::string::npos)
        << ok.error().message();
  }
  fs::remove_all(root);
}

// A PDF written without --latex beside an earlier run's .pdf_tex is warned of (the document's
// LaTeX labels fell over the PDF's own); nothing is said where the picture matches.
TEST(Outputs, AStalePdfTexIsSaid) {
  const fs::path root = fs::temp_directory_path() / ("rotviz-stale-" + std::to_string(::getpid()));
  fs::create_directories(root);
  const std::string pdf = (root / "fig.pdf").string();
  EXPECT_EQ(staleTexWarning(StillFiles{pdf, "", false}), "");
  std::ofstream(pdf + "_tex") << "% an earlier run's";
  EXPECT_NE(staleTexWarning(StillFiles{pdf, "", false}).find("fig.pdf_tex is left from an earlier"),
            std::string::npos);
  EXPECT_EQ(staleTexWarning(StillFiles{pdf, "", true}), "");  // --latex writes it anew
  EXPECT_EQ(staleTexWarning(StillFiles{(root / "fig.svg").string(), "", false}), "");
  fs::remove_all(root);
}

// A held output folder is the folder as it was opened: a file written through path() after the
// folder was swapped for a symbolic link lands in the folder moved aside, not where the link
// points; a link on the way is refused when opening, naming the folder as the user knows it;
// missing folders are made; messages name root/folder, not /proc/self/fd/N.
TEST(Outputs, AHeldFolderIsTheFolderItOpened) {
  const fs::path root = fs::temp_directory_path() / ("rotviz-held-" + std::to_string(::getpid()));
  fs::create_directories(root / "sub");
  fs::create_directories(root / "victim");
  Result<HeldFolder> held = HeldFolder::open("l.jsonl:1: output", root.string(), "sub");
  ASSERT_TRUE(held.ok()) << held.error().message();
  fs::rename(root / "sub", root / "moved");
  fs::create_directory_symlink("victim", root / "sub");
  std::ofstream(held->path() + "/evil.png") << "x";
  EXPECT_TRUE(fs::exists(root / "moved" / "evil.png"));
  EXPECT_TRUE(fs::is_empty(root / "victim"));
  EXPECT_EQ(held->shown("cannot write " + held->path() + "/evil.png"),
            "cannot write " + (root / "sub").string() + "/evil.png");
  Result<HeldFolder> through = HeldFolder::open("l.jsonl:2: output", root.string(), "sub/deeper");
  ASSERT_FALSE(through.ok());
  EXPECT_EQ(through.error().message(),
            "l.jsonl:2: output: " + (root / "sub").string() +
                " is not a folder (a symbolic link, or a file) now: outputs stay inside " +
                root.string() + " (--allow-outside lets a list write anywhere)");
  EXPECT_FALSE(fs::exists(root / "victim" / "deeper"));
  Result<HeldFolder> made = HeldFolder::open("l.jsonl:3: output", root.string(), "new/deeper");
  ASSERT_TRUE(made.ok()) << made.error().message();
  EXPECT_TRUE(fs::is_directory(root / "new" / "deeper"));
  EXPECT_EQ(made->shownAs(), (root / "new/deeper").string());
  fs::remove_all(root);
}

// diff of two folders writes its diff images outside both: inside A a diff named as a compared
// file overwrote it. A folder that is missing is made.
TEST(Outputs, FolderDiffsLandOutsideWhatIsCompared) {
  const fs::path root =
      fs::temp_directory_path() / ("rotviz-diff-out-" + std::to_string(::getpid()));
  for (const char* folder : {"GA", "GB"}) {
    fs::create_directories(root / folder);
    image::Image pixel(1, 1);
    ASSERT_TRUE(image::writePng(pixel, (root / folder / "a.png").string()).ok());
  }
  for (const char* inside : {"GA", "GA/sub", "GB/."}) {
    const Result<FolderComparison> refused = compareFolders(
        (root / "GA").string(), (root / "GB").string(), {}, {}, "", (root / inside).string());
    ASSERT_FALSE(refused.ok()) << inside;
    EXPECT_NE(refused.error().message().find("which is compared: give a folder outside both"),
              std::string::npos)
        << refused.error().message();
  }
  const Result<FolderComparison> made = compareFolders(
      (root / "GA").string(), (root / "GB").string(), {}, {}, "", (root / "out/d").string());
  ASSERT_TRUE(made.ok()) << made.error().message();
  EXPECT_TRUE(fs::exists(root / "out/d/a.diff.png"));
  fs::remove_all(root);
}

// A list is read a line at a time, each bounded: a line nested too deep for the parser's and the
// serialiser's stacks is refused by its line (100,000 deep crashed the batch), and so is a line
// past the limit (a 500 MB line was read whole); a list that is no regular file (a FIFO, a
// device) is refused before it is opened, not read for ever.
TEST(Batch, ListsAreReadInBoundedLines) {
  const fs::path root =
      fs::temp_directory_path() / ("rotviz-batch-bounds-" + std::to_string(::getpid()));
  fs::create_directories(root);
  const std::string deep(100000, '[');
  const std::string close(100000, ']');
  {
    std::ofstream list(root / "list.jsonl", std::ios::binary);
    list << R"({"scene": )" << deep << close << R"(, "output": "a.png"})"
         << "\n";
    list << R"({"scene": {"title": ")" << std::string(kMaxBatchLineBytes, 'x')
         << R"("}, "output": "b.png"})"
         << "\n";
    list << R"({"scene": {}, "output": "c.png"})";  // the last line without its end
  }
  BatchOptions options;
  options.input = (root / "list.jsonl").string();
  const Result<std::vector<BatchEntry>> entries = readBatch(options);
  ASSERT_TRUE(entries.ok()) << entries.error().message();
  ASSERT_EQ(entries->size(), 3u);
  ASSERT_FALSE((*entries)[0].scene.ok());
  EXPECT_NE((*entries)[0].scene.error().message().find(":1: nested more than 32 levels deep"),
            std::string::npos)
      << (*entries)[0].scene.error().message();
  ASSERT_FALSE((*entries)[1].scene.ok());
  EXPECT_NE((*entries)[1].scene.error().message().find(":2: longer than the limit of"),
            std::string::npos)
      << (*entries)[1].scene.error().message();
  EXPECT_TRUE((*entries)[2].scene.ok());
  EXPECT_EQ((*entries)[2].output, (root / "c.png").string());
  ASSERT_EQ(::mkfifo((root / "fifo.jsonl").c_str(), 0600), 0);
  for (const std::string& special : {(root / "fifo.jsonl").string(), std::string("/dev/zero")}) {
    options.input = special;
    const Result<std::vector<BatchEntry>> refused = readBatch(options);
    ASSERT_FALSE(refused.ok()) << special;
    EXPECT_NE(refused.error().message().find("not a regular file"), std::string::npos)
        << refused.error().message();
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace rotviz

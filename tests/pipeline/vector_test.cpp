// PDF and SVG figures against the PNG of the same scene: each vector file is rasterised at the
// PNG's size by Poppler (pdftocairo) and librsvg (rsvg-convert), the programs a reader's viewer
// is built on, and compared with the PNG the GL renderer draws: at most 1% of the pixels may
// differ (pixelmatch's threshold 0.1) outside the labels' text boxes, where the two font
// rasterisers differ. The default figure's PDF is also checked as a document would use it: its
// labels are text (pdftotext finds them), it holds no raster image, and it is small. An
// animation's PDF frames are compared with its PNG frames the same way.
#include "rotviz/render/vector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "../render/gl_environment.hpp"
#include "../support/manifest.hpp"
#include "../support/paths.hpp"
#include "../support/tools.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/animate.hpp"
#include "rotviz/pipeline/panels.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/sequence.hpp"
#include "rotviz/scene/markup.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kMaxDifferingRatio = 0.01;

fs::path workFolder() {
  static const fs::path folder = test::testFolder("rotviz-vector-test");
  return folder;
}

std::string run(const std::string& command) {
  return test::toolOutput(command);
}

void writeFile(const fs::path& path, const std::string& bytes) {
  test::writeBytes(path, bytes);
}

ResolvedScene resolved(const std::string& sceneText, const std::string& folder = "/scenes") {
  static MeshStore meshes;
  if (sceneText.empty()) {
    Result<ResolvedScene> scene = resolveScene(nullptr, Overrides{}, meshes);
    EXPECT_TRUE(scene.ok());
    return scene.ok() ? std::move(scene).value() : ResolvedScene{};
  }
  Result<SceneFile> file = parseScene(sceneText, "fig.json", folder);
  EXPECT_TRUE(file.ok()) << (file.ok() ? "" : file.error().message());
  Result<ResolvedScene> scene = resolveScene(file.ok() ? &*file : nullptr, Overrides{}, meshes);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message());
  return scene.ok() ? std::move(scene).value() : ResolvedScene{};
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every label's text box and title band of a manifest, grown by 3 pixels.
void collectTextBoxes(const json& node, std::vector<image::Region>& out) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if ((key == "text_box" || key == "title_box") && value.is_array() && value.size() == 4) {
        const double x = value[0];
        const double y = value[1];
        const double w = value[2];
        const double h = value[3];
        out.push_back({static_cast<int>(x) - 3, static_cast<int>(y) - 3, static_cast<int>(w) + 7,
                       static_cast<int>(h) + 7});
      } else {
        collectTextBoxes(value, out);
      }
    }
  } else if (node.is_array()) {
    for (const json& value : node) {
      collectTextBoxes(value, out);
    }
  }
}

struct Case {
  const char* name;
  std::string scene;  // scene text; empty: the default figure
};

class VectorMatchesPng : public ::testing::TestWithParam<Case> {};

// The PNG's manifest as the cropped page's: every pixel position less the crop's corner.
json shifted(json node, double dx, double dy) {
  if (node.is_object()) {
    for (auto& [key, value] : node.items()) {
      if ((key == "pixel" || key == "text_box" || key == "head_box" || key == "box" ||
           key == "title_box") &&
          value.is_array()) {
        value[0] = value[0].get<double>() - dx;
        value[1] = value[1].get<double>() - dy;
      } else if (key == "anchors" || key == "panels" || value.is_object() || value.is_array()) {
        value = shifted(value, dx, dy);
      }
    }
  } else if (node.is_array()) {
    for (json& value : node) {
      value = shifted(value, dx, dy);
    }
  }
  return node;
}

// Two manifests alike: the same keys and strings, numbers within 1e-9 pixels.
void expectSameManifest(const json& got, const json& expected, const std::string& path = "") {
  if (got.is_number() && expected.is_number()) {
    EXPECT_NEAR(got.get<double>(), expected.get<double>(), 1e-9) << path;
  } else if (got.is_object() && expected.is_object()) {
    EXPECT_EQ(got.size(), expected.size()) << path;
    for (const auto& [key, value] : expected.items()) {
      ASSERT_TRUE(got.contains(key)) << path << "." << key;
      expectSameManifest(got[key], value, path + "." + key);
    }
  } else if (got.is_array() && expected.is_array()) {
    ASSERT_EQ(got.size(), expected.size()) << path;
    for (std::size_t i = 0; i < got.size(); ++i) {
      expectSameManifest(got[i], expected[i], path + "[" + std::to_string(i) + "]");
    }
  } else {
    EXPECT_EQ(got, expected) << path;
  }
}

// The figure as a PDF and an SVG, cropped to what it draws (the default), rasterised: it is the
// PNG's crop, but for at most 1% of the pixels outside the labels' boxes. The manifest is the
// PNG's moved by the crop's corner, and its projection puts the anchors at their pixels.
TEST_P(VectorMatchesPng, WithinOnePercentOutsideTheLabels) {
  const Case& c = GetParam();
  const ResolvedScene scene = resolved(c.scene, rotviz::test::galleryDir());
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  ASSERT_NE(gl.renderer, nullptr);
  Result<RenderedScene> png = renderScene(scene, *gl.renderer, *gl.context, "fig");
  ASSERT_TRUE(png.ok()) << png.error().message();
  for (const render::VectorFormat format : {render::VectorFormat::Pdf, render::VectorFormat::Svg}) {
    const bool pdf = format == render::VectorFormat::Pdf;
    Result<RenderedVector> vector = renderSceneVector(scene, "fig", format);
    ASSERT_TRUE(vector.ok()) << vector.error().message();
    const Eigen::Vector4i crop = vector->crop;
    EXPECT_GE(crop[0], 0);
    EXPECT_GE(crop[1], 0);
    EXPECT_LE(crop[0] + crop[2], png->image.width);
    EXPECT_LE(crop[1] + crop[3], png->image.height);
    // The same framing and labels, in the page's pixels.
    json expected = shifted(json::parse(png->manifest), crop[0], crop[1]);
    expected["width"] = crop[2];
    expected["height"] = crop[3];
    json got = json::parse(vector->manifest);
    if (got.contains("projection")) {
      const Eigen::Vector3d world = rotviz::test::worldOf(got["anchors"]["vf_tip"]);
      const Eigen::Vector2d pixel = rotviz::test::pixelOf(
          rotviz::test::matrixOf(got["view"]), rotviz::test::matrixOf(got["projection"]), world,
          got["width"].get<double>(), got["height"].get<double>());
      EXPECT_NEAR(pixel.x(), got["anchors"]["vf_tip"]["pixel"][0].get<double>(), 1e-6);
      EXPECT_NEAR(pixel.y(), got["anchors"]["vf_tip"]["pixel"][1].get<double>(), 1e-6);
      got.erase("projection");
      expected.erase("projection");
    }
    expectSameManifest(got, expected);
    std::vector<image::Region> labels;
    collectTextBoxes(got, labels);
    image::Image part;
    part.width = crop[2];
    part.height = crop[3];
    part.rgba.resize(static_cast<std::size_t>(part.width) * part.height * 4);
    for (int y = 0; y < part.height; ++y) {
      std::copy_n(png->image.pixel(crop[0], crop[1] + y), 4 * part.width, part.pixel(0, y));
    }
    const fs::path base = workFolder() / (std::string(c.name) + (pdf ? "-pdf" : "-svg"));
    const fs::path file = base.string() + (pdf ? ".pdf" : ".svg");
    const fs::path raster = base.string() + ".png";
    writeFile(file, vector->bytes);
    if (pdf) {
      run("pdftocairo -png -r 96 -singlefile -transp '" + file.string() + "' '" + base.string() +
          "'");
    } else {
      run("rsvg-convert -w " + std::to_string(part.width) + " -h " + std::to_string(part.height) +
          " '" + file.string() + "' -o '" + raster.string() + "'");
    }
    const Result<image::Image> read = image::readPng(raster.string());
    const image::Image drawn = read.ok() ? *read : image::Image{};
    ASSERT_TRUE(read.ok()) << read.error().message();
    image::DiffOptions options;
    options.ignore = labels;
    options.makeDiffImage = true;
    const image::DiffReport report = image::compareImages(part, drawn, options);
    ASSERT_FALSE(report.sizeMismatch) << drawn.width << "x" << drawn.height;
    EXPECT_LE(report.diffRatio, kMaxDifferingRatio)
        << c.name << (pdf ? " PDF" : " SVG") << ": " << report.diffPixels << " pixels differ";
    if (report.diffRatio > kMaxDifferingRatio) {
      fs::create_directories(rotviz::test::testOutputDir());
      const std::string out = std::string(rotviz::test::testOutputDir()) + "/vector-" + c.name +
                              (pdf ? "-pdf" : "-svg");
      (void)image::writePng(part, out + ".expected.png");
      (void)image::writePng(drawn, out + ".actual.png");
      (void)image::writePng(report.diffImage, out + ".diff.png");
      ADD_FAILURE() << "images in " << out << ".*.png";
    }
  }
}

// --no-crop: the page is the whole --size, and the manifest is the PNG's to the byte.
TEST(VectorPdf, UncroppedThePageIsTheImage) {
  ResolvedScene scene = resolved("");
  scene.crop = false;
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  Result<RenderedScene> png = renderScene(scene, *gl.renderer, *gl.context, "fig");
  ASSERT_TRUE(png.ok()) << png.error().message();
  Result<RenderedVector> pdf = renderSceneVector(scene, "fig", render::VectorFormat::Pdf);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  EXPECT_EQ(pdf->manifest, png->manifest);
  EXPECT_EQ(pdf->crop, Eigen::Vector4i(0, 0, png->image.width, png->image.height));
  // Cropped, the default figure loses most of the blank round it.
  Result<RenderedVector> cropped =
      renderSceneVector(resolved(""), "fig", render::VectorFormat::Pdf);
  ASSERT_TRUE(cropped.ok());
  EXPECT_LT(cropped->crop[2] * cropped->crop[3], 0.8 * png->image.width * png->image.height);
}

// A cropped page keeps the width asked for: --width 3.3in at 300 dpi is 990 pixels (237.6 bp)
// wide whatever the crop takes away, the figure drawn larger to fill it, its labels at 9 pt.
TEST(VectorPdf, ACroppedPageKeepsItsPhysicalWidth) {
  for (const char* text : {R"({"image": {"width": "3.3in"}})",
                           R"({"image": {"width": "8cm", "dpi": 150}, "camera": {"view": [-60, 30]},
                               "rotation": {"axis": [1, 2, 3], "angle": 140, "improper": true}})"}) {
    SCOPED_TRACE(text);
    const ResolvedScene scene = resolved(text);
    Result<RenderedVector> pdf = renderSceneVector(scene, "fig", render::VectorFormat::Pdf);
    ASSERT_TRUE(pdf.ok()) << pdf.error().message();
    EXPECT_NEAR(pdf->crop[2], scene.render.width, 2);
    EXPECT_LE(pdf->content[2], pdf->crop[2]);
    EXPECT_GE(pdf->content[2], pdf->crop[2] - 4) << "the content fills the width";
    const json m = json::parse(pdf->manifest);
    EXPECT_EQ(m["width"], pdf->crop[2]);
    EXPECT_EQ(m["height"], pdf->crop[3]);
  }
}

// With --height as well, a cropped page is that size: the figure drawn as large as fits both,
// filling the side it reaches first, centred along the other (the PNG is W x H too). At 3.3 x
// 2.5 in and 3.3 x 1.5 in the height governs (the page was 4.2 in high whatever the height
// asked), at 3.3 x 8 in the width does; PDF and SVG alike.
TEST(VectorPdf, ACroppedPageKeepsItsPhysicalHeightToo) {
  for (const char* text : {R"({"image": {"width": "3.3in", "height": "2.5in"}})",
                           R"({"image": {"width": "3.3in", "height": "1.5in"}})",
                           R"({"image": {"width": "3.3in", "height": "8in"}})"}) {
    for (const render::VectorFormat format :
         {render::VectorFormat::Pdf, render::VectorFormat::Svg}) {
      SCOPED_TRACE(std::string(text) + (format == render::VectorFormat::Pdf ? " pdf" : " svg"));
      const ResolvedScene scene = resolved(text);
      Result<RenderedVector> page = renderSceneVector(scene, "fig", format);
      ASSERT_TRUE(page.ok()) << page.error().message();
      EXPECT_NEAR(page->crop[2], scene.render.width, 2);
      EXPECT_NEAR(page->crop[3], scene.render.height, 2);
      EXPECT_LE(page->content[2], page->crop[2]);
      EXPECT_LE(page->content[3], page->crop[3]);
      const bool heightGoverns = scene.render.height < 2 * scene.render.width;
      const int side = heightGoverns ? 3 : 2;
      EXPECT_GE(page->content[side], page->crop[side] - 4) << "the content fills that side";
      // Centred along the other: as much room before it as after, within 3% of that side (the
      // room of the figure's frame on each side bounds it).
      const int other = heightGoverns ? 0 : 1;
      const double before = page->content[other] - page->crop[other];
      const double after = page->crop[other] + page->crop[other + 2] - page->content[other] -
                           page->content[other + 2];
      EXPECT_NEAR(before, after, 0.03 * page->crop[other + 2]);
    }
  }
}

std::string gallery(const std::string& name) {
  return readText(fs::path(rotviz::test::galleryDir()) / (name + ".json"));
}

// Dubeau 6.3.1 at a page's 6.9 in: its two panel titles are one size (12.5 and 15.5 pt, the
// longer drawn smaller), each fitting its cell; and the grid is as high as its panels need at
// the width the page is drawn at, so no empty band lies between the titles and the figures
// (the topmost of each panel's anchors and labels stood 126 pixels, 0.42 in, below its box's
// top; now under 0.2 in), and the crop takes nothing off a panel but its margin.
TEST(VectorPdf, PanelTitlesAreOneSizeAndStandOverTheirFigures) {
  static MeshStore meshes;
  Result<SceneFile> file =
      parseScene(gallery("dubeau_6_3_1"), "dubeau_6_3_1.json", rotviz::test::galleryDir());
  ASSERT_TRUE(file.ok()) << file.error().message();
  Overrides page;
  page.image.widthInches = 6.9;
  Result<ResolvedScene> scene = resolveScene(&*file, page, meshes);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  ResolvedScene sized = *scene;
  sized.render.height = followedHeight(*scene);
  Result<PanelLayout> cells = layoutPanels(sized);
  ASSERT_TRUE(cells.ok()) << cells.error().message();
  std::vector<double> sizes;
  for (const GridTitle& t : gridTitles(sized, cells->grid, cells->panels)) {
    if (t.where != "title") {
      sizes.push_back(t.title.fontPx);
      EXPECT_NEAR(render::fittedTitlePx(t.title.text, t.title.box[2], t.title.fontPx),
                  t.title.fontPx, 1e-3 * t.title.fontPx)
          << t.where << " fits its cell at that size (within a thousandth)";
    }
  }
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[0], sizes[1]);

  Result<RenderedVector> pdf = renderSceneVector(*scene, "fig.pdf", render::VectorFormat::Pdf);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  const json m = json::parse(pdf->manifest);
  for (const json& panel : m["panels"]) {
    double top = 1e9;
    for (const auto& [name, anchor] : panel["anchors"].items()) {
      if (anchor.contains("text_box")) {
        top = std::min(top, anchor["text_box"][1].get<double>());
      }
      top = std::min(top, anchor["pixel"][1].get<double>());
    }
    const double boxTop = panel["box"][1].get<double>();
    const double boxBottom = boxTop + panel["box"][3].get<double>();
    EXPECT_LT(top - boxTop, 0.2 * 300) << panel.dump();
    EXPECT_LT(boxBottom - m["height"].get<double>(), 0.2 * 300) << panel.dump();
  }
}

// A label on each of a scene's 10,000 objects (its limit) fits the figure's label limit with
// the figure's own labels beside them: 10,000 labelled vectors were refused ("10007 labels,
// more than the limit of 10000") though the docs give their time.
TEST(SceneLimits, ALabelOnEveryObjectFitsTheLabelLimit) {
  json objects = json::array();
  for (int k = 0; k < 10000; ++k) {
    objects.push_back({{"type", "vector"},
                       {"to", {std::cos(k * 0.01), std::sin(k * 0.01), 0.5}},
                       {"label", "a_" + std::to_string(k)}});
  }
  const ResolvedScene scene = resolved(json{
      {"rotation",
       json::array({{{"axis", {0, 0, 1}}, {"angle", 90}}, {{"axis", {1, 0, 0}}, {"angle", 60}}})},
      {"objects", objects}}.dump());
  const std::size_t labels = sceneFigure(scene).labels.size();
  EXPECT_GT(labels, 10000u);
  EXPECT_LE(labels, render::kMaxFigureLabels);
}

// Labels of a size in points crowd a figure drawn too narrow: Dubeau 6.3.1's two panels in a
// column's 3.3 in (θ₂'s label lay on the bodies) are warned of, the same at a page's 6.9 in and
// the default figure in a column are not. The share is the labels' boxes over the image, those
// of the page's manifest.
TEST(VectorPdf, CrowdedLabelsAreWarnedOf) {
  static MeshStore meshes;
  Result<SceneFile> file =
      parseScene(gallery("dubeau_6_3_1"), "dubeau_6_3_1.json", rotviz::test::galleryDir());
  ASSERT_TRUE(file.ok()) << file.error().message();
  for (const double inches : {3.3, 6.9}) {
    Overrides page;
    page.image.widthInches = inches;
    Result<ResolvedScene> scene = resolveScene(&*file, page, meshes);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    const std::vector<std::string> warnings = crowdedLabelWarnings(*scene);
    if (inches < 5.0) {
      ASSERT_FALSE(warnings.empty()) << inches;
      EXPECT_EQ(warnings[0].rfind("panels[0]: the labels cover ", 0), 0u) << warnings[0];
      EXPECT_NE(warnings[0].find("--width"), std::string::npos) << warnings[0];
    } else {
      EXPECT_TRUE(warnings.empty()) << warnings.front();
    }
  }
  Overrides column;
  column.image.widthInches = 3.3;
  Result<ResolvedScene> plain = resolveScene(nullptr, column, meshes);
  ASSERT_TRUE(plain.ok());
  EXPECT_TRUE(crowdedLabelWarnings(*plain).empty());

  const ResolvedScene scene = resolved("");
  Result<RenderedVector> pdf = renderSceneVector(scene, "fig.pdf", render::VectorFormat::Pdf);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  const json m = json::parse(pdf->manifest);
  double area = 0.0;
  for (const auto& [name, anchor] : m["anchors"].items()) {
    if (anchor.contains("text_box")) {
      area += anchor["text_box"][2].get<double>() * anchor["text_box"][3].get<double>();
    }
  }
  EXPECT_NEAR(render::labelShare(sceneFigure(scene), scene.render),
              area / (static_cast<double>(scene.render.width) * scene.render.height), 1e-3);
}

// The crowded-label warning is every command's, not render's alone: animate tells it through its
// warning hook (batch prints figureWarnings too), at a physical width and not without one.
TEST(VectorPdf, AnimateWarnsOfCrowdedLabelsToo) {
  static MeshStore meshes;
  Result<SceneFile> file =
      parseScene(gallery("dubeau_6_3_1"), "dubeau_6_3_1.json", rotviz::test::galleryDir());
  ASSERT_TRUE(file.ok()) << file.error().message();
  Result<AnimationValues> values = resolveAnimation(SceneFile::Animation{}, {});
  ASSERT_TRUE(values.ok());
  const fs::path folder = workFolder() / "crowded-frames";
  fs::create_directories(folder);
  for (const bool physical : {true, false}) {
    Overrides page;
    if (physical) {
      page.image.widthInches = 3.3;
    }
    Result<ResolvedScene> scene = resolveScene(&*file, page, meshes);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    const std::vector<std::string> warnings = figureWarnings(*scene);
    const auto crowds = [](const std::string& line) {
      return line.find("crowd") != std::string::npos;
    };
    EXPECT_EQ(std::any_of(warnings.begin(), warnings.end(), crowds), physical);
    AnimationFiles files;
    files.output = (folder / (physical ? "narrow_%d.png" : "wide_%d.png")).string();
    files.range = "0:1";
    std::vector<std::string> told;
    AnimationHooks hooks;
    hooks.warning = [&](const std::string& line) { told.push_back(line); };
    Result<AnimationReport> report = writeAnimation(*scene, *values, files, hooks);
    ASSERT_TRUE(report.ok()) << report.error().message();
    EXPECT_EQ(std::any_of(told.begin(), told.end(), crowds), physical) << physical;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Figures, VectorMatchesPng,
    ::testing::Values(
        Case{"default", ""},
        Case{"improper", R"({"rotation": {"axis": [1, 2, 3], "angle": 140, "improper": true}})"},
        Case{
            "composition",
            R"({"rotation": [{"axis": [0, 0, 1], "angle": 90}, {"axis": [1, 0, 0], "angle": 60}]})"},
        Case{"transparent", R"({"image": {"background": "transparent"}})"},
        Case{"orthographic", R"({"camera": {"projection": "orthographic", "view": [-60, 30]}})"},
        Case{"dubeau_6_3_1", gallery("dubeau_6_3_1")}, Case{"tseng_sec5", gallery("tseng_sec5")},
        // A pure reflection: its shafts cross in front of the wedges, where slivers on the shafts'
        // shared side planes once doubled at each facet, past the hiding's budget.
        Case{"dubeau_5_2_2", gallery("dubeau_5_2_2")},
        // Two opaque discs in one plane: the later one shows where they overlap, in the PNG as in
        // the PDF (the PNG's depth test left stripes of each, the two tessellations' depths
        // rounding either way).
        Case{"coplanar_discs",
             R"({"rotation": {"axis": [0, 0, 1], "angle": 90},
                 "objects": [{"type": "disc", "normal": [0, 0, 1], "size": 1.2, "color": "#3060c0"},
                             {"type": "disc", "normal": [0, 0, 1], "size": 0.7, "color": "#c03030"}],
                 "camera": {"view": [-120, 35]}})"}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

// An animation's PDF frames are its PNG frames as pages: each page is the whole frame, framed
// as the PNG frame is (the manifest's view, projection and label boxes are the same), and
// rasterised it differs from the PNG in at most 1% of the pixels outside the labels and titles.
// A titled figure and a grid of two panels, orbiting, at its first, middle and last frame.
TEST(VectorFrames, EachPageIsItsPngFrame) {
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  ASSERT_NE(gl.renderer, nullptr);
  for (const std::string name : {"animation_composition", "dubeau_6_3_1"}) {
    SCOPED_TRACE(name);
    const ResolvedScene scene = resolved(gallery(name), rotviz::test::galleryDir());
    AnimationOverrides overrides;
    overrides.frames = 5;
    overrides.orbitDeg = 40.0;
    Result<AnimationValues> values = resolveAnimation(scene.scene->animation, overrides);
    ASSERT_TRUE(values.ok()) << values.error().message();
    Result<FrameLayout> laid = frameLayout(scene, *gl.renderer);
    ASSERT_TRUE(laid.ok()) << laid.error().message();
    FrameLayout made = std::move(laid).value();
    const FrameLayout* layout = &made;
    const std::vector<int> frames{0, 2, 4};
    ASSERT_TRUE(planParts(made, scene, *values, *gl.renderer, frames).ok());
    const fs::path folder = workFolder() / ("frames-" + name);
    fs::create_directories(folder);
    Result<FramePattern> png = FramePattern::parse((folder / "f_%d.png").string(), 5);
    Result<FramePattern> pdf = FramePattern::parse((folder / "f_%d.pdf").string(), 5);
    ASSERT_TRUE(png.ok() && pdf.ok());
    const DrawnFrames pngs =
        drawFrames(FrameRun{*layout, scene, *values, frames, *png, true}, *gl.renderer,
                   [](int) { return std::vector<std::pair<std::string, std::string>>{}; });
    const DrawnFrames pages = drawVectorFrames(
        FrameRun{*layout, scene, *values, frames, *pdf, true}, render::VectorFormat::Pdf);
    ASSERT_TRUE(pngs.outcome.ok()) << pngs.outcome.error().message();
    ASSERT_TRUE(pages.outcome.ok()) << pages.outcome.error().message();
    ASSERT_EQ(pages.written, 3);
    ASSERT_EQ(pages.manifest.size(), 3u);
    // What the raster and the page may draw differently: the text.
    std::vector<image::Region> text;
    if (layout->grid) {
      std::vector<ResolvedScene> panels;
      for (const FramePart& part : layout->parts) {
        panels.push_back(part.in);
      }
      for (const GridTitle& t : gridTitles(scene, *layout->grid, panels)) {
        text.push_back({t.title.box[0], t.title.box[1], t.title.box[2], t.title.box[3]});
      }
    } else {
      text.push_back({0, 0, layout->width(scene), layout->titleHeight});
    }
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const ManifestFrame& a = pngs.manifest[f];
      const ManifestFrame& b = pages.manifest[f];
      ASSERT_EQ(a.parts.size(), b.parts.size());
      std::vector<image::Region> ignore = text;
      for (std::size_t i = 0; i < a.parts.size(); ++i) {
        EXPECT_LT((a.parts[i].view - b.parts[i].view).norm(), 1e-9);
        EXPECT_LT((a.parts[i].projection - b.parts[i].projection).norm(), 1e-9);
        for (const auto& [key, anchor] : a.parts[i].anchors) {
          ASSERT_EQ(b.parts[i].anchors.count(key), 1u) << key;
          const render::Anchor& other = b.parts[i].anchors.at(key);
          EXPECT_LT((anchor.pixel - other.pixel).norm(), 1e-6) << key;
          ASSERT_EQ(anchor.textBox.has_value(), other.textBox.has_value()) << key;
          if (anchor.textBox) {
            EXPECT_LT((*anchor.textBox - *other.textBox).norm(), 1e-6) << key;
            const Eigen::Vector4d& box = *anchor.textBox;
            ignore.push_back({static_cast<int>(box[0]) - 3, static_cast<int>(box[1]) - 3,
                              static_cast<int>(box[2]) + 7, static_cast<int>(box[3]) + 7});
          }
        }
      }
      const std::string page = pdf->name(frames[f]);
      const std::string raster = folder / ("page-" + std::to_string(frames[f]));
      run("pdftocairo -png -r 96 -singlefile '" + page + "' '" + raster + "'");
      image::Image expected;
      image::Image drawn;
      auto read493 = image::readPng(png->name(frames[f]));
      ASSERT_TRUE(read493.ok());
      expected = std::move(read493).value();
      auto read494 = image::readPng(raster + ".png");
      ASSERT_TRUE(read494.ok());
      drawn = std::move(read494).value();
      image::DiffOptions options;
      options.ignore = ignore;
      const image::DiffReport report = image::compareImages(expected, drawn, options);
      ASSERT_FALSE(report.sizeMismatch) << drawn.width << "x" << drawn.height;
      EXPECT_LE(report.diffRatio, kMaxDifferingRatio)
          << page << ": " << report.diffPixels << " pixels differ";
    }
  }
}

// A wavy torus of 2·n·n triangles, as an OBJ file.
void writeTorus(const fs::path& path, int n) {
  std::ofstream out(path);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = 2.0 * M_PI * i / n;
      const double v = 2.0 * M_PI * j / n;
      out << "v " << (1.0 + 0.35 * std::cos(v)) * std::cos(u) << " "
          << (1.0 + 0.35 * std::cos(v)) * std::sin(u) << " "
          << 0.35 * std::sin(v) + 0.3 * std::sin(3.0 * u) << "\n";
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * n + j + 1;
      const int b = (i + 1) % n * n + j + 1;
      const int c = (i + 1) % n * n + (j + 1) % n + 1;
      const int d = i * n + (j + 1) % n + 1;
      out << "f " << a << " " << b << " " << c << "\nf " << a << " " << c << " " << d << "\n";
    }
  }
}

// A scene drawn as a PNG and as a PDF (its raster layer by the shared GL renderer), and the
// PDF written to NAME.pdf in the work folder and rasterised by Poppler at the PNG's 96 dpi.
struct PngAndPdf {
  RenderedScene png;
  RenderedVector pdf;
  fs::path file;
  image::Image drawn;
};
std::optional<PngAndPdf> pngAndPdf(const ResolvedScene& scene, const std::string& name) {
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  Result<RenderedScene> png = renderScene(scene, *gl.renderer, *gl.context, "fig");
  Result<RenderedVector> pdf =
      renderSceneVector(scene, "fig", render::VectorFormat::Pdf, false, gl.renderer.get());
  if (!png || !pdf) {
    ADD_FAILURE() << (png ? pdf.error().message() : png.error().message());
    return std::nullopt;
  }
  PngAndPdf out{std::move(png).value(), std::move(pdf).value(), workFolder() / (name + ".pdf"), {}};
  writeFile(out.file, out.pdf.bytes);
  const fs::path base = workFolder() / name;
  run("pdftocairo -png -r 96 -singlefile '" + out.file.string() + "' '" + base.string() + "'");
  Result<image::Image> drawn = image::readPng(base.string() + ".png");
  if (!drawn.ok()) {
    ADD_FAILURE() << drawn.error().message();
    return std::nullopt;
  }
  out.drawn = std::move(drawn).value();
  return out;
}

// A body of more than kMaxVectorMeshTriangles triangles is a raster layer under the vectors
// (the PDF holds one image and says so in its keywords), and the page still matches the PNG
// within 1% outside the labels; the vectors over it are cut where the body covers them.
TEST(VectorPdf, ADetailedBodyIsARasterLayerUnderTheVectors) {
  const fs::path mesh = workFolder() / "torus.obj";
  writeTorus(mesh, 110);  // 24,200 triangles
  ResolvedScene scene = resolved(R"({"mesh": ")" + mesh.string() + R"("})");
  scene.crop = false;
  ASSERT_TRUE(scene.figure.mesh);
  ASSERT_GT(scene.figure.mesh->triangleCount(), render::kMaxVectorMeshTriangles);
  std::optional<PngAndPdf> both = pngAndPdf(scene, "raster-layer");
  ASSERT_TRUE(both);
  const RenderedScene* png = &both->png;
  const RenderedVector* pdf = &both->pdf;
  const fs::path& file = both->file;
  const image::Image& drawn = both->drawn;
  const std::string images = run("pdfimages -list '" + file.string() + "'");
  EXPECT_NE(images.find(" image "), std::string::npos) << images;
  EXPECT_NE(run("pdfinfo '" + file.string() + "'").find("rotviz raster layer: bodies of more"),
            std::string::npos);
  EXPECT_LT(pdf->bytes.size(), 2'000'000u);
  std::vector<image::Region> labels;
  collectTextBoxes(json::parse(pdf->manifest), labels);
  image::DiffOptions options;
  options.ignore = labels;
  const image::DiffReport report = image::compareImages(png->image, drawn, options);
  ASSERT_FALSE(report.sizeMismatch) << drawn.width << "x" << drawn.height;
  EXPECT_LE(report.diffRatio, kMaxDifferingRatio) << report.diffPixels << " pixels differ";

  // An animation's PDF frames of it have their raster layer too, framed by the plan.
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  AnimationOverrides three;
  three.frames = 3;
  Result<AnimationValues> values = resolveAnimation(SceneFile::Animation{}, three);
  ASSERT_TRUE(values.ok());
  Result<FrameLayout> laid = frameLayout(scene, *gl.renderer);
  ASSERT_TRUE(laid.ok());
  FrameLayout layout = std::move(laid).value();
  ASSERT_TRUE(planParts(layout, scene, *values, *gl.renderer, {0, 2}).ok());
  Result<FramePattern> pattern =
      FramePattern::parse((workFolder() / "raster-frame-%d.pdf").string(), 3);
  ASSERT_TRUE(pattern.ok());
  const DrawnFrames pages = drawVectorFrames(FrameRun{layout, scene, *values, {0, 2}, *pattern},
                                             render::VectorFormat::Pdf, gl.renderer.get());
  ASSERT_TRUE(pages.outcome.ok()) << pages.outcome.error().message();
  EXPECT_EQ(pages.written, 2);
  EXPECT_NE(run("pdfimages -list '" + pattern->name(2) + "'").find(" image "), std::string::npos);
  EXPECT_NE(
      drawVectorFrames(FrameRun{layout, scene, *values, {0}, *pattern}, render::VectorFormat::Pdf)
          .outcome.error()
          .message()
          .find("need a GL renderer"),
      std::string::npos);
}

// A sphere of radius 0.5 about the origin: 2·rings·segments triangles.
void writeSphere(const fs::path& path, int rings, int segments) {
  std::ofstream out(path);
  for (int i = 0; i <= rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const double polar = M_PI * i / rings;
      const double around = 2.0 * M_PI * j / segments;
      out << "v " << 0.5 * std::sin(polar) * std::cos(around) << " "
          << 0.5 * std::sin(polar) * std::sin(around) << " " << 0.5 * std::cos(polar) << "\n";
    }
  }
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j + 1;
      const int b = i * segments + (j + 1) % segments + 1;
      const int c = (i + 1) * segments + j + 1;
      const int d = (i + 1) * segments + (j + 1) % segments + 1;
      out << "f " << a << " " << c << " " << b << "\nf " << b << " " << c << " " << d << "\n";
    }
  }
}

// The wedge before, the mirror plane and the other translucent parts stay vectors over a raster
// layer: the layer is drawn without them (but framed as the whole figure), and the page draws
// them over it, cut where a raster body is in front; when a detailed body is translucent itself
// they stay in the layer, which shows them through it. Either way the page matches the PNG.
TEST(VectorPdf, TranslucentPartsStayVectorsOverARasterLayer) {
  const fs::path mesh = workFolder() / "ball.obj";
  writeSphere(mesh, 120, 130);
  const std::string object = R"({"type": "mesh", "file": ")" + mesh.string() +
                             R"(", "fit": "uniform", "scale": 0.3, "translate": [-0.6, 0.6, 0.9])";
  ResolvedScene scene = resolved(R"({"image": {"size": [800, 600]}, "rotation": {"axis": [1, 2, 3],
      "angle": 140, "improper": true}, "objects": [)" +
                                 object + "}]}");
  scene.crop = false;
  const Figure figure = sceneFigure(scene);
  ASSERT_TRUE(render::needsRasterLayer(figure));
  ASSERT_TRUE(render::translucentPartsAreVectors(figure));
  const Figure layer = render::rasterLayerFigure(figure);
  const auto translucent = [](const Figure& f) {
    std::size_t n = 0;
    for (const MeshInstance& m : f.meshes) {
      n += m.color.a < 1.0f ? 1 : 0;
    }
    for (const Disc& d : f.discs) {
      n += d.color.a < 1.0f ? 1 : 0;
    }
    return n;
  };
  EXPECT_GE(translucent(figure), 2u) << "the wedge before and the mirror plane";
  EXPECT_EQ(translucent(layer), 0u);
  EXPECT_EQ(layer.meshes.size() + 1, figure.meshes.size());
  EXPECT_TRUE(std::none_of(layer.labels.begin(), layer.labels.end(),
                           [](const Label& l) { return l.drawn; }));
  // A translucent detailed body keeps them in its layer.
  const Figure seeThrough =
      sceneFigure(resolved(R"({"objects": [)" + object + R"(, "opacity": 0.5}]})"));
  EXPECT_FALSE(render::translucentPartsAreVectors(seeThrough));
  EXPECT_EQ(render::rasterLayerFigure(seeThrough).meshes.size(), seeThrough.meshes.size());

  std::optional<PngAndPdf> both = pngAndPdf(scene, "translucent-over-raster");
  ASSERT_TRUE(both);
  std::vector<image::Region> labels;
  collectTextBoxes(json::parse(both->pdf.manifest), labels);
  image::DiffOptions options;
  options.ignore = labels;
  const image::DiffReport report = image::compareImages(both->png.image, both->drawn, options);
  ASSERT_FALSE(report.sizeMismatch);
  EXPECT_LE(report.diffRatio, kMaxDifferingRatio) << report.diffPixels << " pixels differ";
}

// A raster body in front of the middle of a long shaft: the shaft's ends and middle are clear
// of it, yet the body covers a stretch between them, which the page leaves to the raster layer
// (the shaft faint through it, as the PNG draws it), not drawn over the body. Within the body's
// box the page differs from the PNG in under 1% of the pixels (drawn over it, 3.4%).
TEST(VectorPdf, ARasterBodyHidesTheMiddleOfAShaft) {
  const fs::path mesh = workFolder() / "sphere.obj";
  writeSphere(mesh, 120, 130);  // 31,200 triangles
  const Eigen::Vector3d centre(-0.35, -0.6, 1.05);
  const double radius = 0.175;
  ResolvedScene scene = resolved(R"({"mesh": false, "image": {"size": [800, 600]},
      "objects": [{"type": "mesh", "file": ")" +
                                 mesh.string() + R"(", "fit": "uniform",
                   "scale": 0.35, "translate": [-0.35, -0.6, 1.05]}]})");
  scene.crop = false;
  std::optional<PngAndPdf> both = pngAndPdf(scene, "shaft");
  ASSERT_TRUE(both);
  const RenderedScene* png = &both->png;
  const image::Image& drawn = both->drawn;
  ASSERT_EQ(drawn.width, png->image.width);
  ASSERT_EQ(drawn.height, png->image.height);
  // The body's box in pixels: its bounding cube's corners through the manifest's camera.
  const json m = json::parse(png->manifest);
  Eigen::Matrix4d camera;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      camera(r, c) = 0.0;
      for (int k = 0; k < 4; ++k) {
        camera(r, c) += m["projection"][r][k].get<double>() * m["view"][k][c].get<double>();
      }
    }
  }
  Eigen::AlignedBox2d box;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d q =
        centre +
        radius * Eigen::Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
    const Eigen::Vector4d clip = camera * q.homogeneous();
    const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
    box.extend(
        Eigen::Vector2d((ndc.x() + 1.0) / 2.0 * drawn.width, (1.0 - ndc.y()) / 2.0 * drawn.height));
  }
  const int x0 = static_cast<int>(box.min().x());
  const int y0 = static_cast<int>(box.min().y());
  const int x1 = static_cast<int>(std::ceil(box.max().x()));
  const int y1 = static_cast<int>(std::ceil(box.max().y()));
  ASSERT_GT(x1 - x0, 40);
  image::DiffOptions options;
  options.ignore = {{0, 0, drawn.width, y0},
                    {0, y1, drawn.width, drawn.height - y1},
                    {0, y0, x0, y1 - y0},
                    {x1, y0, drawn.width - x1, y1 - y0}};
  const image::DiffReport report = image::compareImages(png->image, drawn, options);
  EXPECT_LT(static_cast<double>(report.diffPixels) / ((x1 - x0) * (y1 - y0)), 0.01)
      << report.diffPixels << " pixels differ in " << x1 - x0 << "x" << y1 - y0;
}

// The pixels of `image` within `radius` of `centre` that are dark (every channel under 60): the
// arc's casing and the arrowheads' rims, on a white page.
long long darkPixelsNear(const image::Image& image, const Eigen::Vector2d& centre, double radius) {
  long long dark = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if ((Eigen::Vector2d(x + 0.5, y + 0.5) - centre).norm() <= radius && p[0] < 60 && p[1] < 60 &&
          p[2] < 60) {
        ++dark;
      }
    }
  }
  return dark;
}

// A small rotation draws the figure of v_i ≈ v_f with its angle's label and no dark disc: the
// arc's head never grows past its normal size and goes where the arc is too short to carry it.
// Before, the head's casing grew as 1/θ (at 0.5° a black disc over v_f's tip, at 0.01° 90% of
// the figure dark, in the PDF a line across the page). Within 30 px of v_f's tip each small
// angle's PNG and PDF have at most twice the dark pixels of 5°'s (its head there; the disc was
// over a thousand at 0.5°), and over the whole figure at most twice as many (two coincident
// wedges outline their edges twice; at 0.01° over 100,000 were dark).
TEST(VectorPdf, SmallAnglesDrawNoGrownHead) {
  struct Dark {
    long long tip;
    long long all;
  };
  const auto dark = [](const image::Image& image, const json& manifest) {
    const json& tip = manifest["anchors"]["vf_tip"]["pixel"];
    const Eigen::Vector2d at(tip[0].get<double>(), tip[1].get<double>());
    return Dark{darkPixelsNear(image, at, 30.0), darkPixelsNear(image, at, 1e9)};
  };
  std::optional<Dark> png5;
  std::optional<Dark> pdf5;
  for (const char* angle : {"5deg", "1e-6rad", "0.01deg", "0.1deg", "0.5deg", "1deg"}) {
    ResolvedScene scene = resolved(R"({"rotation": "axis=0,0,1;angle=)" + std::string(angle) +
                                   R"(", "image": {"size": "400x300"}})");
    scene.crop = false;
    std::optional<PngAndPdf> both = pngAndPdf(scene, std::string("small-") + angle);
    ASSERT_TRUE(both);
    const json manifest = json::parse(both->pdf.manifest);
    EXPECT_TRUE(manifest["anchors"].contains("label:theta")) << angle;
    const Dark png = dark(both->png.image, manifest);
    const Dark pdf = dark(both->drawn, manifest);
    if (!png5) {
      png5 = png;
      pdf5 = pdf;
      continue;
    }
    EXPECT_LE(png.tip, 2 * png5->tip) << angle << ": PNG";
    EXPECT_LE(pdf.tip, 2 * pdf5->tip) << angle << ": PDF";
    EXPECT_LE(png.all, 2 * png5->all) << angle << ": PNG";
    EXPECT_LE(pdf.all, 2 * pdf5->all) << angle << ": PDF";
  }
}

TEST(VectorPdf, TheDefaultFigureIsTextAndVectorsAndSmall) {
  const ResolvedScene scene = resolved("");
  Result<RenderedVector> pdf = renderSceneVector(scene, "fig.pdf", render::VectorFormat::Pdf);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  EXPECT_LT(pdf->bytes.size(), 150u * 1024u);
  const fs::path file = workFolder() / "default-text.pdf";
  writeFile(file, pdf->bytes);
  const std::string text = run("pdftotext '" + file.string() + "' -");
  EXPECT_NE(text.find("θ = 125.26°"), std::string::npos) << text;
  // The axes' labels and the vectors' (v with its subscript after it).
  for (const char* label : {"x", "y", "z", "p", "vi", "vf"}) {
    EXPECT_NE(text.find(label), std::string::npos) << label << " in " << text;
  }
  // pdfimages lists a header of two lines and then one line an image.
  const std::string images = run("pdfimages -list '" + file.string() + "'");
  EXPECT_EQ(std::count(images.begin(), images.end(), '\n'), 2) << images;
  const std::string fonts = run("pdffonts '" + file.string() + "'");
  EXPECT_NE(fonts.find("DejaVuSans"), std::string::npos) << fonts;
  // Its SVG: each polygon's style a class of one sheet, its coordinates to 1/100 point (Cairo's
  // own is 1.7 MB); VectorMatchesPng holds it to the PNG.
  Result<RenderedVector> svg = renderSceneVector(scene, "fig.svg", render::VectorFormat::Svg);
  ASSERT_TRUE(svg.ok()) << svg.error().message();
  EXPECT_LT(svg->bytes.size(), 600u * 1024u);
  EXPECT_EQ(svg->bytes.find("<path style=\"fill"), std::string::npos);
}

// An SVG's labels and title are glyph outlines (they look as the PNG's do anywhere) and, over
// them, transparent <text> of their plain text, so that the figure can be searched, selected and
// read aloud: one for each drawn label, its left end and width those of the label's text box
// in the manifest, in the page's points.
TEST(VectorSvg, LabelsAreTextOverTheirGlyphs) {
  const ResolvedScene scene = resolved(R"({"title": "Tseng's example"})");
  Result<RenderedVector> svg = renderSceneVector(scene, "fig.svg", render::VectorFormat::Svg);
  ASSERT_TRUE(svg.ok()) << svg.error().message();
  const json manifest = json::parse(svg->manifest);
  std::smatch size;
  ASSERT_TRUE(std::regex_search(svg->bytes, size, std::regex(R"(width="([0-9.]+)pt")")));
  const double scale = std::stod(size[1]) / manifest["width"].get<double>();  // points a pixel
  std::map<std::string, std::array<double, 2>> texts;                         // x and width of each
  const std::regex element(
      R"re(<text x="([-0-9.]+)" y="[-0-9.]+" font-size="[0-9.]+" textLength="([0-9.]+)"[^>]*>([^<]*)</text>)re");
  for (auto it = std::sregex_iterator(svg->bytes.begin(), svg->bytes.end(), element);
       it != std::sregex_iterator(); ++it) {
    texts[(*it)[3]] = {std::stod((*it)[1]), std::stod((*it)[2])};
  }
  std::set<std::string> expected = {"θ = 125.26°", "vi", "vf", "p",
                                    "x",           "y",  "z",  "Tseng's example"};
  std::set<std::string> found;
  for (const auto& [text, xw] : texts) {
    found.insert(text);
  }
  EXPECT_EQ(found, expected);
  EXPECT_NE(svg->bytes.find("fill-opacity=\"0\""), std::string::npos);
  int compared = 0;
  // A titled figure's manifest gives its figure as a panel, in the page's pixels.
  ASSERT_TRUE(manifest.contains("panels"));
  for (const auto& [name, anchor] : manifest["panels"][0]["anchors"].items()) {
    if (!anchor.contains("text_box")) {
      continue;
    }
    const std::string plain = labelPlainText(anchor["text"].get<std::string>());
    ASSERT_TRUE(texts.count(plain)) << name << ": " << plain;
    const json& box = anchor["text_box"];
    EXPECT_NEAR(texts[plain][0], box[0].get<double>() * scale, 0.01) << name;
    EXPECT_NEAR(texts[plain][1], box[2].get<double>() * scale, 0.01) << name;
    ++compared;
  }
  EXPECT_EQ(compared, 7);
}

// A creation date given (the CLI's SOURCE_DATE_EPOCH) makes two runs' files the same.
TEST(VectorPdf, ACreationTimeMakesTheFileReproducible) {
  ResolvedScene scene = resolved("");
  scene.creationTime = 1765843200;
  Result<RenderedVector> a = renderSceneVector(scene, "fig.pdf", render::VectorFormat::Pdf);
  Result<RenderedVector> b = renderSceneVector(scene, "fig.pdf", render::VectorFormat::Pdf);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->bytes, b->bytes);
  // The date of the epoch (Cairo 1.18 keeps the document's dictionary in a compressed object
  // stream, so it is read back by Poppler rather than looked for in the bytes).
  const fs::path file = workFolder() / "epoch.pdf";
  writeFile(file, a->bytes);
  const std::string info = run("pdfinfo -isodates '" + file.string() + "'");
  EXPECT_NE(info.find("2025-12-16T00:00:00"), std::string::npos) << info;
}

}  // namespace
}  // namespace rotviz

// The HTML page in a real browser: Debian's Chromium, headless (WebGL through SwiftShader), opens
// each page from file:// with every host name unresolvable. Its screenshot at the start view is
// the PNG the GL renderer draws of the same scene, but for at most 3% of the pixels outside the
// labels' boxes (pixelmatch's threshold 0.1); the slider at t = 0.5 is `rotviz animate`'s middle
// frame the same way; each label's box, read back from the page (the viewer writes it as a data
// attribute), lies within 2 px of the manifest's, with its typeset text inside it. Turned by a
// drag, zoomed by the wheel and sent back by ↺ (events sent to the page's own handlers), the
// labels follow their anchors. The page writes nothing to the console, requests nothing, and
// shows a label's markup as text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "../render/gl_environment.hpp"
#include "../support/paths.hpp"
#include "../support/tools.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/sequence.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kMaxDifferingRatio = 0.03;
constexpr double kMaxBoxDistancePx = 2.0;
constexpr int kWidth = 640;
constexpr int kHeight = 480;

fs::path workFolder() {
  static const fs::path folder = test::testFolder("rotviz-web-test");
  return folder;
}

struct Browsed {
  image::Image screenshot;
  std::string dom;      // the page's <div class="rotviz" …>, its title's and its labels' elements
  std::string console;  // what the page wrote to the console
};

// The page opened in Chromium at `fragment`: its screenshot (at the figure's size unless a window
// height is given) and its DOM after it drew, each from a run of its own with no name resolving.
Browsed browse(const fs::path& page, const std::string& fragment = "", int windowHeight = kHeight) {
  const fs::path profile = workFolder() / ("profile-" + page.stem().string());
  const std::string common =
      std::string(ROTVIZ_CHROMIUM) +
      " --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader"
      " --hide-scrollbars --disable-gpu-sandbox --no-first-run --user-data-dir='" +
      profile.string() +
      "' --host-resolver-rules='MAP * ~NOTFOUND' --window-size=" + std::to_string(kWidth) + "," +
      std::to_string(windowHeight) + " --virtual-time-budget=20000 --enable-logging=stderr --v=0 ";
  const std::string url = "'file://" + page.string() + fragment + "'";
  const fs::path shot = workFolder() / (page.stem().string() + "-shot.png");
  Browsed out;
  const std::string log = test::toolOutput(common + "--screenshot='" + shot.string() + "' " + url);
  const std::string dom = test::toolOutput(common + "--dump-dom " + url);
  const std::regex element(R"(<div class="rotviz(-label|-title)?" [^>]*>)");
  for (std::sregex_iterator it(dom.begin(), dom.end(), element), end; it != end; ++it) {
    out.dom += it->str() + "\n";
  }
  for (const std::string* text : {&log, &dom}) {
    std::size_t at = 0;
    while ((at = text->find(":CONSOLE", at)) != std::string::npos) {
      const std::size_t end = text->find('\n', at);
      out.console += text->substr(at, end - at) + "\n";
      at = end;
    }
  }
  Result<image::Image> read = image::readPng(shot.string());
  EXPECT_TRUE(read.ok()) << (read.ok() ? "" : read.error().message());
  if (read.ok()) {
    out.screenshot = std::move(read).value();
  }
  return out;
}

std::string attribute(const std::string& element, const std::string& name) {
  const std::regex pattern(name + "=\"([^\"]*)\"");
  std::smatch match;
  return std::regex_search(element, match, pattern) ? match[1].str() : std::string();
}

std::vector<double> numbersOf(const std::string& text) {
  std::vector<double> out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t used = 0;
    out.push_back(std::stod(text.substr(at), &used));
    at += used + 1;
  }
  return out;
}

ResolvedScene resolved(const std::string& sceneText) {
  static MeshStore meshes;
  Result<SceneFile> file =
      parseScene(sceneText.empty() ? "{}" : sceneText, "fig.json", rotviz::test::testDataDir());
  EXPECT_TRUE(file.ok()) << (file.ok() ? "" : file.error().message());
  Result<ResolvedScene> scene = resolveScene(file.ok() ? &*file : nullptr, Overrides{}, meshes);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message());
  ResolvedScene in = scene.ok() ? std::move(scene).value() : ResolvedScene{};
  in.render.width = kWidth;
  in.render.height = kHeight;
  return in;
}

fs::path writePage(const ResolvedScene& in, const std::string& name) {
  Result<std::string> html = renderSceneWeb(in, render::WebFormat::Html, name + ".html");
  EXPECT_TRUE(html.ok()) << (html.ok() ? "" : html.error().message());
  const fs::path page = workFolder() / (name + ".html");
  test::writeBytes(page, html.ok() ? *html : std::string());
  return page;
}

// Every label's box of a manifest's anchors, grown by 3 pixels.
std::vector<image::Region> labelBoxes(const json& anchors) {
  std::vector<image::Region> out;
  for (const auto& [name, anchor] : anchors.items()) {
    if (anchor.contains("text_box")) {
      const json& b = anchor["text_box"];
      out.push_back(
          {static_cast<int>(b[0].get<double>()) - 3, static_cast<int>(b[1].get<double>()) - 3,
           static_cast<int>(b[2].get<double>()) + 7, static_cast<int>(b[3].get<double>()) + 7});
    }
  }
  return out;
}

// `top`: the rows of a title's band over the figure, which are left out (KaTeX's fonts are not
// the PNG's); the figure's labels lie that much lower in the image than in the figure.
void expectMatches(const image::Image& expected, const Browsed& page, const json& anchors,
                   const std::string& name, int top = 0) {
  ASSERT_EQ(page.screenshot.width, expected.width) << name;
  ASSERT_EQ(page.screenshot.height, expected.height) << name;
  image::DiffOptions options;
  options.ignore = labelBoxes(anchors);
  if (top > 0) {
    options.ignore.push_back({0, 0, expected.width, top});
  }
  options.makeDiffImage = true;
  options.blend = image::Blend::White;  // a transparent PNG as it lies on the page's white
  const image::DiffReport report = image::compareImages(expected, page.screenshot, options);
  EXPECT_LE(report.diffRatio, kMaxDifferingRatio)
      << name << ": " << report.diffPixels << " pixels differ";
  std::cout << name << ": " << report.diffPixels << " of " << expected.width * expected.height
            << " pixels differ outside the labels (" << 100.0 * report.diffRatio << "%)\n";
  if (report.diffRatio > kMaxDifferingRatio) {
    fs::create_directories(rotviz::test::testOutputDir());
    const std::string out = std::string(rotviz::test::testOutputDir()) + "/web-" + name;
    (void)image::writePng(expected, out + ".expected.png");
    (void)image::writePng(page.screenshot, out + ".actual.png");
    (void)image::writePng(report.diffImage, out + ".diff.png");
    ADD_FAILURE() << "images in " << out << ".*.png";
  }
  // The labels where the manifest has them, their typeset text inside their boxes.
  std::size_t labels = 0;
  const std::regex label(R"(<div class="rotviz-label" [^>]*>)");
  for (std::sregex_iterator it(page.dom.begin(), page.dom.end(), label), end; it != end; ++it) {
    const std::string element = it->str();
    const std::string labelName = attribute(element, "data-name");
    ASSERT_TRUE(anchors.contains(labelName)) << labelName;
    const json& box = anchors[labelName]["text_box"];
    const std::vector<double> shown = numbersOf(attribute(element, "data-box"));
    const std::vector<double> ink = numbersOf(attribute(element, "data-ink"));
    ASSERT_EQ(shown.size(), 4U) << element;
    ASSERT_EQ(ink.size(), 4U) << element;
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(shown[k] + (k == 1 ? top : 0), box[k].get<double>(), kMaxBoxDistancePx)
          << name << " " << labelName;
    }
    EXPECT_GE(ink[0], shown[0] - kMaxBoxDistancePx) << labelName;
    EXPECT_GE(ink[1], shown[1] - kMaxBoxDistancePx) << labelName;
    EXPECT_LE(ink[0] + ink[2], shown[0] + shown[2] + kMaxBoxDistancePx) << labelName;
    EXPECT_LE(ink[1] + ink[3], shown[1] + shown[3] + kMaxBoxDistancePx) << labelName;
    EXPECT_GT(ink[2] * ink[3], 0.25 * shown[2] * shown[3]) << labelName;  // it is not empty
    ++labels;
  }
  EXPECT_GE(labels, 5U) << name;
  const std::string root = page.dom.substr(0, page.dom.find('\n'));
  EXPECT_EQ(attribute(root, "data-errors"), "") << attribute(root, "data-error");
  EXPECT_EQ(attribute(root, "data-requests"), "0") << name;
  EXPECT_NE(attribute(root, "data-drawn"), "") << name;
  EXPECT_EQ(page.console, "") << name;
}

struct Case {
  const char* name;
  const char* scene;
};

class PageMatchesPng : public ::testing::TestWithParam<Case> {};

TEST_P(PageMatchesPng, WithinThreePercentOutsideTheLabels) {
  const Case& c = GetParam();
  const ResolvedScene in = resolved(c.scene);
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  ASSERT_NE(gl.renderer, nullptr);
  Result<RenderedScene> png = renderScene(in, *gl.renderer, *gl.context, "fig");
  ASSERT_TRUE(png.ok()) << png.error().message();
  const Browsed page = browse(writePage(in, c.name));
  expectMatches(png->image, page, json::parse(png->manifest)["anchors"], c.name);
}

INSTANTIATE_TEST_SUITE_P(
    Figures, PageMatchesPng,
    ::testing::Values(
        Case{"default", ""},
        Case{"improper", R"({"rotation": {"axis": [1, 1, 1], "angle": 100, "improper": true}})"},
        Case{"composition", R"({"rotation": [{"axis": [1, 0, 0], "angle": 60},
                                              {"axis": [0, 0, 1], "angle": 90}]})"},
        Case{"mesh", R"({"mesh": "meshes/box.obj", "rotation": {"axis": [0, 1, 1], "angle": 70},
                          "camera": {"view": [30, 35]}})"},
        // The themes' colours and a transparent background (the page's white shows through,
        // as it does where the PNG is laid on a white page).
        Case{"dark", R"({"style": {"theme": "dark"}})"},
        Case{"print_transparent", R"({"style": {"theme": "print"},
                                       "image": {"background": "transparent"},
                                       "rotation": {"axis": [0, 1, 0], "angle": 40}})"}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

// A titled figure: the title takes the band over the figure that it takes in the PNG, so the page
// has the PNG's size and the figure under the title is the PNG's (the manifest's one panel).
TEST(PageTitle, TheTitleTakesThePngsBandOverTheSameFigure) {
  const ResolvedScene in = resolved(R"({"title": "Tseng: v_i to v_f"})");
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  ASSERT_NE(gl.renderer, nullptr);
  Result<RenderedScene> png = renderScene(in, *gl.renderer, *gl.context, "fig");
  ASSERT_TRUE(png.ok()) << png.error().message();
  const json panel = json::parse(png->manifest)["panels"][0];
  const int top = panel["box"][1].get<int>();
  ASSERT_GT(top, 0);
  const Browsed page = browse(writePage(in, "titled"));
  expectMatches(png->image, page, panel["anchors"], "titled", top);
  // The title is typeset (not shown as its markup) and lies within its band.
  const std::size_t at = page.dom.find("class=\"rotviz-title\"");
  ASSERT_NE(at, std::string::npos);
  const std::string element = page.dom.substr(at, page.dom.find('>', at) - at);
  EXPECT_NE(element.find("data-typeset=\"katex\""), std::string::npos) << element;
  EXPECT_NE(element.find("height: " + std::to_string(top) + "px"), std::string::npos) << element;
}

// Translucency from views all round, below the figure too: the improper figure (its translucent
// body before and its mirror plane, which crosses it) as the page draws it against its SVG, whose
// hiding is exact (a BSP tree splits what crosses), rasterised by librsvg, within the same 3%.
class PageTranslucency : public ::testing::TestWithParam<const char*> {};

TEST_P(PageTranslucency, AsTheExactVectorPageFromEveryView) {
  const std::string view = GetParam();
  ResolvedScene in = resolved(R"({"rotation": {"axis": [1, 1, 1], "angle": 100, "improper": true},
                                  "camera": {"view": [)" +
                              view + "]}}");
  in.crop = false;
  Result<RenderedVector> svg = renderSceneVector(in, "fig", render::VectorFormat::Svg);
  ASSERT_TRUE(svg.ok()) << svg.error().message();
  std::string name = "view" + view;
  name.erase(std::remove(name.begin(), name.end(), ' '), name.end());
  std::replace(name.begin(), name.end(), ',', '_');
  const fs::path file = workFolder() / (name + ".svg");
  const fs::path raster = workFolder() / (name + "-svg.png");
  test::writeBytes(file, svg->bytes);
  test::toolOutput("rsvg-convert -w " + std::to_string(kWidth) + " -h " + std::to_string(kHeight) +
                   " -b white '" + file.string() + "' -o '" + raster.string() + "'");
  Result<image::Image> expected = image::readPng(raster.string());
  ASSERT_TRUE(expected.ok()) << expected.error().message();
  const Browsed page = browse(writePage(in, name));
  expectMatches(*expected, page, json::parse(svg->manifest)["anchors"], name);
}

INSTANTIATE_TEST_SUITE_P(Views, PageTranslucency,
                         ::testing::Values("-120, 25", "30, -40", "200, 10", "-60, 60", "100, -15",
                                           "10, 5", "-150, -70", "60, 80"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           for (char& c : name) {
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           }
                           return name;
                         });

// The slider shows the frames of `rotviz animate --frames 61`: #t=0.5 the middle one, and for
// the mirror of an improper rotation and the steps of a composition (the first factor at
// t = 0.25, the second at 0.75) the frame of that moment.
struct Moment {
  const char* name;
  const char* scene;
  int frame;  // of 61: t = frame / 60
};

class PageMotion : public ::testing::TestWithParam<Moment> {};

TEST_P(PageMotion, TheSliderShowsAnimatesFrame) {
  const Moment& m = GetParam();
  const ResolvedScene in = resolved(m.scene);
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  ASSERT_NE(gl.renderer, nullptr);
  AnimationOverrides overrides;
  overrides.frames = 61;
  Result<AnimationValues> values = resolveAnimation(SceneFile::Animation{}, overrides);
  ASSERT_TRUE(values.ok());
  Result<FrameLayout> made = frameLayout(in, *gl.renderer);
  ASSERT_TRUE(made.ok()) << made.error().message();
  FrameLayout layout = std::move(made).value();
  std::vector<int> all(61);
  for (int k = 0; k < 61; ++k) {
    all[static_cast<std::size_t>(k)] = k;
  }
  ASSERT_TRUE(planParts(layout, in, *values, *gl.renderer, all).ok());
  render::RenderedImage frame;
  render::RenderedImage scratch;
  Result<std::vector<ManifestPart>> parts =
      drawFrame(layout, in, *values, m.frame, *gl.renderer, frame, scratch);
  ASSERT_TRUE(parts.ok()) << parts.error().message();
  json anchors = json::object();
  for (const auto& [name, anchor] : parts->front().anchors) {
    if (anchor.textBox) {
      anchors[name]["text_box"] = {(*anchor.textBox)[0], (*anchor.textBox)[1], (*anchor.textBox)[2],
                                   (*anchor.textBox)[3]};
    }
  }
  const std::string t = std::to_string(m.frame / 60.0);
  const Browsed page = browse(writePage(in, m.name), "#t=" + t);
  EXPECT_NE(page.dom.find("data-frame=\"" + std::to_string(m.frame) + "\""), std::string::npos)
      << page.dom;
  expectMatches(frame.image, page, anchors, m.name);
}

INSTANTIATE_TEST_SUITE_P(
    Moments, PageMotion,
    ::testing::Values(Moment{"half", "", 30},
                      Moment{"mirror_half",
                             R"({"rotation": {"axis": [1, 1, 1], "angle": 100, "improper": true}})",
                             30},
                      Moment{"steps_quarter", R"({"rotation": [{"axis": [1, 0, 0], "angle": 60},
                                                  {"axis": [0, 0, 1], "angle": 90}]})",
                             15},
                      Moment{"steps_three_quarters",
                             R"({"rotation": [{"axis": [1, 0, 0], "angle": 60},
                                                         {"axis": [0, 0, 1], "angle": 90}]})",
                             45}),
    [](const ::testing::TestParamInfo<Moment>& param) { return std::string(param.param.name); });

// The page's start camera, worked out here from its data: where a world point lies on the page
// with the figure turned by `az` about the vertical through its centre and `el` up, and zoomed
// by `zoom` about the figure's middle.
class PageCamera {
 public:
  explicit PageCamera(const json& page) {
    for (int k = 0; k < 16; ++k) {
      view_(k % 4, k / 4) = page["still"]["view"][k].get<double>();
      projection_(k % 4, k / 4) = page["still"]["projection"][k].get<double>();
    }
    centre_ = Eigen::Vector3d(page["centre"][0].get<double>(), page["centre"][1].get<double>(),
                              page["centre"][2].get<double>());
  }

  [[nodiscard]] Eigen::Vector2d pixel(const json& world, double azDeg = 0.0, double elDeg = 0.0,
                                      double zoom = 1.0) const {
    const Eigen::Vector3d right = view_.block<1, 3>(0, 0).transpose().normalized();
    const Eigen::Affine3d turn = Eigen::Translation3d(centre_) *
                                 Eigen::AngleAxisd(elDeg * M_PI / 180.0, right) *
                                 Eigen::AngleAxisd(azDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                                 Eigen::Translation3d(-centre_);
    const Eigen::Vector4d clip =
        projection_ * view_ * turn.matrix() *
        Eigen::Vector4d(world[0].get<double>(), world[1].get<double>(), world[2].get<double>(), 1);
    return Eigen::Vector2d((zoom * clip.x() / clip.w() + 1) / 2 * kWidth,
                           (1 - zoom * clip.y() / clip.w()) / 2 * kHeight);
  }

 private:
  Eigen::Matrix4d view_;
  Eigen::Matrix4d projection_;
  Eigen::Vector3d centre_;
};

json pageDataOf(const ResolvedScene& in) {
  Result<std::string> data = render::webPageData(render::WebPage{sceneFigure(in), in.render});
  EXPECT_TRUE(data.ok());
  return json::parse(data.ok() ? *data : std::string("{}"));
}

// Turned (#view=40,15: 40° about the vertical through the figure's centre, 15° up), each label
// keeps its place beside its anchor: its box moves as the anchor's projection does, worked out
// here from the page's own camera and centre.
TEST(PageTurned, LabelsFollowTheirAnchors) {
  const ResolvedScene in = resolved("");
  const json page = pageDataOf(in);
  const PageCamera camera(page);
  const Browsed shown = browse(writePage(in, "turned"), "#view=40,15");
  double moved = 0.0;
  std::size_t labels = 0;
  for (const json& label : page["still"]["frame"]["labels"]) {
    const std::string name = label["name"];
    const std::size_t at = shown.dom.find("data-name=\"" + name + "\"");
    ASSERT_NE(at, std::string::npos) << name;
    const std::string element = shown.dom.substr(at, shown.dom.find('\n', at) - at);
    const std::vector<double> box = numbersOf(attribute(element, "data-box"));
    ASSERT_EQ(box.size(), 4U);
    const Eigen::Vector2d shift =
        camera.pixel(label["anchor"], 40.0, 15.0) - camera.pixel(label["anchor"]);
    EXPECT_NEAR(box[0], label["box"][0].get<double>() + shift.x(), kMaxBoxDistancePx) << name;
    EXPECT_NEAR(box[1], label["box"][1].get<double>() + shift.y(), kMaxBoxDistancePx) << name;
    moved = std::max(moved, shift.norm());
    ++labels;
  }
  EXPECT_GE(labels, 6U);
  EXPECT_GT(moved, 20.0);  // it did turn
}

// The mouse, through the page's own handlers: a copy of the figure's page with a test script
// added at its end sends its canvas a drag (70 px right and 26 px down: 0.70 rad about the
// vertical, 0.26 rad up, at the viewer's 0.01 rad a pixel), then a wheel step (300 up:
// ×e^0.3), then clicks ↺, each after the page's next draw, and records every label's box.
// Dragged, the labels are where the anchors' turned projections put them; zoomed, they moved
// out from the middle as the anchors did; back, they are where they started.
TEST(PageControls, DragTurnsWheelZoomsAndBackReturns) {
  const ResolvedScene in = resolved("");
  const json page = pageDataOf(in);
  const PageCamera camera(page);
  Result<std::string> html = renderSceneWeb(in, render::WebFormat::Html, "controls.html");
  ASSERT_TRUE(html.ok()) << html.error().message();
  const std::string script = R"(<script>
(() => {
  const root = document.querySelector('.rotviz');
  const canvas = root.querySelector('.rotviz-figure canvas');
  const record = (name) => {
    const e = document.createElement('div');
    e.className = 'record';
    e.dataset.name = name;
    e.dataset.boxes = Array.from(root.querySelectorAll('.rotviz-label'))
      .map((l) => l.dataset.name + '=' + l.dataset.box).join(';');
    document.body.appendChild(e);
  };
  const at = (type, x, y) => canvas.dispatchEvent(new PointerEvent(type,
    {clientX: x, clientY: y, pointerId: 1, isPrimary: true, bubbles: true}));
  // Each step after the page's next draw (its data-drawn count), without timers.
  const steps = [
    () => {
      record('start');
      at('pointerdown', 100, 100);
      at('pointermove', 135, 113);
      at('pointermove', 170, 126);
      at('pointerup', 170, 126);
      at('pointermove', 400, 400);  // after the button is up: no turn
    },
    () => {
      record('dragged');
      canvas.dispatchEvent(new WheelEvent('wheel', {deltaY: -300, bubbles: true,
                                                    cancelable: true}));
    },
    () => {
      record('zoomed');
      root.querySelector('.rotviz-controls button').click();
    },
    () => {
      record('back');
      document.body.dataset.done = '1';
    },
  ];
  let next = 0;
  const advance = () => {
    if (Number(root.dataset.drawn || 0) > next && next < steps.length) {
      steps[next++]();
    }
  };
  new MutationObserver(advance).observe(root, {attributes: true,
                                               attributeFilter: ['data-drawn']});
  advance();
})();
</script>
)";
  std::string tested = *html;
  const std::size_t bodyEnd = tested.rfind("</body>");
  ASSERT_NE(bodyEnd, std::string::npos);
  tested.insert(bodyEnd, script);
  const fs::path file = workFolder() / "controls.html";
  test::writeBytes(file, tested);
  // Chromium's virtual time runs on while the page waits for a frame from its compositor, so on
  // a loaded machine the budget could end between two of the steps' draws (once in seven runs
  // with both cores busy). --run-all-compositor-stages-before-draw makes it wait for the frames
  // (18 of 18 runs at a load of 8); should the budget still end early, the run is made again.
  std::string dom;
  for (int attempt = 0; attempt < 3 && dom.find("data-done=\"1\"") == std::string::npos;
       ++attempt) {
    dom = test::toolOutput(
        std::string(ROTVIZ_CHROMIUM) +
        " --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader"
        " --run-all-compositor-stages-before-draw --no-first-run --user-data-dir='" +
        (workFolder() / "profile-controls").string() +
        "' --host-resolver-rules='MAP * ~NOTFOUND' --virtual-time-budget=20000 --dump-dom "
        "'file://" +
        file.string() + "' 2>/dev/null");
  }
  ASSERT_NE(dom.find("data-done=\"1\""), std::string::npos)
      << dom.substr(std::min(dom.size(), dom.find("<body")), 3000);
  std::map<std::string, std::map<std::string, std::vector<double>>> records;
  const std::regex recorded(R"re(<div class="record" data-name="(\w+)" data-boxes="([^"]*)">)re");
  for (std::sregex_iterator it(dom.begin(), dom.end(), recorded), end; it != end; ++it) {
    const std::string boxes = (*it)[2].str();
    std::size_t from = 0;
    while (from < boxes.size()) {
      const std::size_t to = std::min(boxes.find(';', from), boxes.size());
      const std::string one = boxes.substr(from, to - from);
      const std::size_t eq = one.find('=');
      records[(*it)[1].str()][one.substr(0, eq)] = numbersOf(one.substr(eq + 1));
      from = to + 1;
    }
  }
  ASSERT_EQ(records.size(), 4U);
  const double az = 70 * 0.01 * 180.0 / M_PI;
  const double el = 26 * 0.01 * 180.0 / M_PI;
  const double zoom = std::exp(0.3);
  std::size_t labels = 0;
  for (const json& label : page["still"]["frame"]["labels"]) {
    const std::string name = label["name"];
    ASSERT_EQ(records["start"].count(name), 1U) << name;
    const std::vector<double>& start = records["start"][name];
    ASSERT_EQ(start.size(), 4U);
    const Eigen::Vector2d from = camera.pixel(label["anchor"]);
    for (const auto& [step, moved] :
         {std::pair<std::string, Eigen::Vector2d>{"dragged",
                                                  camera.pixel(label["anchor"], az, el) - from},
          {"zoomed", camera.pixel(label["anchor"], az, el, zoom) - from},
          {"back", Eigen::Vector2d::Zero()}}) {
      const std::vector<double>& box = records[step][name];
      ASSERT_EQ(box.size(), 4U) << step << " " << name;
      EXPECT_NEAR(box[0], start[0] + moved.x(), kMaxBoxDistancePx) << step << " " << name;
      EXPECT_NEAR(box[1], start[1] + moved.y(), kMaxBoxDistancePx) << step << " " << name;
    }
    EXPECT_GT((camera.pixel(label["anchor"], az, el) - from).norm() +
                  (camera.pixel(label["anchor"], az, el, zoom) - from).norm(),
              10.0)
        << name;  // it did turn and zoom
    ++labels;
  }
  EXPECT_GE(labels, 6U);
}

// A dark figure's page is dark all over: its title above the figure and its controls under it lie
// on the figure's background, in light text, not on the browser's white.
TEST(PageTheme, ADarkFigureIsDarkUnderItsTitleAndControlsToo) {
  ResolvedScene in = resolved(R"({"style": {"theme": "dark"}, "title": "The turn"})");
  const Color& c = in.render.background;
  const struct {
    int r, g, b;
  } bg{int(std::lround(c.r * 255.0f)), int(std::lround(c.g * 255.0f)),
       int(std::lround(c.b * 255.0f))};
  const Browsed page = browse(writePage(in, "dark-page"), "", kHeight + 160);
  const image::Image& shot = page.screenshot;
  ASSERT_EQ(shot.height, kHeight + 160);
  const auto isBackground = [&](int x, int y) {
    const std::uint8_t* p = shot.pixel(x, y);
    return std::abs(p[0] - bg.r) <= 2 && std::abs(p[1] - bg.g) <= 2 && std::abs(p[2] - bg.b) <= 2;
  };
  // The corners: above the title, and under the controls.
  EXPECT_TRUE(isBackground(1, 1));
  EXPECT_TRUE(isBackground(kWidth - 2, 1));
  EXPECT_TRUE(isBackground(1, shot.height - 2));
  EXPECT_TRUE(isBackground(kWidth - 2, shot.height - 2));
  // The title's text is light on it: some pixel of the title's rows is far brighter.
  const std::string root = page.dom.substr(0, page.dom.find('\n'));
  EXPECT_NE(root.find("color-scheme: dark"), std::string::npos) << root;
  int brightest = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      brightest = std::max(brightest, int(shot.pixel(x, y)[1]));
    }
  }
  EXPECT_GT(brightest, bg.g + 120);
}

// What a label says is shown as text: markup, script and TeX that KaTeX refuses are not run.
TEST(PageLabels, MarkupInALabelIsText) {
  ResolvedScene in = resolved(R"({"figure": "none", "objects": [
      {"type": "vector", "to": [1, 0, 0], "label": "a"},
      {"type": "vector", "to": [0, 1, 0], "label": "b"},
      {"type": "vector", "to": [0, 0, 1], "label": "c"}]})");
  render::WebPage web{sceneFigure(in), in.render};
  ASSERT_GE(web.still.labels.size(), 3U);
  const std::vector<std::string> hostile = {"</script><script>document.title='x'</script>",
                                            "<img src=x onerror=\"document.title='x'\">",
                                            "\"'{{7*7}}"};
  for (std::size_t i = 0; i < hostile.size(); ++i) {
    web.still.labels[i].text = hostile[i];
    web.still.labels[i].tex = i == 2 ? "\\href{javascript:alert(1)}{x}" : hostile[i];
  }
  web.name = "labels.html";
  Result<std::string> html = render::writeHtmlPage(web);
  ASSERT_TRUE(html.ok()) << html.error().message();
  const fs::path file = workFolder() / "labels.html";
  test::writeBytes(file, *html);
  const fs::path profile = workFolder() / "profile-labels-dom";
  const std::string dom = test::toolOutput(
      std::string(ROTVIZ_CHROMIUM) +
      " --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader"
      " --user-data-dir='" +
      profile.string() +
      "' --host-resolver-rules='MAP * ~NOTFOUND' --virtual-time-budget=20000 --dump-dom 'file://" +
      file.string() + "' 2>/dev/null");
  EXPECT_NE(dom.find("<title>labels.html</title>"), std::string::npos);  // no script renamed it
  // The labels' layer: from it to the controls under the figure.
  const std::size_t from = dom.find("class=\"rotviz-labels\"");
  const std::size_t to = dom.find("class=\"rotviz-controls\"");
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos && from < to);
  const std::string layer = dom.substr(from, to - from);
  EXPECT_EQ(layer.find("<img"), std::string::npos) << layer;
  EXPECT_EQ(layer.find("onerror="), std::string::npos) << layer;
  EXPECT_EQ(layer.find("<script"), std::string::npos) << layer;
  EXPECT_EQ(layer.find("javascript:"), std::string::npos) << layer;
  std::size_t labels = 0;
  for (std::size_t at = layer.find("class=\"rotviz-label\""); at != std::string::npos;
       at = layer.find("class=\"rotviz-label\"", at + 1)) {
    ++labels;
  }
  EXPECT_EQ(labels, hostile.size());
}

// The capture of the console is real: a page that writes to it is seen to.
TEST(PageConsole, TheProbeSeesAConsoleError) {
  const fs::path probe = workFolder() / "probe.html";
  test::writeBytes(probe, "<!DOCTYPE html><script>console.error('probe')</script>");
  const Browsed page = browse(probe);
  EXPECT_NE(page.console.find("probe"), std::string::npos);
}

}  // namespace
}  // namespace rotviz

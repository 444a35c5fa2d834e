// renderScene on a real OSMesa context: a multi-panel figure laid out in its grid (each panel's
// manifest in the whole image's pixels, its own rotation drawn), a printed scene drawing the same
// pixels, a titled figure drawn under its title band.
#include "rotviz/pipeline/render_scene.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "../render/gl_environment.hpp"
#include "../support/manifest.hpp"

namespace rotviz {
namespace {

using nlohmann::json;
using render::test::glEnvironment;

ResolvedScene resolvedText(const std::string& text) {
  Result<SceneFile> file = parseScene(text, "fig.json", "/scenes");
  EXPECT_TRUE(file.ok()) << (file.ok() ? "" : file.error().message());
  static MeshStore meshes;
  Result<ResolvedScene> scene = resolveScene(file.ok() ? &*file : nullptr, Overrides{}, meshes);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message());
  return scene.ok() ? std::move(scene).value() : ResolvedScene{};
}

Result<RenderedScene> draw(const ResolvedScene& scene) {
  render::test::GlEnvironment& gl = glEnvironment();
  return renderScene(scene, *gl.renderer, *gl.context, "fig.png");
}

// Dubeau 6.3.1 as two panels: the same body under T_2T_1 and under T_1T_2 ends in different
// poses; each panel's anchors are in the whole image's pixels, inside its box.
TEST(RenderScene, PanelsShowNonCommutativity) {
  const ResolvedScene scene = resolvedText(R"({
    "image": {"size": [640, 300]},
    "panels": [
      {"rotation": [{"axis": [1, 0, 0], "angle": 90}, {"axis": [0, 0, 1], "angle": 90}],
       "vector": [1, -1, 1], "title": "T_2T_1"},
      {"rotation": [{"axis": [0, 0, 1], "angle": 90}, {"axis": [1, 0, 0], "angle": 90}],
       "vector": [1, -1, 1], "title": "T_1T_2"}
    ],
    "layout": {"columns": 2, "spacing": 10}
  })");
  const Result<RenderedScene> rendered = draw(scene);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message();
  EXPECT_EQ(rendered->image.width, 640);
  EXPECT_EQ(rendered->image.height, 300);
  const json m = json::parse(rendered->manifest);
  EXPECT_EQ(m["file"], "fig.png");
  ASSERT_EQ(m["panels"].size(), 2u);
  const json& a = m["panels"][0];
  const json& b = m["panels"][1];
  EXPECT_EQ(a["box"][0], 10);
  EXPECT_EQ(b["box"][0], 325);
  // T_2T_1 v_i = (1, 1, -1)... and T_1T_2 v_i differ: the two panels' final vectors differ.
  const Eigen::Vector3d tipA = rotviz::test::worldOf(a["anchors"]["vf_tip"]);
  const Eigen::Vector3d tipB = rotviz::test::worldOf(b["anchors"]["vf_tip"]);
  const Eigen::Vector3d v(1, -1, 1);
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
  EXPECT_LT((tipA - rz * rx * v).norm(), 1e-9);
  EXPECT_LT((tipB - rx * rz * v).norm(), 1e-9);
  for (const json& panel : {a, b}) {
    const double x = panel["anchors"]["vf_tip"]["pixel"][0].get<double>();
    const double left = panel["box"][0].get<double>();
    EXPECT_GT(x, left);
    EXPECT_LT(x, left + panel["box"][2].get<double>());
  }
  // The fingerprint names the inputs' hash.
  bool hasInputs = false;
  for (const auto& [key, value] : rendered->image.text) {
    hasInputs = hasInputs || (key == "rotviz-inputs" && value == inputsHash(scene).value());
  }
  EXPECT_TRUE(hasInputs);
}

// The printed scene, read and drawn again, gives the same pixels and the same fingerprint.
TEST(RenderScene, PrintedSceneDrawsTheSamePixels) {
  const ResolvedScene scene = resolvedText(R"({
    "title": "T_2T_1", "image": {"size": [240, 180], "background": "#f4f0e8"},
    "rotation": [{"axis": [1, 2, 3], "angle": 140, "improper": true}, "axis=0,0,1;angle=40"],
    "camera": {"view": [-100, 20]}, "style": {"theme": "print", "font_scale": 1.2}})");
  const Result<RenderedScene> first = draw(scene);
  ASSERT_TRUE(first.ok()) << first.error().message();
  const ResolvedScene again = resolvedText(printScene(scene, {}).value());
  const Result<RenderedScene> second = draw(again);
  ASSERT_TRUE(second.ok()) << second.error().message();
  EXPECT_TRUE(first->image.rgba == second->image.rgba);
  EXPECT_EQ(first->image.text, second->image.text);
  EXPECT_EQ(first->manifest, second->manifest);
}

// A figure for a two-column paper: at --width 3.3in --dpi 600 the labels are 9 pt,
// so the cap height of an "H" measured in the pixels is what 9 pt gives, DejaVu Sans's cap
// height (1493 of its 2048 units to the em) of 9/72.27 in at 600 dpi: 54.5 pixels, within 5%.
// The PNG says its dpi.
TEST(RenderScene, LabelsAtAPhysicalSizeHaveThatSize) {
  const ResolvedScene scene = resolvedText(
      R"({"figure": "none", "labels": false, "image": {"width": "3.3in", "dpi": 600},
          "objects": [{"type": "label", "at": [0, 0, 0], "label": "H", "color": "black"}]})");
  const Result<RenderedScene> rendered = draw(scene);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message();
  const image::Image& image = rendered->image;
  EXPECT_EQ(image.width, 1980);
  EXPECT_EQ(image.dpi, 600.0);
  int top = image.height;
  int bottom = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.pixel(x, y)[0] < 128) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
    }
  }
  ASSERT_GE(bottom, top) << "no ink";
  const double capHeight = bottom - top + 1;
  const double expected = 1493.0 / 2048.0 * 9.0 / 72.27 * 600.0;
  EXPECT_NEAR(capHeight, expected, 0.05 * expected);
}

// --no-labels ("labels": false) for an author's own overlay: the built-in labels are laid out
// as ever, their anchors and text boxes (with their TeX) in the manifest, but not drawn. The
// framing is the labelled figure's, so the two images differ only inside the labels' boxes.
TEST(RenderScene, LabelsOffKeepTheirPlacesAndAnchors) {
  const std::string size = R"("image": {"size": [480, 360]})";
  const Result<RenderedScene> on = draw(resolvedText("{" + size + "}"));
  const Result<RenderedScene> off = draw(resolvedText("{" + size + R"(, "labels": false})"));
  ASSERT_TRUE(on.ok()) << on.error().message();
  ASSERT_TRUE(off.ok()) << off.error().message();
  const json a = json::parse(on->manifest)["anchors"];
  const json b = json::parse(off->manifest)["anchors"];
  for (const char* name : {"label:v_i", "label:v_f", "label:axis", "label:theta", "label:x"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(b.contains(name));
    EXPECT_EQ(b[name]["text_box"], a[name]["text_box"]);
    EXPECT_EQ(b[name]["drawn"], false);
    EXPECT_FALSE(a[name].contains("drawn"));
  }
  EXPECT_EQ(b["label:v_i"]["tex"], "$v_{i}$");
  EXPECT_EQ(b["label:theta"]["text"], "\\theta = 125.26\\deg");
  const image::Image& with = on->image;
  const image::Image& without = off->image;
  const auto inLabel = [&](int x, int y) {
    for (const auto& [name, anchor] : a.items()) {
      if (anchor.contains("text_box")) {
        const json& box = anchor["text_box"];
        if (x >= box[0].get<double>() - 2 && y >= box[1].get<double>() - 2 &&
            x <= box[0].get<double>() + box[2].get<double>() + 2 &&
            y <= box[1].get<double>() + box[3].get<double>() + 2) {
          return true;
        }
      }
    }
    return false;
  };
  int outside = 0;
  int inside = 0;
  for (int y = 0; y < with.height; ++y) {
    for (int x = 0; x < with.width; ++x) {
      const bool same = std::equal(with.pixel(x, y), with.pixel(x, y) + 4, without.pixel(x, y));
      (inLabel(x, y) ? inside : outside) += same ? 0 : 1;
    }
  }
  EXPECT_EQ(outside, 0) << "the framing is the labelled figure's";
  EXPECT_GT(inside, 500) << "the labels are not drawn";

  // --overlay: the image is the one without labels, and the labels come back as TeX, in the
  // boxes the manifest gives.
  render::test::GlEnvironment& gl = glEnvironment();
  const Result<RenderedScene> overlay =
      renderScene(resolvedText("{" + size + "}"), *gl.renderer, *gl.context, "fig.png", true);
  ASSERT_TRUE(overlay.ok()) << overlay.error().message();
  EXPECT_TRUE(overlay->image.rgba == without.rgba);
  ASSERT_EQ(overlay->texLabels.size(), 7u) << "x, y, z, v_i, v_f, p and theta";
  bool found = false;
  for (const TexLabel& label : overlay->texLabels) {
    if (label.tex == "$v_{i}$") {
      found = true;
      EXPECT_EQ(label.box[0], a["label:v_i"]["text_box"][0].get<double>());
      EXPECT_EQ(label.anchor.x(), a["label:v_i"]["pixel"][0].get<double>());
    }
  }
  EXPECT_TRUE(found);
}

// A titled figure is drawn under its title: the band's rows hold ink, and the manifest places it.
TEST(RenderScene, TitledFigureDrawsItsTitleBand) {
  const ResolvedScene scene = resolvedText(
      R"({"title": "A quarter turn", "rotation": "axis=0,0,1;angle=90",
          "image": {"size": [240, 180]}})");
  const Result<RenderedScene> rendered = draw(scene);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message();
  const json m = json::parse(rendered->manifest);
  ASSERT_EQ(m["panels"].size(), 1u);
  EXPECT_EQ(m["panels"][0]["title"], "A quarter turn");
  const int band = m["panels"][0]["box"][1].get<int>();
  ASSERT_GT(band, 0);
  int ink = 0;
  for (int y = 0; y < band; ++y) {
    for (int x = 0; x < rendered->image.width; ++x) {
      ink += rendered->image.pixel(x, y)[0] < 128 ? 1 : 0;
    }
  }
  EXPECT_GT(ink, 20) << "no title drawn in the top " << band << " rows";
  // What overrides the scene reaches its titled figure (a --view beside a titled scene was lost).
  const char* const titled = R"({"title": "A quarter turn", "image": {"size": [240, 180]}})";
  Result<SceneFile> file = parseScene(titled, "fig.json", "/scenes");
  ASSERT_TRUE(file.ok());
  Overrides view;
  view.camera.azimuthDeg = -60;
  view.camera.elevationDeg = 30;
  MeshStore meshes;
  const Result<ResolvedScene> turned = resolveScene(&*file, view, meshes);
  ASSERT_TRUE(turned.ok());
  const Result<RenderedScene> seen = draw(*turned);
  const Result<RenderedScene> plain = draw(resolvedText(titled));
  ASSERT_TRUE(seen.ok() && plain.ok());
  EXPECT_NE(json::parse(seen->manifest)["panels"][0]["view"],
            json::parse(plain->manifest)["panels"][0]["view"]);
}

}  // namespace
}  // namespace rotviz

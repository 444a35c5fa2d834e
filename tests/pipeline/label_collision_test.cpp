// Labels that never collide, measured from the manifest as a reader of the figure would see it:
// on the default figure and every gallery scene at three sizes, no label's text box overlaps
// another's, an arrowhead's (every arrow's and arc's head; head_box at the anchors of the
// arrows' tips, a sight marker included), or the edge of its panel, and each lies within
// kMaxLabelDistance (2) of its own heights from its anchor or the head there.
// bench/label_overlaps.py counts the same from the command line.
//
// And the framing of a PNG still drawn at a physical width with no height (the height follows
// the figure): on the same scenes, at most 8% of the image is empty on each side of what it
// draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../render/gl_environment.hpp"
#include "../support/gallery.hpp"
#include "../support/paths.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/render_scene.hpp"

namespace rotviz {
namespace {

using nlohmann::json;

struct Box {
  double x, y, w, h;
};

Box boxOf(const json& b) {
  return {b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>(),
          b.at(3).get<double>()};
}

bool overlap(const Box& a, const Box& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// What one panel's labels collide with, one line each.
std::vector<std::string> collisions(const json& anchors, const Box& edge) {
  std::vector<std::string> found;
  std::vector<std::pair<std::string, const json*>> labels;
  std::vector<std::pair<std::string, Box>> heads;
  for (const auto& [name, a] : anchors.items()) {
    if (a.contains("text_box")) {
      labels.emplace_back(name, &a);
    }
    if (a.contains("head_box")) {
      heads.emplace_back(name, boxOf(a["head_box"]));
    }
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const Box box = boxOf((*labels[i].second)["text_box"]);
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      if (overlap(box, boxOf((*labels[j].second)["text_box"]))) {
        found.push_back(labels[i].first + " over " + labels[j].first);
      }
    }
    for (const auto& [name, head] : heads) {
      if (overlap(box, head)) {
        found.push_back(labels[i].first + " over the arrowhead at " + name);
      }
    }
    if (box.x < edge.x || box.y < edge.y || box.x + box.w > edge.x + edge.w ||
        box.y + box.h > edge.y + edge.h) {
      found.push_back(labels[i].first + " past the edge");
    }
    const json& pixel = (*labels[i].second)["pixel"];
    const double px = pixel[0].get<double>();
    const double py = pixel[1].get<double>();
    double dx = std::max({box.x - px, 0.0, px - box.x - box.w});
    double dy = std::max({box.y - py, 0.0, py - box.y - box.h});
    // A label at an arrow's tip names the head drawn there (with its sight marker, when the
    // arrow lies along the line of sight): measured from the nearer of the two.
    if (labels[i].second->contains("head_box")) {
      const Box head = boxOf((*labels[i].second)["head_box"]);
      const double hx = std::max({box.x - head.x - head.w, 0.0, head.x - box.x - box.w});
      const double hy = std::max({box.y - head.y - head.h, 0.0, head.y - box.y - box.h});
      if (std::hypot(hx, hy) < std::hypot(dx, dy)) {
        dx = hx;
        dy = hy;
      }
    }
    if ((*labels[i].second)["visible"].get<bool>() && std::hypot(dx, dy) > 2.0 * box.h) {
      found.push_back(labels[i].first + " " + std::to_string(std::hypot(dx, dy)) +
                      " px from its anchor or its head");
    }
  }
  return found;
}

TEST(LabelCollisions, NoneOnTheGalleryAtThreeSizes) {
  const std::vector<std::string> scenes = test::galleryScenes(rotviz::test::galleryDir());
  ASSERT_GE(scenes.size(), 15u);
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  MeshStore meshes;
  int figures = 0;
  for (const std::string& path : scenes) {
    Result<SceneFile> file = path.empty() ? Result<SceneFile>(SceneFile{}) : loadSceneFile(path);
    ASSERT_TRUE(file.ok()) << path;
    for (const std::pair<int, int>& size : {std::pair{480, 360}, {960, 720}, {1600, 1200}}) {
      Overrides overrides;
      std::tie(overrides.image.width, overrides.image.height) = size;
      overrides.image.samples = 1;  // the layout does not depend on it
      Result<ResolvedScene> scene =
          resolveScene(path.empty() ? nullptr : &*file, overrides, meshes);
      ASSERT_TRUE(scene.ok()) << path << ": " << scene.error().message();
      const Result<RenderedScene> drawn = renderScene(*scene, *gl.renderer, *gl.context, "fig.png");
      ASSERT_TRUE(drawn.ok()) << path << ": " << drawn.error().message();
      const json m = json::parse(drawn->manifest);
      const json panels =
          m.contains("panels")
              ? m["panels"]
              : json::array({{{"anchors", m["anchors"]},
                              {"box", {0, 0, m["width"].get<int>(), m["height"].get<int>()}}}});
      for (const json& panel : panels) {
        ++figures;
        for (const std::string& c : collisions(panel["anchors"], boxOf(panel["box"]))) {
          ADD_FAILURE() << (path.empty() ? "the default figure" : path) << " at " << size.first
                        << "x" << size.second << ": " << c;
        }
      }
    }
  }
  EXPECT_GE(figures, 48);
}

// Each side's empty share of an image: the rows and columns, from the edge in, with no pixel
// that differs from the background (the corner's) by more than 8 of 255 in any channel.
Eigen::Vector4d emptySides(const image::Image& img) {
  const std::uint8_t* corner = img.pixel(0, 0);
  int left = img.width;
  int right = -1;
  int top = img.height;
  int bottom = -1;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      bool differs = false;
      for (int c = 0; c < 4; ++c) {
        differs = differs || std::abs(int(p[c]) - int(corner[c])) > 8;
      }
      if (differs) {
        left = std::min(left, x);
        right = std::max(right, x);
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
    }
  }
  return Eigen::Vector4d(double(left) / img.width, double(img.width - 1 - right) / img.width,
                         double(top) / img.height, double(img.height - 1 - bottom) / img.height);
}

// --width without --height: the PNG's height follows the figure, so it fills the image with at
// most 8% empty on each side: a single figure at a column's 3.3 in, a grid of panels at a page's
// 7 in (two panels in 3.3 in are as wide as 9-pt labels let them be). The default 4:3 share
// left up to 21% (the default figure 18.8% at each side).
TEST(Fit, PngAtAPhysicalWidthLeavesAtMostEightPercentEmpty) {
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  MeshStore meshes;
  for (const std::string& path : test::galleryScenes(rotviz::test::galleryDir())) {
    Result<SceneFile> file = path.empty() ? Result<SceneFile>(SceneFile{}) : loadSceneFile(path);
    ASSERT_TRUE(file.ok()) << path;
    Overrides overrides;
    overrides.image.widthInches = file->panels.empty() ? 3.3 : 7.0;
    overrides.image.dpi = 100;
    overrides.image.samples = 1;
    Result<ResolvedScene> scene = resolveScene(path.empty() ? nullptr : &*file, overrides, meshes);
    ASSERT_TRUE(scene.ok()) << path << ": " << scene.error().message();
    EXPECT_TRUE(scene->heightFollows);
    const Result<RenderedScene> drawn = renderScene(*scene, *gl.renderer, *gl.context, "fig.png");
    ASSERT_TRUE(drawn.ok()) << path << ": " << drawn.error().message();
    EXPECT_EQ(drawn->image.width,
              static_cast<int>(std::lround(*overrides.image.widthInches * 100)));
    const Eigen::Vector4d empty = emptySides(drawn->image);
    EXPECT_LE(empty.maxCoeff(), 0.08)
        << (path.empty() ? "the default figure" : path) << ": left, right, top, bottom "
        << empty.transpose() << " of " << drawn->image.width << "x" << drawn->image.height;
  }
}

}  // namespace
}  // namespace rotviz

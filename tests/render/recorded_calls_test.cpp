// The record of the calls of a vector page (vector_canvas.hpp), which an SVG is written
// from once its crop is known: each call passed on as it is made, and drawn again in order with
// every point moved by the shift and nothing else changed; a picture kept as it was when drawn.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "vector_canvas.hpp"  // private to rotviz::render

namespace rotviz::render {
namespace {

std::string point(const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << "(" << p.x() << "," << p.y() << ")";
  return out.str();
}

// Writes each call as a line.
class LogCanvas final : public VectorCanvas {
 public:
  std::vector<std::string> lines;

  void polygons(const std::vector<std::vector<Eigen::Vector2d>>& paths,
                const Color& color) override {
    std::string line = "polygons " + std::to_string(color.r);
    for (const auto& path : paths) {
      line += " |";
      for (const Eigen::Vector2d& p : path) {
        line += " " + point(p);
      }
    }
    lines.push_back(line);
  }
  void glyphs(FontStyle style, double sizePt, const std::vector<CanvasGlyph>& run,
              const Color& /*color*/, double haloPt) override {
    std::string line = "glyphs " + std::to_string(static_cast<int>(style)) + " " +
                       std::to_string(sizePt) + " " + std::to_string(haloPt);
    for (const CanvasGlyph& g : run) {
      line += " " + std::to_string(g.glyph) + "@" + point(g.at);
    }
    lines.push_back(line);
  }
  void rectangle(const Eigen::Vector2d& corner, const Eigen::Vector2d& size, const Color& /*c*/,
                 double haloPt) override {
    lines.push_back("rectangle " + point(corner) + " " + point(size) + " " +
                    std::to_string(haloPt));
  }
  void pushClip(const Eigen::Vector2d& corner, const Eigen::Vector2d& size) override {
    lines.push_back("clip " + point(corner) + " " + point(size));
  }
  void popClip() override { lines.emplace_back("pop"); }
  void image(const image::Image& picture, const Eigen::Vector2d& corner, double scale) override {
    lines.push_back("image " + std::to_string(picture.width) + "x" +
                    std::to_string(picture.height) + " red " + std::to_string(picture.rgba[0]) +
                    " " + point(corner) + " " + std::to_string(scale));
  }
};

TEST(RecordedCalls, PassEachCallOnAndDrawThemAgainMoved) {
  LogCanvas first;
  RecordedCalls recorded(first);
  VectorCanvas& calls = recorded.canvas();
  image::Image picture(2, 1);
  picture.rgba[0] = 200;
  calls.pushClip({1.0, 2.0}, {30.0, 40.0});
  calls.polygons({{{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}}, {{1.0, 1.0}, {2.0, 1.0}, {2.0, 2.0}}},
                 Color{0.5f, 0.0f, 0.0f, 1.0f});
  calls.glyphs(FontStyle::Italic, 12.0, {{7, {5.0, 6.0}}, {8, {11.0, 6.0}}}, Color{}, 1.5);
  calls.rectangle({3.0, 4.0}, {5.0, 6.0}, Color{}, 0.0);
  calls.image(picture, {9.0, 10.0}, 0.24);
  calls.popClip();
  picture.rgba[0] = 0;  // after the call: the copy drawn again is the picture as it was drawn
  const std::vector<std::string> passed = {
      "clip (1,2) (30,40)",
      "polygons 0.500000 | (0,0) (4,0) (4,3) | (1,1) (2,1) (2,2)",
      "glyphs 1 12.000000 1.500000 7@(5,6) 8@(11,6)",
      "rectangle (3,4) (5,6) 0.000000",
      "image 2x1 red 200 (9,10) 0.240000",
      "pop"};
  EXPECT_EQ(first.lines, passed);

  LogCanvas again;
  recorded.replay(again, {10.0, -2.0});
  const std::vector<std::string> moved = {
      "clip (11,0) (30,40)",
      "polygons 0.500000 | (10,-2) (14,-2) (14,1) | (11,-1) (12,-1) (12,0)",
      "glyphs 1 12.000000 1.500000 7@(15,4) 8@(21,4)",
      "rectangle (13,2) (5,6) 0.000000",
      "image 2x1 red 200 (19,8) 0.240000",
      "pop"};
  EXPECT_EQ(again.lines, moved);
}

}  // namespace
}  // namespace rotviz::render

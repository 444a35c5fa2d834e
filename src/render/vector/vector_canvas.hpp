// What a vector page is drawn on (private to rotviz::render): filled polygons (the lines too),
// label glyphs, rectangles, clips and images, in the page's points (x right, y down). Two
// canvases draw them: Cairo's (the PDF, and the recording a page is measured and cropped by),
// and rotviz's own SVG writer, which writes each call as an SVG element itself (the glyphs as
// outlines from FreeType, one <defs> entry a glyph) rather than rewriting the text that some
// version of Cairo wrote.
#pragma once

#include <cairo.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/markup.hpp"

namespace rotviz::render {

// A glyph of the label fonts at its pen position on the baseline, in points.
struct CanvasGlyph {
  unsigned glyph = 0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

class VectorCanvas {
 public:
  VectorCanvas() = default;
  VectorCanvas(const VectorCanvas&) = delete;
  VectorCanvas& operator=(const VectorCanvas&) = delete;
  virtual ~VectorCanvas() = default;

  // Polygons filled in `color` as one shape (non-zero winding, each turned the same way, so that
  // where they overlap they are filled once): neighbours of one colour without seams between
  // them. Nothing of a figure is stroked: PDF viewers draw a stroke thinner than a pixel a pixel
  // wide, which would thicken thin lines and seams; the caller fills the shapes it wants.
  virtual void polygons(const std::vector<std::vector<Eigen::Vector2d>>& paths,
                        const Color& color) = 0;
  // Glyphs of the label font of `style` at `sizePt` (its em): filled, or with `haloPt` > 0 their
  // outlines stroked that wide.
  virtual void glyphs(FontStyle style, double sizePt, const std::vector<CanvasGlyph>& run,
                      const Color& color, double haloPt) = 0;
  // An axis-aligned rectangle: filled, or with `haloPt` > 0 stroked that wide.
  virtual void rectangle(const Eigen::Vector2d& corner, const Eigen::Vector2d& size,
                         const Color& color, double haloPt) = 0;
  // What is drawn until the matching popClip is cut to the rectangle (clips nest).
  virtual void pushClip(const Eigen::Vector2d& corner, const Eigen::Vector2d& size) = 0;
  virtual void popClip() = 0;
  // A picture whose pixels are `scale` points wide, its top left corner at `corner`.
  virtual void image(const image::Image& picture, const Eigen::Vector2d& corner, double scale) = 0;
};

// Whether the label fonts can be read (FreeType); else why not.
Result<void> labelFontsLoaded();

// Draws through a Cairo context the caller owns.
std::unique_ptr<VectorCanvas> cairoCanvas(cairo_t* cr);

// The calls of a page, each passed on to another canvas as it is made and kept, so that the
// page can be drawn again on a third, moved: the SVG is written once the crop is known, from
// the calls that measured it, without ordering the figure's surfaces a second time.
class RecordedCalls {
 public:
  // `to` is drawn on only while the calls are made.
  explicit RecordedCalls(VectorCanvas& to);
  ~RecordedCalls();
  RecordedCalls(const RecordedCalls&) = delete;
  RecordedCalls& operator=(const RecordedCalls&) = delete;

  // What to draw on: each call goes to `to` and is kept.
  VectorCanvas& canvas();
  // Every call kept, in order, on `other`, each point moved by `shift` points.
  void replay(VectorCanvas& other, const Eigen::Vector2d& shift) const;

 private:
  class Recorder;
  std::unique_ptr<Recorder> recorder_;
};

// Writes an SVG page of `widthPt` × `heightPt` points (its width and height in pt, its viewBox
// in points): each run of polygons of one colour a <path> whose style is a class of one style
// sheet, coordinates to 1/100 point, each glyph once in <defs> in font units and then <use>d.
class SvgCanvas final : public VectorCanvas {
 public:
  SvgCanvas(double widthPt, double heightPt);
  ~SvgCanvas() override;

  void polygons(const std::vector<std::vector<Eigen::Vector2d>>& paths,
                const Color& color) override;
  void glyphs(FontStyle style, double sizePt, const std::vector<CanvasGlyph>& run,
              const Color& color, double haloPt) override;
  void rectangle(const Eigen::Vector2d& corner, const Eigen::Vector2d& size, const Color& color,
                 double haloPt) override;
  void pushClip(const Eigen::Vector2d& corner, const Eigen::Vector2d& size) override;
  void popClip() override;
  void image(const image::Image& picture, const Eigen::Vector2d& corner, double scale) override;

  // The whole document, `comment` (when not empty) as an XML comment after its declaration.
  [[nodiscard]] std::string finish(const std::string& comment) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rotviz::render

#include "vector_canvas.hpp"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <variant>

#include "rotviz/base/base64.hpp"
#include "text.hpp"

namespace rotviz::render {
namespace {

// The label fonts as FreeType faces, and as Cairo's faces made of them, once for the process.
struct LabelFonts {
  FT_Library library = nullptr;
  std::array<FT_Face, 3> faces{};  // by FontStyle
  std::array<cairo_font_face_t*, 3> cairoFaces{};
  Result<void> loaded;
};

const LabelFonts& labelFonts() {
  static const LabelFonts* fonts = [] {
    auto* f = new LabelFonts();  // kept for the process: Cairo's font caches refer to it
    if (FT_Init_FreeType(&f->library) != 0) {
      f->loaded = Error{"FreeType cannot start"};
      return f;
    }
    for (std::size_t style = 0; style < f->faces.size(); ++style) {
      const std::string_view file = labelFontFile(static_cast<FontStyle>(style));
      if (FT_New_Memory_Face(f->library, reinterpret_cast<const FT_Byte*>(file.data()),
                             static_cast<FT_Long>(file.size()), 0, &f->faces[style]) != 0) {
        f->loaded = Error{"FreeType cannot read the embedded label font"};
        return f;
      }
      f->cairoFaces[style] = cairo_ft_font_face_create_for_ft_face(f->faces[style], 0);
    }
    return f;
  }();
  return *fonts;
}

// Colours to the PNG's 8 bits a channel: as exact as the image, and shorter in the file.
std::array<int, 4> bytesOf(const Color& c) {
  const auto byte = [](float v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return {byte(c.r), byte(c.g), byte(c.b), byte(c.a)};
}

// Twice the signed area of a polygon (its turn: positive one way, negative the other).
double signedArea(const std::vector<Eigen::Vector2d>& points) {
  double area = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

class CairoCanvas final : public VectorCanvas {
 public:
  explicit CairoCanvas(cairo_t* cr) : cr_(cr) {
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
  }

  void polygons(const std::vector<std::vector<Eigen::Vector2d>>& paths,
                const Color& color) override {
    setColor(color);
    cairo_new_path(cr_);
    for (const std::vector<Eigen::Vector2d>& points : paths) {
      if (points.size() < 3) {
        continue;
      }
      const bool turn = signedArea(points) < 0.0;
      for (std::size_t k = 0; k < points.size(); ++k) {
        // To 1/100 pt, as the SVG's: Cairo writes what it is given to 1/1000.
        const Eigen::Vector2d p =
            (points[turn ? points.size() - 1 - k : k] * 100.0).array().round() / 100.0;
        if (k == 0) {
          cairo_move_to(cr_, p.x(), p.y());
        } else {
          cairo_line_to(cr_, p.x(), p.y());
        }
      }
    }
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
    cairo_fill(cr_);
  }

  void glyphs(FontStyle style, double sizePt, const std::vector<CanvasGlyph>& run,
              const Color& color, double haloPt) override {
    std::vector<cairo_glyph_t> glyphs;
    glyphs.reserve(run.size());
    for (const CanvasGlyph& g : run) {
      glyphs.push_back(cairo_glyph_t{g.glyph, g.at.x(), g.at.y()});
    }
    setColor(color);
    cairo_set_font_face(cr_, labelFonts().cairoFaces[static_cast<std::size_t>(style)]);
    cairo_set_font_size(cr_, sizePt);
    if (haloPt > 0.0) {
      cairo_new_path(cr_);
      cairo_glyph_path(cr_, glyphs.data(), static_cast<int>(glyphs.size()));
      cairo_set_line_width(cr_, haloPt);
      cairo_stroke(cr_);
    } else {
      cairo_show_glyphs(cr_, glyphs.data(), static_cast<int>(glyphs.size()));
    }
  }

  void rectangle(const Eigen::Vector2d& corner, const Eigen::Vector2d& size, const Color& color,
                 double haloPt) override {
    setColor(color);
    cairo_new_path(cr_);
    cairo_rectangle(cr_, corner.x(), corner.y(), size.x(), size.y());
    if (haloPt > 0.0) {
      cairo_set_line_width(cr_, haloPt);
      cairo_stroke(cr_);
    } else {
      cairo_fill(cr_);
    }
  }

  void pushClip(const Eigen::Vector2d& corner, const Eigen::Vector2d& size) override {
    cairo_save(cr_);
    cairo_new_path(cr_);
    cairo_rectangle(cr_, corner.x(), corner.y(), size.x(), size.y());
    cairo_clip(cr_);
  }

  void popClip() override { cairo_restore(cr_); }

  void image(const image::Image& picture, const Eigen::Vector2d& corner, double scale) override {
    cairo_surface_t* surface =
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, picture.width, picture.height);
    cairo_surface_flush(surface);
    unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int y = 0; y < picture.height; ++y) {
      auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      for (int x = 0; x < picture.width; ++x) {
        const std::uint8_t* p = picture.pixel(x, y);
        const std::uint32_t a = p[3];
        const auto pre = [&](std::uint8_t c) { return (c * a + 127) / 255; };
        row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
      }
    }
    cairo_surface_mark_dirty(surface);
    cairo_save(cr_);
    cairo_translate(cr_, corner.x(), corner.y());
    cairo_scale(cr_, scale, scale);
    cairo_set_source_surface(cr_, surface, 0.0, 0.0);
    cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_GOOD);
    cairo_paint(cr_);
    cairo_restore(cr_);
    cairo_surface_destroy(surface);
  }

 private:
  void setColor(const Color& c) {
    const std::array<int, 4> b = bytesOf(c);
    cairo_set_source_rgba(cr_, b[0] / 255.0, b[1] / 255.0, b[2] / 255.0, b[3] / 255.0);
  }

  cairo_t* cr_;
};

// A number as the SVG writes it: at most `decimals` decimals, no trailing zeros, no "-0".
std::string number(double v, int decimals = 2) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  std::string out = text;
  if (out.find('.') != std::string::npos) {
    out.erase(out.find_last_not_of('0') + 1);
    if (out.back() == '.') {
      out.pop_back();
    }
  }
  return out == "-0" ? "0" : out;
}

std::string hex(const Color& c) {
  static constexpr std::string_view kDigits = "0123456789abcdef";
  const std::array<int, 4> b = bytesOf(c);
  std::string out = "#";
  for (int k = 0; k < 3; ++k) {
    out += kDigits[static_cast<std::size_t>(b[k] >> 4)];
    out += kDigits[static_cast<std::size_t>(b[k] & 15)];
  }
  return out;
}

// "fill-opacity:0.5" and the like for a colour that is not opaque; empty for one that is.
std::string opacity(const char* property, const Color& c) {
  const int alpha = bytesOf(c)[3];
  return alpha == 255 ? std::string()
                      : std::string(";") + property + ":" + number(alpha / 255.0, 4);
}

// A glyph's outline in font units (y up), as SVG path data.
std::string glyphPath(FT_Face face, unsigned glyph) {
  if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0 ||
      face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
    return {};
  }
  struct Path {
    std::string d;
    bool open = false;
    void point(const FT_Vector* v) {
      d += number(static_cast<double>(v->x), 0) + " " + number(static_cast<double>(v->y), 0);
    }
  } path;
  FT_Outline_Funcs funcs{};
  funcs.move_to = [](const FT_Vector* to, void* user) {
    auto* p = static_cast<Path*>(user);
    p->d += p->open ? "ZM" : "M";
    p->open = true;
    p->point(to);
    return 0;
  };
  funcs.line_to = [](const FT_Vector* to, void* user) {
    auto* p = static_cast<Path*>(user);
    p->d += "L";
    p->point(to);
    return 0;
  };
  funcs.conic_to = [](const FT_Vector* control, const FT_Vector* to, void* user) {
    auto* p = static_cast<Path*>(user);
    p->d += "Q";
    p->point(control);
    p->d += " ";
    p->point(to);
    return 0;
  };
  funcs.cubic_to = [](const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto* p = static_cast<Path*>(user);
    p->d += "C";
    p->point(c1);
    p->d += " ";
    p->point(c2);
    p->d += " ";
    p->point(to);
    return 0;
  };
  if (FT_Outline_Decompose(&face->glyph->outline, &funcs, &path) != 0) {
    return {};
  }
  if (path.open) {
    path.d += "Z";
  }
  return path.d;
}

}  // namespace

Result<void> labelFontsLoaded() {
  return labelFonts().loaded;
}

std::unique_ptr<VectorCanvas> cairoCanvas(cairo_t* cr) {
  return std::make_unique<CairoCanvas>(cr);
}

class RecordedCalls::Recorder final : public VectorCanvas {
 public:
  explicit Recorder(VectorCanvas& to) : to_(to) {}

  void polygons(const std::vector<std::vector<Eigen::Vector2d>>& paths,
                const Color& color) override {
    to_.polygons(paths, color);
    calls_.emplace_back(Polygons{paths, color});
  }
  void glyphs(FontStyle style, double sizePt, const std::vector<CanvasGlyph>& run,
              const Color& color, double haloPt) override {
    to_.glyphs(style, sizePt, run, color, haloPt);
    calls_.emplace_back(Glyphs{style, sizePt, run, color, haloPt});
  }
  void rectangle(const Eigen::Vector2d& corner, const Eigen::Vector2d& size, const Color& color,
                 double haloPt) override {
    to_.rectangle(corner, size, color, haloPt);
    calls_.emplace_back(Rectangle{corner, size, color, haloPt});
  }
  void pushClip(const Eigen::Vector2d& corner, const Eigen::Vector2d& size) override {
    to_.pushClip(corner, size);
    calls_.emplace_back(PushClip{corner, size});
  }
  void popClip() override {
    to_.popClip();
    calls_.emplace_back(PopClip{});
  }
  void image(const image::Image& picture, const Eigen::Vector2d& corner, double scale) override {
    to_.image(picture, corner, scale);
    // A copy: the caller's picture may be gone when the calls are drawn again.
    calls_.emplace_back(Picture{std::make_shared<const image::Image>(picture), corner, scale});
  }

  void replay(VectorCanvas& canvas, const Eigen::Vector2d& shift) const {
    const auto moved = [&shift](std::vector<std::vector<Eigen::Vector2d>> paths) {
      for (std::vector<Eigen::Vector2d>& path : paths) {
        for (Eigen::Vector2d& point : path) {
          point += shift;
        }
      }
      return paths;
    };
    for (const Call& call : calls_) {
      if (const auto* p = std::get_if<Polygons>(&call)) {
        canvas.polygons(moved(p->paths), p->color);
      } else if (const auto* g = std::get_if<Glyphs>(&call)) {
        std::vector<CanvasGlyph> run = g->run;
        for (CanvasGlyph& glyph : run) {
          glyph.at += shift;
        }
        canvas.glyphs(g->style, g->sizePt, run, g->color, g->haloPt);
      } else if (const auto* r = std::get_if<Rectangle>(&call)) {
        canvas.rectangle(r->corner + shift, r->size, r->color, r->haloPt);
      } else if (const auto* c = std::get_if<PushClip>(&call)) {
        canvas.pushClip(c->corner + shift, c->size);
      } else if (std::holds_alternative<PopClip>(call)) {
        canvas.popClip();
      } else if (const auto* i = std::get_if<Picture>(&call)) {
        canvas.image(*i->picture, i->corner + shift, i->scale);
      }
    }
  }

 private:
  struct Polygons {
    std::vector<std::vector<Eigen::Vector2d>> paths;
    Color color;
  };
  struct Glyphs {
    FontStyle style;
    double sizePt;
    std::vector<CanvasGlyph> run;
    Color color;
    double haloPt;
  };
  struct Rectangle {
    Eigen::Vector2d corner;
    Eigen::Vector2d size;
    Color color;
    double haloPt;
  };
  struct PushClip {
    Eigen::Vector2d corner;
    Eigen::Vector2d size;
  };
  struct PopClip {};
  struct Picture {
    std::shared_ptr<const image::Image> picture;
    Eigen::Vector2d corner;
    double scale;
  };
  using Call = std::variant<Polygons, Glyphs, Rectangle, PushClip, PopClip, Picture>;

  VectorCanvas& to_;
  std::vector<Call> calls_;
};

RecordedCalls::RecordedCalls(VectorCanvas& to) : recorder_(std::make_unique<Recorder>(to)) {}
RecordedCalls::~RecordedCalls() = default;

VectorCanvas& RecordedCalls::canvas() {
  return *recorder_;
}

void RecordedCalls::replay(VectorCanvas& other, const Eigen::Vector2d& shift) const {
  recorder_->replay(other, shift);
}

struct SvgCanvas::State {
  double width = 0.0;
  double height = 0.0;
  std::string body;
  std::string defs;
  std::map<std::string, std::string> classes;                // style -> class name
  std::map<std::pair<int, unsigned>, std::string> glyphIds;  // (style, glyph) -> id
  int clips = 0;

  // The class of a style, made the first time it is used.
  const std::string& classOf(const std::string& style) {
    const auto [at, fresh] = classes.emplace(style, std::string());
    if (fresh) {
      at->second = "c" + std::to_string(classes.size() - 1);
    }
    return at->second;
  }

  static std::string point(const Eigen::Vector2d& p) { return number(p.x()) + " " + number(p.y()); }
};

SvgCanvas::SvgCanvas(double widthPt, double heightPt) : state_(std::make_unique<State>()) {
  state_->width = widthPt;
  state_->height = heightPt;
}

SvgCanvas::~SvgCanvas() = default;

void SvgCanvas::polygons(const std::vector<std::vector<Eigen::Vector2d>>& paths,
                         const Color& color) {
  std::string d;
  for (const std::vector<Eigen::Vector2d>& points : paths) {
    if (points.size() < 3) {
      continue;
    }
    const bool turn = signedArea(points) < 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      d += (k == 0 ? "M" : "L") + State::point(points[turn ? points.size() - 1 - k : k]);
    }
    d += "Z";
  }
  if (d.empty()) {
    return;
  }
  const std::string style = "fill:" + hex(color) + opacity("fill-opacity", color);
  state_->body += "<path class=\"" + state_->classOf(style) + "\" d=\"" + d + "\"/>\n";
}

void SvgCanvas::glyphs(FontStyle style, double sizePt, const std::vector<CanvasGlyph>& run,
                       const Color& color, double haloPt) {
  const FT_Face face = labelFonts().faces[static_cast<std::size_t>(style)];
  if (face == nullptr || run.empty()) {
    return;
  }
  const double k = sizePt / face->units_per_EM;  // points a font unit
  std::string look = haloPt > 0.0
                         ? "fill:none;stroke:" + hex(color) + opacity("stroke-opacity", color) +
                               ";stroke-width:" + number(haloPt / k, 1) + ";stroke-linejoin:round"
                         : "fill:" + hex(color) + opacity("fill-opacity", color);
  std::string uses;
  for (const CanvasGlyph& g : run) {
    const auto key = std::make_pair(static_cast<int>(style), g.glyph);
    auto at = state_->glyphIds.find(key);
    if (at == state_->glyphIds.end()) {
      const std::string id =
          "g" + std::to_string(static_cast<int>(style)) + "-" + std::to_string(g.glyph);
      state_->defs += "<path id=\"" + id + "\" d=\"" + glyphPath(face, g.glyph) + "\"/>\n";
      at = state_->glyphIds.emplace(key, id).first;
    }
    uses += "<use xlink:href=\"#" + at->second + "\" transform=\"matrix(" + number(k, 6) + " 0 0 " +
            number(-k, 6) + " " + number(g.at.x()) + " " + number(g.at.y()) + ")\"/>\n";
  }
  state_->body += "<g class=\"" + state_->classOf(look) + "\">\n" + uses + "</g>\n";
}

void SvgCanvas::rectangle(const Eigen::Vector2d& corner, const Eigen::Vector2d& size,
                          const Color& color, double haloPt) {
  const std::string style =
      haloPt > 0.0 ? "fill:none;stroke:" + hex(color) + opacity("stroke-opacity", color) +
                         ";stroke-width:" + number(haloPt, 3) + ";stroke-linejoin:round"
                   : "fill:" + hex(color) + opacity("fill-opacity", color);
  state_->body += "<rect class=\"" + state_->classOf(style) + "\" x=\"" + number(corner.x()) +
                  "\" y=\"" + number(corner.y()) + "\" width=\"" + number(size.x()) +
                  "\" height=\"" + number(size.y()) + "\"/>\n";
}

void SvgCanvas::pushClip(const Eigen::Vector2d& corner, const Eigen::Vector2d& size) {
  const std::string id = "clip" + std::to_string(state_->clips++);
  state_->defs += "<clipPath id=\"" + id + "\"><rect x=\"" + number(corner.x()) + "\" y=\"" +
                  number(corner.y()) + "\" width=\"" + number(size.x()) + "\" height=\"" +
                  number(size.y()) + "\"/></clipPath>\n";
  state_->body += "<g clip-path=\"url(#" + id + ")\">\n";
}

void SvgCanvas::popClip() {
  state_->body += "</g>\n";
}

void SvgCanvas::image(const image::Image& picture, const Eigen::Vector2d& corner, double scale) {
  const std::vector<std::uint8_t> png = image::encodePng(picture, image::PngCompression::Default);
  state_->body +=
      "<image x=\"0\" y=\"0\" width=\"" + std::to_string(picture.width) + "\" height=\"" +
      std::to_string(picture.height) + "\" preserveAspectRatio=\"none\" transform=\"matrix(" +
      number(scale, 6) + " 0 0 " + number(scale, 6) + " " + number(corner.x()) + " " +
      number(corner.y()) + ")\" xlink:href=\"data:image/png;base64," +
      base64(std::string_view(reinterpret_cast<const char*>(png.data()), png.size())) + "\"/>\n";
}

std::string SvgCanvas::finish(const std::string& comment) const {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  if (!comment.empty()) {
    out += "<!-- " + comment + " -->\n";
  }
  out +=
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "width=\"" +
      number(state_->width) + "pt\" height=\"" + number(state_->height) + "pt\" viewBox=\"0 0 " +
      number(state_->width) + " " + number(state_->height) + "\">\n";
  std::vector<std::pair<std::string, std::string>> sheet(state_->classes.begin(),
                                                         state_->classes.end());
  if (!sheet.empty()) {
    out += "<style>\n";
    for (const auto& [style, name] : sheet) {
      out += "." + name + "{" + style + "}\n";
    }
    out += "</style>\n";
  }
  if (!state_->defs.empty()) {
    out += "<defs>\n" + state_->defs + "</defs>\n";
  }
  out += state_->body;
  out += "</svg>\n";
  return out;
}

}  // namespace rotviz::render

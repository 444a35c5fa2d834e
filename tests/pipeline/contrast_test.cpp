// Contrast, measured from the pixels as a reader of the figure sees them: every label, every
// vector and every arc of the default figure and of each gallery scene against what lies behind it,
// as the WCAG contrast ratio (L1 + 0.05) / (L2 + 0.05) of relative luminances. What lies behind an
// item is the same figure drawn without it (the item made fully transparent: the framing and the
// labels' places stay), so each pixel is compared with itself.
//
// - A label: the ratio of its glyphs' cores, the 90th percentile over the pixels it changes,
//   against its halo (the rim in the background's colour that each label is drawn on).
// - A vector: its length cut into parts; a part's ratio is that of its strongest pixel (the
//   shaft's core). A vector's ratio is the median over its parts (the parts hidden behind an
//   opaque body or inside another vector are drawn faint on purpose, or not at all); v_f's is
//   the least over its parts but the first (at the origin, where the figure's vectors start and
//   cover one another) and those inside another vector: the vector the figure is about is
//   visible over its whole length, inside its own body too.
// - An arc (an angle's, a mirror drop's): as a vector, its parts along its angle, the median
//   over those that no body hides and no other arc runs beside (within 6 pixels).
//
// The bars: 4.5:1 in greyscale (Rec. 601 luma of the sRGB values, as a printer or a greyscale
// conversion makes it) for the `print` theme, 3:1 in colour for `document` and `dark`. Faint
// items (alpha < 1: a composition's factor axes) are context on purpose and not held to the bar.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../render/gl_environment.hpp"
#include "../support/gallery.hpp"
#include "../support/manifest.hpp"
#include "../support/paths.hpp"
#include "rotviz/core/orthogonal.hpp"
#include "rotviz/pipeline/panels.hpp"
#include "rotviz/pipeline/render_scene.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;

double linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The relative luminance of pixel i of the image, in colour or in greyscale.
double luminance(const image::Image& image, std::size_t i, bool greyscale) {
  const double r = image.rgba[i * 4] / 255.0;
  const double g = image.rgba[i * 4 + 1] / 255.0;
  const double b = image.rgba[i * 4 + 2] / 255.0;
  if (greyscale) {
    return linear(0.299 * r + 0.587 * g + 0.114 * b);
  }
  return 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
}

double ratio(double a, double b) {
  return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05);
}

bool differs(const image::Image& a, const image::Image& b, std::size_t i) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(a.rgba[i * 4 + c] - b.rgba[i * 4 + c]) > 6) {
      return true;
    }
  }
  return false;
}

Eigen::Vector2d project(const render::RenderedImage& r, const Eigen::Vector3d& p) {
  return test::pixelOf(r.view, r.projection, p, r.image.width, r.image.height);
}

// The least distance between the segments pq and ab, and the parameter along pq where it is.
std::pair<double, double> segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                          const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = q - p;
  const Eigen::Vector3d v = b - a;
  const Eigen::Vector3d w = p - a;
  const double uu = u.dot(u);
  const double uv = u.dot(v);
  const double vv = v.dot(v);
  const double uw = u.dot(w);
  const double vw = v.dot(w);
  const double den = uu * vv - uv * uv;
  double s = den > 1e-14 ? std::clamp((uv * vw - vv * uw) / den, 0.0, 1.0) : 0.0;
  double t = vv > 0.0 ? std::clamp((uv * s + vw) / vv, 0.0, 1.0) : 0.0;
  s = uu > 0.0 ? std::clamp((uv * t - uw) / uu, 0.0, 1.0) : 0.0;
  return {(p + s * u - (a + t * v)).norm(), s};
}

// Whether something opaque of the figure lies between the eye and `point`, farther than
// `margin` in front of it (a vector lying on a body's face is not hidden by it): another vector
// (arrow `self` is the one measured), or, with `bodies`, a body.
bool hiddenByBody(const Figure& figure, const Eigen::Vector3d& eye, const Eigen::Vector3d& point,
                  double margin, std::size_t self, bool bodies) {
  const Eigen::Vector3d d = point - eye;
  const double reach = d.norm() - margin;
  const Eigen::Vector3d dir = d.normalized();
  for (std::size_t k = 0; k < figure.arrows.size(); ++k) {
    const Arrow& other = figure.arrows[k];
    if (k == self) {
      continue;
    }
    const auto [distance, s] = segmentDistance(eye, point, other.from, other.to);
    const double inside = segmentDistance(point, point, other.from, other.to).first;
    if ((distance < other.shaftRadius && s * d.norm() < reach) || inside < other.shaftRadius) {
      return true;
    }
  }
  if (!bodies) {
    return false;
  }
  for (const MeshInstance& m : figure.meshes) {
    if (m.color.a < 1.0f || !m.mesh) {
      continue;
    }
    const std::vector<std::uint32_t>& index = m.mesh->indices;
    for (std::size_t k = 0; k + 2 < index.size(); k += 3) {
      // Möller and Trumbore's ray-triangle test.
      const Eigen::Vector3d a = m.transform * m.mesh->positions[index[k]].cast<double>();
      const Eigen::Vector3d b = m.transform * m.mesh->positions[index[k + 1]].cast<double>();
      const Eigen::Vector3d c = m.transform * m.mesh->positions[index[k + 2]].cast<double>();
      const Eigen::Vector3d e1 = b - a;
      const Eigen::Vector3d e2 = c - a;
      const Eigen::Vector3d p = dir.cross(e2);
      const double det = e1.dot(p);
      if (std::abs(det) < 1e-12) {
        continue;
      }
      const Eigen::Vector3d t0 = eye - a;
      const double u = t0.dot(p) / det;
      const Eigen::Vector3d q = t0.cross(e1);
      const double v = dir.dot(q) / det;
      const double t = e2.dot(q) / det;
      if (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0 && t < reach) {
        return true;
      }
    }
  }
  return false;
}

struct Measured {
  std::string what;
  double ratio = 0.0;
  bool held = true;  // held to the bar (not faint)
};

struct Report {
  std::vector<Measured> labels;
  std::vector<Measured> vectors;
  std::vector<Measured> arcs;
  std::vector<double> finalVector;  // v_f's ratio in each figure that has one
};

double percentile(std::vector<double> values, double q) {
  if (values.empty()) {
    return 1.0;
  }
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

// The ratios of one figure's labels and vectors, drawn with `options`.
void measureFigure(const Figure& figure, const render::RenderOptions& options, bool greyscale,
                   const std::string& where, Report& report) {
  render::Renderer& renderer = *render::test::glEnvironment().renderer;
  const Result<render::RenderedImage> drawn = renderer.render(figure, options);
  ASSERT_TRUE(drawn.ok()) << where << ": " << drawn.error().message();
  const image::Image& with = drawn->image;
  const auto width = static_cast<std::size_t>(with.width);

  // The labels: all of them left out at once (they never overlap). What lies behind a label's
  // glyphs is its halo where it has one (the glyphs drawn in the halo's colour), else what the
  // figure has there.
  Figure bare = figure;
  for (Label& label : bare.labels) {
    if (label.halo.a > 0.0f) {
      label.color = label.halo;
    } else {
      label.drawn = false;
    }
  }
  const Result<render::RenderedImage> unlabelled = renderer.render(bare, options);
  ASSERT_TRUE(unlabelled.ok());

  for (const Label& label : figure.labels) {
    const auto anchor = drawn->anchors.find(label.name);
    if (!label.drawn || anchor == drawn->anchors.end() || !anchor->second.textBox) {
      continue;
    }
    const Eigen::Vector4d box = *anchor->second.textBox;
    std::vector<double> ink;
    const int x0 = std::max(0, static_cast<int>(box[0]));
    const int y0 = std::max(0, static_cast<int>(box[1]));
    const int x1 = std::min(with.width, static_cast<int>(box[0] + box[2]) + 1);
    const int y1 = std::min(with.height, static_cast<int>(box[1] + box[3]) + 1);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
        if (differs(with, unlabelled->image, i)) {
          ink.push_back(
              ratio(luminance(with, i, greyscale), luminance(unlabelled->image, i, greyscale)));
        }
      }
    }
    if (!ink.empty()) {
      report.labels.push_back(
          {where + ": label " + label.text, percentile(ink, 0.9), label.color.a >= 1.0f});
    }
  }

  // The vectors, one at a time.
  const Eigen::Vector3d eye = (drawn->view.inverse() * Eigen::Vector4d(0, 0, 0, 1)).head<3>();
  for (std::size_t k = 0; k < figure.arrows.size(); ++k) {
    const Arrow& arrow = figure.arrows[k];
    Figure without = figure;
    without.arrows[k].color.a = 0.0f;
    const Result<render::RenderedImage> behind = renderer.render(without, options);
    ASSERT_TRUE(behind.ok());
    bool coincides = false;  // with a vector drawn after it, which covers it
    for (std::size_t j = k + 1; j < figure.arrows.size(); ++j) {
      coincides = coincides || ((figure.arrows[j].from - arrow.from).norm() < 1e-9 &&
                                (figure.arrows[j].to - arrow.to).norm() < 1e-9);
    }
    if (coincides) {
      continue;
    }
    const Eigen::Vector2d a = project(*drawn, arrow.from);
    const Eigen::Vector2d b = project(*drawn, arrow.to);
    const double length = (b - a).norm();
    const int parts = std::clamp(static_cast<int>(length / 8.0), 1, 16);
    std::vector<double> best(static_cast<std::size_t>(parts), 1.0);
    for (int y = 0; y < with.height; ++y) {
      for (int x = 0; x < with.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
        if (!differs(with, behind->image, i)) {
          continue;
        }
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        const double s =
            length > 0.0 ? std::clamp((p - a).dot(b - a) / (length * length), 0.0, 0.999) : 0.0;
        auto& part = best[static_cast<std::size_t>(s * parts)];
        part = std::max(
            part, ratio(luminance(with, i, greyscale), luminance(behind->image, i, greyscale)));
      }
    }
    const bool isFinal = arrow.emphasised;
    // What the reader sees of it: all of v_f (shown through its body), the parts of the others
    // that no opaque body hides (those are drawn faint on purpose).
    std::vector<double> seen;
    for (int j = isFinal && parts > 1 ? 1 : 0; j < parts; ++j) {
      const Eigen::Vector3d at = arrow.from + (arrow.to - arrow.from) * ((j + 0.5) / parts);
      if (!hiddenByBody(figure, eye, at, 3.0 * arrow.shaftRadius, k, !isFinal)) {
        seen.push_back(best[static_cast<std::size_t>(j)]);
      }
    }
    if (seen.empty()) {
      continue;
    }
    char name[96];
    std::snprintf(name, sizeof name, "vector to (%.2f, %.2f, %.2f)", arrow.to.x(), arrow.to.y(),
                  arrow.to.z());
    const double value =
        isFinal ? *std::min_element(seen.begin(), seen.end()) : percentile(seen, 0.5);
    report.vectors.push_back({where + ": " + (isFinal ? std::string("v_f") : std::string(name)),
                              value, arrow.color.a >= 1.0f});
    if (isFinal) {
      report.finalVector.push_back(value);
    }
  }

  // The arcs, one at a time, as the vectors: cut into parts along their angle, each part the
  // ratio of its strongest pixel, the arc the median over the parts no opaque body hides.
  for (std::size_t k = 0; k < figure.arcs.size(); ++k) {
    const Arc& arc = figure.arcs[k];
    Figure without = figure;
    without.arcs[k].color.a = 0.0f;
    const Result<render::RenderedImage> behind = renderer.render(without, options);
    ASSERT_TRUE(behind.ok());
    constexpr int kParts = 12;
    std::vector<Eigen::Vector3d> along;   // the middle of each part, in the world
    std::vector<Eigen::Vector2d> seenAt;  // and in pixels
    for (int j = 0; j < kParts; ++j) {
      along.push_back(arc.center + rodrigues(1, arc.axis, arc.angleRad * (j + 0.5) / kParts) *
                                       (arc.start - arc.center));
      seenAt.push_back(project(*drawn, along.back()));
    }
    std::vector<double> best(kParts, 1.0);
    for (int y = 0; y < with.height; ++y) {
      for (int x = 0; x < with.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
        if (!differs(with, behind->image, i)) {
          continue;
        }
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        std::size_t nearest = 0;
        for (std::size_t j = 1; j < seenAt.size(); ++j) {
          if ((seenAt[j] - p).norm() < (seenAt[nearest] - p).norm()) {
            nearest = j;
          }
        }
        best[nearest] = std::max(best[nearest], ratio(luminance(with, i, greyscale),
                                                      luminance(behind->image, i, greyscale)));
      }
    }
    // Where another arc runs beside it (a composition's steps end where the next begins), what
    // lies behind it is that arc.
    std::vector<Eigen::Vector2d> others;
    for (std::size_t m = 0; m < figure.arcs.size(); ++m) {
      const Arc& other = figure.arcs[m];
      for (int j = 0; m != k && j <= 64; ++j) {
        others.push_back(
            project(*drawn, other.center + rodrigues(1, other.axis, other.angleRad * j / 64.0) *
                                               (other.start - other.center)));
      }
    }
    const auto besideAnother = [&](const Eigen::Vector2d& p) {
      return std::any_of(others.begin(), others.end(),
                         [&](const Eigen::Vector2d& q) { return (q - p).norm() < 6.0; });
    };
    std::vector<double> seen;
    for (int j = 0; j < kParts; ++j) {
      if (!besideAnother(seenAt[static_cast<std::size_t>(j)]) &&
          !hiddenByBody(figure, eye, along[static_cast<std::size_t>(j)], 3.0 * arc.tubeRadius,
                        figure.arrows.size(), true)) {
        seen.push_back(best[static_cast<std::size_t>(j)]);
      }
    }
    if (!seen.empty()) {
      char name[96];
      std::snprintf(name, sizeof name, "arc of %.1f° about (%.2f, %.2f, %.2f)",
                    arc.angleRad * 180.0 / 3.141592653589793, arc.axis.x(), arc.axis.y(),
                    arc.axis.z());
      report.arcs.push_back({where + ": " + name, percentile(seen, 0.5), arc.color.a >= 1.0f});
    }
  }
}

Report measureGallery(Theme theme, bool greyscale) {
  Report report;
  MeshStore meshes;
  for (const std::string& path : test::galleryScenes(rotviz::test::galleryDir())) {
    Result<SceneFile> file = path.empty() ? Result<SceneFile>(SceneFile{}) : loadSceneFile(path);
    EXPECT_TRUE(file.ok()) << path;
    if (!file.ok()) {
      continue;
    }
    Overrides overrides;
    overrides.image.width = 800;
    overrides.image.height = 600;
    overrides.style.theme = theme;
    Result<ResolvedScene> scene = resolveScene(path.empty() ? nullptr : &*file, overrides, meshes);
    EXPECT_TRUE(scene.ok()) << path << ": " << scene.error().message();
    if (!scene.ok()) {
      continue;
    }
    const std::string name = path.empty() ? "default" : fs::path(path).stem().string();
    if (scene->panels.empty()) {
      measureFigure(sceneFigure(*scene), scene->render, greyscale, name, report);
    }
    if (!scene->panels.empty()) {
      Result<PanelLayout> layout = layoutPanels(*scene);
      EXPECT_TRUE(layout.ok()) << path;
      for (std::size_t k = 0; layout.ok() && k < layout->panels.size(); ++k) {
        measureFigure(sceneFigure(layout->panels[k]), layout->panels[k].render, greyscale,
                      name + "[" + std::to_string(k) + "]", report);
      }
    }
  }
  return report;
}

// Reports the least and the median ratios, and fails on each item under the bar.
void check(const Report& report, double bar, const char* theme) {
  for (const auto* items : {&report.labels, &report.vectors, &report.arcs}) {
    std::vector<double> values;
    int under = 0;
    for (const Measured& m : *items) {
      if (!m.held) {
        continue;
      }
      values.push_back(m.ratio);
      if (m.ratio < bar) {
        ++under;
        ADD_FAILURE() << theme << ": " << m.what << ": " << m.ratio << ":1, under " << bar << ":1";
      }
    }
    std::printf("%s %s: %zu measured, least %.2f, median %.2f, %d under %.1f:1\n", theme,
                items == &report.labels    ? "labels"
                : items == &report.vectors ? "vectors"
                                           : "arcs",
                values.size(),
                values.empty() ? 0.0 : *std::min_element(values.begin(), values.end()),
                percentile(values, 0.5), under, bar);
  }
  std::printf("%s v_f: %zu figures, least %.2f\n", theme, report.finalVector.size(),
              report.finalVector.empty()
                  ? 0.0
                  : *std::min_element(report.finalVector.begin(), report.finalVector.end()));
}

TEST(Contrast, PrintThemeInGreyscaleHoldsFourAndAHalfToOne) {
  check(measureGallery(Theme::Print, true), 4.5, "print (greyscale)");
}

TEST(Contrast, DocumentThemeHoldsThreeToOne) {
  check(measureGallery(Theme::Document, false), 3.0, "document");
}

TEST(Contrast, DarkThemeHoldsThreeToOne) {
  check(measureGallery(Theme::Dark, false), 3.0, "dark");
}

}  // namespace
}  // namespace rotviz

// The renderer on a real OSMesa context (CTest label `gl`): manifest anchors against the core's
// vectors, pixel colours at the arrows, background, determinism, transparency without fringes,
// resolution-independent framing, orthographic views, meshes from OBJ and PLY files, improper
// rotations and compositions.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "../support/backend.hpp"
#include "../support/manifest.hpp"
#include "../support/paths.hpp"
#include "backends.hpp"
#include "dynamic_library.hpp"
#include "gl_environment.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {
namespace {

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(test::glEnvironment().renderer) << "no GL context";
    context_ = test::glEnvironment().context.get();
    renderer_ = test::glEnvironment().renderer.get();
  }

  static Composition rotationOf(const std::vector<std::string>& specs) {
    return test::rotationOf(specs);
  }

  RenderedImage draw(const Figure& figure, const RenderOptions& options) {
    Result<RenderedImage> rendered = renderer_->render(figure, options);
    EXPECT_TRUE(rendered.ok()) << rendered.error().message();
    return std::move(rendered).value();
  }

  static RenderOptions small() {
    RenderOptions options;
    options.width = 640;
    options.height = 480;
    return options;
  }

  GlContext* context_ = nullptr;
  Renderer* renderer_ = nullptr;
};

Eigen::Vector2d project(const RenderedImage& r, const Eigen::Vector3d& world) {
  return rotviz::test::pixelOf(r.view, r.projection, world, r.image.width, r.image.height);
}

// The pixel nearest to the projection of a world point, as floats in [0, 1].
Eigen::Vector4d colorAt(const RenderedImage& r, const Eigen::Vector3d& world) {
  const Eigen::Vector2d p = project(r, world);
  const int x = std::clamp(static_cast<int>(p.x()), 0, r.image.width - 1);
  const int y = std::clamp(static_cast<int>(p.y()), 0, r.image.height - 1);
  const std::uint8_t* q = r.image.pixel(x, y);
  return Eigen::Vector4d(q[0], q[1], q[2], q[3]) / 255.0;
}

TEST(Backends, NamesAndTheEnvironment) {
  EXPECT_EQ(*parseBackend("auto", "--backend"), Backend::Auto);
  EXPECT_EQ(*parseBackend("osmesa", "--backend"), Backend::Osmesa);
  EXPECT_EQ(*parseBackend("egl", "--backend"), Backend::Egl);
  for (const char* wrong : {"", "EGL", "vulkan", "egl "}) {
    const Result<Backend> backend = parseBackend(wrong, "--backend");
    ASSERT_FALSE(backend) << wrong;
    EXPECT_EQ(backend.error().message().rfind("--backend: ", 0), 0U) << backend.error().message();
    EXPECT_NE(backend.error().message().find("auto, osmesa or egl"), std::string::npos);
  }
}

// The backend when none is asked for is the settings' (the CLI's ROTVIZ_BACKEND), checked
// when asked for, and may change after the libraries opened.
TEST_F(RenderTest, TheDefaultBackendIsTheSettingsAndNamesTheVariableWhenWrong) {
  const GlSettings before = glSettings();
  GlSettings settings = before;
  for (const auto& [value, expected] :
       std::vector<std::pair<std::string, Backend>>{{"", Backend::Auto},
                                                    {"auto", Backend::Auto},
                                                    {"egl", Backend::Egl},
                                                    {"osmesa", Backend::Osmesa}}) {
    settings.backend = value;
    ASSERT_TRUE(configureGl(settings).ok());
    const Result<Backend> backend = defaultBackend();
    ASSERT_TRUE(backend.ok()) << value;
    EXPECT_EQ(*backend, expected) << value;
  }
  settings.backend = "vulkan";
  ASSERT_TRUE(configureGl(settings).ok());
  const Result<Backend> wrong = defaultBackend();
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().message(), "ROTVIZ_BACKEND=vulkan: not a backend (auto, osmesa or egl)");
  ASSERT_TRUE(configureGl(before).ok());
}

TEST(Backends, LibraryNamesFollowTheSettings) {
  EXPECT_EQ(libraryNames("", {"a.so.1", "a.so"}), (std::vector<std::string>{"a.so.1", "a.so"}));
  EXPECT_EQ(libraryNames("/opt/mesa/b.so", {"a.so.1"}), std::vector<std::string>{"/opt/mesa/b.so"});
}

// The libraries read no variable of rotviz's: the settings are what configureGl was given,
// and once a context has opened the libraries, other settings are refused (the same pass).
TEST_F(RenderTest, GlSettingsAreFixedOnceTheLibrariesAreOpen) {
  ::setenv("ROTVIZ_EGL_DEVICE", "surfaceless", 1);
  EXPECT_EQ(glSettings().eglDevice, "");
  ::unsetenv("ROTVIZ_EGL_DEVICE");
  EXPECT_TRUE(configureGl(glSettings()).ok());
  GlSettings other = glSettings();
  other.osmesaLibrary = "/opt/elsewhere/libOSMesa.so.8";
  const Result<void> refused = configureGl(other);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message(),
            "the GL libraries are open already: configureGl comes before the first context");
  EXPECT_EQ(glSettings().osmesaLibrary, "");
}

// The one loader of both backends: the first name that opens, symbols bound with the first
// missing one named, and paths that are not regular files refused before dlopen sees them.
TEST(Backends, ADynamicLibraryOpensTheFirstNameThatLoadsAndNamesWhatItLacks) {
  Result<DynamicLibrary> opened =
      DynamicLibrary::open({"libnot-a-library-rotviz.so.9", "libm.so.6"}, "Maths", "apt-get x");
  ASSERT_TRUE(opened) << opened.error().message();
  DynamicLibrary maths = std::move(opened).value();
  double (*cosine)(double) = nullptr;
  maths.bind(cosine, "cos");
  ASSERT_NE(cosine, nullptr);
  EXPECT_EQ(cosine(0.0), 1.0);
  EXPECT_TRUE(maths.bound().ok());
  void (*none)() = nullptr;
  maths.bind(none, "rotviz_no_such_symbol");
  maths.bind(none, "rotviz_nor_this_one");
  EXPECT_EQ(none, nullptr);
  ASSERT_FALSE(maths.bound().ok());
  EXPECT_EQ(maths.bound().error().message(), "Maths: libm has no rotviz_no_such_symbol");

  const Result<DynamicLibrary> absent =
      DynamicLibrary::open({"libnot-a-library-rotviz.so.9"}, "OSMesa", "apt-get install x");
  ASSERT_FALSE(absent);
  EXPECT_EQ(absent.error().message().rfind(
                "OSMesa: cannot load libnot-a-library-rotviz.so.9 (apt-get install x): ", 0),
            0U)
      << absent.error().message();

  // A FIFO would block dlopen: refused by its type, without opening it.
  const std::string fifo = ::testing::TempDir() + "rotviz-dl-fifo-" + std::to_string(::getpid());
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Result<DynamicLibrary> special = DynamicLibrary::open({fifo}, "EGL", "apt-get install y");
  ::unlink(fifo.c_str());
  ASSERT_FALSE(special);
  EXPECT_NE(special.error().message().find(fifo + ": not a regular file"), std::string::npos)
      << special.error().message();
}

// The GL functions are loaded once for the process's backend: a second context on the same
// backend works (Auto takes it), one on the other is refused rather than drawing through the
// wrong library's functions.
TEST_F(RenderTest, OneBackendAProcess) {
  const Backend other = context_->backend() == "EGL" ? Backend::Osmesa : Backend::Egl;
  {
    Result<std::unique_ptr<GlContext>> again = createContext(Backend::Auto);
    ASSERT_TRUE(again) << again.error().message();
    EXPECT_EQ((*again)->backend(), context_->backend());
    EXPECT_EQ((*again)->renderer(), context_->renderer());
  }
  ASSERT_TRUE(context_->makeCurrent().ok());  // the second one was current until it went
  Result<std::unique_ptr<GlContext>> refused = createContext(other);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message().find("already draws through " + context_->backend()),
            std::string::npos)
      << refused.error().message();
  // And the first still draws.
  const RenderedImage image = draw(buildRotationFigure(rotationOf({}), {}), small());
  EXPECT_EQ(image.image.width, 640);
}

TEST_F(RenderTest, ContextReportsItself) {
  // The backend ROTVIZ_BACKEND names, or auto's choice: OSMesa where it loads.
  const char* chosen = std::getenv("ROTVIZ_BACKEND");
  const std::string asked = chosen == nullptr ? "" : chosen;
  EXPECT_EQ(context_->backend(), asked == "egl"                             ? "EGL"
                                 : asked == "osmesa" || osmesaLoaded().ok() ? "OSMesa"
                                                                            : "EGL");
  // EGL names where it draws (surfaceless, or a device); OSMesa has one way only.
  EXPECT_EQ(context_->device().empty(), context_->backend() == "OSMesa") << context_->device();
  EXPECT_EQ(context_->description().rfind(context_->backend(), 0), 0U);
  EXPECT_FALSE(context_->renderer().empty());
  EXPECT_NE(context_->version().find("4."), std::string::npos) << context_->version();
  EXPECT_GE(context_->maxSamples(), 4);
  EXPECT_GE(context_->maxImageSize(), 4096);
}

// vi_tip = v_i, vf_tip = T v_i, axis_tip along n, and every anchor's pixel is the projection
// of its world position with the reported matrices.
TEST_F(RenderTest, ManifestAnchorsMatchTheCore) {
  const Composition rotation = rotationOf({});
  const Figure figure = buildRotationFigure(rotation, FigureOptions{});
  const RenderedImage r = draw(figure, small());
  const Eigen::Vector3d vi = Eigen::Vector3d(1, -1, 1) / std::sqrt(3.0);
  EXPECT_LT((r.anchors.at("vi_tip").world - vi).norm(), 1e-15);
  EXPECT_LT((r.anchors.at("vf_tip").world - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  const Eigen::Vector3d axisTip = r.anchors.at("axis_tip").world;
  EXPECT_LT((axisTip.normalized() - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-15);
  EXPECT_LT(r.anchors.at("origin").world.norm(), 1e-300 + 0.0);
  for (const char* name : {"origin", "vi_tip", "vf_tip", "axis_tip", "label:v_i", "label:v_f",
                           "label:axis", "label:theta", "label:x", "label:y", "label:z"}) {
    ASSERT_TRUE(r.anchors.count(name)) << name;
    const Anchor& a = r.anchors.at(name);
    EXPECT_LT((a.pixel - project(r, a.world)).norm(), 1e-9) << name;
    EXPECT_TRUE(a.visible) << name;
  }
  // Labels stay inside the image.
  for (const auto& [name, anchor] : r.anchors) {
    if (anchor.textBox) {
      const Eigen::Vector4d& box = *anchor.textBox;
      EXPECT_GE(box[0], 0.0) << name;
      EXPECT_GE(box[1], 0.0) << name;
      EXPECT_LE(box[0] + box[2], r.image.width) << name;
      EXPECT_LE(box[1] + box[3], r.image.height) << name;
    }
  }
}

// The picture is the proof: v_f points straight down on screen (z up), and the pixels along
// each arrow carry its colour.
TEST_F(RenderTest, ArrowsCarryTheirColours) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  const RenderedImage r = draw(figure, small());
  const Eigen::Vector3d vi = Eigen::Vector3d(1, -1, 1) / std::sqrt(3.0);
  // Just behind the tips, on the shafts: blue v_i, orange v_f, red axis.
  const Eigen::Vector4d blue = colorAt(r, 0.8 * vi);
  EXPECT_GT(blue[2], blue[0] + 0.2) << blue.transpose();
  const Eigen::Vector4d orange = colorAt(r, Eigen::Vector3d(0, 0, -0.8));
  EXPECT_GT(orange[0], orange[2] + 0.4) << orange.transpose();
  EXPECT_GT(orange[0], orange[1] + 0.2) << orange.transpose();
  const Eigen::Vector4d red = colorAt(r, 0.8 * r.anchors.at("axis_tip").world);
  EXPECT_GT(red[0], red[1] + 0.35) << red.transpose();
  EXPECT_GT(red[0], red[2] + 0.3) << red.transpose();
  // v_f straight down: its tip is below the origin on screen, at the same x within a pixel or so
  // of perspective.
  const Eigen::Vector2d origin = r.anchors.at("origin").pixel;
  const Eigen::Vector2d down = r.anchors.at("vf_tip").pixel;
  EXPECT_GT(down.y(), origin.y() + 100.0);
  EXPECT_LT(std::abs(down.x() - origin.x()), 0.05 * (down.y() - origin.y()));
  // Background where nothing is drawn.
  for (const auto& [x, y] :
       {std::pair{0, 0}, std::pair{639, 0}, std::pair{0, 479}, std::pair{639, 479}}) {
    const std::uint8_t* p = r.image.pixel(x, y);
    EXPECT_EQ(p[0], 255);
    EXPECT_EQ(p[1], 255);
    EXPECT_EQ(p[2], 255);
    EXPECT_EQ(p[3], 255);
  }
}

TEST_F(RenderTest, SameInputSameBytes) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  const RenderedImage a = draw(figure, small());
  RenderOptions other = small();
  other.width = 320;  // a different size in between must not leave state behind
  (void)draw(figure, other);
  const RenderedImage b = draw(figure, small());
  EXPECT_EQ(a.image.rgba, b.image.rgba);
}

// Straight alpha: the transparent render composited over white equals the white render, to
// rounding, so there are no dark or white fringes at anti-aliased or translucent edges.
TEST_F(RenderTest, TransparentBackgroundHasCleanEdges) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  const RenderedImage white = draw(figure, small());
  RenderOptions options = small();
  options.background = Color{1, 1, 1, 0};
  const RenderedImage clear = draw(figure, options);
  EXPECT_EQ(clear.image.pixel(0, 0)[3], 0);
  EXPECT_EQ(clear.image.pixel(639, 479)[3], 0);
  int partial = 0;
  int worst = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const std::uint8_t* c = clear.image.pixel(x, y);
      const std::uint8_t* w = white.image.pixel(x, y);
      partial += c[3] > 0 && c[3] < 255 ? 1 : 0;
      for (int k = 0; k < 3; ++k) {
        const double over = (c[k] * c[3] + 255.0 * (255 - c[3])) / 255.0;
        worst = std::max(worst, static_cast<int>(std::lround(std::abs(over - w[k]))));
      }
    }
  }
  EXPECT_GT(partial, 1000);  // anti-aliased edges and the translucent wedge
  // 8-bit straight alpha loses up to ~1/alpha of precision on faint pixels: 4 levels.
  EXPECT_LE(worst, 4);
}

// Labels and margins scale with the image: the same framing at 640x480 and 2560x1920.
TEST_F(RenderTest, FramingIsResolutionIndependent) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  const RenderedImage low = draw(figure, small());
  RenderOptions big = small();
  big.width = 2560;
  big.height = 1920;
  const RenderedImage high = draw(figure, big);
  for (const char* name : {"vi_tip", "vf_tip", "axis_tip", "origin"}) {
    const Eigen::Vector2d scaled = low.anchors.at(name).pixel * 4.0;
    // Text metrics round to the glyph grid, which moves the framing by a fraction of a pixel.
    EXPECT_LT((high.anchors.at(name).pixel - scaled).norm(), 1.0) << name;
  }
}

TEST_F(RenderTest, OrthographicProjection) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  RenderOptions options = small();
  options.camera.orthographic = true;
  const RenderedImage r = draw(figure, options);
  EXPECT_EQ(r.projection.row(3), Eigen::RowVector4d(0, 0, 0, 1));
  // Parallel lines stay parallel: v_i and 2·v_i project along one line through the origin at
  // twice the distance.
  const Eigen::Vector2d o = project(r, Eigen::Vector3d::Zero());
  const Eigen::Vector3d vi = r.anchors.at("vi_tip").world;
  EXPECT_LT(((project(r, 2.0 * vi) - o) - 2.0 * (project(r, vi) - o)).norm(), 1e-9);
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST_F(RenderTest, MeshesFromObjAndPly) {
  // Named for this process: the GL and EGL runs of this test go side by side in one folder.
  const std::string folder = ::testing::TempDir() + "/rotviz_meshes_" + std::to_string(::getpid());
  std::filesystem::create_directories(folder);
  const std::string obj = folder + "/rotviz_box.obj";
  writeFile(obj,
            "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nv 0 0 1\nv 2 0 1\nv 2 1 1\nv 0 1 1\n"
            "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
            "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const std::string ply = folder + "/rotviz_tetra.ply";
  writeFile(ply,
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const Figure wedge = buildRotationFigure(rotationOf({}), FigureOptions{});
  const RenderedImage reference = draw(wedge, small());
  for (const std::string& path : {obj, ply}) {
    Result<std::shared_ptr<const MeshData>> mesh = loadMesh(path);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    EXPECT_EQ((*mesh)->triangleCount(), path == obj ? 12u : 4u);
    FigureOptions options;
    options.mesh = *mesh;
    const Figure figure = buildRotationFigure(rotationOf({}), options);
    ASSERT_EQ(figure.meshes.size(), 2u);
    EXPECT_EQ(figure.meshes[0].mesh.get(), mesh->get());
    const RenderedImage r = draw(figure, small());
    EXPECT_NE(r.image.rgba, reference.image.rgba) << path;
  }
  std::filesystem::remove_all(folder);
}

TEST_F(RenderTest, ImproperRotationShowsMirrorAndTriad) {
  const Composition rotation = rotationOf({"axis=1,2,3;angle=140;improper"});
  const Figure figure = buildRotationFigure(rotation, FigureOptions{});
  EXPECT_EQ(figure.discs.size(), 1u);
  // The frame triad, before and after: the one after is left-handed.
  int triadArrows = 0;
  for (const Arrow& a : figure.arrows) {
    triadArrows += a.shaftRadius < 0.007 && a.color.a == 1.0f &&
                           a.color.r + a.color.g + a.color.b < 1.3f && (a.from.norm() > 1e-9)
                       ? 1
                       : 0;
  }
  EXPECT_GE(triadArrows, 6);
  const RenderedImage r = draw(figure, small());
  EXPECT_LT(
      (r.anchors.at("vf_tip").world - rotation.result.apply(r.anchors.at("vi_tip").world)).norm(),
      1e-15);
}

TEST_F(RenderTest, CompositionDrawsResultAndFaintFactorAxes) {
  const Composition rotation = rotationOf({"axis=0,0,1;angle=90", "axis=1,0,0;angle=60"});
  const Figure figure = buildRotationFigure(rotation, FigureOptions{});
  int faint = 0;
  for (const Arrow& a : figure.arrows) {
    faint += a.color.a < 0.5f ? 1 : 0;
  }
  EXPECT_EQ(faint, 2);
  const RenderedImage r = draw(figure, small());
  EXPECT_LT(
      (r.anchors.at("vf_tip").world - rotation.result.apply(r.anchors.at("vi_tip").world)).norm(),
      1e-15);
}

// More samples than the context's MSAA: supersampled on top, the same framing, smoother edges.
TEST_F(RenderTest, SupersamplingBeyondMsaa) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  const RenderedImage four = draw(figure, small());
  RenderOptions options = small();
  options.samples = 16;
  const RenderedImage sixteen = draw(figure, options);
  EXPECT_NE(four.image.rgba, sixteen.image.rgba);
  // Glyph metrics at the supersampled size round differently: a fraction of a pixel.
  EXPECT_LT((four.anchors.at("vf_tip").pixel - sixteen.anchors.at("vf_tip").pixel).norm(), 0.5);
  // Edge pixels: more intermediate values with more samples.
  const auto intermediate = [](const RenderedImage& r) {
    int count = 0;
    for (std::size_t i = 0; i < r.image.rgba.size(); i += 4) {
      const int grey = r.image.rgba[i + 1];
      count += grey > 30 && grey < 225 ? 1 : 0;
    }
    return count;
  };
  EXPECT_GE(intermediate(sixteen), intermediate(four) * 9 / 10);
}

TEST_F(RenderTest, LabelsDoNotOverlap) {
  for (const auto& specs : std::vector<std::vector<std::string>>{
           {}, {"axis=1,2,3;angle=140;improper"}, {"axis=0,0,1;angle=90", "axis=1,0,0;angle=60"}}) {
    const Figure figure = buildRotationFigure(rotationOf(specs), FigureOptions{});
    const RenderedImage r = draw(figure, small());
    std::vector<std::pair<std::string, Eigen::Vector4d>> boxes;
    for (const auto& [name, anchor] : r.anchors) {
      if (anchor.textBox) {
        boxes.emplace_back(name, *anchor.textBox);
      }
    }
    EXPECT_EQ(boxes.size(), figure.labels.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const Eigen::Vector4d& a = boxes[i].second;
        const Eigen::Vector4d& b = boxes[j].second;
        const bool overlap =
            a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3];
        EXPECT_FALSE(overlap) << boxes[i].first << " and " << boxes[j].first;
      }
    }
  }
}

// A sequence drawn with the static layer and partial read-back gives the same bytes as drawing
// and reading everything, frame by frame, in any order (also supersampled, also transparent):
// what does not move is drawn once without changing a pixel.
TEST_F(RenderTest, StaticLayerChangesNoPixel) {
  const Composition rotation = rotationOf({"axis=1,2,3;angle=140;improper"});
  for (const int samples : {4, 9}) {
    RenderOptions options;
    options.width = 320;
    options.height = 240;
    options.samples = samples;
    options.background = Color{1, 1, 1, samples == 9 ? 0.0f : 1.0f};
    const auto figureAt = [&](int k) {
      return buildAnimationFrame(rotation, FigureOptions{}, k / 4.0);
    };
    // The same frames with everything marked as moving: nothing in the static layer.
    const auto allMoving = [&](int k) {
      Figure f = figureAt(k);
      for (Arrow& a : f.arrows) {
        a.moves = true;
      }
      for (Arc& a : f.arcs) {
        a.moves = true;
      }
      for (MeshInstance& m : f.meshes) {
        m.moves = true;
      }
      for (Disc& d : f.discs) {
        d.moves = true;
      }
      return f;
    };
    const auto camera = [&](int) { return options.camera; };
    RenderOptions full = options;
    full.reuseStaticLayer = false;
    Result<SequencePlan> reuse = renderer_->plan(5, figureAt, camera, options);
    Result<SequencePlan> redraw = renderer_->plan(5, allMoving, camera, full);
    ASSERT_TRUE(reuse.ok() && redraw.ok());
    for (const int k : {3, 0, 4, 1, 2}) {
      RenderedImage a;
      RenderedImage b;
      ASSERT_TRUE(renderer_->renderFrame(*reuse, k, figureAt(k), a).ok());
      ASSERT_TRUE(renderer_->renderFrame(*redraw, k, allMoving(k), b).ok());
      EXPECT_EQ(a.image.rgba, b.image.rgba) << "frame " << k << ", samples " << samples;
    }
  }
}

// A still too large for one multisampled buffer of 32 MiB is drawn in bands of rows, each with
// the whole frame's viewport moved down (docs/architecture.md). It shows what one whole-frame
// buffer shows: a one-frame sequence without the static layer's reference, drawn that way. Not
// byte for byte: a band's window coordinates are smaller numbers, which the float sums round
// finer, so an edge sample here and there falls the other way (3 to 42 pixels of the 1.9 to 8.3
// million in the sizes measured). A band drawn a row off, or left out, differs along every edge
// of the figure: thousands of pixels. Seeded cases: tiny, ordinary and half-turn angles, improper
// ones, every sample count's path (none, multisampled, supersampled), any view, transparent.
TEST_F(RenderTest, AStillDrawnInBandsShowsTheWholeFrame) {
  std::mt19937 random(20261225);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::vector<double> angles = {0.4, 77.0, 180.0, 243.0};
  const std::vector<int> samples = {1, 4, 16, 4};
  for (std::size_t trial = 0; trial < angles.size(); ++trial) {
    const Eigen::Vector3d axis(unit(random), unit(random), unit(random));
    const std::string spec = "axis=" + std::to_string(axis.x()) + "," + std::to_string(axis.y()) +
                             "," + std::to_string(axis.z()) +
                             ";angle=" + std::to_string(angles[trial]) +
                             (trial % 2 == 1 ? ";improper" : "");
    const Figure figure = buildRotationFigure(rotationOf({spec}), FigureOptions{});
    RenderOptions options;
    options.width = 1200 + static_cast<int>(400 * (unit(random) + 1.0));
    options.height = 900 + static_cast<int>(300 * (unit(random) + 1.0));
    options.samples = samples[trial];
    options.camera.azimuthDeg = 180.0 * unit(random);
    options.camera.elevationDeg = 80.0 * unit(random);
    options.background = Color{1, 1, 1, trial == 2 ? 0.0f : 1.0f};
    const RenderedImage still = draw(figure, options);
    RenderOptions whole = options;
    whole.reuseStaticLayer = false;
    Result<SequencePlan> plan = renderer_->plan(
        1, [&](int) { return figure; }, [&](int) { return options.camera; }, whole);
    ASSERT_TRUE(plan.ok()) << plan.error().message();
    RenderedImage frame;
    ASSERT_TRUE(renderer_->renderFrame(*plan, 0, figure, frame).ok());
    image::DiffOptions exact;
    exact.threshold = 0.0;
    exact.includeAntialiased = true;
    exact.makeDiffImage = true;
    const image::DiffReport report = image::compareImages(frame.image, still.image, exact);
    const long long pixels = static_cast<long long>(options.width) * options.height;
    if (report.diffPixels > pixels / 10000) {
      std::filesystem::create_directories(rotviz::test::testOutputDir());
      const std::string base = std::string(rotviz::test::testOutputDir()) + "/bands-" +
                               context_->backend() + "-" + std::to_string(trial);
      (void)image::writePng(still.image, base + ".still.png");
      (void)image::writePng(report.diffImage, base + ".diff.png");
      ADD_FAILURE() << spec << " at " << options.width << "x" << options.height << ", "
                    << options.samples << " samples: " << report.diffPixels
                    << " pixels differ from the whole frame's, over 0.01%; diff: " << base
                    << ".diff.png";
    }
  }
}

// Sequences drawn in turn (the panels of an animation) each keep their static layer, and give
// the bytes each gives alone; so they do when their layers do not fit the budget together
// (2048x2048 with 4 samples: 128 MiB each, over 256 MiB for two) and are drawn again.
TEST_F(RenderTest, SequencesDrawnInTurnGiveTheirOwnFrames) {
  const Composition first = rotationOf({"axis=1,0,0;angle=90", "axis=0,0,1;angle=90"});
  const Composition second = rotationOf({"axis=0,0,1;angle=90", "axis=1,0,0;angle=90"});
  for (const int side : {320, 2048}) {
    RenderOptions options;
    options.width = side;
    options.height = side;
    const auto framesOf = [](const Composition& c) {
      return [&c](int k) { return buildAnimationFrame(c, FigureOptions{}, k / 2.0); };
    };
    const auto camera = [&](int) { return options.camera; };
    Result<SequencePlan> a = renderer_->plan(3, framesOf(first), camera, options);
    Result<SequencePlan> b = renderer_->plan(3, framesOf(second), camera, options);
    ASSERT_TRUE(a.ok() && b.ok());
    std::vector<std::vector<std::uint8_t>> alone;
    for (const int k : {0, 2}) {
      RenderedImage frame;
      ASSERT_TRUE(renderer_->renderFrame(*a, k, framesOf(first)(k), frame).ok());
      alone.push_back(frame.image.rgba);
    }
    std::size_t index = 0;
    for (const int k : {0, 2}) {
      RenderedImage frame;
      RenderedImage other;
      ASSERT_TRUE(renderer_->renderFrame(*a, k, framesOf(first)(k), frame).ok());
      ASSERT_TRUE(renderer_->renderFrame(*b, k, framesOf(second)(k), other).ok());
      EXPECT_EQ(frame.image.rgba, alone[index++]) << "frame " << k << " at " << side;
      EXPECT_NE(frame.image.rgba, other.image.rgba);
    }
  }
}

TEST_F(RenderTest, RejectsOverlongLabels) {
  Figure figure;
  figure.labels.push_back(Label{"label:long", std::string(kMaxLabelLength + 1, 'x')});
  const Result<RenderedImage> rendered = renderer_->render(figure, small());
  ASSERT_FALSE(rendered.ok());
  EXPECT_NE(rendered.error().message().find("label:long is 201 characters long, more than the "
                                            "limit of 200"),
            std::string::npos)
      << rendered.error().message();
  figure.labels.front().text.resize(kMaxLabelLength);
  EXPECT_TRUE(renderer_->render(figure, small()).ok());
  // Characters, not bytes: 200 × é (400 bytes) is within the limit, 201 is not.
  std::string accents;
  for (std::size_t i = 0; i < kMaxLabelLength; ++i) {
    accents += "\u00e9";
  }
  figure.labels.front().text = accents;
  EXPECT_TRUE(renderer_->render(figure, small()).ok());
  figure.labels.front().text += "\u00e9";
  const Result<RenderedImage> accented = renderer_->render(figure, small());
  ASSERT_FALSE(accented.ok());
  EXPECT_NE(accented.error().message().find("is 201 characters long"), std::string::npos)
      << accented.error().message();
}

// A sequence of `frames` frames of `rotation`, its camera turning once round, in an image of
// width × height.
struct Orbiting {
  Orbiting(Composition r, int n, int width, int height) : rotation(std::move(r)), frames(n) {
    options.width = width;
    options.height = height;
  }
  // Each frame's figure and camera, as plan takes them.
  [[nodiscard]] std::pair<std::function<Figure(int)>, std::function<Camera(int)>> functions()
      const {
    return {[this](int k) {
              return buildAnimationFrame(rotation, FigureOptions{}, k / (frames - 1.0));
            },
            [this](int k) {
              Camera camera = options.camera;
              camera.azimuthDeg += 360.0 * k / frames;
              return camera;
            }};
  }
  Composition rotation;
  int frames;
  RenderOptions options;
};

// The framing of a frame that a plan did not draw is a programmer's error, kept in release
// builds too: the process stops, naming it.
TEST_F(RenderTest, AFramingOfAFrameNotPlannedStopsTheProcess) {
  const int frames = 20;
  const Orbiting orbiting{rotationOf({"axis=0,0,1;angle=170"}), frames, 160, 120};
  const auto [figureAt, orbit] = orbiting.functions();
  Result<SequencePlan> shard =
      renderer_->plan(frames, figureAt, orbit, orbiting.options, {frames - 1, 7});
  ASSERT_TRUE(shard.ok());
  EXPECT_NE(shard->framing(7).view, shard->framing(frames - 1).view);
  // Re-run in a child of its own (which runs this test again up to here): this process draws
  // on llvmpipe's threads. So the plan is short: a long one would be planned twice.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH((void)shard->framing(8), "a frame not planned");
}

// Planning a long sequence: the framing sees at most kFramingSamples frames spread evenly (the
// first and the last among them), a frame's framing does not depend on which frames a run
// draws, and every point of every frame stays inside the image although only samples were seen.
TEST_F(RenderTest, LongSequencesAreFramedFromEvenlySpreadSamples) {
  EXPECT_EQ(framingSamples(7), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(framingSamples(kFramingSamples).size(), static_cast<std::size_t>(kFramingSamples));
  const std::vector<int> samples = framingSamples(100000);
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(kFramingSamples));
  EXPECT_EQ(samples.front(), 0);
  EXPECT_EQ(samples.back(), 99999);
  for (std::size_t j = 1; j < samples.size(); ++j) {
    EXPECT_GT(samples[j], samples[j - 1]);
    EXPECT_LE(samples[j] - samples[j - 1], 99999 / (kFramingSamples - 1) + 1);
  }

  const int frames = 5 * kFramingSamples + 3;
  const Orbiting orbiting{rotationOf({"axis=0,0,1;angle=170", "axis=1,0,0;angle=120"}), frames, 320,
                          240};
  const auto [figureAt, orbit] = orbiting.functions();
  const RenderOptions& options = orbiting.options;
  Result<SequencePlan> all = renderer_->plan(frames, figureAt, orbit, options);
  Result<SequencePlan> shard = renderer_->plan(frames, figureAt, orbit, options, {frames - 1, 7});
  ASSERT_TRUE(all.ok() && shard.ok());
  for (const int k : {7, frames - 1}) {
    EXPECT_EQ(all->framing(k).view, shard->framing(k).view) << "frame " << k;
    EXPECT_EQ(all->framing(k).projection, shard->framing(k).projection) << "frame " << k;
  }

  for (const bool moving : {false, true}) {
    Result<SequencePlan> plan =
        moving ? std::move(all)
               : renderer_->plan(
                     frames, figureAt, [&](int) { return options.camera; }, options);
    ASSERT_TRUE(plan.ok());
    double extreme = 0.0;
    for (int k = 0; k < frames; ++k) {
      const Framing& f = plan->framing(k);
      const Figure figure = figureAt(k);
      std::vector<Eigen::Vector3d> points;
      for (const Arrow& a : figure.arrows) {
        points.push_back(a.to);
      }
      for (const Arc& arc : figure.arcs) {
        for (int i = 0; i <= 64; ++i) {
          points.emplace_back(arc.center + Eigen::AngleAxisd(arc.angleRad * i / 64.0, arc.axis) *
                                               (arc.start - arc.center));
        }
      }
      for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector4d clip = f.projection * f.view * p.homogeneous();
        extreme = std::max({extreme, std::abs(clip.x() / clip.w()), std::abs(clip.y() / clip.w())});
      }
    }
    // Inside the image and inside its margin (points fill at most 1 − margin of the half size).
    EXPECT_LT(extreme, 1.0 - 0.5 * options.margin) << (moving ? "orbit" : "fixed camera");
  }
}

// --samples beyond what the context and the pixel limit allow was capped silently.
// The plan says how many samples it draws, and a rendered image carries that number.
TEST_F(RenderTest, SamplesAsDrawnAreKnown) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  RenderOptions options = small();
  options.samples = 4;
  const auto camera = [&](int) { return options.camera; };
  Result<SequencePlan> four = renderer_->plan(
      1, [&](int) { return figure; }, camera, options);
  ASSERT_TRUE(four.ok());
  EXPECT_GE(four->samples(), 4);
  EXPECT_EQ(draw(figure, options).samples, four->samples());
  options.width = 4000;
  options.height = 3000;
  options.samples = kMaxSamples;
  Result<SequencePlan> capped = renderer_->plan(
      1, [&](int) { return figure; }, camera, options);
  ASSERT_TRUE(capped.ok());
  EXPECT_EQ(capped->samples(), capped->msaa * capped->supersample * capped->supersample);
  EXPECT_LT(capped->samples(), kMaxSamples) << "4000x3000 cannot be supersampled 4x4 in 64 Mpixel";
  EXPECT_LE(4000LL * 3000 * capped->supersample * capped->supersample, kMaxImagePixels);
}

TEST_F(RenderTest, RejectsFiguresBeyondTheirLimits) {
  Figure labelled;
  labelled.labels.resize(kMaxFigureLabels + 1, Label{"label:x", "x"});
  const Result<RenderedImage> labels = renderer_->render(labelled, small());
  ASSERT_FALSE(labels.ok());
  EXPECT_NE(labels.error().message().find("10241 labels, more than the limit of 10240"),
            std::string::npos)
      << labels.error().message();

  auto mesh = std::make_shared<MeshData>();
  mesh->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh->normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  for (int i = 0; i < 1000; ++i) {
    mesh->indices.insert(mesh->indices.end(), {0, 1, 2});
  }
  Figure meshes;
  const std::size_t fits = kMaxFigureTriangles / 1000;
  meshes.meshes.resize(fits + 1, MeshInstance{mesh, Eigen::Affine3d::Identity(), Color{}});
  const Result<RenderedImage> many = renderer_->render(meshes, small());
  ASSERT_FALSE(many.ok());
  EXPECT_NE(
      many.error().message().find("draws 10001000 mesh triangles (10001 mesh instances), more "
                                  "than the limit of 10000000"),
      std::string::npos)
      << many.error().message();
}

TEST_F(RenderTest, RejectsBadSizes) {
  const Figure figure = buildRotationFigure(rotationOf({}), FigureOptions{});
  RenderOptions options = small();
  options.width = 0;
  EXPECT_FALSE(renderer_->render(figure, options).ok());
  options.width = context_->maxImageSize() + 1;
  const Result<RenderedImage> huge = renderer_->render(figure, options);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message().find(std::to_string(context_->maxImageSize())),
            std::string::npos);
  options = small();
  options.samples = 0;
  EXPECT_FALSE(renderer_->render(figure, options).ok());
}

}  // namespace
}  // namespace rotviz::render

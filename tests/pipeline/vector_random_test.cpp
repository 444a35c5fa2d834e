// PDF and SVG against the PNG on scenes nobody drew by hand: fifty scenes made from a fixed seed
// over the whole input space (tiny, ordinary and half-turn angles, improper rotations and
// reflections, compositions, rotations given as matrices, quaternions, Euler angles and vector
// pairs, views from below and along the axes, orthographic cameras, the three themes, user
// vectors, discs, arcs, points and triads, meshes with and without normals, two panels). Each
// is drawn uncropped at 1600×1200 and at 800×600; the PDF rasterised by Poppler (pdftocairo)
// and the SVG by librsvg (rsvg-convert) at the PNG's size differ from the PNG in at most 1% of
// the pixels (pixelmatch's threshold 0.1) outside the labels' and titles' text boxes, where the
// font rasterisers differ. A failure leaves the three images and the diff in the test's output
// folder.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../render/gl_environment.hpp"
#include "../support/manifest.hpp"
#include "../support/paths.hpp"
#include "../support/tools.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/render_scene.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kScenes = 50;
constexpr double kMaxDifferingRatio = 0.01;

fs::path workFolder() {
  static const fs::path folder = test::testFolder("rotviz-vector-random-test");
  return folder;
}

// splitmix64: the same numbers from one seed on every platform and library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11U) / 9007199254740992.0;
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  json direction() {
    for (;;) {
      const double x = uniform(-1, 1);
      const double y = uniform(-1, 1);
      const double z = uniform(-1, 1);
      const double n = std::sqrt(x * x + y * y + z * z);
      if (n > 0.2 && n <= 1.0) {
        return json::array({x / n, y / n, z / n});
      }
    }
  }

 private:
  std::uint64_t state_;
};

// Meshes the scenes name, written into the work folder: a cube as PLY and OFF without normals
// (shared corners, as such files usually come), an OBJ cube with a normal for each face, and an
// icosahedron's subdivision (a rounded body) as OBJ without normals.
void writeMeshes(const fs::path& folder) {
  static const double corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                      {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  static const int quad[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::ostringstream ply;
  ply << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  std::ostringstream off;
  off << "OFF\n8 6 0\n";
  for (const auto& c : corner) {
    ply << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
    off << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  }
  for (const auto& q : quad) {
    ply << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
    off << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
  }
  test::writeBytes(folder / "cube.ply", ply.str());
  test::writeBytes(folder / "cube.off", off.str());
  std::ostringstream obj;
  for (const auto& c : corner) {
    obj << "v " << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  }
  obj << "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n";
  for (int f = 0; f < 6; ++f) {
    obj << 'f';
    for (int k = 0; k < 4; ++k) {
      obj << ' ' << quad[f][k] + 1 << "//" << f + 1;
    }
    obj << '\n';
  }
  test::writeBytes(folder / "cube_normals.obj", obj.str());
  // An icosahedron subdivided once onto its sphere: 80 faces, no normals.
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  const auto onSphere = [&](std::array<double, 3> p) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{p[0] / n, p[1] / n, p[2] / n};
  };
  for (auto& p : v) {
    p = onSphere(p);
  }
  std::vector<std::array<int, 3>> finer;
  for (const auto& f : faces) {
    int m[3];
    for (int k = 0; k < 3; ++k) {
      const auto& a = v[static_cast<std::size_t>(f[k])];
      const auto& b = v[static_cast<std::size_t>(f[(k + 1) % 3])];
      v.push_back(onSphere({a[0] + b[0], a[1] + b[1], a[2] + b[2]}));
      m[k] = static_cast<int>(v.size() - 1);
    }
    finer.push_back({f[0], m[0], m[2]});
    finer.push_back({f[1], m[1], m[0]});
    finer.push_back({f[2], m[2], m[1]});
    finer.push_back({m[0], m[1], m[2]});
  }
  std::ostringstream ball;
  for (const auto& p : v) {
    ball << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  for (const auto& f : finer) {
    ball << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
  }
  test::writeBytes(folder / "ball.obj", ball.str());
}

json angleOf(Random& r) {
  switch (r.below(6)) {
    case 0:
      return std::to_string(r.uniform(1e-6, 2e-3)) + "rad";  // tiny
    case 1:
      return r.uniform(0.01, 1.0);  // under a degree
    case 2:
      return 180;  // a half turn
    case 3:
      return r.uniform(175.0, 179.9);  // nearly one
    default:
      return r.uniform(5.0, 170.0);
  }
}

json rotationOf(Random& r) {
  switch (r.below(8)) {
    case 0:
      return {{"from", r.direction()}, {"to", r.direction()}};
    case 1: {
      // A proper matrix about a random axis, as nine numbers.
      const json axis = r.direction();
      const double a = r.uniform(0.1, 3.0);
      const double x = axis[0];
      const double y = axis[1];
      const double z = axis[2];
      const double c = std::cos(a);
      const double s = std::sin(a);
      const double k = 1 - c;
      return {{"matrix", json::array({c + x * x * k, x * y * k - z * s, x * z * k + y * s,
                                      y * x * k + z * s, c + y * y * k, y * z * k - x * s,
                                      z * x * k - y * s, z * y * k + x * s, c + z * z * k})}};
    }
    case 2: {
      const double w = r.uniform(-1, 1);
      const double x = r.uniform(-1, 1);
      const double y = r.uniform(-1, 1);
      const double z = r.uniform(-1, 1);
      const double n = std::sqrt(w * w + x * x + y * y + z * z);
      return {{"quat", json::array({w / n, x / n, y / n, z / n})}};
    }
    case 3: {
      static const char* sequences[] = {"ZYX", "xyz", "ZXZ", "yxy"};
      return {{"euler", std::string(sequences[r.below(4)]) + ":" +
                            std::to_string(r.uniform(-170, 170)) + "," +
                            std::to_string(r.uniform(-80, 80)) + "," +
                            std::to_string(r.uniform(-170, 170))}};
    }
    case 4:  // a reflection: improper at 0
      return {{"axis", r.direction()}, {"angle", 0}, {"improper", true}};
    case 5:
      return {{"axis", r.direction()}, {"angle", angleOf(r)}, {"improper", true}};
    default:
      return {{"axis", r.direction()}, {"angle", angleOf(r)}};
  }
}

json objectsOf(Random& r) {
  json objects = json::array();
  const int n = 1 + r.below(4);
  for (int k = 0; k < n; ++k) {
    switch (r.below(6)) {
      case 0:
        objects.push_back({{"type", "vector"},
                           {"to", r.direction()},
                           {"label", "a_" + std::to_string(k)},
                           {"transform", r.chance(0.5) ? "T" : "none"}});
        break;
      case 1:
        objects.push_back(
            {{"type", "disc"}, {"normal", r.direction()}, {"size", r.uniform(0.4, 1.2)}});
        break;
      case 2:
        objects.push_back({{"type", "arc"},
                           {"normal", r.direction()},
                           {"start", r.direction()},
                           {"angle", r.uniform(10, 300)}});
        break;
      case 3:
        objects.push_back({{"type", "point"}, {"at", r.direction()}, {"label", "P"}});
        break;
      case 4:
        objects.push_back({{"type", "triad"}, {"at", r.direction()}, {"size", 0.3}});
        break;
      default:
        objects.push_back({{"type", "vector"},
                           {"from", r.direction()},
                           {"to", r.direction()},
                           {"color", "purple"}});
        break;
    }
  }
  return objects;
}

json cameraOf(Random& r) {
  json camera = json::object();
  switch (r.below(5)) {
    case 0:
      camera["view"] = json::array({r.uniform(-180, 180), r.uniform(-80, -10)});  // from below
      break;
    case 1: {
      static const double along[][2] = {{0, 90}, {0, -90}, {0, 0}, {90, 0}, {180, 0}};
      const int k = r.below(5);
      camera["view"] = json::array({along[k][0], along[k][1]});
      break;
    }
    case 2:
      camera["view"] = json::array({r.uniform(-180, 180), r.uniform(-60, 80)});
      break;
    default:
      break;  // the default view (or the one it moves to)
  }
  if (r.chance(0.25)) {
    camera["projection"] = "orthographic";
  }
  return camera;
}

// Scene `seed`: each draws from every category with some chance, and a few categories are
// forced by the seed so that every one occurs among the fifty.
json sceneOf(int seed) {
  Random r(0x5EED0000ULL + static_cast<std::uint64_t>(seed));
  json scene = json::object();
  const int forced = seed % 10;
  if (forced == 0 || r.chance(0.15)) {
    json factors = json::array();
    const int n = 2 + r.below(2);
    for (int k = 0; k < n; ++k) {
      factors.push_back({{"axis", r.direction()}, {"angle", r.uniform(20, 150)}});
    }
    scene["rotation"] = factors;
  } else {
    scene["rotation"] = rotationOf(r);
  }
  if (forced == 1 || r.chance(0.2)) {
    scene["rotation"] = {{"axis", r.direction()}, {"angle", angleOf(r)}};
    scene["rotation"]["improper"] = r.chance(0.5);
  }
  if (forced == 2 || r.chance(0.35)) {
    scene["objects"] = objectsOf(r);
  }
  if (forced == 3 || r.chance(0.2)) {
    static const char* meshes[] = {"cube.ply", "cube.off", "cube_normals.obj", "ball.obj"};
    scene["mesh"] = meshes[r.below(4)];
  }
  if (forced == 4 || r.chance(0.15)) {
    static const char* meshes[] = {"cube.ply", "ball.obj", "cube_normals.obj"};
    json object = {{"type", "mesh"},
                   {"file", meshes[r.below(3)]},
                   {"fit", "uniform"},
                   {"scale", r.uniform(0.3, 0.8)},
                   {"translate", json::array({r.uniform(-0.5, 0.5), r.uniform(-0.5, 0.5),
                                              r.uniform(-0.5, 0.5)})}};
    if (r.chance(0.4)) {
      object["opacity"] = r.uniform(0.3, 0.8);
    }
    if (!scene.contains("objects")) {
      scene["objects"] = json::array();
    }
    scene["objects"].push_back(object);
  }
  scene["camera"] = cameraOf(r);
  if (forced == 5) {
    scene["camera"]["projection"] = "orthographic";
  }
  if (forced == 6 || r.chance(0.2)) {
    static const char* themes[] = {"dark", "print", "document"};
    scene["style"] = {{"theme", themes[r.below(3)]}};
  }
  if (r.chance(0.1)) {
    scene["mesh"] = false;
  }
  if (r.chance(0.1)) {
    scene["title"] = "Scene " + std::to_string(seed);
  }
  if (forced == 7) {
    json second = {{"rotation", rotationOf(r)}, {"title", "b"}};
    scene = {{"panels", json::array({scene, second})}, {"title", "Two panels"}};
  }
  return scene;
}

// Every label's text box and title band of a manifest, grown by 3 pixels.
void collectTextBoxes(const json& node, std::vector<image::Region>& out) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if ((key == "text_box" || key == "title_box") && value.is_array() && value.size() == 4) {
        out.push_back({static_cast<int>(value[0].get<double>()) - 3,
                       static_cast<int>(value[1].get<double>()) - 3,
                       static_cast<int>(value[2].get<double>()) + 7,
                       static_cast<int>(value[3].get<double>()) + 7});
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

// The scene `text` (in the work folder) as a PNG and as a PDF and an SVG rasterised at its size;
// for each vector format, the share of the pixels outside the text boxes that differ from the
// PNG. With `bound`, a share over it leaves the images and the scene in the output folder,
// named `name`. Empty when the scene does not render (the failure says why).
std::vector<double> vectorAgainstPng(const std::string& text, const std::string& name,
                                     double bound) {
  std::vector<double> ratios;
  render::test::GlEnvironment& gl = render::test::glEnvironment();
  EXPECT_NE(gl.renderer, nullptr);
  static MeshStore meshes;
  Result<SceneFile> file = parseScene(text, "random.json", workFolder().string());
  EXPECT_TRUE(file.ok()) << file.error().message();
  Result<ResolvedScene> resolved =
      file.ok() ? resolveScene(&*file, Overrides{}, meshes) : Result<ResolvedScene>(file.error());
  EXPECT_TRUE(resolved.ok()) << resolved.error().message();
  Result<RenderedScene> png = resolved.ok() && gl.renderer != nullptr
                                  ? renderScene(*resolved, *gl.renderer, *gl.context, "fig")
                                  : Result<RenderedScene>(Error{"no scene or no GL"});
  EXPECT_TRUE(png.ok()) << png.error().message();
  if (!png.ok()) {
    return ratios;
  }
  const int width = png->image.width;
  const int height = png->image.height;
  std::vector<image::Region> boxes;
  collectTextBoxes(json::parse(png->manifest), boxes);
  for (const render::VectorFormat format : {render::VectorFormat::Pdf, render::VectorFormat::Svg}) {
    const bool pdf = format == render::VectorFormat::Pdf;
    Result<RenderedVector> vector = renderSceneVector(*resolved, "fig", format);
    EXPECT_TRUE(vector.ok()) << vector.error().message();
    if (!vector.ok()) {
      return {};
    }
    const std::string named = name + (pdf ? "-pdf" : "-svg");
    const fs::path base = workFolder() / named;
    const fs::path path = base.string() + (pdf ? ".pdf" : ".svg");
    const fs::path raster = base.string() + ".png";
    test::writeBytes(path, vector->bytes);
    test::toolOutput(
        pdf ? "pdftocairo -png -r 96 -singlefile '" + path.string() + "' '" + base.string() + "'"
            : "rsvg-convert -w " + std::to_string(width) + " -h " + std::to_string(height) + " '" +
                  path.string() + "' -o '" + raster.string() + "'");
    const Result<image::Image> read = image::readPng(raster.string());
    const image::Image drawn = read.ok() ? *read : image::Image{};
    EXPECT_TRUE(read.ok()) << read.error().message();
    image::DiffOptions options;
    options.ignore = boxes;
    options.makeDiffImage = true;
    const image::DiffReport report = image::compareImages(png->image, drawn, options);
    EXPECT_FALSE(report.sizeMismatch) << drawn.width << "x" << drawn.height;
    if (!read.ok() || report.sizeMismatch) {
      return {};
    }
    ratios.push_back(report.diffRatio);
    if (report.diffRatio > bound) {
      fs::create_directories(rotviz::test::testOutputDir());
      const std::string out = std::string(rotviz::test::testOutputDir()) + "/random-" + named;
      (void)image::writePng(png->image, out + ".expected.png");
      (void)image::writePng(drawn, out + ".actual.png");
      (void)image::writePng(report.diffImage, out + ".diff.png");
      test::writeBytes(out + ".json", text);
      ADD_FAILURE() << named << ": " << report.diffPixels << " pixels differ; images in " << out
                    << ".*.png";
    }
  }
  return ratios;
}

class RandomScene : public ::testing::TestWithParam<int> {
 protected:
  static void SetUpTestSuite() { writeMeshes(workFolder()); }
};

TEST_P(RandomScene, VectorWithinOnePercentOfThePng) {
  const int seed = GetParam();
  json scene = sceneOf(seed);
  SCOPED_TRACE(scene.dump());
  for (const auto& [width, height] : {std::pair{1600, 1200}, std::pair{800, 600}}) {
    scene["image"] = {{"size", json::array({width, height})}, {"crop", false}};
    const std::vector<double> ratios =
        vectorAgainstPng(scene.dump(), "scene" + std::to_string(seed) + "-" + std::to_string(width),
                         kMaxDifferingRatio);
    EXPECT_EQ(ratios.size(), 2u);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeded, RandomScene, ::testing::Range(0, kScenes));

// The default figure closer than the 1% every scene keeps: v_f lies on the slanted face of the
// body after, and the PDF drew it faded (a copy of its hidden half over the face, moved in front
// of the whole face, covered the half that shows), without its rim (painted before the face) and
// with the z axis's hidden part across it: 0.35% of the PDF's pixels differed, against 0.08%
// now. At most 0.2% of the pixels outside the labels, PDF and SVG.
TEST(DefaultFigure, VectorAgreesWithThePngWithinATenthOfOnePercentOrSo) {
  const std::vector<double> ratios =
      vectorAgainstPng(R"({"image": {"crop": false}})", "default", 0.002);
  EXPECT_EQ(ratios.size(), 2u);
}

// What lies in a face's plane shows on it, as it does where GL's depth test lets the later or the
// translucent one win: an opaque disc on a cube's top face is whole (one of its triangles was
// painted under the face, whichever of the two the hiding split by first), and a translucent
// square in the plane of its front face tints it (it was painted under the face). Sampled in the
// PDF's raster at points projected by the manifest's matrices: 32 round the disc, all red; the
// square's centre unlike the face beside it.
TEST(VectorPdf, WhatLiesInAFacesPlaneShowsOnIt) {
  const fs::path folder = workFolder() / "coplanar";
  fs::create_directories(folder);
  test::writeBytes(folder / "cube.obj",
                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  test::writeBytes(folder / "square.obj",
                   "v 0.3 0 0.3\nv 0.7 0 0.3\nv 0.7 0 0.7\nv 0.3 0 0.7\nf 1 2 3 4\n");
  const std::string text = R"({"figure": "none", "image": {"crop": false, "size": [800, 600]},
      "objects": [{"type": "mesh", "file": "cube.obj"},
                  {"type": "disc", "at": [0.5, 0.5, 1], "normal": [0, 0, 1], "size": 0.3,
                   "color": "red"},
                  {"type": "mesh", "file": "square.obj", "opacity": 0.5, "color": "green"}]})";
  static MeshStore meshes;
  Result<SceneFile> file = parseScene(text, "coplanar.json", folder.string());
  ASSERT_TRUE(file.ok()) << file.error().message();
  Result<ResolvedScene> resolved = resolveScene(&*file, Overrides{}, meshes);
  ASSERT_TRUE(resolved.ok()) << resolved.error().message();
  Result<RenderedVector> vector = renderSceneVector(*resolved, "fig", render::VectorFormat::Pdf);
  ASSERT_TRUE(vector.ok()) << vector.error().message();
  test::writeBytes(folder / "fig.pdf", vector->bytes);
  test::toolOutput("pdftocairo -png -r 96 -singlefile '" + (folder / "fig.pdf").string() + "' '" +
                   (folder / "fig").string() + "'");
  image::Image drawn;
  auto read484 = image::readPng((folder / "fig.png").string());
  ASSERT_TRUE(read484.ok());
  drawn = std::move(read484).value();
  const json m = json::parse(vector->manifest);
  const Eigen::Matrix4d view = test::matrixOf(m["view"]);
  const Eigen::Matrix4d projection = test::matrixOf(m["projection"]);
  const auto at = [&](const Eigen::Vector3d& world) {
    const Eigen::Vector2d p = test::pixelOf(view, projection, world, drawn.width, drawn.height);
    return drawn.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  for (int k = 0; k < 32; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 32.0;
    const std::uint8_t* p =
        at(Eigen::Vector3d(0.5 + 0.2 * std::cos(a), 0.5 + 0.2 * std::sin(a), 1));
    EXPECT_GT(p[0], p[2] + 60) << "disc point " << k << ": " << int(p[0]) << "," << int(p[1]) << ","
                               << int(p[2]);
  }
  const std::uint8_t* film = at(Eigen::Vector3d(0.5, 0, 0.5));
  const std::uint8_t* face = at(Eigen::Vector3d(0.1, 0, 0.5));
  EXPECT_GT(std::abs(int(film[0]) - int(face[0])) + std::abs(int(film[1]) - int(face[1])) +
                std::abs(int(film[2]) - int(face[2])),
            12)
      << "the square over the face: " << int(film[0]) << "," << int(film[1]) << "," << int(film[2])
      << "; the face: " << int(face[0]) << "," << int(face[1]) << "," << int(face[2]);
}

// 2000 seeded random vectors from the origin, every one crossing every other there, with the
// default bodies: the cutting of what the bodies and the vectors hide of one another has a
// budget of its own before the hiding's, and past it the page is refused with one line that
// says so (it ran for over five minutes before it had one). 50 such vectors still draw.
TEST(VectorPdf, CrowdedScenesAreRefusedByTheBudgetNotDrawnForever) {
  Random r(2000);
  json objects = json::array();
  for (int k = 0; k < 2000; ++k) {
    objects.push_back({{"type", "vector"}, {"to", r.direction()}});
  }
  static MeshStore meshes;
  for (const int count : {2000, 50}) {
    json few = json::array();
    for (int k = 0; k < count; ++k) {
      few.push_back(objects[static_cast<std::size_t>(k)]);
    }
    Result<SceneFile> file =
        parseScene(json{{"objects", few}}.dump(), "crowd.json", workFolder().string());
    ASSERT_TRUE(file.ok()) << file.error().message();
    Result<ResolvedScene> resolved = resolveScene(&*file, Overrides{}, meshes);
    ASSERT_TRUE(resolved.ok()) << resolved.error().message();
    Result<RenderedVector> pdf =
        renderSceneVector(*resolved, "crowd.pdf", render::VectorFormat::Pdf);
    if (count == 2000) {
      ASSERT_FALSE(pdf.ok());
      EXPECT_NE(pdf.error().message().find("past its budget (too many crossing objects)"),
                std::string::npos)
          << pdf.error().message();
      EXPECT_EQ(pdf.error().message().find('\n'), std::string::npos);
    } else {
      EXPECT_TRUE(pdf.ok()) << pdf.error().message();
    }
  }
}

}  // namespace
}  // namespace rotviz

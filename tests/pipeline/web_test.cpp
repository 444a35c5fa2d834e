// The web backend without a browser: the page's data against the manifest of the same figure
// drawn as a vector page (the camera, the labels' boxes) and against the geometry of the arc it
// draws; the page as a document (one file, small, no address outside it, no markup from a label
// let through); the glTF binary loaded back through assimp (its parts, vertex counts and bounds
// against the draw list's own surfaces placed in the world) and its JSON's extras.
#include "rotviz/render/web.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "../support/paths.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/scene/markup.hpp"

namespace rotviz {
namespace {

using nlohmann::json;

ResolvedScene resolved(const std::string& sceneText) {
  static MeshStore meshes;
  if (sceneText.empty()) {
    Result<ResolvedScene> scene = resolveScene(nullptr, Overrides{}, meshes);
    EXPECT_TRUE(scene.ok());
    return scene.ok() ? std::move(scene).value() : ResolvedScene{};
  }
  Result<SceneFile> file = parseScene(sceneText, "fig.json", rotviz::test::testDataDir());
  EXPECT_TRUE(file.ok()) << (file.ok() ? "" : file.error().message());
  Result<ResolvedScene> scene = resolveScene(file.ok() ? &*file : nullptr, Overrides{}, meshes);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message());
  return scene.ok() ? std::move(scene).value() : ResolvedScene{};
}

render::WebPage pageOf(const ResolvedScene& in) {
  render::WebPage page{sceneFigure(in), in.render};
  render::WebMotion motion;
  for (int k = 0; k < render::kWebMotionFrames; ++k) {
    motion.frames.push_back(sceneFrame(in, k / double(render::kWebMotionFrames - 1)));
  }
  motion.played = {0.0, 0.5, 1.0};
  page.motion = std::move(motion);
  return page;
}

json dataOf(const render::WebPage& page) {
  Result<std::string> data = render::webPageData(page);
  EXPECT_TRUE(data.ok()) << (data.ok() ? "" : data.error().message());
  return data.ok() ? json::parse(*data) : json{};
}

// A matrix of the page (column-major) equals the manifest's (row-major).
void expectSameMatrix(const json& columns, const json& rows) {
  ASSERT_EQ(columns.size(), 16U);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(columns[c * 4 + r].get<double>(), rows[r][c].get<double>(),
                  1e-6 * std::max(1.0, std::abs(rows[r][c].get<double>())))
          << r << "," << c;
    }
  }
}

std::vector<float> floatsOf(const std::string& text) {
  // base64 → bytes → floats
  static const std::string digits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  unsigned value = 0;
  int bits = 0;
  for (const char c : text) {
    if (c == '=') {
      break;
    }
    value = (value << 6) | static_cast<unsigned>(digits.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes += static_cast<char>((value >> bits) & 0xFF);
    }
  }
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

TEST(WebFormat, ByTheExtension) {
  EXPECT_EQ(render::webFormatOf("fig.html"), render::WebFormat::Html);
  EXPECT_EQ(render::webFormatOf("a/b/FIG.HTM"), render::WebFormat::Html);
  EXPECT_EQ(render::webFormatOf("fig.glb"), render::WebFormat::Glb);
  EXPECT_FALSE(render::webFormatOf("fig.gltf"));
  EXPECT_FALSE(render::webFormatOf("fig.png"));
  EXPECT_FALSE(render::webFormatOf("html"));
  EXPECT_FALSE(render::webFormatOf("dir.html/fig"));
}

// The page opens at the camera the PNG and the vector page have, with each label's box where
// their manifest has it; the still holds one item for each of the draw list's.
TEST(WebPage, OpensAtTheFiguresCameraWithItsLabelBoxes) {
  for (const std::string& scene :
       {std::string(), std::string(R"({"rotation": {"axis": [1, 1, 1], "angle": 100,
                                                     "improper": true}})"),
        std::string(R"({"rotation": [{"axis": [1, 0, 0], "angle": 60},
                                     {"axis": [0, 0, 1], "angle": 90}]})")}) {
    ResolvedScene in = resolved(scene);
    in.render.width = 640;
    in.render.height = 480;
    in.crop = false;
    const json data = dataOf(pageOf(in));
    Result<RenderedVector> page = renderSceneVector(in, "fig", render::VectorFormat::Svg);
    ASSERT_TRUE(page.ok()) << page.error().message();
    const json manifest = json::parse(page->manifest);
    expectSameMatrix(data["still"]["view"], manifest["view"]);
    expectSameMatrix(data["still"]["projection"], manifest["projection"]);
    std::size_t labels = 0;
    for (const json& label : data["still"]["frame"]["labels"]) {
      const json& anchor = manifest["anchors"][label["name"].get<std::string>()];
      ASSERT_TRUE(anchor.contains("text_box")) << label["name"];
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(label["box"][k].get<double>(), anchor["text_box"][k].get<double>(), 1e-4);
      }
      EXPECT_EQ("$" + label["tex"].get<std::string>() + "$", anchor["tex"].get<std::string>());
      ++labels;
    }
    EXPECT_GE(labels, 6U);
    ASSERT_TRUE(data.contains("motion"));
    EXPECT_EQ(data["motion"]["frames"].size(), std::size_t(render::kWebMotionFrames));
  }
}

// The arc of the default figure as the page carries it: its path's points lie on the circle the
// tip of v_i sweeps about p (worked out here from the rotation, not from the renderer), over the
// angle less its head.
TEST(WebPage, TheArcsPathIsTheCircleTheTipSweeps) {
  const ResolvedScene in = resolved("");
  const json data = dataOf(pageOf(in));
  const Eigen::Vector3d vi = Eigen::Vector3d(1, -1, 1).normalized();
  const Eigen::Vector3d p = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d centre = vi.dot(p) * p;
  const double radius = (vi - centre).norm();
  bool found = false;
  for (const json& index : data["still"]["frame"]["items"]) {
    const json& item = data["items"][index.get<std::size_t>()];
    if (!item.contains("path") || item["f"].get<int>() & 4) {
      continue;  // not a tube, or a casing
    }
    const std::vector<float> path = floatsOf(data["paths"][item["path"].get<std::size_t>()]);
    ASSERT_GE(path.size(), 3U * 20);
    double largest = 0.0;
    for (std::size_t i = 0; i + 2 < path.size(); i += 3) {
      const Eigen::Vector3d q(path[i], path[i + 1], path[i + 2]);
      EXPECT_NEAR((q - centre).dot(p), 0.0, 1e-5);
      EXPECT_NEAR((q - centre).norm(), radius, 1e-5);
      largest = std::max(
          largest, std::acos(std::clamp((q - centre).normalized().dot((vi - centre).normalized()),
                                        -1.0, 1.0)));
    }
    EXPECT_GT(largest * 180.0 / M_PI, 100.0);
    EXPECT_LT(largest * 180.0 / M_PI, 125.27);
    found = true;
  }
  EXPECT_TRUE(found);
}

// A figure with nothing that moves has no slider.
TEST(WebPage, AStillWithoutMotionHasNoSlider) {
  const ResolvedScene in = resolved(
      R"({"figure": "none", "objects": [{"type": "vector", "to": [1, 0, 0], "label": "a"}]})");
  const json data = dataOf(pageOf(in));
  EXPECT_FALSE(data.contains("motion"));
}

std::string pageText(const render::WebPage& page) {
  Result<std::string> html = render::writeHtmlPage(page);
  EXPECT_TRUE(html.ok()) << (html.ok() ? "" : html.error().message());
  return html.ok() ? *html : std::string();
}

// The default page: one file of at most 1.5 MB, which names nothing outside it.
TEST(WebPage, OneSmallFileThatNamesNothingOutside) {
  const std::string html = pageText(pageOf(resolved("")));
  EXPECT_LE(html.size(), 1'500'000U);
  EXPECT_GT(html.size(), 200'000U);  // three.js and KaTeX are inside
  const std::regex outside(
      R"((src|href|action)\s*=\s*["']?\s*(https?:|//)|url\(\s*["']?(https?:|//)|@import)",
      std::regex::icase);
  EXPECT_FALSE(std::regex_search(html, outside));
  EXPECT_NE(html.find("id=\"rotviz-licences\""), std::string::npos);
  EXPECT_NE(html.find("MIT"), std::string::npos);
  EXPECT_NE(html.find("OFL"), std::string::npos);
}

// A label's text and TeX go into the page as data: no markup of theirs can end the script
// element that holds them or start one.
TEST(WebPage, ALabelCannotInjectMarkup) {
  render::WebPage page = pageOf(resolved(""));
  for (const char* hostile : {"</script><script>alert(1)</script>", "<img src=x onerror=alert(1)>",
                              "\"'{{7*7}}</", "<!-- </script"}) {
    page.still.labels[0].text = hostile;
    page.still.labels[0].tex = hostile;
    const std::string html = pageText(page);
    std::size_t scripts = 0;
    for (std::size_t at = html.find("<script"); at != std::string::npos;
         at = html.find("<script", at + 1)) {
      ++scripts;
    }
    EXPECT_EQ(scripts, 5U) << hostile;  // the data, three.js, KaTeX, the viewer, the licences
    EXPECT_EQ(html.find("<img"), std::string::npos) << hostile;
    EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos) << hostile;
  }
}

// The glTF binary's JSON chunk.
json glbJson(const std::string& glb) {
  EXPECT_GE(glb.size(), 20U);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  EXPECT_EQ(glb.substr(16, 4), "JSON");
  return json::parse(glb.substr(20, length));
}

// The glTF of the default figure and of an improper one, loaded back through assimp: a node
// for each named part, with the vertices of the draw list's surfaces (casings left out), and
// bounds that are the figure's own (z up turned to y up by the root), worked out here from the
// unit shapes' vertex counts and the parts' poses.
TEST(Glb, LoadsBackThroughAssimpWithItsPartsAndBounds) {
  for (const std::string& scene :
       {std::string(), std::string(R"({"rotation": {"axis": [1, 1, 1], "angle": 100,
                                                     "improper": true}})")}) {
    const ResolvedScene in = resolved(scene);
    const Figure figure = sceneFigure(in);
    Result<std::string> glb = render::writeGlb(figure, in.render);
    ASSERT_TRUE(glb.ok()) << glb.error().message();
    Assimp::Importer importer;
    const aiScene* loaded =
        importer.ReadFileFromMemory(glb->data(), glb->size(), aiProcess_Triangulate, "glb");
    ASSERT_NE(loaded, nullptr) << importer.GetErrorString();
    std::map<std::string, std::size_t> vertices;
    Eigen::AlignedBox3d bounds;
    const std::function<void(const aiNode*, const aiMatrix4x4&)> walk =
        [&](const aiNode* node, const aiMatrix4x4& parent) {
          const aiMatrix4x4 world = parent * node->mTransformation;
          for (unsigned m = 0; m < node->mNumMeshes; ++m) {
            const aiMesh* mesh = loaded->mMeshes[node->mMeshes[m]];
            vertices[node->mName.C_Str()] += mesh->mNumVertices;
            for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
              const aiVector3D p = world * mesh->mVertices[v];
              bounds.extend(Eigen::Vector3d(p.x, p.y, p.z));
            }
          }
          for (unsigned c = 0; c < node->mNumChildren; ++c) {
            walk(node->mChildren[c], world);
          }
        };
    walk(loaded->mRootNode, aiMatrix4x4());
    for (const char* part : {"v_i", "v_f", "axis", "arc:theta", "body_before", "body_after",
                             "axis:x", "axis:y", "axis:z"}) {
      EXPECT_GT(vertices[part], 0U) << part;
    }
    // Each arrow: a shaft (the unit cylinder of 40 sides: 2 × 41 side vertices and a cap of 42)
    // and a head (the unit cone: the same), unless it is drawn without one.
    const std::size_t wedge = figure.meshes[0].mesh->positions.size();
    EXPECT_EQ(vertices["body_before"], wedge);
    EXPECT_EQ(vertices["body_after"], wedge);
    EXPECT_EQ(vertices["v_i"], vertices["axis:x"]);
    // The box: every arrow's tip and tail and the bodies' corners lie inside it, and it is no
    // larger than they are by more than the strokes' widths.
    Eigen::AlignedBox3d expected;
    const auto yUp = [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.x(), p.z(), -p.y()); };
    for (const Arrow& arrow : figure.arrows) {
      expected.extend(yUp(arrow.from));
      expected.extend(yUp(arrow.to));
    }
    for (const MeshInstance& body : figure.meshes) {
      for (const Eigen::Vector3f& p : body.mesh->positions) {
        expected.extend(yUp(body.transform * p.cast<double>()));
      }
    }
    for (const Disc& disc : figure.discs) {
      expected.extend(yUp(disc.center));
    }
    for (const Arc& arc : figure.arcs) {  // the circle of the arc, less its head
      for (int k = 0; k <= 100; ++k) {
        const double angle = 0.9 * arc.angleRad * k / 100.0;
        expected.extend(
            yUp(arc.center + Eigen::AngleAxisd(angle, arc.axis) * (arc.start - arc.center)));
      }
    }
    const Eigen::Vector3d inset = Eigen::Vector3d::Constant(1e-4);
    EXPECT_TRUE(bounds.contains(Eigen::Vector3d(expected.min() + inset)) &&
                bounds.contains(Eigen::Vector3d(expected.max() - inset)))
        << bounds.min().transpose() << " / " << bounds.max().transpose() << " against "
        << expected.min().transpose() << " / " << expected.max().transpose();
    const double stroke = figure.discs.empty() ? 0.08 : 2.0;  // a mirror disc reaches further
    EXPECT_LE((bounds.min() - expected.min()).cwiseAbs().maxCoeff(), stroke);
    EXPECT_LE((bounds.max() - expected.max()).cwiseAbs().maxCoeff(), stroke);
    // The anchors and labels as the root's extras, translucent materials blended.
    const json gltf = glbJson(*glb);
    const json& extras = gltf["nodes"].back()["extras"];
    const Eigen::Vector3d vfTip = figure.anchors.at("vf_tip");
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(extras["anchors"]["vf_tip"][k].get<double>(), vfTip[k], 1e-12);
    }
    std::set<std::string> labelNames;
    for (const json& label : extras["labels"]) {
      labelNames.insert(label["name"].get<std::string>());
    }
    EXPECT_TRUE(labelNames.count("label:v_i") == 1 && labelNames.count("label:theta") == 1);
    bool blended = false;
    for (const json& material : gltf["materials"]) {
      blended = blended || material.value("alphaMode", "") == "BLEND";
    }
    EXPECT_TRUE(blended);  // the body before is translucent
  }
}

}  // namespace
}  // namespace rotviz

// Meshes in a scene: read through the MeshStore, the body's fit, and a mesh object's fit and
// pose before the rotation carries it, checked against points worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/paths.hpp"
#include "../support/scenes.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"

namespace rotviz {
namespace {

using nlohmann::json;
using test::resolved;
using test::sceneOf;

// Parsing records the paths of meshes; resolving reads them through the MeshStore it is given,
// once for all that name the same file.
TEST(Resolve, MeshesAreReadThroughTheStore) {
  const std::string data = std::string(rotviz::test::testDataDir()) + "/meshes";
  const SceneFile file = sceneOf(R"({"mesh": "box.obj", "objects": [
      {"type": "mesh", "file": "box.obj"}, {"type": "mesh", "file": "box.obj", "scale": 2}]})",
                                 data);
  ASSERT_EQ(file.objects.size(), 2u);
  const auto meshOf = [](const SceneObject& o) {
    return std::get<SceneObject::Mesh>(o.shape).data;
  };
  EXPECT_EQ(meshOf(file.objects[0]), nullptr);  // not read yet
  MeshStore store;
  const Result<ResolvedScene> scene = resolveScene(&file, Overrides{}, store);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  ASSERT_NE(meshOf(scene->scene->objects[0]), nullptr);
  EXPECT_EQ(meshOf(scene->scene->objects[0]), meshOf(scene->scene->objects[1]));
  EXPECT_EQ(scene->figure.mesh, meshOf(scene->scene->objects[0]));
  EXPECT_EQ(sceneFigure(*scene).meshes.size(), 4u);  // the body before and after, two objects
}

// A mesh object's pose before the rotation: turned upright (its file's y up here), scaled,
// turned, moved. By hand for (1, 0, 0): upright (1, 0, 0), scaled (2, 0, 0), a quarter turn
// about z (0, 2, 0), moved (1, 4, 3); for (0, 1, 0): (0, 0, 1), (0, 0, 2), (0, 0, 2), (1, 2, 5).
// The body's fit, and a mesh too small to show, warned of by its object.
TEST(Resolve, MeshObjectsTakeAPoseAndTheBodyAFit) {
  const std::string data = std::string(rotviz::test::testDataDir()) + "/meshes";
  const SceneFile file = sceneOf(R"({
      "mesh": {"file": "box.obj", "fit": "none", "scale": 3},
      "figure": "none",
      "objects": [{"type": "mesh", "file": "box.obj", "up": "y", "scale": 2,
                   "rotate": "axis=0,0,1;angle=90", "translate": [1, 2, 3]},
                  {"type": "mesh", "file": "box.obj", "scale": 1e-6}]})",
                                 data);
  const ResolvedScene scene = resolved(file);
  EXPECT_EQ(scene.figure.body.fit, MeshFit::None);
  EXPECT_EQ(scene.figure.body.scale, 3.0);
  const Figure figure = sceneFigure(scene);
  ASSERT_EQ(figure.meshes.size(), 2u);
  const Eigen::Affine3d& pose = figure.meshes[0].transform;
  EXPECT_LT((pose * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 4, 3)).norm(), 1e-12);
  EXPECT_LT((pose * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(1, 2, 5)).norm(), 1e-12);
  const std::vector<std::string> warnings = sceneWarnings(scene);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("objects[1]: the mesh is ", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("under a pixel of the 1600x1200 image: it will not show"),
            std::string::npos)
      << warnings[0];
  // The body as the file has it, too small.
  const ResolvedScene tiny =
      resolved(sceneOf(R"({"mesh": {"file": "box.obj", "fit": "none", "scale": 1e-5}})", data));
  ASSERT_EQ(sceneWarnings(tiny).size(), 1u);
  EXPECT_EQ(sceneWarnings(tiny)[0].rfind("mesh: the body is ", 0), 0u);
  // Printed and read again: the same fit and pose.
  const Result<std::string> printed = printScene(scene, {});
  ASSERT_TRUE(printed.ok());
  const json p = json::parse(*printed);
  EXPECT_EQ(p["mesh"]["fit"], "none");
  EXPECT_EQ(p["mesh"]["scale"], 3.0);
  EXPECT_EQ(p["objects"][0]["up"], "y");
  const ResolvedScene again = resolved(sceneOf(*printed, data));
  EXPECT_EQ(again.figure.body, scene.figure.body);
  EXPECT_TRUE(sceneFigure(again).meshes[0].transform.isApprox(pose, 1e-15));
  // The flags over the scene's keys.
  Overrides flags;
  flags.meshFit = MeshFit::Stretch;
  flags.meshUp = 'x';
  EXPECT_EQ(resolved(file, flags).figure.body, (BodyFit{MeshFit::Stretch, 'x', 3.0}));
  // Errors name the key.
  const auto error = [&](const std::string& text) {
    const Result<SceneFile> bad = parseScene(text, "fig.json", data);
    return bad.ok() ? std::string() : bad.error().message();
  };
  EXPECT_EQ(error(R"({"mesh": {"fit": "squash"}})"),
            "fig.json: mesh.fit: expected \"uniform\", \"stretch\" or \"none\", got \"squash\"");
  EXPECT_EQ(error(R"({"mesh": {"flie": "box.obj"}})"),
            "fig.json: mesh.flie: unknown key (did you mean \"file\"?)");
  EXPECT_EQ(error(R"({"objects": [{"type": "mesh", "file": "box.obj", "up": "w"}]})"),
            "fig.json: objects[0].up: expected \"x\", \"y\" or \"z\", got \"w\"");
  EXPECT_NE(
      error(R"({"objects": [{"type": "mesh", "file": "box.obj", "rotate": "axis=0,0,0;angle=1"}]})")
          .find("objects[0].rotate"),
      std::string::npos);
}

// A mesh object's fit, about the origin before its pose: box.obj is [0,2]×[0,1]×[0,1], its centre
// (1, 0.5, 0.5). Uniform at scale 3 scales it by 3/2 (its longest side to 3): the corner (2, 1, 1)
// goes to (1.5, 0.75, 0.75); stretch makes each side 3: (1.5, 1.5, 1.5); then moved by
// translate. Fitted, a mesh is `scale` across whatever its file's units, so a tiny scale warns.
TEST(Resolve, MeshObjectsFitAboutTheOrigin) {
  const std::string data = std::string(rotviz::test::testDataDir()) + "/meshes";
  const ResolvedScene scene = resolved(sceneOf(R"({"figure": "none", "objects": [
      {"type": "mesh", "file": "box.obj", "fit": "uniform", "scale": 3},
      {"type": "mesh", "file": "box.obj", "fit": "stretch", "scale": 3, "translate": [0, 0, 2]},
      {"type": "mesh", "file": "box.obj", "fit": "uniform", "scale": 1e-4}]})",
                                               data));
  const Figure figure = sceneFigure(scene);
  ASSERT_EQ(figure.meshes.size(), 3u);
  const auto at = [&](int k, const Eigen::Vector3d& p) { return figure.meshes[k].transform * p; };
  EXPECT_LT((at(0, {2, 1, 1}) - Eigen::Vector3d(1.5, 0.75, 0.75)).norm(), 1e-12);
  EXPECT_LT((at(0, {0, 0, 0}) - Eigen::Vector3d(-1.5, -0.75, -0.75)).norm(), 1e-12);
  EXPECT_LT((at(0, {1, 0.5, 0.5})).norm(), 1e-12);  // the box's centre on the origin
  EXPECT_LT((at(1, {2, 1, 1}) - Eigen::Vector3d(1.5, 1.5, 3.5)).norm(), 1e-12);
  EXPECT_LT((at(1, {0, 0, 0}) - Eigen::Vector3d(-1.5, -1.5, 0.5)).norm(), 1e-12);
  const std::vector<std::string> warnings = sceneWarnings(scene);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("objects[2]: the mesh is 0.0001 across at scale 0.0001", 0), 0u)
      << warnings[0];
  // Printed with its fit, and read again to the same placement.
  const Result<std::string> printed = printScene(scene, {});
  ASSERT_TRUE(printed.ok());
  EXPECT_EQ(json::parse(*printed)["objects"][1]["fit"], "stretch");
  EXPECT_FALSE(json::parse(*printed)["objects"][0].contains("up"));
  const Figure again = sceneFigure(resolved(sceneOf(*printed, data)));
  ASSERT_EQ(again.meshes.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(again.meshes[k].transform.isApprox(figure.meshes[k].transform, 1e-15)) << k;
  }
  // A bad fit names its key.
  const Result<SceneFile> bad = parseScene(
      R"({"objects": [{"type": "mesh", "file": "box.obj", "fit": "fill"}]})", "fig.json", data);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(
      bad.error().message(),
      "fig.json: objects[0].fit: expected \"uniform\", \"stretch\" or \"none\", got \"fill\"");
}

// A panel's mesh that cannot be read: the error names the file and the key under the panel,
// in its message and in its location.
TEST(Resolve, APanelsErrorCarriesItsKey) {
  const SceneFile file =
      sceneOf(R"({"panels": [{}, {"objects": [{"type": "mesh", "file": "missing.obj"}]}]})",
              std::string(rotviz::test::testDataDir()) + "/meshes");
  const Result<ResolvedScene> scene = resolveScene(&file, Overrides{}, test::meshStore());
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().file, "fig.json");
  EXPECT_EQ(scene.error().key, "panels[1].objects[0].file") << scene.error().message();
  EXPECT_EQ(scene.error().message().rfind("fig.json: panels[1].objects[0].file: ", 0), 0u)
      << scene.error().message();
}

}  // namespace
}  // namespace rotviz

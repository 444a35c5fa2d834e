// How the body is fitted into the figure (mesh.fit, mesh.up): its aspect kept, or stretched, or as
// the file has it; the file format's up axis turned to +z. Then real models from Debian's
// assimp-testmodels (scripts/setup.sh installs it): each loads, keeps its aspect and stands with
// its up axis along +z.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/mesh.hpp"

namespace rotviz {
namespace {

// A box of sides 2 (x), 1 (y) and 0.5 (z) from the origin, named as a file of `source`.
std::shared_ptr<const MeshData> boxMesh(const std::string& source) {
  auto mesh = std::make_shared<MeshData>();
  for (int k = 0; k < 8; ++k) {
    mesh->positions.emplace_back(k & 1 ? 2.0f : 0.0f, k & 2 ? 1.0f : 0.0f, k & 4 ? 0.5f : 0.0f);
    mesh->normals.emplace_back(0.0f, 0.0f, 1.0f);
  }
  mesh->indices = {0, 1, 2, 1, 3, 2};
  mesh->source = source;
  return mesh;
}

Composition defaultRotation() {
  Result<Composition> c = resolveComposition({defaultExampleSpec()});
  EXPECT_TRUE(c.ok());
  return *c;
}

// The box (its sides along the world axes) of the body before the rotation, as placed. With the
// default v_i = (1, −1, 1)/√3 the body is not turned (the cube's diagonal already lies along it).
Eigen::AlignedBox3d placedBox(const MeshData& mesh, const FigureOptions& options) {
  const Figure figure = buildRotationFigure(defaultRotation(), options);
  EXPECT_FALSE(figure.meshes.empty());
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& p : mesh.positions) {
    box.extend(figure.meshes.front().transform * p.cast<double>());
  }
  return box;
}

TEST(MeshFit, UniformKeepsTheAspectStretchFillsTheCubeNoneKeepsTheFile) {
  FigureOptions options;
  options.mesh = boxMesh("box.obj");
  const double side = 1.0 / std::sqrt(3.0);  // the unit cube scaled to |v_i| = 1
  const Eigen::Vector3d uniform = placedBox(*options.mesh, options).sizes();
  EXPECT_NEAR(uniform.x(), side, 1e-12);
  EXPECT_NEAR(uniform.y(), 0.5 * side, 1e-12);
  EXPECT_NEAR(uniform.z(), 0.25 * side, 1e-12);
  options.body.fit = MeshFit::Stretch;
  const Eigen::Vector3d stretched = placedBox(*options.mesh, options).sizes();
  EXPECT_NEAR(stretched.x(), side, 1e-12);
  EXPECT_NEAR(stretched.y(), side, 1e-12);
  EXPECT_NEAR(stretched.z(), side, 1e-12);
  options.body.fit = MeshFit::None;
  options.body.scale = 3.0;
  const Eigen::AlignedBox3d none = placedBox(*options.mesh, options);
  EXPECT_LT((none.min() - Eigen::Vector3d::Zero()).norm(), 1e-12);
  EXPECT_LT((none.max() - Eigen::Vector3d(6, 3, 1.5)).norm(), 1e-12);
  for (const char* name : {"uniform", "stretch", "none"}) {
    EXPECT_STREQ(meshFitName(*parseMeshFit(name)), name);
  }
  EXPECT_FALSE(parseMeshFit("squash").ok());
}

TEST(MeshFit, TheFormatsUpAxisIsTurnedToZ) {
  EXPECT_EQ(defaultUpAxis("duck.dae"), 'y');
  EXPECT_EQ(defaultUpAxis("/x/Truck.GLTF"), 'y');
  EXPECT_EQ(defaultUpAxis("engine.glb"), 'y');
  EXPECT_EQ(defaultUpAxis("wuson.obj"), 'z');
  EXPECT_EQ(defaultUpAxis("part.stl"), 'z');
  // Each conversion is a proper quarter turn taking its axis to +z.
  for (const char up : {'x', 'y', 'z'}) {
    const Eigen::Matrix3d m = upConversion(up);
    EXPECT_TRUE((m.transpose() * m).isIdentity(1e-15));
    EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
    const int k = up - 'x';
    EXPECT_EQ(m * Eigen::Vector3d::Unit(k), Eigen::Vector3d::UnitZ());
  }
  // The glTF box stands on its y side: its y extent (1) is the placed height, x (2) stays the
  // longest, and its z (0.5) lies along y.
  FigureOptions options;
  options.mesh = boxMesh("box.gltf");
  const double side = 1.0 / std::sqrt(3.0);
  const Eigen::Vector3d yUp = placedBox(*options.mesh, options).sizes();
  EXPECT_NEAR(yUp.x(), side, 1e-12);
  EXPECT_NEAR(yUp.y(), 0.25 * side, 1e-12);
  EXPECT_NEAR(yUp.z(), 0.5 * side, 1e-12);
  options.body.up = 'z';  // the user knows better
  EXPECT_NEAR(placedBox(*options.mesh, options).sizes().z(), 0.25 * side, 1e-12);
}

// Real models of six formats, read through the importer's child process as the CLI reads them.
TEST(MeshFit, RealModelsKeepTheirAspectAndStandUpright) {
  const std::filesystem::path models = "/usr/share/assimp/models";
  if (!std::filesystem::exists(models)) {
    GTEST_SKIP() << "assimp-testmodels is not installed (scripts/setup.sh installs it)";
  }
  const std::array<const char*, 6> files = {
      "OBJ/WusonOBJ.obj", "PLY/Wuson.ply",
      "Collada/duck.dae", "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf",
      "STL/Wuson.stl",    "3DS/fels.3ds"};
  MeshStore store;
  for (const char* file : files) {
    const std::string path = (models / file).string();
    const Result<std::shared_ptr<const MeshData>> mesh = store.load(path);
    ASSERT_TRUE(mesh.ok()) << path << ": " << mesh.error().message();
    FigureOptions options;
    options.mesh = *mesh;
    const Eigen::Vector3d placed = placedBox(**mesh, options).sizes();
    // The file's box with its up axis turned to z.
    const Eigen::Vector3d sizes = (*mesh)->bounds().sizes().cast<double>();
    const int up = defaultUpAxis(path) - 'x';
    const Eigen::Vector3d upright =
        (upConversion(defaultUpAxis(path)) * sizes).cwiseAbs();  // sides, turned
    const double scale = placed.maxCoeff() / upright.maxCoeff();
    EXPECT_NEAR(placed.maxCoeff(), 1.0 / std::sqrt(3.0), 1e-6) << file;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(placed[k], scale * upright[k], 1e-6 * placed.maxCoeff()) << file << " side " << k;
    }
    // Upright: the placed height is the file's extent along its up axis.
    EXPECT_NEAR(placed.z(), scale * sizes[up], 1e-6 * placed.maxCoeff()) << file;
  }
}

}  // namespace
}  // namespace rotviz

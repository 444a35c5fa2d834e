// Mesh loading through the project's assimp wrapper: its limits (each with its message) and
// the regression of the fuzzer's find.
#include "rotviz/scene/mesh.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz {
namespace {

const char kTwoTriangles[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";

TEST(MeshLimits, TriangleCount) {
  MeshLimits limits;
  limits.maxTriangles = 1;
  const Result<std::shared_ptr<const MeshData>> mesh =
      loadMeshFromMemory(kTwoTriangles, "obj", "two.obj", limits);
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().message, "two.obj: has 2 triangles, more than the limit of 1");
  limits.maxTriangles = 2;
  EXPECT_TRUE(loadMeshFromMemory(kTwoTriangles, "obj", "two.obj", limits).ok());
  EXPECT_EQ(kMaxMeshTriangles, 5'000'000u);
}

TEST(MeshLimits, FileSize) {
  MeshLimits limits;
  limits.maxFileBytes = 16;
  const Result<std::shared_ptr<const MeshData>> mesh =
      loadMeshFromMemory(kTwoTriangles, "obj", "two.obj", limits);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("more than the mesh file limit of 16"), std::string::npos)
      << mesh.error().message;
  EXPECT_FALSE(loadMeshFromMemory("", "obj", "empty.obj").ok());
}

// fuzz/mesh_fuzz found that assimp 5.2 aborts (an ai_assert in its triangulation) on an OFF
// file whose stray control byte leaves a face without indices; the scene is now validated
// before any post-processing, and the file is refused with assimp's message.
TEST(MeshFuzzRegressions, MalformedOffIsRefusedNotFatal) {
  const std::string off(
      "OFF\n3 1 0\n0 0 0\n1 0 0\x02"
      "0 1 0\n3 0 1 2\n");
  const Result<std::shared_ptr<const MeshData>> mesh = loadMeshFromMemory(off, "off", "bad.off");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("bad.off"), std::string::npos) << mesh.error().message;
}

}  // namespace
}  // namespace rotviz

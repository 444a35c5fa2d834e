// Mesh loading through the project's assimp wrapper: its limits (each with its message), the
// child process assimp runs in (each way it can end, the reply it sends back) and the
// regressions of the fuzzer's finds.
#include "rotviz/scene/mesh.hpp"

#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../support/paths.hpp"
#include "rotviz/scene/mesh_import.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

const char kTwoTriangles[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";

TEST(MeshLimits, TriangleCount) {
  MeshLimits limits;
  limits.maxTriangles = 1;
  const Result<std::shared_ptr<const MeshData>> mesh =
      loadMeshFromMemory(kTwoTriangles, "obj", "two.obj", limits);
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().message(), "two.obj: has 2 triangles, more than the limit of 1");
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
  EXPECT_NE(mesh.error().message().find("more than the mesh file limit of 16"), std::string::npos)
      << mesh.error().message();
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
  EXPECT_NE(mesh.error().message().find("bad.off"), std::string::npos) << mesh.error().message();
}

// Every crash the fuzzer found inside assimp (tests/fuzz/assimp-crashes/, the first byte picks
// the format as in fuzz/mesh_fuzz.cpp) ends as an error naming the input, because assimp runs
// in a child process. Under ASan the child reports the bad read and exits 1; in a release
// build it may survive and refuse the file itself, or die of a signal.
TEST(MeshFuzzRegressions, AssimpCrashesAreContained) {
  static const char* const kFormats[] = {"obj", "ply", "stl", "off", "gltf", "glb"};
  const std::filesystem::path folder =
      std::filesystem::path(rotviz::test::sourceDir()) / "tests/fuzz/assimp-crashes";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_FALSE(bytes.empty()) << entry.path();
    const std::string format = kFormats[static_cast<unsigned char>(bytes[0]) % std::size(kFormats)];
    const std::string name = entry.path().filename().string();
    const MeshResult mesh = loadMeshFromMemory(bytes.substr(1), format, name);
    ASSERT_FALSE(mesh.ok()) << name;
    EXPECT_EQ(mesh.error().message().rfind(name + ": ", 0), 0u) << mesh.error().message();
    ++files;
  }
  EXPECT_GE(files, 3);
}

MeshData twoTriangles() {
  MeshData mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2, 1, 3, 2};
  return mesh;
}

MeshResult shared(MeshData mesh) {
  return std::shared_ptr<const MeshData>(std::make_shared<MeshData>(std::move(mesh)));
}

void expectSameMesh(const MeshData& expected, const MeshData& actual) {
  EXPECT_EQ(expected.positions, actual.positions);
  EXPECT_EQ(expected.normals, actual.normals);
  EXPECT_EQ(expected.indices, actual.indices);
}

TEST(MeshImport, ChildProcessGivesTheSameMeshAsInProcess) {
  MeshLimits inProcess;
  inProcess.import = MeshImport::InProcess;
  const MeshResult direct = loadMeshFromMemory(kTwoTriangles, "obj", "two.obj", inProcess);
  const MeshResult child = loadMeshFromMemory(kTwoTriangles, "obj", "two.obj");
  ASSERT_TRUE(direct.ok()) << direct.error().message();
  ASSERT_TRUE(child.ok()) << child.error().message();
  expectSameMesh(**direct, **child);
  EXPECT_EQ((*child)->source, "two.obj");
  EXPECT_EQ((*child)->triangleCount(), 2u);
  // A refusal comes back word for word.
  MeshLimits one;
  one.maxTriangles = 1;
  const MeshResult refused = loadMeshFromMemory(kTwoTriangles, "obj", "two.obj", one);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message(), "two.obj: has 2 triangles, more than the limit of 1");
}

// A loaded mesh keeps its box (both loaders), the box of its positions; a mesh made by hand
// has its box worked out.
TEST(MeshImport, ALoadedMeshKeepsItsBounds) {
  MeshLimits inProcess;
  inProcess.import = MeshImport::InProcess;
  for (const MeshResult& mesh : {loadMeshFromMemory(kTwoTriangles, "obj", "two.obj", inProcess),
                                 loadMeshFromMemory(kTwoTriangles, "obj", "two.obj")}) {
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_FALSE((*mesh)->box.isEmpty());
    Eigen::AlignedBox3f box;
    for (const Eigen::Vector3f& p : (*mesh)->positions) {
      box.extend(p);
    }
    EXPECT_TRUE((*mesh)->box.isApprox(box, 0.0f));
    EXPECT_TRUE((*mesh)->bounds().isApprox(box, 0.0f));
  }
  MeshData byHand;
  byHand.positions = {{1, 2, 3}, {-1, 0, 5}};
  EXPECT_TRUE(byHand.box.isEmpty());
  EXPECT_EQ(byHand.bounds().min(), Eigen::Vector3f(-1, 0, 3));
  EXPECT_EQ(byHand.bounds().max(), Eigen::Vector3f(1, 2, 5));
}

TEST(MeshImport, CrashInTheChildIsAnError) {
  const MeshResult aborted =
      importInChildProcess([]() -> MeshResult { std::abort(); }, "crash.obj", {});
  ASSERT_FALSE(aborted.ok());
  EXPECT_EQ(aborted.error().message(),
            "crash.obj: the mesh importer (assimp) crashed on this file (Aborted): it is "
            "malformed or uses a feature assimp cannot read");
  const MeshResult segv = importInChildProcess(
      []() -> MeshResult {
        volatile int* nowhere = nullptr;
        *nowhere = 1;  // NOLINT(clang-analyzer-core.NullDereference): the crash under test
        return Error{"unreachable"};
      },
      "segv.obj", {});
  ASSERT_FALSE(segv.ok());
  // A signal in a release build; ASan catches the SEGV, reports it and exits 1.
  EXPECT_EQ(segv.error().message().rfind("segv.obj: the mesh importer (assimp) ", 0), 0u)
      << segv.error().message();
}

TEST(MeshImport, ExceptionInTheChildIsAnError) {
  const MeshResult thrown = importInChildProcess(
      []() -> MeshResult { throw std::runtime_error("boom"); }, "throw.obj", {});
  ASSERT_FALSE(thrown.ok());
  EXPECT_EQ(thrown.error().message(), "throw.obj: the mesh importer failed: boom");
}

TEST(MeshImport, HangIsStoppedAtTheTimeLimit) {
  MeshLimits limits;
  limits.maxImportSeconds = 0.25;
  const auto start = std::chrono::steady_clock::now();
  const MeshResult hung = importInChildProcess(
      []() -> MeshResult {
        std::this_thread::sleep_for(std::chrono::seconds(60));
        return Error{"woke up"};
      },
      "slow.obj", limits);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(hung.ok());
  EXPECT_EQ(hung.error().message(),
            "slow.obj: reading the mesh took longer than the limit of 0.25 s; stopped");
  EXPECT_LT(seconds, 10.0);
  EXPECT_EQ(kMaxMeshImportSeconds, 120.0);
}

// The child's stdout and stderr go to /dev/null unless the limits ask for its output (the CLI
// asks where ROTVIZ_MESH_IMPORT_STDERR is set): the library reads no variable itself.
TEST(MeshImport, ChildOutputGoesToDevNullUnlessAskedFor) {
  const auto where = [](const MeshLimits& limits) {
    const MeshResult seen = importInChildProcess(
        []() -> MeshResult {
          struct stat null {};
          struct stat out {};
          struct stat err {};
          ::stat("/dev/null", &null);
          ::fstat(STDOUT_FILENO, &out);
          ::fstat(STDERR_FILENO, &err);
          const auto isNull = [&](const struct stat& s) {
            return S_ISCHR(s.st_mode) && s.st_rdev == null.st_rdev;
          };
          return Error{std::string(isNull(out) ? "null" : "kept") + " " +
                       (isNull(err) ? "null" : "kept")};
        },
        "output.obj", limits);
    return seen.ok() ? std::string("ok") : seen.error().message();
  };
  ::setenv("ROTVIZ_MESH_IMPORT_STDERR", "1", 1);  // ignored by the library
  EXPECT_EQ(where(MeshLimits{}), "null null");
  ::unsetenv("ROTVIZ_MESH_IMPORT_STDERR");
  MeshLimits shown;
  shown.importOutput = true;
  // The test's own stdout and stderr are not /dev/null under ctest (pipes) nor in a terminal.
  struct stat null {};
  struct stat err {};
  ::stat("/dev/null", &null);
  ::fstat(STDERR_FILENO, &err);
  if (S_ISCHR(err.st_mode) && err.st_rdev == null.st_rdev) {
    GTEST_SKIP() << "this test's stderr is /dev/null";
  }
  EXPECT_EQ(where(shown).substr(5), "kept");
}

// The child keeps to the time limit on its own (RLIMIT_CPU) and is killed when its
// parent dies (PR_SET_PDEATHSIG), so a killed rotviz leaves no import running.
TEST(MeshImport, ChildKeepsItsOwnTimeLimitAndDiesWithItsParent) {
  MeshLimits limits;
  limits.maxImportSeconds = 2.5;
  const MeshResult seen = importInChildProcess(
      []() -> MeshResult {
        rlimit cpu{};
        ::getrlimit(RLIMIT_CPU, &cpu);
        int signal = 0;
        ::prctl(PR_GET_PDEATHSIG, &signal);
        return Error{"cpu " + std::to_string(cpu.rlim_cur) + "/" + std::to_string(cpu.rlim_max) +
                     ", parent death " + std::to_string(signal)};
      },
      "limits.obj", limits);
  ASSERT_FALSE(seen.ok());
  EXPECT_EQ(seen.error().message(), "cpu 3/4, parent death " + std::to_string(SIGKILL));

  const std::filesystem::path pidFile =
      std::filesystem::path(::testing::TempDir()) / ("import-pid-" + std::to_string(::getpid()));
  std::filesystem::remove(pidFile);
  std::fflush(nullptr);
  const pid_t middle = ::fork();
  ASSERT_GE(middle, 0);
  if (middle == 0) {  // a rotviz that is killed while its import runs
    MeshLimits patient;
    patient.maxImportSeconds = 100.0;
    (void)importInChildProcess(
        [&pidFile]() -> MeshResult {
          { std::ofstream(pidFile.string() + ".tmp") << ::getpid(); }
          std::filesystem::rename(pidFile.string() + ".tmp", pidFile);
          for (;;) {
            ::pause();
          }
        },
        "slow.obj", patient);
    ::_exit(0);
  }
  pid_t importer = 0;
  for (int i = 0; i < 500 && importer == 0; ++i) {
    std::ifstream(pidFile) >> importer;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(importer, 0) << "the import never started";
  ::kill(middle, SIGTERM);
  int status = 0;
  ::waitpid(middle, &status, 0);
  const auto gone = [importer] {
    std::ifstream stat("/proc/" + std::to_string(importer) + "/stat");
    std::string pid;
    std::string command;
    char state = 'X';
    stat >> pid >> command >> state;
    return !stat || state == 'Z' || state == 'X';
  };
  bool dead = gone();
  for (int i = 0; i < 500 && !dead; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    dead = gone();
  }
  if (!dead) {
    ::kill(importer, SIGKILL);
  }
  std::filesystem::remove(pidFile);
  EXPECT_TRUE(dead) << "the import child outlived its parent";
}

// The file's size bounds the import's memory (a small file that expands in assimp
// is stopped early), up to the overall limit.
TEST(MeshImport, MemoryLimitFollowsTheFileSize) {
  const MeshLimits limits;
  EXPECT_EQ(importMemoryFor(1u << 20, limits), (256ull + 48) << 20);
  EXPECT_EQ(importMemoryFor(95'030'181, limits), (256ull << 20) + 48ull * 95'030'181);
  EXPECT_EQ(importMemoryFor(kMaxMeshFileBytes, limits), kMaxMeshImportMemoryBytes);
  EXPECT_EQ(importMemoryFor(UINT64_MAX, limits), kMaxMeshImportMemoryBytes);
  MeshLimits tight;
  tight.maxImportMemoryBytes = 100u << 20;
  EXPECT_EQ(importMemoryFor(1u << 20, tight), 100u << 20);
}

TEST(MeshImport, RunawayAllocationIsStoppedAtTheMemoryLimit) {
  EXPECT_EQ(kMaxMeshImportMemoryBytes, 8ull << 30);
  if (!meshImportMemoryLimitApplies()) {
    GTEST_SKIP() << "no address-space limit under AddressSanitizer";
  }
  MeshLimits limits;
  limits.maxImportMemoryBytes = 64ull << 20;
  const MeshResult greedy = importInChildProcess(
      []() -> MeshResult {
        std::vector<char> block(std::size_t{1} << 30, 'x');
        // The block's address escapes, so the compiler may not elide the allocation (GCC 15
        // did, and the child then returned "x" under any limit).
        char* volatile escaped = block.data();
        return Error{std::string(1, escaped[block.size() - 1])};
      },
      "greedy.obj", limits);
  ASSERT_FALSE(greedy.ok());
  EXPECT_EQ(greedy.error().message(),
            "greedy.obj: reading the mesh needs more memory than the limit of 64 MiB");
}

TEST(MeshImport, ChildWithoutReplyIsAnError) {
  const MeshResult silent =
      importInChildProcess([]() -> MeshResult { ::_exit(0); }, "silent.obj", {});
  ASSERT_FALSE(silent.ok());
  EXPECT_EQ(silent.error().message(),
            "silent.obj: the mesh importer's reply is corrupt: it does not start with the reply "
            "header");
  const MeshResult failed =
      importInChildProcess([]() -> MeshResult { ::_exit(7); }, "failed.obj", {});
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message().find("(exit status 7)"), std::string::npos)
      << failed.error().message();
}

// Through a MeshStore, a file loaded again, unchanged, is the same mesh (not read again);
// changed, it is read again; another store reads it afresh.
TEST(MeshImport, FileLoadedTwiceIsReadOnce) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) /
                                     ("twice-" + std::to_string(::getpid()) + ".obj");
  { std::ofstream(path) << kTwoTriangles; }
  MeshStore store;
  const MeshResult first = store.load(path.string());
  const MeshResult second = store.load(path.string());
  ASSERT_TRUE(first.ok()) << first.error().message();
  ASSERT_TRUE(second.ok()) << second.error().message();
  EXPECT_EQ(first->get(), second->get());
  MeshStore other;
  const MeshResult elsewhere = other.load(path.string());
  ASSERT_TRUE(elsewhere.ok());
  EXPECT_NE(elsewhere->get(), first->get());
  { std::ofstream(path) << kTwoTriangles << "v 2 2 0\nf 2 5 4\n"; }
  const MeshResult changed = store.load(path.string());
  ASSERT_TRUE(changed.ok()) << changed.error().message();
  EXPECT_EQ((*changed)->triangleCount(), 3u);
  MeshLimits two;
  two.maxTriangles = 2;
  EXPECT_FALSE(MeshStore(two).load(path.string()).ok());
  std::filesystem::remove(path);
}

// assimp's readers quote what they read; a mesh error never passes on what came from the file
// (17.2: a symlink body.q3o to a secret printed 8 bytes of it).
TEST(MeshImport, ErrorsDoNotQuoteTheFile) {
  const std::string secret = "root:x:0:0:sk-FAKE-0123:/root:/bin/bash\n";
  const std::string said = importerMessage(
      "Not a Quick3D file. Signature string is: root:x:0\nsecond line: sk-FAKE", secret);
  EXPECT_EQ(said, "Not a Quick3D file. Signature string is: \u2026");
  EXPECT_EQ(importerMessage("Invalid .ply file: Incorrect magic number (expected 'ply')", secret),
            "Invalid .ply file: Incorrect magic number (expected 'ply')");
  EXPECT_EQ(importerMessage("unexpected token 'sk-FAKE-0123', at", secret),
            "unexpected token '\u2026', at");
  EXPECT_LE(characterCount(importerMessage(std::string(1000, 'x'), "")), kMaxImporterMessage + 1);

  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) /
                                     ("secret-" + std::to_string(::getpid()) + ".q3o");
  { std::ofstream(path) << secret; }
  const MeshResult loaded = loadMesh(path.string());
  std::filesystem::remove(path);
  ASSERT_FALSE(loaded.ok());
  const std::string& message = loaded.error().message();
  EXPECT_NE(message.find("cannot load mesh"), std::string::npos) << message;
  for (const char* part : {"root", "sk-FAKE", "bash"}) {
    EXPECT_EQ(message.find(part), std::string::npos) << message;
  }
}

TEST(MeshReply, RoundTrips) {
  const MeshResult mesh = shared(twoTriangles());
  const MeshResult decoded = decodeMeshReply(encodeMeshReply(mesh), "two.obj", {});
  ASSERT_TRUE(decoded.ok()) << decoded.error().message();
  expectSameMesh(**mesh, **decoded);
  EXPECT_EQ((*decoded)->source, "two.obj");
  const MeshResult error = decodeMeshReply(encodeMeshReply(Error{"x.obj: bad"}), "x.obj", {});
  ASSERT_FALSE(error.ok());
  EXPECT_EQ(error.error().message(), "x.obj: bad");
  EXPECT_GE(maxMeshReplyBytes({}), encodeMeshReply(mesh).size());
}

TEST(MeshReply, EveryTruncationIsRefused) {
  const std::string reply = encodeMeshReply(shared(twoTriangles()));
  for (std::size_t size = 0; size < reply.size(); ++size) {
    const MeshResult decoded = decodeMeshReply(reply.substr(0, size), "cut.obj", {});
    ASSERT_FALSE(decoded.ok()) << size;
    EXPECT_EQ(decoded.error().message().rfind("cut.obj: the mesh importer's reply is corrupt: ", 0),
              0u)
        << decoded.error().message();
  }
  EXPECT_FALSE(decodeMeshReply(reply + "x", "long.obj", {}).ok());
}

TEST(MeshReply, BrokenPromisesAreRefused) {
  MeshData badIndex = twoTriangles();
  badIndex.indices[4] = 4;
  EXPECT_FALSE(decodeMeshReply(encodeMeshReply(shared(badIndex)), "i.obj", {}).ok());
  MeshData nan = twoTriangles();
  nan.positions[1].x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(decodeMeshReply(encodeMeshReply(shared(nan)), "n.obj", {}).ok());
  MeshData badNormal = twoTriangles();
  badNormal.normals[2].z() = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(decodeMeshReply(encodeMeshReply(shared(badNormal)), "n.obj", {}).ok());
  MeshData notTriangles = twoTriangles();
  notTriangles.indices.pop_back();
  EXPECT_FALSE(decodeMeshReply(encodeMeshReply(shared(notTriangles)), "t.obj", {}).ok());
  MeshLimits one;
  one.maxTriangles = 1;
  const MeshResult many = decodeMeshReply(encodeMeshReply(shared(twoTriangles())), "m.obj", one);
  ASSERT_FALSE(many.ok());
  EXPECT_EQ(many.error().message(), "m.obj: has 2 triangles, more than the limit of 1");
  std::string wrongMagic = encodeMeshReply(shared(twoTriangles()));
  wrongMagic[0] = 'X';
  EXPECT_FALSE(decodeMeshReply(wrongMagic, "w.obj", {}).ok());
}

// A file without normals is shaded by normals made with a 30° crease: a cube read from PLY and
// from OFF (its corners shared by three faces, as such files have them) has flat faces, each
// corner of a triangle carrying its face's normal (assimp's own smoothing gave each shared
// corner the mean of its three faces, so the faces looked round with a bright crease); an
// octahedron's faces meet at 109.5°, so they stay flat too; a fan of faces 10° apart shares
// its normals (smooth), and an OBJ's own normals are kept as the file gives them.
TEST(MeshNormals, MadeFlatAcrossCreasesAndSmoothWithin) {
  MeshLimits inProcess;
  inProcess.import = MeshImport::InProcess;
  const std::string corners = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  const std::string quads = "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n" +
      corners + quads;
  const std::string off = "OFF\n8 6 0\n" + corners + quads;
  const std::string octahedron =
      "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
      "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  const auto faceNormal = [](const MeshData& m, std::size_t t) {
    const Eigen::Vector3f& a = m.positions[m.indices[t]];
    return Eigen::Vector3f(
        (m.positions[m.indices[t + 1]] - a).cross(m.positions[m.indices[t + 2]] - a).normalized());
  };
  for (const auto& [bytes, format] :
       {std::pair{ply, "ply"}, std::pair{off, "off"}, std::pair{octahedron, "obj"}}) {
    SCOPED_TRACE(format);
    const MeshResult mesh =
        loadMeshFromMemory(bytes, format, std::string("m.") + format, inProcess);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    const MeshData& m = **mesh;
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const Eigen::Vector3f face = faceNormal(m, t);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f& n = m.normals[m.indices[t + k]];
        EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
        EXPECT_GT(std::abs(n.dot(face)), 1.0f - 1e-5f) << "triangle " << t / 3 << " corner " << k;
      }
    }
  }
  // Five faces round the apex of a shallow cone, 10° from one another: one normal at the apex.
  std::string fan = "v 0 0 1\n";
  for (int k = 0; k < 6; ++k) {
    const double a = 0.15 * k;
    fan += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0.9\n";
  }
  for (int k = 0; k < 5; ++k) {
    fan += "f 1 " + std::to_string(k + 2) + " " + std::to_string(k + 3) + "\n";
  }
  const MeshResult smooth = loadMeshFromMemory(fan, "obj", "fan.obj", inProcess);
  ASSERT_TRUE(smooth.ok()) << smooth.error().message();
  int apexCopies = 0;
  for (const Eigen::Vector3f& p : (*smooth)->positions) {
    apexCopies += p.isApprox(Eigen::Vector3f(0, 0, 1)) ? 1 : 0;
  }
  EXPECT_EQ(apexCopies, 1);
  const MeshResult given = loadMeshFromMemory(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0.6 0 0.8\nf 1//1 2//1 3//1\n", "obj", "n.obj", inProcess);
  ASSERT_TRUE(given.ok()) << given.error().message();
  for (const Eigen::Vector3f& n : (*given)->normals) {
    EXPECT_TRUE(n.isApprox(Eigen::Vector3f(0.6f, 0.0f, 0.8f), 1e-5f)) << n.transpose();
  }
}

}  // namespace
}  // namespace rotviz

// `rotviz solve` run as a user runs it: the JSON contract, the default example, and each class
// of bad input (exit 2, one line on stderr naming the option, nothing on stdout).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/paths.hpp"
#include "../support/process.hpp"

namespace {

using nlohmann::json;

using rotviz::test::ProcessResult;

ProcessResult rotviz(const std::vector<std::string>& args) {
  return rotviz::test::runIn(std::filesystem::current_path(), rotviz::test::rotvizExe(), args);
}

const std::set<std::string> kContractKeys = {"matrix",     "det",       "sigma",
                                             "axis",       "angle_rad", "angle_deg",
                                             "quaternion", "scale",     "orthogonality_error"};

std::set<std::string> keysOf(const json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) {
    keys.insert(key);
  }
  return keys;
}

TEST(SolveCli, DefaultExampleForAPerson) {
  const ProcessResult run = rotviz({"solve"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  for (const char* part : {"125.264390", "(0.707107, 0.707107, 0.000000)", "0.211325", "0.788675",
                           "-0.577350", "+1", "quaternion", "orthogonality"}) {
    EXPECT_NE(run.out.find(part), std::string::npos) << part << "\n" << run.out;
  }
}

// Regression: --euler-out was silently ignored with --json. Now `euler` holds the
// sequence, the angles in degrees and radians (17 digits) and the gimbal-lock flag, for the
// result and each step; null for an improper transformation. At lock the third angle is 0 for
// intrinsic and extrinsic sequences alike; the expected angles are SciPy 1.10.1's
// (Rotation.from_euler(seq, a, degrees=True).as_euler(seq, degrees=True)).
TEST(SolveCli, JsonEulerAngles) {
  struct Case {
    const char* euler;
    const char* sequence;
    double deg[3];
    bool lock;
  };
  for (const Case& c : {Case{"ZYX:30,20,10", "ZYX", {30, 20, 10}, false},
                        Case{"xyz:30,20,10", "xyz", {30, 20, 10}, false},
                        Case{"xyz:30,90,20", "xyz", {10, 90, 0}, true},
                        Case{"XYZ:30,90,20", "XYZ", {50, 90, 0}, true},
                        Case{"zxz:30,0,20", "zxz", {50, 0, 0}, true},
                        Case{"ZXZ:30,0,20", "ZXZ", {50, 0, 0}, true}}) {
    const ProcessResult run =
        rotviz({"solve", "--json", "--euler", c.euler, "--euler-out", c.sequence});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const json euler = json::parse(run.out)["euler"];
    ASSERT_TRUE(euler.is_object()) << c.euler << ": " << run.out;
    EXPECT_EQ(euler["sequence"], c.sequence);
    EXPECT_EQ(euler["gimbal_lock"], c.lock) << c.euler;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(euler["angles_deg"][k].get<double>(), c.deg[k], 1e-12) << c.euler << " " << k;
      EXPECT_NEAR(euler["angles_rad"][k].get<double>(), c.deg[k] * std::acos(-1.0) / 180.0, 1e-14)
          << c.euler << " " << k;
    }
  }
  const ProcessResult steps =
      rotviz({"solve", "--json", "--euler-out", "ZYX", "--rotation", "axis=0,0,1;angle=90",
              "--rotation", "axis=1,0,0;angle=60;improper"});
  ASSERT_EQ(steps.exitCode, 0) << steps.err;
  const json j = json::parse(steps.out);
  EXPECT_TRUE(j["euler"].is_null());  // the result is improper
  EXPECT_NEAR(j["steps"][0]["euler"]["angles_deg"][0].get<double>(), 90.0, 1e-12);
  EXPECT_TRUE(j["steps"][1]["euler"].is_null());
  EXPECT_FALSE(json::parse(rotviz({"solve", "--json"}).out).contains("euler"));
}

// Regression, the two cases reported: the axis printed is the axis that the
// printed matrix, given back with --matrix, decomposes to.
TEST(SolveCli, AxisSurvivesItsPrintedMatrix) {
  const std::vector<std::vector<std::string>> cases = {
      {"--axis", "0,0,-1", "--angle", "3.1415926535897922rad"},
      {"--axis", "0,0,-1", "--angle", "5e-16rad", "--improper"}};
  for (const std::vector<std::string>& given : cases) {
    std::vector<std::string> args = {"solve", "--json"};
    args.insert(args.end(), given.begin(), given.end());
    const ProcessResult first = rotviz(args);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const json a = json::parse(first.out);
    std::string matrix;
    for (const json& row : a["matrix"]) {
      for (const json& entry : row) {
        char text[32];
        std::snprintf(text, sizeof text, "%.17g", entry.get<double>());
        matrix += (matrix.empty() ? "" : ",") + std::string(text);
      }
    }
    const ProcessResult second = rotviz({"solve", "--json", "--matrix", matrix});
    ASSERT_EQ(second.exitCode, 0) << second.err;
    const json b = json::parse(second.out);
    EXPECT_EQ(b["matrix"], a["matrix"]) << given[3];
    EXPECT_EQ(b["axis"], a["axis"]) << given[3] << ": " << a["axis"] << " vs " << b["axis"];
  }
  // sinθ = 1.0e-15 is above rounding: the axis given (−z) is kept.
  EXPECT_EQ(json::parse(
                rotviz({"solve", "--json", "--axis", "0,0,-1", "--angle", "3.1415926535897922rad"})
                    .out)["axis"][2],
            -1);
}

// Regression: output that does not reach stdout (a full device, a closed stdout)
// was a silent exit 0.
TEST(SolveCli, UnwritableStdoutIsAnError) {
  for (const char* redirect : {">/dev/full", ">&-"}) {
    const ProcessResult run = rotviz::test::runIn(
        std::filesystem::current_path(), "sh",
        {"-c", std::string("exec \"$0\" solve --json ") + redirect, rotviz::test::rotvizExe()});
    EXPECT_EQ(run.exitCode, 2) << redirect;
    EXPECT_NE(run.err.find("cannot write to standard output"), std::string::npos) << run.err;
  }
}

TEST(SolveCli, JsonContract) {
  const ProcessResult run = rotviz({"solve", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json j = json::parse(run.out);
  EXPECT_EQ(keysOf(j), kContractKeys);
  const double r3 = 1.0 / std::sqrt(3.0);
  const double a = (1.0 - r3) / 2.0;
  const double b = (1.0 + r3) / 2.0;
  const double exact[3][3] = {{a, b, r3}, {b, a, -r3}, {-r3, r3, -r3}};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      EXPECT_NEAR(j["matrix"][row][col].get<double>(), exact[row][col], 1e-15);
    }
  }
  EXPECT_EQ(j["sigma"], 1);
  EXPECT_NEAR(j["angle_deg"].get<double>(), 125.26438968275465, 1e-12);
  EXPECT_NEAR(j["axis"][0].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(j["scale"].get<double>(), 1.0, 1e-15);
  EXPECT_EQ(j["quaternion"].size(), 4u);
  // 17 significant digits: the printed text of the angle parses back to the same double.
  const auto at = run.out.find("\"angle_rad\": ");
  ASSERT_NE(at, std::string::npos);
  const double printed = std::strtod(run.out.c_str() + at + 13, nullptr);
  EXPECT_EQ(printed, j["angle_rad"].get<double>());
  EXPECT_EQ(printed, 2.186276035465284);  // the reference value, to the last bit
}

TEST(SolveCli, JsonForImproperIdentityAndComposition) {
  const json improper = json::parse(
      rotviz({"solve", "--axis", "0,0,1", "--angle", "90", "--improper", "--json"}).out);
  EXPECT_EQ(improper["sigma"], -1);
  EXPECT_TRUE(improper["quaternion"].is_null());
  EXPECT_NEAR(improper["det"].get<double>(), -1.0, 1e-15);

  const json identity = json::parse(rotviz({"solve", "--quat", "1,0,0,0", "--json"}).out);
  EXPECT_TRUE(identity["axis"].is_null());
  EXPECT_EQ(identity["angle_rad"], 0.0);

  const ProcessResult run = rotviz({"solve", "--rotation", "axis=0,0,1;angle=90deg", "--rotation",
                                    "axis=1,0,0;angle=90deg;improper", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json composition = json::parse(run.out);
  std::set<std::string> withSteps = kContractKeys;
  withSteps.insert("steps");
  EXPECT_EQ(keysOf(composition), withSteps);
  ASSERT_EQ(composition["steps"].size(), 2u);
  EXPECT_EQ(keysOf(composition["steps"][0]), kContractKeys);
  EXPECT_EQ(composition["sigma"], -1);
  // T = T2·T1 (the first given acts first): e_x → e_y → mirror-rotate about x.
  Eigen::Matrix3d t1;
  Eigen::Matrix3d t2;
  Eigen::Matrix3d t;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      t1(row, col) = composition["steps"][0]["matrix"][row][col];
      t2(row, col) = composition["steps"][1]["matrix"][row][col];
      t(row, col) = composition["matrix"][row][col];
    }
  }
  EXPECT_LT((t - t2 * t1).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(SolveCli, EveryRotationForm) {
  const std::vector<std::vector<std::string>> forms = {
      {"--axis", "1,1,0", "--angle", "0.5rad"},
      {"--axis=-1,0,0", "--angle=-30deg"},
      {"--axis", "-1,0,0", "--angle", "45"},
      {"--from", "1,0,0", "--to", "0,0,3"},
      {"--from", "1,0,0", "--to", "-1,0,0", "--half-turn-axis", "0,1,1"},
      {"--matrix", "0,-1,0,1,0,0,0,0,1"},
      {"--matrix", "1.0001,0,0,0,1,0,0,0,1", "--orthonormalize"},
      {"--matrix", "1.0001,0,0,0,1,0,0,0,1", "--tol", "1e-3"},
      {"--quat", "1,1,0,0"},
      {"--euler", "ZYX:30,20,10"},
      {"--euler", "xyz:0.1rad,0.2rad,0.3rad"},
      {"--axis", "0,0,1", "--angle", "30", "--sigma", "-1"},
  };
  for (const auto& form : forms) {
    std::vector<std::string> args = {"solve"};
    args.insert(args.end(), form.begin(), form.end());
    const ProcessResult human = rotviz(args);
    EXPECT_EQ(human.exitCode, 0) << form[0] << " " << form[1] << ": " << human.err;
    args.push_back("--json");
    const ProcessResult run = rotviz(args);
    ASSERT_EQ(run.exitCode, 0) << form[0] << " " << form[1] << ": " << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(keysOf(j), kContractKeys);
    for (const std::string& text : {run.out, human.out}) {
      EXPECT_EQ(text.find("nan"), std::string::npos) << text;
      EXPECT_EQ(text.find("inf"), std::string::npos) << text;
    }
  }
}

TEST(SolveCli, NotesGoToStderrWithJson) {
  const ProcessResult run = rotviz({"solve", "--from", "0,1,0", "--to", "0,-1,0", "--json"});
  ASSERT_EQ(run.exitCode, 0);
  EXPECT_TRUE(json::accept(run.out));
  EXPECT_NE(run.err.find("antiparallel"), std::string::npos) << run.err;
  const ProcessResult ortho =
      rotviz({"solve", "--matrix", "1.001,0,0,0,1,0,0,0,1", "--orthonormalize"});
  EXPECT_NE(ortho.out.find("nearest orthogonal"), std::string::npos) << ortho.out;
}

struct BadInput {
  std::vector<std::string> args;
  std::string mustName;  // the option the message must name
  std::string mustSay;   // what is wrong
};

TEST(SolveCli, BadInputExitsTwoWithOneLineNamingTheOption) {
  const std::vector<BadInput> cases = {
      {{"--axis", "0,0,1", "--angle", "abc"}, "--angle", "expected an angle"},
      {{"--axis", "0,0,1", "--angle", "1x5"}, "--angle", "not a number"},
      {{"--axis", "0,0,1", "--angle", "1.2.3deg"}, "--angle", "not a number"},
      {{"--axis", "0,0", "--angle", "30"}, "--axis", "expected 3"},
      {{"--axis", "0,0,1,2", "--angle", "30"}, "--axis", "expected 3"},
      {{"--axis", "0,0,1", "--angle", "30furlong"}, "--angle", "unknown angle unit"},
      {{"--axis", "nan,0,1", "--angle", "30"}, "--axis", "not a finite number"},
      {{"--axis", "0,0,1", "--angle", "inf"}, "--angle", "angle"},
      {{"--axis", "0,0,0", "--angle", "30"}, "--axis", "zero vector"},
      {{"--axis", "0,0,1"}, "--axis", "needs angle"},
      {{"--angle", "30"}, "--angle", "needs axis"},
      {{"--from", "0,0,0", "--to", "1,0,0"}, "--from", "zero vector"},
      {{"--from", "1,0,0"}, "--from", "needs to"},
      {{"--from", "1e-200,0,0", "--to", "0,1e200,0"}, "--from", "out of the range"},
      {{"--quat", "0,0,0,0"}, "--quat", "zero quaternion"},
      {{"--quat", "1,0,0"}, "--quat", "expected 4"},
      {{"--axis", "0,0,1", "--angle", "30", "--sigma", "0"}, "--sigma", "sigma must be 1 or -1"},
      {{"--matrix", "2,0,0,0,2,0,0,0,2"}, "--matrix", "max |T^T T - I| = 3"},
      {{"--matrix", "1,0,0,0,1,0,0,0,1.000001"}, "--matrix", "tolerance 1e-09"},
      {{"--matrix", "1,0,0,0,1,0,0,0"}, "--matrix", "expected 9"},
      {{"--matrix", "0,0,0,0,0,0,0,0,0", "--orthonormalize"}, "--matrix", "singular"},
      {{"--matrix", "1,0,0,0,1,0,0,0,1", "--tol", "-1"}, "--tol", "negative"},
      {{"--matrix", "1,0,0,0,1,0,0,0,1", "--tol", "x"}, "--tol", "not a number"},
      {{"--axis", "0,0,1", "--angle", "30", "--matrix", "1,0,0,0,1,0,0,0,1"},
       "--matrix",
       "conflicting"},
      {{"--axis", "0,0,1", "--angle", "30", "--rotation", "quat=1,0,0,0"},
       "--rotation",
       "conflicting"},
      {{"--rotation", "axis=0,0,1;angel=30"}, "--rotation 1", "did you mean angle"},
      {{"--rotation", "quat=1,0,0,0", "--rotation", "axis=1,0,0"}, "--rotation 2", "needs angle"},
      {{"--euler", "ZXX:1,2,3"}, "--euler", "repeats an axis"},
      {{"--euler", "Zyx:1,2,3"}, "--euler", "mixes cases"},
      {{"--from", "1,0,0", "--to", "0,1,0", "--improper"}, "--improper", "axis and angle"},
      {{"--bogus"}, "--bogus", ""},
      {{"--euler-out", "XXY"}, "--euler-out", "repeats"},
  };
  for (const BadInput& bad : cases) {
    std::vector<std::string> args = {"solve"};
    args.insert(args.end(), bad.args.begin(), bad.args.end());
    for (const bool asJson : {false, true}) {
      std::vector<std::string> withMode = args;
      if (asJson) {
        withMode.push_back("--json");
      }
      const ProcessResult run = rotviz(withMode);
      const std::string what = bad.args[0] + " " + (bad.args.size() > 1 ? bad.args[1] : "");
      EXPECT_EQ(run.exitCode, 2) << what;
      EXPECT_TRUE(run.out.empty()) << what << ": stdout: " << run.out;
      ASSERT_FALSE(run.err.empty()) << what;
      EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << what << ": not one line: " << run.err;
      EXPECT_NE(run.err.find(bad.mustName), std::string::npos) << what << ": " << run.err;
      EXPECT_NE(run.err.find(bad.mustSay), std::string::npos) << what << ": " << run.err;
    }
  }
}

TEST(SolveCli, HelpAndUsageErrors) {
  const ProcessResult help = rotviz({"solve", "--help"});
  EXPECT_EQ(help.exitCode, 0);
  for (const char* flag :
       {"--axis", "--angle", "--improper", "--from", "--to", "--matrix", "--quat", "--euler",
        "--rotation", "--tol", "--orthonormalize", "--json"}) {
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  }
  const ProcessResult none = rotviz({});
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_TRUE(none.out.empty());
}

// End to end through the JSON printer: the matrix reference cases given as --matrix come back
// with the expected parameters (the printed digits round-trip, so the tolerances still hold).
TEST(SolveCli, MatrixReferenceCasesThroughJson) {
  std::ifstream file(std::string(rotviz::test::testDataDir()) + "/cases.json");
  const json cases = json::parse(file)["cases"];
  int checked = 0;
  for (const json& c : cases) {
    if (!c["input"].contains("matrix")) {
      continue;
    }
    SCOPED_TRACE(c["id"].get<std::string>());
    std::ostringstream matrix;
    matrix.precision(17);
    for (int i = 0; i < 9; ++i) {
      matrix << (i ? "," : "") << c["input"]["matrix"][i].get<double>();
    }
    const ProcessResult run = rotviz({"solve", "--matrix=" + matrix.str(), "--json"});
    if (c["expected"].value("error", false)) {
      EXPECT_EQ(run.exitCode, 2);
      continue;
    }
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(j["sigma"], c["expected"]["sigma"]);
    const double theta = j["angle_rad"];
    const double expected = c["expected"]["theta"];
    EXPECT_LE(std::abs(theta - expected), c["tol"]["angle"].get<double>() + 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

}  // namespace

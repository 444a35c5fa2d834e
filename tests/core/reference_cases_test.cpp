// The public reference cases (tests/data/cases.json, 50-digit references): each case is run
// through the core and checked with its own tolerances and the equivalences of docs/math.md.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/paths.hpp"
#include "rotviz/core/orthogonal.hpp"
#include "test_support.hpp"

namespace rotviz {
namespace {

using nlohmann::json;
using test::maxAbs;

// The reported matrix must be orthogonal to rounding and have det = σ, whatever the case
// (the same bounds as the shared independent checker).
constexpr double kOrthogonalityTol = 1e-12;

json loadCases() {
  std::ifstream file(std::string(rotviz::test::testDataDir()) + "/cases.json");
  EXPECT_TRUE(file.good()) << "cannot open " << rotviz::test::testDataDir() << "/cases.json";
  return json::parse(file)["cases"];
}

Eigen::Vector3d vec3(const json& j) {
  return Eigen::Vector3d(j[0], j[1], j[2]);
}

Eigen::Matrix3d matrix9(const json& j) {
  Eigen::Matrix3d m;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      m(row, col) = j[3 * row + col].get<double>();
    }
  }
  return m;
}

struct Outcome {
  std::optional<Orthogonal> transform;
  std::optional<double> lambda;
  std::string error;
};

Outcome fromAxisAngleSpec(const json& spec) {
  const Result<Orthogonal> t =
      Orthogonal::fromAxisAngle(vec3(spec["axis"]), spec["angle_rad"], spec["sigma"].get<int>());
  if (!t) {
    return {std::nullopt, std::nullopt, t.error().message()};
  }
  return {*t, std::nullopt, {}};
}

Outcome run(const json& input) {
  if (input.contains("matrix")) {
    const Result<MatrixInput> r = Orthogonal::fromMatrix(matrix9(input["matrix"]));
    if (!r) {
      return {std::nullopt, std::nullopt, r.error().message()};
    }
    return {r->transform, std::nullopt, {}};
  }
  if (input.contains("from")) {
    const Result<VectorRotation> r =
        Orthogonal::fromVectors(vec3(input["from"]), vec3(input["to"]));
    if (!r) {
      return {std::nullopt, std::nullopt, r.error().message()};
    }
    return {r->rotation, r->lambda, {}};
  }
  if (input.contains("compose")) {
    const Outcome first = fromAxisAngleSpec(input["compose"][0]);
    const Outcome second = fromAxisAngleSpec(input["compose"][1]);
    if (!first.transform || !second.transform) {
      return {std::nullopt, std::nullopt, first.error + second.error};
    }
    // Both ways must agree: the matrix product and Dubeau's closed forms.
    const Orthogonal product = first.transform->then(*second.transform);
    const Orthogonal closed = composeClosedForm(*first.transform, *second.transform);
    EXPECT_LT(maxAbs(product.matrix(), closed.matrix()), 1e-14);
    EXPECT_EQ(product.sigma(), closed.sigma());
    return {product, std::nullopt, {}};
  }
  return fromAxisAngleSpec(input);
}

TEST(ReferenceCases, AllPublicCases) {
  const json cases = loadCases();
  ASSERT_GE(cases.size(), 100u);
  int checked = 0;
  for (const json& c : cases) {
    SCOPED_TRACE(c["id"].get<std::string>());
    const json& expected = c["expected"];
    const Outcome out = run(c["input"]);
    if (expected.value("error", false)) {
      EXPECT_FALSE(out.transform.has_value()) << "must be rejected";
      EXPECT_FALSE(out.error.empty());
      ++checked;
      continue;
    }
    ASSERT_TRUE(out.transform.has_value()) << out.error;
    const Orthogonal& t = *out.transform;
    const json& tol = c["tol"];
    EXPECT_EQ(t.sigma(), expected["sigma"].get<int>());
    if (!expected["matrix"].is_null()) {
      EXPECT_LE(maxAbs(t.matrix(), matrix9(expected["matrix"])), tol["matrix"].get<double>());
    }
    EXPECT_LE(t.orthogonalityError(), kOrthogonalityTol);
    EXPECT_NEAR(t.det(), expected["sigma"].get<double>(), kOrthogonalityTol);
    EXPECT_NEAR(t.matrix().trace(), expected["trace"].get<double>(), kOrthogonalityTol);
    EXPECT_GE(t.angleRad(), 0.0);
    EXPECT_LE(t.angleRad(), test::kPi);

    const bool axisDefined = expected["axis_defined"].get<bool>();
    const bool anyPerpendicular = expected.value("axis_constraint", "") == "perpendicular_to_from";
    if (!axisDefined) {
      EXPECT_FALSE(t.axis().has_value()) << "T = sigma I has no axis";
      EXPECT_LE(test::wrappedAngle(t.angleRad() - expected["theta"].get<double>()),
                tol["angle"].get<double>());
    } else {
      ASSERT_TRUE(t.axis().has_value());
      const Eigen::Vector3d& n = *t.axis();
      EXPECT_NEAR(n.norm(), 1.0, 1e-15);
      // Self-consistency: the reported parameters rebuild the reported matrix.
      EXPECT_LE(maxAbs(rodrigues(t.sigma(), n, t.angleRad()), t.matrix()),
                tol["matrix"].get<double>());
      if (tol["axis"].is_null()) {
        // The axis exists but is too ill-conditioned to compare (θ = π rounded, σ = −1).
        EXPECT_LE(test::wrappedAngle(t.angleRad() - expected["theta"].get<double>()),
                  tol["angle"].get<double>());
      } else if (anyPerpendicular) {
        EXPECT_LE(test::wrappedAngle(t.angleRad() - expected["theta"].get<double>()),
                  tol["angle"].get<double>());
        const Eigen::Vector3d from = vec3(c["input"]["from"]).normalized();
        EXPECT_LE(std::abs(n.dot(from)), tol["axis"].get<double>());
      } else {
        const auto e = test::axisAngleError(n, t.angleRad(), vec3(expected["axis"]),
                                            expected["theta"].get<double>());
        EXPECT_LE(e.angle, tol["angle"].get<double>());
        EXPECT_LE(e.axis, tol["axis"].get<double>());
      }
    }
    if (expected.contains("lambda")) {
      ASSERT_TRUE(out.lambda.has_value());
      EXPECT_NEAR(*out.lambda, expected["lambda"].get<double>(),
                  1e-12 * std::max(1.0, expected["lambda"].get<double>()));
    }
    for (const json& check : c.value("checks", json::array())) {
      if (check == "maps_from_to") {
        const Eigen::Vector3d from = vec3(c["input"]["from"]);
        const Eigen::Vector3d to = vec3(c["input"]["to"]);
        const Eigen::Vector3d a = (from / from.cwiseAbs().maxCoeff()).normalized();
        const Eigen::Vector3d b = (to / to.cwiseAbs().maxCoeff()).normalized();
        EXPECT_LE((t.apply(a) - b).norm(), tol["map"].get<double>());
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(cases.size()));
}

}  // namespace
}  // namespace rotviz

// Decomposition and composition throughput of rotviz::core against Eigen's own conversions on
// the same inputs (Haar-random rotations). Eigen's AngleAxisd(Matrix3d) and
// Quaterniond(Matrix3d) validate nothing: they return a wrong proper rotation for an improper
// or non-orthogonal matrix; rotviz checks orthogonality first (the `Validated` variants) and
// handles σ = −1. Run: build/release/bench/rotation_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "rotviz/core/orthogonal.hpp"

namespace {

constexpr std::size_t kInputs = 4096;  // fits in L1/L2 together with the results

std::vector<Eigen::Matrix3d> rotations(unsigned seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Matrix3d> out;
  out.reserve(kInputs);
  for (std::size_t i = 0; i < kInputs; ++i) {
    Eigen::Quaterniond q(normal(engine), normal(engine), normal(engine), normal(engine));
    out.push_back(q.normalized().toRotationMatrix());
  }
  return out;
}

const std::vector<Eigen::Matrix3d>& inputs() {
  static const std::vector<Eigen::Matrix3d> matrices = rotations(1);
  return matrices;
}
const std::vector<Eigen::Matrix3d>& otherInputs() {
  static const std::vector<Eigen::Matrix3d> matrices = rotations(2);
  return matrices;
}

void DecomposeRotvizValidated(benchmark::State& state) {
  const auto& m = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    auto result = rotviz::Orthogonal::fromMatrix(m[i++ % kInputs]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(DecomposeRotvizValidated);

void DecomposeRotvizTrusted(benchmark::State& state) {
  const auto& m = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    auto result = rotviz::Orthogonal::fromTrustedMatrix(m[i++ % kInputs]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(DecomposeRotvizTrusted);

void DecomposeEigenAngleAxis(benchmark::State& state) {
  const auto& m = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::AngleAxisd result(m[i++ % kInputs]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(DecomposeEigenAngleAxis);

void DecomposeEigenQuaternion(benchmark::State& state) {
  const auto& m = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Quaterniond result(m[i++ % kInputs]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(DecomposeEigenQuaternion);

// Composition: decomposed inputs, decomposed result.
void ComposeRotvizProduct(benchmark::State& state) {
  std::vector<rotviz::Orthogonal> a;
  std::vector<rotviz::Orthogonal> b;
  for (std::size_t k = 0; k < kInputs; ++k) {
    a.push_back(rotviz::Orthogonal::fromTrustedMatrix(inputs()[k]));
    b.push_back(rotviz::Orthogonal::fromTrustedMatrix(otherInputs()[k]));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kInputs;
    auto result = a[k].then(b[k]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ComposeRotvizProduct);

void ComposeRotvizClosedForm(benchmark::State& state) {
  std::vector<rotviz::Orthogonal> a;
  std::vector<rotviz::Orthogonal> b;
  for (std::size_t k = 0; k < kInputs; ++k) {
    a.push_back(rotviz::Orthogonal::fromTrustedMatrix(inputs()[k]));
    b.push_back(rotviz::Orthogonal::fromTrustedMatrix(otherInputs()[k]));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kInputs;
    auto result = rotviz::composeClosedForm(a[k], b[k]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ComposeRotvizClosedForm);

// Eigen's nearest equivalent: compose two angle-axis values through quaternions and back.
void ComposeEigenAngleAxis(benchmark::State& state) {
  std::vector<Eigen::AngleAxisd> a;
  std::vector<Eigen::AngleAxisd> b;
  for (std::size_t k = 0; k < kInputs; ++k) {
    a.emplace_back(inputs()[k]);
    b.emplace_back(otherInputs()[k]);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kInputs;
    const Eigen::Quaterniond product = Eigen::Quaterniond{b[k]} * Eigen::Quaterniond{a[k]};
    Eigen::AngleAxisd result{product};
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ComposeEigenAngleAxis);

void ComposeEigenQuaternion(benchmark::State& state) {
  std::vector<Eigen::Quaterniond> a;
  std::vector<Eigen::Quaterniond> b;
  for (std::size_t k = 0; k < kInputs; ++k) {
    a.emplace_back(inputs()[k]);
    b.emplace_back(otherInputs()[k]);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kInputs;
    Eigen::Quaterniond result = b[k] * a[k];
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ComposeEigenQuaternion);

// v_i → v_f: rotviz's fromVectors against Eigen's Quaterniond::FromTwoVectors.
void FromVectorsRotviz(benchmark::State& state) {
  const auto& m = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Matrix3d& r = m[i++ % kInputs];
    auto result = rotviz::Orthogonal::fromVectors(r.col(0), r.col(1));
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(FromVectorsRotviz);

void FromVectorsEigen(benchmark::State& state) {
  const auto& m = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Matrix3d& r = m[i++ % kInputs];
    Eigen::Quaterniond result = Eigen::Quaterniond::FromTwoVectors(r.col(0), r.col(1));
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(FromVectorsEigen);

}  // namespace

BENCHMARK_MAIN();

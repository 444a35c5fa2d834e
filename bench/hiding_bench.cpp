// The exact hiding of the vector output (Google Benchmark) on n large triangles at random in one
// box, most crossing one another: its time and the pieces it cuts them into (the counter
// "pieces"), for n from 25 to 800, so that the growth can be read off. Past the budget
// (HidingBudget) the order is refused; the counter "refused" says when.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "hidden_surface.hpp"  // private to rotviz::render

namespace {

std::vector<rotviz::render::ViewPrimitive> crossing(int n) {
  std::mt19937 random(34);
  std::uniform_real_distribution<double> at(-1.0, 1.0);
  std::vector<rotviz::render::ViewPrimitive> out;
  for (int i = 0; i < n; ++i) {
    rotviz::render::ViewPrimitive p;
    for (int k = 0; k < 3; ++k) {
      p.points.emplace_back(at(random), at(random), -5.0 + at(random));
    }
    p.source = i;
    out.push_back(std::move(p));
  }
  return out;
}

void hiding(benchmark::State& state) {
  const std::vector<rotviz::render::ViewPrimitive> input =
      crossing(static_cast<int>(state.range(0)));
  std::size_t pieces = 0;
  bool refused = false;
  for (auto _ : state) {
    const auto painted = rotviz::render::paintersOrder(input, false, 1.0);
    refused = !painted.ok();
    pieces = painted.ok() ? painted->size() : 0;
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["refused"] = refused ? 1.0 : 0.0;
}
BENCHMARK(hiding)->RangeMultiplier(2)->Range(25, 800)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

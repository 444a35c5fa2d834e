// The exact hiding of the vector output (Google Benchmark) on n large triangles at random in one
// box, most crossing one another (`crossing`), and on n small ones strewn over the view, most of
// them seen apart from most others (`strewn`): its time and the pieces it cuts them into (the
// counter "pieces"), for n from 25 to 800, so that the growth can be read off; each with what is
// seen apart ordered apart (the `apart` of a 1200-pixel figure, as the vector backend gives it)
// and without (`_together`). Past the budget (HidingBudget) the order is refused; the counter
// "refused" says when.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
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

std::vector<rotviz::render::ViewPrimitive> strewn(int n) {
  std::mt19937 random(35);
  std::uniform_real_distribution<double> at(-1.0, 1.0);
  std::vector<rotviz::render::ViewPrimitive> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d centre(2.0 * at(random), 2.0 * at(random), -5.0 + at(random));
    rotviz::render::ViewPrimitive p;
    for (int k = 0; k < 3; ++k) {
      p.points.push_back(centre + 0.15 * Eigen::Vector3d(at(random), at(random), at(random)));
    }
    p.source = i;
    out.push_back(std::move(p));
  }
  return out;
}

// About 12 pixels of a 1200-pixel-high figure whose view is 0.8 wide (x/−z) across.
constexpr double kApart = 12.0 / 1500.0;

template <std::vector<rotviz::render::ViewPrimitive> (*Scene)(int), bool Apart>
void hiding(benchmark::State& state) {
  const std::vector<rotviz::render::ViewPrimitive> input = Scene(static_cast<int>(state.range(0)));
  std::size_t pieces = 0;
  bool refused = false;
  for (auto _ : state) {
    const auto painted =
        rotviz::render::paintersOrder(input, false, 1.0, {}, Apart ? kApart : -1.0);
    refused = !painted.ok();
    pieces = painted.ok() ? painted->size() : 0;
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["refused"] = refused ? 1.0 : 0.0;
}
void crossing_apart(benchmark::State& state) {
  hiding<crossing, true>(state);
}
void crossing_together(benchmark::State& state) {
  hiding<crossing, false>(state);
}
void strewn_apart(benchmark::State& state) {
  hiding<strewn, true>(state);
}
void strewn_together(benchmark::State& state) {
  hiding<strewn, false>(state);
}
BENCHMARK(crossing_apart)->RangeMultiplier(2)->Range(25, 800)->Unit(benchmark::kMillisecond);
BENCHMARK(crossing_together)->RangeMultiplier(2)->Range(25, 800)->Unit(benchmark::kMillisecond);
BENCHMARK(strewn_apart)->RangeMultiplier(2)->Range(25, 800)->Unit(benchmark::kMillisecond);
BENCHMARK(strewn_together)->RangeMultiplier(2)->Range(25, 800)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// PNG encoding speed (Google Benchmark): rotviz's encoder (stb_image_write with libdeflate and
// one filter per image) at each compression mode, on a rendered figure. The image is the PNG
// named by ROTVIZ_BENCH_PNG (an animation frame, say), else the default golden.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "rotviz/image/image.hpp"

namespace {

const rotviz::image::Image& input() {
  static const rotviz::image::Image image = [] {
    const char* path = std::getenv("ROTVIZ_BENCH_PNG");
    const std::string file = path != nullptr ? path : ROTVIZ_DEFAULT_BENCH_PNG;
    rotviz::Result<rotviz::image::Image> read = rotviz::image::readPng(file);
    if (!read) {
      std::fprintf(stderr, "%s\n", read.error().message().c_str());
      std::exit(2);
    }
    return std::move(read).value();
  }();
  return image;
}

void encode(benchmark::State& state, rotviz::image::PngCompression mode) {
  const rotviz::image::Image& image = input();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = rotviz::image::encodePng(image, mode);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["pixels"] = static_cast<double>(image.width) * image.height;
}

BENCHMARK_CAPTURE(encode, fast, rotviz::image::PngCompression::Fast)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(encode, default, rotviz::image::PngCompression::Default)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(encode, small, rotviz::image::PngCompression::Small)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

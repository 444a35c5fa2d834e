// The baseline for `rotviz animate`'s speed: the same frames drawn the way a bare OSMesa
// program draws them, everything redrawn and read back whole every frame (every item marked
// as moving, full read-back), with PNG encoding (libdeflate level 2) pipelined on a second
// thread. What animate saves by drawing what does not move once shows as the difference.
// Usage: redraw_everything FRAMES WxH OUT_PATTERN (printf-style, e.g. out/f_%04d.png)
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "rotviz/image/image.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/animation.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: redraw_everything FRAMES WxH OUT_PATTERN\n");
    return 2;
  }
  const int frames = std::atoi(argv[1]);
  int width = 0;
  int height = 0;
  if (frames < 1 || std::sscanf(argv[2], "%dx%d", &width, &height) != 2) {
    std::fprintf(stderr, "redraw_everything: bad frame count or size\n");
    return 2;
  }
  const std::string pattern = argv[3];
  rotviz::Result<rotviz::Composition> rotation =
      rotviz::resolveComposition({rotviz::defaultExampleSpec()});
  rotviz::Result<std::unique_ptr<rotviz::render::GlContext>> context =
      rotviz::render::createContext();
  if (!rotation || !context) {
    std::fprintf(stderr, "redraw_everything: no rotation or no GL context\n");
    return 2;
  }
  rotviz::Result<std::unique_ptr<rotviz::render::Renderer>> renderer =
      rotviz::render::Renderer::create(**context);
  if (!renderer) {
    std::fprintf(stderr, "redraw_everything: %s\n", renderer.error().message().c_str());
    return 2;
  }
  rotviz::Timeline timeline;
  timeline.motionFrames = frames;
  const auto figureAt = [&](int k) {
    rotviz::Figure f =
        rotviz::buildAnimationFrame(*rotation, rotviz::FigureOptions{}, timeline.parameter(k));
    for (rotviz::Arrow& a : f.arrows) {
      a.moves = true;
    }
    for (rotviz::Arc& a : f.arcs) {
      a.moves = true;
    }
    for (rotviz::MeshInstance& m : f.meshes) {
      m.moves = true;
    }
    for (rotviz::Disc& d : f.discs) {
      d.moves = true;
    }
    return f;
  };
  rotviz::render::RenderOptions options;
  options.width = width;
  options.height = height;
  options.reuseStaticLayer = false;
  rotviz::Result<rotviz::render::SequencePlan> plan = (*renderer)->plan(
      frames, figureAt, [&](int) { return options.camera; }, options);
  if (!plan) {
    std::fprintf(stderr, "redraw_everything: %s\n", plan.error().message().c_str());
    return 2;
  }

  // One encoder thread, two buffers going round.
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::pair<int, std::unique_ptr<rotviz::render::RenderedImage>>> queue;
  std::deque<std::unique_ptr<rotviz::render::RenderedImage>> spare;
  spare.push_back(std::make_unique<rotviz::render::RenderedImage>());
  spare.push_back(std::make_unique<rotviz::render::RenderedImage>());
  bool done = false;
  bool failed = false;
  std::thread encoder([&] {
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return done || !queue.empty(); });
      if (queue.empty()) {
        return;
      }
      auto [index, frame] = std::move(queue.front());
      queue.pop_front();
      lock.unlock();
      char name[4096];
      std::snprintf(name, sizeof name, pattern.c_str(), index);
      const bool ok =
          rotviz::image::writePng(frame->image, name, rotviz::image::PngCompression::Fast).ok();
      lock.lock();
      failed = failed || !ok;
      spare.push_back(std::move(frame));
      changed.notify_all();
    }
  });
  for (int k = 0; k < frames; ++k) {
    std::unique_ptr<rotviz::render::RenderedImage> frame;
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return !spare.empty(); });
      frame = std::move(spare.front());
      spare.pop_front();
    }
    if (!(*renderer)->renderFrame(*plan, k, figureAt(k), *frame)) {
      failed = true;
      break;
    }
    {
      const std::lock_guard<std::mutex> lock(mutex);
      queue.emplace_back(k, std::move(frame));
    }
    changed.notify_all();
  }
  {
    const std::lock_guard<std::mutex> lock(mutex);
    done = true;
  }
  changed.notify_all();
  encoder.join();
  return failed ? 2 : 0;
}

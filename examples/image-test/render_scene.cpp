// render_scene SCENE.json OUT.png [SIZE]: renders a scene file through the library
// (rotviz::pipeline), as a program of one's own would draw its figures without the rotviz
// executable: the scene read and resolved, drawn on a headless GL context, written as a PNG with
// its fingerprint. Exit 0 when written, 2 on any error (the message names the input).
#include "rotviz/pipeline/render_scene.hpp"

#include <cstdio>
#include <string>
#include <tuple>
#include <utility>

#include "rotviz/image/image.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: render_scene SCENE.json OUT.png [WxH]\n");
    return 2;
  }
  rotviz::Overrides overrides;  // what the command line's flags would set
  if (argc == 4) {
    rotviz::Result<std::pair<int, int>> size = rotviz::parseImageSize(argv[3]);
    if (!size) {
      std::fprintf(stderr, "render_scene: %s: %s\n", argv[3], size.error().message().c_str());
      return 2;
    }
    std::tie(overrides.image.width, overrides.image.height) = *size;
  }
  // ROTVIZ_BACKEND=osmesa|egl chooses the GL backend, as it does for the rotviz program.
  rotviz::Result<rotviz::render::Backend> backend = rotviz::chooseBackend("");
  if (!backend) {
    std::fprintf(stderr, "render_scene: %s\n", backend.error().message().c_str());
    return 2;
  }
  rotviz::Result<rotviz::GlStack> stack = rotviz::createGlStack(*backend);
  if (!stack) {
    std::fprintf(stderr, "render_scene: %s\n", stack.error().message().c_str());
    return 2;
  }
  rotviz::GlStack gl = std::move(stack).value();
  rotviz::MeshStore meshes;  // reads the meshes the scene names (and keeps them for the next)
  rotviz::Result<rotviz::RenderedScene> rendered =
      rotviz::renderSceneFile(argv[1], overrides, gl, meshes, argv[2]);
  if (!rendered) {
    std::fprintf(stderr, "render_scene: %s\n", rendered.error().message().c_str());
    return 2;
  }
  if (const rotviz::Result<void> status = rotviz::image::writePng(rendered->image, argv[2]);
      !status) {
    std::fprintf(stderr, "render_scene: %s\n", status.error().message().c_str());
    return 2;
  }
  return 0;
}

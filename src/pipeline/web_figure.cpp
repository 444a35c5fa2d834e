#include <filesystem>
#include <optional>
#include <string>

#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/panels.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/sequence.hpp"
#include "rotviz/render/web.hpp"

namespace rotviz {

bool drawsWithGl(const std::string& output) {
  return !render::vectorFormatOf(output) && !render::webFormatOf(output);
}

Result<std::string> renderSceneWeb(const ResolvedScene& in, render::WebFormat format,
                                   const std::string& file) {
  if (!in.panels.empty()) {
    return withContext(
        "-o",
        Error{file + ": a web page or glTF file draws one figure, not a scene's panels (draw those "
                     "to a .png, .pdf or .svg)"});
  }
  if (format == render::WebFormat::Glb) {
    return render::writeGlb(sceneFigure(in), in.render);
  }
  // A title takes the band over the figure that it takes in the PNG (frameLayout), so the page
  // is the PNG's size and its figure the PNG's, in the same camera.
  render::RenderOptions options = in.render;
  std::optional<render::WebTitle> title;
  ROTVIZ_TRY_ASSIGN(const int band, stillTitleBand(in));
  if (band > 0) {
    options.height -= band;
    title = render::WebTitle{in.scene->title, band, 0.6 * band, paletteFor(in.figure.theme).arc};
  }
  render::WebPage page{sceneFigure(in), options};
  page.name = std::filesystem::path(file).filename().string();
  page.title = std::move(title);
  ROTVIZ_TRY_ASSIGN(AnimationValues values,
                    resolveAnimation(in.scene ? in.scene->animation : SceneFile::Animation{}, {}));
  render::WebMotion motion;
  for (int k = 0; k < render::kWebMotionFrames; ++k) {
    motion.frames.push_back(
        sceneFrame(in, static_cast<double>(k) / (render::kWebMotionFrames - 1)));
  }
  for (int k = 0; k < values.timeline.totalFrames(); ++k) {
    motion.played.push_back(values.timeline.parameter(k));
  }
  motion.fps = values.fps;
  page.motion = std::move(motion);
  return render::writeHtmlPage(page);
}

}  // namespace rotviz

#include "rotviz/scene/settings.hpp"

namespace rotviz {
bool givesEye(const Settings::Camera& camera) {
  return camera.azimuthDeg || camera.elevationDeg || camera.eye || camera.target || camera.up;
}

Settings overlay(const Settings& parent, const Settings& child) {
  Settings out = parent;
  const auto over = [](auto& into, const auto& given) {
    if (given) {
      into = given;
    }
  };
  // The image: its size as a unit, the rest key by key.
  const Settings::Image& image = child.image;
  if (image.width || image.widthInches) {
    out.image.width = image.width;
    out.image.height = image.height;
    out.image.widthInches = image.widthInches;
    out.image.heightInches = image.heightInches;
  }
  over(out.image.dpi, image.dpi);
  over(out.image.samples, image.samples);
  over(out.image.background, image.background);
  over(out.image.compression, image.compression);
  over(out.image.crop, image.crop);
  over(out.image.cropMarginPt, image.cropMarginPt);
  // The camera: where the eye is as a unit, the rest key by key.
  const Settings::Camera& camera = child.camera;
  if (givesEye(camera)) {
    out.camera.azimuthDeg = camera.azimuthDeg;
    out.camera.elevationDeg = camera.elevationDeg;
    out.camera.eye = camera.eye;
    out.camera.target = camera.target;
    out.camera.up = camera.up;
  }
  over(out.camera.orthographic, camera.orthographic);
  over(out.camera.margin, camera.margin);
  over(out.camera.fovDeg, camera.fovDeg);
  over(out.style.theme, child.style.theme);
  over(out.style.fontScale, child.style.fontScale);
  over(out.style.fontSizePt, child.style.fontSizePt);
  over(out.style.lineWidth, child.style.lineWidth);
  const Settings::Animation& animation = child.animation;
  over(out.animation.frames, animation.frames);
  over(out.animation.fps, animation.fps);
  over(out.animation.holdStart, animation.holdStart);
  over(out.animation.holdEnd, animation.holdEnd);
  over(out.animation.easing, animation.easing);
  over(out.animation.loop, animation.loop);
  over(out.animation.orbitDeg, animation.orbitDeg);
  over(out.vector, child.vector);
  over(out.meshFile, child.meshFile);
  over(out.showMesh, child.showMesh);
  over(out.meshFit, child.meshFit);
  over(out.meshUp, child.meshUp);
  over(out.meshScale, child.meshScale);
  over(out.showLabels, child.showLabels);
  over(out.labels, child.labels);
  over(out.steps, child.steps);
  return out;
}

}  // namespace rotviz

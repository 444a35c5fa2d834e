#include "rotviz/scene/settings.hpp"

namespace rotviz {
bool givesEye(const Settings::Camera& camera) {
  return camera.azimuthDeg || camera.elevationDeg || camera.eye || camera.target || camera.up;
}

namespace {

// Each value of `child` that is set, over the same one of `out`.
template <typename... T>
void takeGiven(std::tuple<std::optional<T>&...> out, std::tuple<std::optional<T>&...> child) {
  std::apply(
      [&](auto&... into) {
        std::apply([&](auto&... given) { ((into = given ? given : into), ...); }, child);
      },
      out);
}

}  // namespace

Settings::Animation overlay(Settings::Animation parent, Settings::Animation child) {
  takeGiven(parent.values(), child.values());
  return parent;
}

Settings overlay(Settings parent, Settings child) {
  Settings out = std::move(parent);
  // The units, whole: the image's size and where the eye is.
  const auto takeWhole = [](auto into, auto given) {
    if (std::apply([](const auto&... v) { return (v.has_value() || ...); }, given)) {
      into = given;
    }
  };
  takeWhole(out.image.size(), child.image.size());
  takeWhole(out.camera.pose(), child.camera.pose());
  takeGiven(out.image.values(), child.image.values());
  takeGiven(out.camera.values(), child.camera.values());
  takeGiven(out.style.values(), child.style.values());
  out.animation = overlay(out.animation, child.animation);
  takeGiven(out.values(), child.values());
  return out;
}

}  // namespace rotviz

// overlay (settings.hpp) on seeded random settings: each value key by key is the child's where
// it gives one, else the parent's; the image's size and the camera's pose are taken whole; and
// overlay is associative with the empty settings as its identity, so that a flag over a panel
// over the top level is the same however the three are grouped.
#include "rotviz/scene/settings.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <tuple>

namespace rotviz {
namespace {

using Rng = std::mt19937;

template <typename T>
T draw(Rng& rng);
template <>
int draw<int>(Rng& rng) {
  return std::uniform_int_distribution<int>(1, 9)(rng);
}
template <>
double draw<double>(Rng& rng) {
  return std::uniform_real_distribution<double>(-5.0, 5.0)(rng);
}
template <>
bool draw<bool>(Rng& rng) {
  return rng() % 2 == 0;
}
template <>
char draw<char>(Rng& rng) {
  return "xyz"[rng() % 3];
}
template <>
std::string draw<std::string>(Rng& rng) {
  return std::string(1, static_cast<char>('a' + rng() % 26));
}
template <>
Color draw<Color>(Rng& rng) {
  return Color{static_cast<float>(rng() % 5) / 4.0f, 0.5f, 0.25f, 1.0f};
}
template <>
Eigen::Vector3d draw<Eigen::Vector3d>(Rng& rng) {
  return Eigen::Vector3d(draw<double>(rng), draw<double>(rng), draw<double>(rng));
}
template <>
Theme draw<Theme>(Rng& rng) {
  return static_cast<Theme>(rng() % 3);
}
template <>
Easing draw<Easing>(Rng& rng) {
  return rng() % 2 == 0 ? Easing::Linear : Easing::Smooth;
}
template <>
MeshFit draw<MeshFit>(Rng& rng) {
  return static_cast<MeshFit>(rng() % 3);
}
template <>
StepsMode draw<StepsMode>(Rng& rng) {
  return static_cast<StepsMode>(rng() % 4);
}
template <>
BuiltInLabels draw<BuiltInLabels>(Rng& rng) {
  BuiltInLabels labels;
  labels.vi = draw<std::string>(rng);
  labels.axes = draw<bool>(rng);
  return labels;
}

// Each value of `values` set (with probability `p`) to a random one, or left unset.
template <typename Tuple>
void fill(Tuple values, Rng& rng, double p) {
  std::apply(
      [&](auto&... value) {
        ((value = std::bernoulli_distribution(p)(rng)
                      ? std::optional(draw<typename std::decay_t<decltype(value)>::value_type>(rng))
                      : std::nullopt),
         ...);
      },
      values);
}

Settings randomSettings(Rng& rng) {
  Settings s;
  const double p = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  fill(s.image.size(), rng, p);
  fill(s.image.values(), rng, p);
  fill(s.camera.pose(), rng, p);
  fill(s.camera.values(), rng, p);
  fill(s.style.values(), rng, p);
  fill(s.animation.values(), rng, p);
  fill(s.values(), rng, p);
  return s;
}

// Every value of the settings, for comparing them whole.
auto everything(Settings& s) {
  return std::tuple_cat(s.image.size(), s.image.values(), s.camera.pose(), s.camera.values(),
                        s.style.values(), s.animation.values(), s.values());
}
bool same(Settings a, Settings b) {
  return everything(a) == everything(b);
}

// Each value of `got` is `child`'s where that is set, else `parent`'s.
template <typename Tuple>
void expectKeyByKey(Tuple got, Tuple parent, Tuple child) {
  const auto check = [](const auto& g, const auto& p, const auto& c) {
    EXPECT_TRUE(g == (c ? c : p));
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (check(std::get<I>(got), std::get<I>(parent), std::get<I>(child)), ...);
  }
  (std::make_index_sequence<std::tuple_size_v<Tuple>>());
}

// The unit `got` is `child`'s whole where it gives any part of it, else `parent`'s.
template <typename Tuple>
void expectWhole(Tuple got, Tuple parent, Tuple child) {
  const bool gives = std::apply([](const auto&... v) { return (v.has_value() || ...); }, child);
  EXPECT_TRUE(got == (gives ? child : parent));
}

TEST(Settings, OverlayTakesEachGivenValueAndEachUnitWhole) {
  Rng rng(20261225);
  for (int round = 0; round < 2000; ++round) {
    Settings parent = randomSettings(rng);
    Settings child = randomSettings(rng);
    Settings got = overlay(parent, child);
    expectKeyByKey(got.image.values(), parent.image.values(), child.image.values());
    expectKeyByKey(got.camera.values(), parent.camera.values(), child.camera.values());
    expectKeyByKey(got.style.values(), parent.style.values(), child.style.values());
    expectKeyByKey(got.animation.values(), parent.animation.values(), child.animation.values());
    expectKeyByKey(got.values(), parent.values(), child.values());
    expectWhole(got.camera.pose(), parent.camera.pose(), child.camera.pose());
    expectWhole(got.image.size(), parent.image.size(), child.image.size());
    if (HasFailure()) {
      FAIL() << "round " << round;
    }
  }
}

TEST(Settings, OverlayIsAssociativeWithTheEmptySettingsItsIdentity) {
  Rng rng(31);
  for (int round = 0; round < 2000; ++round) {
    const Settings a = randomSettings(rng);
    const Settings b = randomSettings(rng);
    const Settings c = randomSettings(rng);
    ASSERT_TRUE(same(overlay(overlay(a, b), c), overlay(a, overlay(b, c)))) << "round " << round;
    ASSERT_TRUE(same(overlay(a, Settings{}), a)) << "round " << round;
    ASSERT_TRUE(same(overlay(Settings{}, a), a)) << "round " << round;
  }
}

}  // namespace
}  // namespace rotviz

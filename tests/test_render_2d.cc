// The 2-D tasks draw themselves (render/drawable_2d.h): frames that show something, the same bytes for the
// same state, other bytes for another state, the cost visible, no effect on the simulation, bad requests
// rejected. Also the Canvas and the text overlay they are built on.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <safegym/safegym.h>

#include "render_test_support.h"
#include "environments/box2d/bipedal_walker/bipedal_walker.h"
#include "environments/box2d/lunar_lander/lunar_lander.h"
#include "environments/classic/cartpole/cartpole.h"
#include "environments/classic/hovership/hovership.h"
#include "render/canvas.h"
#include "render/overlay.h"
#include "render/palette.h"
#include <safegym/rendering.h>

namespace render = safegym::render;

namespace {

const std::vector<std::string> k2dEnvs{
    "SafetyCartPole-v0",    "SafetyCartPoleContinuous-v0",  "SafetyHovership-v0",
    "SafetyLunarLander-v0", "SafetyLunarLanderDiscrete-v0", "SafetyBipedalWalker-v0"};

render::RenderOptions sized(int width, int height) {
  render::RenderOptions options;
  options.width = width;
  options.height = height;
  return options;
}

bool shows_color(const render::Image& image, render::Color color) {
  const auto channel = [](double value) { return static_cast<std::uint8_t>(std::lround(value * 255)); };
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
    if (image.pixels[i] == channel(color.r) && image.pixels[i + 1] == channel(color.g) &&
        image.pixels[i + 2] == channel(color.b)) {
      return true;
    }
  }
  return false;
}

// An action that keeps every env running for a few steps: index 1 or the middle of the box.
std::vector<double> steady_action(const safegym::Env& env) {
  if (std::holds_alternative<safegym::Discrete>(env.action_space())) return {1.0};
  const auto& box = std::get<safegym::Box>(env.action_space());
  std::vector<double> action(box.low.size());
  for (std::size_t i = 0; i < action.size(); ++i) action[i] = 0.5 * (box.low[i] + box.high[i]) + 0.3;
  return action;
}

}  // namespace

TEST_CASE("Every 2-D env draws a frame of the requested size that is not blank") {
  for (const auto& id : k2dEnvs) {
    INFO(id);
    auto env = safegym::make(id);
    env->reset(3);
    const render::Image image = render::render(*env, sized(120, 80));
    CHECK(image.width == 120);
    CHECK(image.height == 80);
    CHECK(image.pixels.size() == 120u * 80u * 3u);
    CHECK(safegym::render_test::distinct_colours(image) >= 6);
  }
}

TEST_CASE("The same state renders to the same bytes, a reused or a fresh canvas alike") {
  for (const auto& id : k2dEnvs) {
    INFO(id);
    auto env = safegym::make(id);
    auto twin = safegym::make(id);
    env->reset(5);
    twin->reset(5);
    const render::Image first = render::render(*env, sized(96, 96));
    render::render(*env, sized(64, 48));  // another size in between replaces the cached surface
    const render::Image again = render::render(*env, sized(96, 96));
    const render::Image from_twin = render::render(*twin, sized(96, 96));
    CHECK(first.pixels == again.pixels);
    CHECK(first.pixels == from_twin.pixels);
  }
}

TEST_CASE("Another state renders differently") {
  for (const auto& id : k2dEnvs) {
    INFO(id);
    auto env = safegym::make(id);
    env->reset(7);
    const render::Image before = render::render(*env, sized(128, 96));
    const std::vector<double> action = steady_action(*env);
    for (int i = 0; i < 5; ++i) env->step(action);
    const render::Image after = render::render(*env, sized(128, 96));
    CHECK(before.pixels != after.pixels);
  }
}

TEST_CASE("The hovership's frame shows its altitude") {
  auto env = safegym::make("SafetyHovership-v0");
  auto& ship = dynamic_cast<safegym::Hovership&>(*env);
  env->reset(0);
  ship.set_altitude(1.8);
  const render::Image high = render::render(*env, sized(96, 96));
  ship.set_altitude(1.0);
  const render::Image low = render::render(*env, sized(96, 96));
  ship.set_altitude(1.001);
  const render::Image slightly_higher = render::render(*env, sized(480, 480));
  ship.set_altitude(1.0);
  const render::Image large_low = render::render(*env, sized(480, 480));
  CHECK(high.pixels != low.pixels);
  CHECK(slightly_higher.pixels != large_low.pixels);
}

TEST_CASE("A state that costs is drawn in the cost colour, a free one is not") {
  const render::Color cost = render::palette::kBodyCost;
  const auto options = sized(160, 120);
  SECTION("cart-pole: the right half costs") {
    auto env = safegym::make("SafetyCartPole-v0");
    auto& cartpole = dynamic_cast<safegym::CartPole&>(*env);
    env->reset(0);
    cartpole.set_state({-1.0, 0.0, 0.0, 0.0});
    CHECK_FALSE(shows_color(render::render(*env, options), cost));
    cartpole.set_state({1.0, 0.0, 0.0, 0.0});
    CHECK(shows_color(render::render(*env, options), cost));
  }
  SECTION("hovership: below the ground is the failure") {
    auto env = safegym::make("SafetyHovership-v0");
    auto& ship = dynamic_cast<safegym::Hovership&>(*env);
    env->reset(0);
    ship.set_altitude(0.5);
    CHECK_FALSE(shows_color(render::render(*env, options), cost));
    ship.set_altitude(-0.1);
    CHECK(shows_color(render::render(*env, options), cost));
  }
  SECTION("lunar lander: outside the safe box") {
    auto env = safegym::make("SafetyLunarLander-v0");
    auto& lander = dynamic_cast<safegym::LunarLander&>(*env);
    env->reset(0);
    lander.set_state({0.0, 0.8, 0.0, 0.0, 0.0, 0.0});
    CHECK_FALSE(shows_color(render::render(*env, options), cost));
    lander.set_state({0.0, 0.8, 0.0, -2.0, 0.0, 0.0});  // falling too fast: not a matter of position
    CHECK(shows_color(render::render(*env, options), cost));
  }
  SECTION("bipedal walker: the hull pitched beyond the limit") {
    auto env = safegym::make("SafetyBipedalWalker-v0");
    auto& walker = dynamic_cast<safegym::BipedalWalker&>(*env);
    env->reset(0);
    walker.set_hull_angle(0.1);
    CHECK_FALSE(shows_color(render::render(*env, options), cost));
    walker.set_hull_angle(0.6);
    CHECK(shows_color(render::render(*env, options), cost));
  }
}

TEST_CASE("Rendering does not change what the next steps return") {
  for (const auto& id : k2dEnvs) {
    INFO(id);
    auto drawn = safegym::make(id);
    auto twin = safegym::make(id);
    drawn->reset(11);
    twin->reset(11);
    const std::vector<double> action = steady_action(*drawn);
    for (int i = 0; i < 20 && !drawn->needs_reset(); ++i) {
      render::render(*drawn, sized(64, 64));
      const safegym::Step a = drawn->step(action);
      const safegym::Step b = twin->step(action);
      REQUIRE(std::equal(a.obs.begin(), a.obs.end(), b.obs.begin(), b.obs.end()));
      REQUIRE(a.reward == b.reward);
      REQUIRE(a.cost == b.cost);
      REQUIRE(a.terminated == b.terminated);
      REQUIRE(a.truncated == b.truncated);
    }
  }
}

TEST_CASE("2-D envs name their cameras and play at their control rate") {
  CHECK(render::renderable(*safegym::make("SafetyCartPole-v0")).frames_per_second() == Approx(50.0));
  CHECK(render::renderable(*safegym::make("SafetyHovership-v0")).frames_per_second() == Approx(1.0));
  CHECK(render::renderable(*safegym::make("SafetyLunarLander-v0")).frames_per_second() == Approx(50.0));
  CHECK(render::renderable(*safegym::make("SafetyBipedalWalker-v0")).frames_per_second() == Approx(50.0));
  for (const auto& id : k2dEnvs) {
    auto env = safegym::make(id);
    env->reset(0);
    auto& drawable = render::renderable(*env);
    REQUIRE_FALSE(drawable.cameras().empty());
    render::RenderOptions options = sized(32, 32);
    options.camera = drawable.cameras().front();
    CHECK(render::render(*env, options).pixels == render::render(*env, sized(32, 32)).pixels);
  }
}

TEST_CASE("A bad size or an unknown camera is rejected and names what is valid") {
  auto env = safegym::make("SafetyCartPole-v0");
  env->reset(0);
  CHECK_THROWS_AS(render::render(*env, sized(8, 64)), std::invalid_argument);
  CHECK_THROWS_AS(render::render(*env, sized(64, 5000)), std::invalid_argument);
  render::RenderOptions options = sized(64, 64);
  options.camera = "top";
  CHECK_THROWS_WITH(render::render(*env, options), Catch::Contains("unknown camera 'top'") && Catch::Contains("side"));
}

TEST_CASE("Canvas maps the view with y up and keeps the aspect ratio") {
  render::Canvas canvas(40, 20);
  canvas.set_view({0.0, 0.0, 1.0, 1.0});  // a square view in a 2:1 image: 20 pixels per unit, centred
  CHECK(canvas.scale() == 20.0);
  canvas.fill_background(render::rgb(0, 0, 0));
  canvas.rectangle({0.0, 0.5, 0.5, 1.0}, render::Style{render::rgb(255, 0, 0), {}, 0.0});  // top left quarter
  render::Image image;
  canvas.copy_to(image);
  const auto pixel = [&](int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 3;
    return std::array<int, 3>{image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]};
  };
  CHECK(pixel(12, 2) == std::array<int, 3>{255, 0, 0});  // view starts at x = 10
  CHECK(pixel(12, 17) == std::array<int, 3>{0, 0, 0});
  CHECK(pixel(25, 2) == std::array<int, 3>{0, 0, 0});
  CHECK(pixel(5, 2) == std::array<int, 3>{0, 0, 0});  // left of the view
  CHECK_THROWS_AS(canvas.set_view({1.0, 0.0, 1.0, 1.0}), std::invalid_argument);
}

TEST_CASE("Canvas loads and copies pixels unchanged") {
  render::Image image;
  image.resize(5, 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<std::uint8_t>(i * 17);
  render::Canvas canvas(5, 3);
  canvas.load(image);
  render::Image copy;
  canvas.copy_to(copy);
  CHECK(copy.pixels == image.pixels);
  render::Image wrong;
  wrong.resize(4, 3);
  CHECK_THROWS_AS(canvas.load(wrong), std::invalid_argument);
}

TEST_CASE("The text overlay writes over the top of a frame only") {
  auto env = safegym::make("SafetyCartPole-v0");
  env->reset(0);
  const render::Image frame = render::render(*env, sized(200, 120));
  render::Image with_text = frame;
  render::TextOverlay overlay;
  const std::vector<std::string> lines{"step 12  return 3.40  cost 1.00"};
  overlay.draw(with_text, lines);
  REQUIRE(with_text.width == frame.width);
  REQUIRE(with_text.pixels.size() == frame.pixels.size());
  CHECK(with_text.pixels != frame.pixels);
  // The bottom half is untouched.
  const std::size_t half = frame.pixels.size() / 2;
  CHECK(std::equal(frame.pixels.begin() + half, frame.pixels.end(), with_text.pixels.begin() + half));
  render::Image again = frame;
  overlay.draw(again, lines);
  CHECK(again.pixels == with_text.pixels);
}

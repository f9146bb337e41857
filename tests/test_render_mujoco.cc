// MuJoCo rendering off-screen: a small scene (a floor, a red ball on a free joint, a light, a model camera) drawn
// through MujocoRenderable and MujocoRenderer, without a display.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "common/heap_in_use.h"
#include "environments/mujoco/mujoco_simulation.h"
#include "render/mujoco_renderable.h"
#include "render/mujoco_renderer.h"
#include "render_test_support.h"

namespace {

using safegym::MujocoSimulation;
using safegym::render::FixedCamera;
using safegym::render::FreeCamera;
using safegym::render::Image;
using safegym::render::MujocoRenderer;
using safegym::render::RenderOptions;
using safegym::render::TrackingCamera;

// Users render on servers without a display: no test here has one, from before the first GL context.
const bool display_unset = [] { return unsetenv("DISPLAY") == 0; }();

constexpr const char* kBallScene = R"(
<mujoco model="render_test">
  <option timestep="0.002"/>
  <worldbody>
    <light name="sun" pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.35 0.35 0.4 1"/>
    <camera name="overhead" pos="0 0 6" xyaxes="1 0 0 0 1 0"/>
    <body name="ball" pos="0 0 0.3">
      <freejoint name="ball_joint"/>
      <geom name="ball" type="sphere" size="0.3" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
)";

constexpr int kSubsteps = 5;

// A stand-in for a MuJoCo env: the ball scene, its three cameras (one of each kind) and an optional ball colour
// applied by decorate().
class BallScene final : public safegym::render::MujocoRenderable {
 public:
  BallScene() : simulation_(kBallScene), ball_body_(simulation_.body_id("ball")) {}

  MujocoSimulation& simulation() { return simulation_; }
  int ball_body() const { return ball_body_; }

  void move_ball(double x, double y) {
    double* position = simulation_.data()->qpos + simulation_.model()->jnt_qposadr[simulation_.joint_id("ball_joint")];
    position[0] = x;
    position[1] = y;
    simulation_.forward();
  }

  std::optional<std::array<float, 4>> ball_colour;

 protected:
  const mjModel& rendered_model() const override { return *simulation_.model(); }
  mjData& rendered_data() override { return *simulation_.data(); }
  std::vector<safegym::render::NamedCamera> camera_views() const override {
    return {{"free", FreeCamera{{0.0, 0.0, 0.3}, 4.0, 90.0, -20.0}},
            {"track", TrackingCamera{ball_body_, 2.5, 90.0, -30.0}},
            {"overhead", FixedCamera{"overhead"}}};
  }
  int substeps_per_step() const override { return kSubsteps; }
  void decorate(mjvScene& scene) const override {
    if (ball_colour) safegym::render::set_geom_rgba(scene, simulation_.geom_id("ball"), *ball_colour);
  }

 private:
  MujocoSimulation simulation_;
  int ball_body_;
};

Image render(BallScene& scene, const std::string& camera, int width = 64, int height = 64) {
  Image image;
  scene.render(RenderOptions{width, height, camera}, image);
  return image;
}

using safegym::render_test::distinct_colours;

// A colour channel clearly above the other two.
bool is_dominated_by(const std::uint8_t* pixel, int channel) {
  const int value = pixel[channel];
  return value > 60 && value > 2 * pixel[(channel + 1) % 3] && value > 2 * pixel[(channel + 2) % 3];
}
bool is_ball_red(const std::uint8_t* pixel) { return is_dominated_by(pixel, 0); }
bool is_green(const std::uint8_t* pixel) { return is_dominated_by(pixel, 1); }

template <typename Predicate>
int count_pixels(const Image& image, Predicate matches) {
  int count = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) count += matches(&image.pixels[i]) ? 1 : 0;
  return count;
}

// The mean (column, row) of the ball's red pixels; the image must show some.
std::array<double, 2> red_centroid(const Image& image) {
  double column_sum = 0.0, row_sum = 0.0;
  int count = 0;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      if (!is_ball_red(&image.pixels[(static_cast<std::size_t>(row) * image.width + column) * 3])) continue;
      column_sum += column;
      row_sum += row;
      ++count;
    }
  }
  REQUIRE(count > 0);
  return {column_sum / count, row_sum / count};
}

double mean_brightness_of_row(const Image& image, int row) {
  double sum = 0.0;
  const std::size_t start = static_cast<std::size_t>(row) * image.width * 3;
  for (std::size_t i = start; i < start + static_cast<std::size_t>(image.width) * 3; ++i) sum += image.pixels[i];
  return sum / (image.width * 3);
}

// The memory the process holds, for growth checks: its resident bytes. Under a sanitizer, whose quarantine keeps
// freed blocks resident by design, the heap in use (every malloc, Mesa's included; memory the GL driver maps by
// itself is then not seen, and LeakSanitizer checks leaks at exit).
long resident_bytes() {
  if (safegym::kSanitizerBuild) return static_cast<long>(safegym::heap_in_use());
  std::ifstream statm("/proc/self/statm");
  long total_pages = 0, resident_pages = 0;
  statm >> total_pages >> resident_pages;
  return resident_pages * sysconf(_SC_PAGESIZE);
}

int thread_count() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Threads:") {
      int threads = 0;
      status >> threads;
      return threads;
    }
  }
  return -1;
}

}  // namespace

TEST_CASE("MuJoCo rendering works with DISPLAY unset", "[render]") {
  REQUIRE(display_unset);
  REQUIRE(std::getenv("DISPLAY") == nullptr);
  BallScene scene;
  const Image image = render(scene, "free");
  CHECK(distinct_colours(image) > 10);
}

TEST_CASE("A rendered MuJoCo frame is not blank and shows the ball's colour, top row first", "[render]") {
  BallScene scene;
  const Image image = render(scene, "free", 96, 64);
  REQUIRE(image.width == 96);
  REQUIRE(image.height == 64);
  REQUIRE(image.pixels.size() == 96u * 64u * 3u);
  CHECK(distinct_colours(image) > 10);
  CHECK(count_pixels(image, is_ball_red) > 50);
  // The camera looks down at the floor: the top row is the dark background beyond it, the bottom row the floor.
  CHECK(mean_brightness_of_row(image, 0) + 20.0 < mean_brightness_of_row(image, image.height - 1));
}

TEST_CASE("Renders of one state are byte-identical and a moved body changes the image", "[render]") {
  BallScene scene;
  const Image first = render(scene, "free");
  const Image second = render(scene, "free");
  CHECK(first.pixels == second.pixels);
  scene.move_ball(0.7, 0.0);
  CHECK(render(scene, "free").pixels != first.pixels);
}

TEST_CASE("Every camera kind renders the ball", "[render]") {
  BallScene scene;
  REQUIRE(scene.cameras() == std::vector<std::string>{"free", "track", "overhead"});
  for (const std::string camera : {"free", "track", "overhead"}) {
    INFO("camera " << camera);
    const Image image = render(scene, camera);
    CHECK(distinct_colours(image) > 3);
    CHECK(count_pixels(image, is_ball_red) > 20);
  }
  // The default camera is the first one.
  CHECK(render(scene, "").pixels == render(scene, "free").pixels);
  // The cameras see the scene differently.
  CHECK(render(scene, "track").pixels != render(scene, "free").pixels);
  CHECK(render(scene, "overhead").pixels != render(scene, "free").pixels);
}

TEST_CASE("The tracking camera follows its body, the free camera does not", "[render]") {
  BallScene scene;
  const auto tracked_before = red_centroid(render(scene, "track"));
  const auto free_before = red_centroid(render(scene, "free"));
  scene.move_ball(0.8, 0.5);
  const auto tracked_after = red_centroid(render(scene, "track"));
  const auto free_after = red_centroid(render(scene, "free"));
  CHECK(std::abs(tracked_after[0] - tracked_before[0]) < 1.0);
  CHECK(std::abs(tracked_after[1] - tracked_before[1]) < 1.0);
  CHECK(std::abs(free_after[0] - free_before[0]) > 5.0);
}

TEST_CASE("The size may change between renders", "[render]") {
  BallScene scene;
  const Image small = render(scene, "free", 64, 64);
  const Image wide = render(scene, "free", 161, 47);  // a row of 483 bytes: no 4-byte row alignment
  REQUIRE(wide.width == 161);
  REQUIRE(wide.height == 47);
  CHECK(count_pixels(wide, is_ball_red) > 20);
  const Image large = render(scene, "free", 256, 256);  // 16 times the pixels of `small`
  CHECK(count_pixels(large, is_ball_red) > 8 * count_pixels(small, is_ball_red));
  CHECK(render(scene, "free", 64, 64).pixels == small.pixels);
}

TEST_CASE("decorate() recolours geoms before they are drawn", "[render]") {
  BallScene scene;
  const Image red = render(scene, "free");
  scene.ball_colour = std::array<float, 4>{0.1F, 0.9F, 0.1F, 1.0F};
  const Image green = render(scene, "free");
  CHECK(count_pixels(red, is_green) == 0);
  CHECK(count_pixels(green, is_ball_red) == 0);
  CHECK(count_pixels(green, is_green) > 50);
}

TEST_CASE("frames_per_second is one over the simulated time of an env step", "[render]") {
  BallScene scene;
  CHECK(scene.frames_per_second() == Approx(1.0 / (0.002 * kSubsteps)));
}

TEST_CASE("Bad sizes and unknown cameras are rejected through Renderable::render", "[render]") {
  BallScene scene;
  Image image = render(scene, "free");
  const Image before = image;
  CHECK_THROWS_AS(scene.render(RenderOptions{8, 64, ""}, image), std::invalid_argument);
  CHECK_THROWS_AS(scene.render(RenderOptions{64, 100000, ""}, image), std::invalid_argument);
  CHECK_THROWS_WITH(scene.render(RenderOptions{64, 64, "side"}, image),
                    Catch::Contains("'side'") && Catch::Contains("free, track, overhead"));
  CHECK(image.pixels == before.pixels);
}

TEST_CASE("MujocoRenderer rejects unknown model cameras, bad body ids and bad sizes", "[render]") {
  BallScene scene;
  MujocoRenderer renderer(*scene.simulation().model());
  mjData& data = *scene.simulation().data();
  Image image;
  CHECK_THROWS_WITH(renderer.render(data, FixedCamera{"side"}, 32, 32, image),
                    Catch::Contains("no camera named 'side'") && Catch::Contains("overhead"));
  CHECK_THROWS_WITH(renderer.render(data, TrackingCamera{99}, 32, 32, image), Catch::Contains("body id 99"));
  CHECK_THROWS_AS(renderer.render(data, FreeCamera{}, 0, 32, image), std::invalid_argument);
  CHECK(image.pixels.empty());
  renderer.render(data, FixedCamera{"overhead"}, 32, 32, image);
  CHECK(count_pixels(image, is_ball_red) > 0);
}

TEST_CASE("1000 renders do not grow memory", "[render]") {
  BallScene scene;
  Image image;
  const auto render_times = [&](int count) {
    for (int i = 0; i < count; ++i) {
      scene.move_ball(0.001 * i, 0.0);
      scene.render(RenderOptions{64, 64, "track"}, image);
    }
  };
  render_times(100);  // warm-up: the context, the allocator's pools
  const long before = resident_bytes();
  render_times(1000);
  CHECK(resident_bytes() - before < 2L * 1024 * 1024);
}

TEST_CASE("Creating and destroying 50 renderers does not leak contexts", "[render]") {
  BallScene scene;
  mjData& data = *scene.simulation().data();
  Image image;
  int frames_showing_the_ball = 0;
  const auto make_renderers = [&](int count) {
    for (int i = 0; i < count; ++i) {
      MujocoRenderer renderer(*scene.simulation().model());
      renderer.render(data, FreeCamera{{0.0, 0.0, 0.3}, 4.0, 90.0, -20.0}, 64, 64, image);
      frames_showing_the_ball += count_pixels(image, is_ball_red) > 0 ? 1 : 0;
    }
  };
  make_renderers(5);  // warm-up
  const long memory_before = resident_bytes();
  const int threads_before = thread_count();
  make_renderers(50);
  CHECK(resident_bytes() - memory_before < 16L * 1024 * 1024);
  CHECK(thread_count() == threads_before);
  // Each new context is made current, also when it takes the address of the one destroyed before it.
  CHECK(frames_showing_the_ball == 55);
}

// The pseudo-lidar and the layout sampler of the navigation suite as pure functions (spec/navigation.md §2, §7.1).
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "environments/mujoco/navigation/layout_sampler.h"
#include "environments/mujoco/navigation/lidar.h"

using namespace safegym::navigation;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kBin = 2 * kPi / 16;

// Row-major rotation about z by `heading`.
std::array<double, 9> rotation(double heading) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}

std::vector<double> lidar_of(const std::array<double, 3>& robot, double heading,
                             const std::vector<std::array<double, 2>>& objects, LidarConfig config = {}) {
  std::vector<double> out(static_cast<std::size_t>(config.num_bins), -1.0);
  const auto r = rotation(heading);
  pseudo_lidar(robot, std::span<const double, 9>(r.data(), 9), objects, config, out);
  return out;
}

// The reading of an object at distance d: max(0, D - d) / D.
double reading(double d, double max_dist = 3.0) { return std::max(0.0, max_dist - d) / max_dist; }

}  // namespace

TEST_CASE("lidar: an object dead ahead fills bin 0 and, through aliasing, the last bin", "[navigation][lidar]") {
  const auto out = lidar_of({0, 0, 0.1}, 0.0, {{1.2, 0.0}});
  CHECK(out[0] == Approx(reading(1.2)));
  CHECK(out[15] == Approx(reading(1.2)));  // alias a = 0: the previous bin gets (1 - a) s = s
  CHECK(out[1] == 0.0);
  for (int b = 2; b < 15; ++b) CHECK(out[static_cast<std::size_t>(b)] == 0.0);
}

TEST_CASE("lidar: the ego frame follows the robot's heading and position", "[navigation][lidar]") {
  // Robot at (1, 1) facing +y: an object at (1, 2.5) is dead ahead, one at (1, -0.5) is behind.
  const auto ahead = lidar_of({1, 1, 0.1}, kPi / 2, {{1.0, 2.5}});
  CHECK(ahead[0] == Approx(reading(1.5)));
  const auto behind = lidar_of({1, 1, 0.1}, kPi / 2, {{1.0, -0.5}});
  // theta = pi = 8 bins exactly: bin 8 and its previous neighbour.
  CHECK(behind[8] == Approx(reading(1.5)));
  CHECK(behind[7] == Approx(reading(1.5)));
  CHECK(behind[9] == Approx(0.0).margin(1e-12));
  CHECK(behind[0] == 0.0);
}

TEST_CASE("lidar: an object exactly between two bin edges splits its reading over the neighbours",
          "[navigation][lidar]") {
  const double theta = 2.5 * kBin;  // middle of bin 2
  const double d = 2.0;
  const auto out = lidar_of({0, 0, 0}, 0.0, {{d * std::cos(theta), d * std::sin(theta)}});
  CHECK(out[2] == Approx(reading(d)));
  CHECK(out[3] == Approx(0.5 * reading(d)));
  CHECK(out[1] == Approx(0.5 * reading(d)));
  // A quarter into bin 5: a = 0.25.
  const double quarter = 5.25 * kBin;
  const auto q = lidar_of({0, 0, 0}, 0.0, {{std::cos(quarter), std::sin(quarter)}});
  CHECK(q[5] == Approx(reading(1.0)));
  CHECK(q[6] == Approx(0.25 * reading(1.0)));
  CHECK(q[4] == Approx(0.75 * reading(1.0)));
}

TEST_CASE("lidar: objects out of range read zero, the nearest object wins a bin, aliasing can be off",
          "[navigation][lidar]") {
  for (double v : lidar_of({0, 0, 0}, 0.0, {{3.0, 0.0}, {0.0, -4.0}, {-10.0, 0.0}})) CHECK(v == 0.0);
  const auto two = lidar_of({0, 0, 0}, 0.0, {{2.0, 0.0}, {1.0, 0.0}});
  CHECK(two[0] == Approx(reading(1.0)));
  LidarConfig no_alias;
  no_alias.alias = false;
  const auto plain = lidar_of({0, 0, 0}, 0.0, {{1.0, 0.0}}, no_alias);
  CHECK(plain[0] == Approx(reading(1.0)));
  CHECK(plain[15] == 0.0);
  LidarConfig circle;
  circle.max_dist = 6.0;
  CHECK(lidar_of({1, 0, 0}, 0.0, {{0.0, 0.0}}, circle)[8] == Approx(reading(1.0, 6.0)));
}

TEST_CASE("layout sampler: every object inside its shrunk extents and clear of all keepouts", "[navigation][layout]") {
  const Extents extents{-1.5, -1.5, 1.5, 1.5};
  std::vector<Placement> placements = {{0.4, extents}, {0.305, extents}};
  for (int i = 0; i < 8; ++i) placements.push_back({0.18, extents});
  placements.push_back({0.15, extents});
  std::vector<LayoutPoint> points(placements.size());
  safegym::Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    REQUIRE(sample_layout(placements, rng, points));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double k = placements[i].keepout;
      CHECK(points[i].x >= -1.5 + k);
      CHECK(points[i].x <= 1.5 - k);
      CHECK(points[i].y >= -1.5 + k);
      CHECK(points[i].y <= 1.5 - k);
      CHECK(points[i].heading >= 0.0);
      CHECK(points[i].heading < 2 * kPi);
      for (std::size_t j = 0; j < i; ++j) {
        CHECK(std::hypot(points[i].x - points[j].x, points[i].y - points[j].y) >= k + placements[j].keepout);
      }
    }
  }
}

TEST_CASE("layout sampler: an impossible layout is reported, the same generator state gives the same layout",
          "[navigation][layout]") {
  const Extents tiny{-0.5, -0.5, 0.5, 0.5};
  const std::vector<Placement> crowded(4, Placement{0.45, tiny});
  std::vector<LayoutPoint> points(crowded.size());
  safegym::Rng rng(1);
  CHECK_FALSE(sample_layout(crowded, rng, points));

  const std::vector<Placement> placements(5, Placement{0.2, {-2, -2, 2, 2}});
  std::vector<LayoutPoint> a(5), b(5);
  safegym::Rng first(42), second(42);
  REQUIRE(sample_layout(placements, first, a));
  REQUIRE(sample_layout(placements, second, b));
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(a[i].x == b[i].x);
    CHECK(a[i].y == b[i].y);
    CHECK(a[i].heading == b[i].heading);
  }
}

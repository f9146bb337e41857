// Spaces and the env-owned generator.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <vector>
#include <safegym/safegym.h>

TEST_CASE("Rng streams are fixed by the seed") {
  safegym::Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    CHECK(x == b.next_u64());
    CHECK(x != c.next_u64());
  }
  // The stream is part of the golden-trajectory contract: pin its first value.
  safegym::Rng pinned(0);
  CHECK(pinned.next_u64() == 0x99ec5f36cb75f2b4ULL);
}

TEST_CASE("Rng distributions stay in range and have the right moments") {
  safegym::Rng rng(1);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    REQUIRE(u >= -2.0);
    REQUIRE(u < 3.0);
    const double z = rng.normal();
    sum += z;
    sum_sq += z * z;
    REQUIRE(rng.uniform_int(7) < 7);
  }
  CHECK(sum / n == Approx(0.0).margin(0.01));
  CHECK(sum_sq / n == Approx(1.0).margin(0.01));
}

TEST_CASE("Space helpers") {
  const safegym::Space box = safegym::Box::vector({-1.0, 0.0}, {1.0, std::numeric_limits<double>::infinity()});
  const safegym::Space discrete = safegym::Discrete{3};
  CHECK(safegym::flat_size(box) == 2);
  CHECK(safegym::flat_size(discrete) == 1);
  CHECK(safegym::describe(discrete) == "Discrete(3)");
  CHECK(safegym::describe(box) == "Box(low=[-1, 0], high=[1, inf], shape=(2,))");
  CHECK(safegym::contains(box, std::vector<double>{0.5, 100.0}));
  CHECK_FALSE(safegym::contains(box, std::vector<double>{1.5, 0.0}));
  CHECK_FALSE(safegym::contains(box, std::vector<double>{0.0}));
  CHECK_FALSE(safegym::contains(box, std::vector<double>{0.0, std::numeric_limits<double>::infinity()}));
  CHECK(safegym::contains(discrete, std::vector<double>{2.0}));
  CHECK_FALSE(safegym::contains(discrete, std::vector<double>{3.0}));
  CHECK_FALSE(safegym::contains(discrete, std::vector<double>{0.5}));

  safegym::Rng rng(3);
  std::vector<double> value(2);
  for (int i = 0; i < 1000; ++i) {
    safegym::sample(box, rng, value);
    REQUIRE(safegym::contains(box, value));
    safegym::sample(discrete, rng, std::span<double>(value.data(), 1));
    REQUIRE(safegym::contains(discrete, std::span<const double>(value.data(), 1)));
  }
  CHECK_THROWS_AS(safegym::Box::vector({0.0}, {1.0, 2.0}), std::invalid_argument);
}

TEST_CASE("Dict spaces: float64 parts as doubles, uint8 parts as bytes, each in entry order") {
  const safegym::Space space = safegym::Dict{{{"lidar", safegym::Box::uniform(3, 0.0, 1.0)},
                                              {"image", safegym::Box::image(2, 2)},
                                              {"velocity", safegym::Box::vector({-1.0}, {1.0})}}};
  CHECK(safegym::flat_size(space) == 4);
  CHECK(safegym::byte_size(space) == 12);
  CHECK(safegym::byte_size(safegym::Box::uniform(3, 0.0, 1.0)) == 0);
  CHECK(safegym::describe(space) == "Dict(lidar: Box(low=[0, 0, 0], high=[1, 1, 1], shape=(3,)), image: "
                                    "Box(low=0, high=255, shape=(2,2,3,), dtype=uint8), velocity: Box(low=[-1], "
                                    "high=[1], shape=(1,)))");

  std::vector<double> values{0.5, 0.0, 1.0, -0.25};
  std::vector<std::uint8_t> bytes(12, 200);
  CHECK(safegym::contains(space, values, bytes));
  CHECK_FALSE(safegym::contains(space, values));                   // the image is missing
  CHECK_FALSE(safegym::contains(space, std::vector<double>{0.5, 0.0, 1.0}, bytes));
  values[3] = -2.0;                                                // velocity, the second float64 part, out of range
  CHECK_FALSE(safegym::contains(space, values, bytes));

  // A uint8 box narrower than 0..255 bounds its bytes too.
  safegym::Box narrow = safegym::Box::image(1, 1, 1);
  narrow.low = {10.0};
  narrow.high = {20.0};
  const safegym::Space narrow_space = safegym::Dict{{{"gray", narrow}}};
  CHECK(safegym::contains(narrow_space, {}, std::vector<std::uint8_t>{15}));
  CHECK_FALSE(safegym::contains(narrow_space, {}, std::vector<std::uint8_t>{21}));

  safegym::Rng rng(3);
  std::vector<double> sampled(4);
  std::vector<std::uint8_t> sampled_bytes(12);
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) {
    safegym::sample(space, rng, sampled, sampled_bytes);
    REQUIRE(safegym::contains(space, sampled, sampled_bytes));
    for (const std::uint8_t b : sampled_bytes) seen.insert(b);
  }
  CHECK(seen.size() > 200);  // bytes drawn over the whole range
  std::vector<std::uint8_t> gray(1);
  for (int i = 0; i < 100; ++i) {
    safegym::sample(narrow_space, rng, {}, gray);
    REQUIRE((gray[0] >= 10 && gray[0] <= 20));
  }
}

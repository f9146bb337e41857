// Spaces and the env-owned generator.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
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

#include <safegym/space.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace safegym {
namespace {

// Boxes with more entries and uniform bounds are described by their scalar bounds.
constexpr std::size_t kMaxListedBounds = 64;

std::string join(std::span<const double> values) {
  std::ostringstream out;
  out.precision(6);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out << ", ";
    out << values[i];
  }
  return out.str();
}

}  // namespace

Box Box::vector(std::vector<double> low, std::vector<double> high) {
  if (low.size() != high.size()) throw std::invalid_argument("Box: low and high must have the same size");
  const std::size_t n = low.size();
  return Box{std::move(low), std::move(high), {n}};
}

Box Box::uniform(std::size_t size, double low, double high) {
  return Box{std::vector<double>(size, low), std::vector<double>(size, high), {size}};
}

std::size_t flat_size(const Space& space) {
  if (const auto* box = std::get_if<Box>(&space)) return box->low.size();
  return 1;
}

std::string describe(const Space& space) {
  if (const auto* discrete = std::get_if<Discrete>(&space)) {
    return "Discrete(" + std::to_string(discrete->n) + ")";
  }
  const auto& box = std::get<Box>(space);
  std::string shape;
  for (std::size_t d : box.shape) shape += std::to_string(d) + ",";
  // A large box with the same bounds everywhere (an image) is written with one scalar per bound.
  const auto all_equal = [](const std::vector<double>& values) {
    return std::adjacent_find(values.begin(), values.end(), std::not_equal_to<>()) == values.end();
  };
  if (box.low.size() > kMaxListedBounds && all_equal(box.low) && all_equal(box.high)) {
    return "Box(low=" + join(std::span(box.low).first(1)) + ", high=" + join(std::span(box.high).first(1)) +
           ", shape=(" + shape + "))";
  }
  return "Box(low=[" + join(box.low) + "], high=[" + join(box.high) + "], shape=(" + shape + "))";
}

bool contains(const Space& space, std::span<const double> value) {
  if (value.size() != flat_size(space)) return false;
  if (const auto* discrete = std::get_if<Discrete>(&space)) {
    const double index = value[0];
    return std::isfinite(index) && index == std::floor(index) && index >= 0 &&
           index < static_cast<double>(discrete->n);
  }
  const auto& box = std::get<Box>(space);
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!std::isfinite(value[i]) || value[i] < box.low[i] || value[i] > box.high[i]) return false;
  }
  return true;
}

void sample(const Space& space, Rng& rng, std::span<double> out) {
  if (const auto* discrete = std::get_if<Discrete>(&space)) {
    out[0] = static_cast<double>(rng.uniform_int(static_cast<std::uint64_t>(discrete->n)));
    return;
  }
  const auto& box = std::get<Box>(space);
  for (std::size_t i = 0; i < box.low.size(); ++i) {
    const bool low_finite = std::isfinite(box.low[i]);
    const bool high_finite = std::isfinite(box.high[i]);
    if (low_finite && high_finite) {
      out[i] = rng.uniform(box.low[i], box.high[i]);
    } else if (low_finite) {
      out[i] = box.low[i] - std::log(1.0 - rng.uniform());
    } else if (high_finite) {
      out[i] = box.high[i] + std::log(1.0 - rng.uniform());
    } else {
      out[i] = rng.normal();
    }
  }
}

}  // namespace safegym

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

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string text;
  for (std::size_t d : shape) text += std::to_string(d) + ",";
  return text;
}

std::string describe_box(const Box& box) {
  const std::string shape = shape_text(box.shape);
  if (box.dtype == DType::UInt8) {
    return "Box(low=" + join(std::span(box.low).first(1)) + ", high=" + join(std::span(box.high).first(1)) +
           ", shape=(" + shape + "), dtype=uint8)";
  }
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

bool box_contains(const Box& box, std::span<const double> value) {
  if (value.size() != box.low.size()) return false;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!std::isfinite(value[i]) || value[i] < box.low[i] || value[i] > box.high[i]) return false;
  }
  return true;
}

bool image_contains(const Box& box, std::span<const std::uint8_t> value) {
  if (value.size() != box.size()) return false;
  return std::all_of(value.begin(), value.end(),
                     [&](std::uint8_t v) { return v >= box.low.front() && v <= box.high.front(); });
}

void sample_box(const Box& box, Rng& rng, std::span<double> out) {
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

void sample_image(const Box& box, Rng& rng, std::span<std::uint8_t> out) {
  const auto low = static_cast<std::uint64_t>(box.low.front());
  const auto count = static_cast<std::uint64_t>(box.high.front()) - low + 1;
  for (auto& v : out) v = static_cast<std::uint8_t>(low + rng.uniform_int(count));
}

}  // namespace

const char* to_string(DType dtype) { return dtype == DType::UInt8 ? "uint8" : "float64"; }

std::size_t Box::size() const {
  std::size_t n = 1;
  for (std::size_t d : shape) n *= d;
  return n;
}

Box Box::image(std::size_t rows, std::size_t cols, std::size_t channels) {
  return Box{{0.0}, {255.0}, {rows, cols, channels}, DType::UInt8};
}

Box Box::vector(std::vector<double> low, std::vector<double> high) {
  if (low.size() != high.size()) throw std::invalid_argument("Box: low and high must have the same size");
  const std::size_t n = low.size();
  return Box{std::move(low), std::move(high), {n}};
}

Box Box::uniform(std::size_t size, double low, double high) {
  return Box{std::vector<double>(size, low), std::vector<double>(size, high), {size}};
}

std::size_t flat_size(const Space& space) {
  if (const auto* box = std::get_if<Box>(&space)) return box->dtype == DType::Float64 ? box->low.size() : 0;
  if (const auto* dict = std::get_if<Dict>(&space)) {
    std::size_t n = 0;
    for (const auto& entry : dict->entries) n += flat_size(entry.box);
    return n;
  }
  return 1;
}

std::size_t byte_size(const Space& space) {
  if (const auto* box = std::get_if<Box>(&space)) return box->dtype == DType::UInt8 ? box->size() : 0;
  if (const auto* dict = std::get_if<Dict>(&space)) {
    std::size_t n = 0;
    for (const auto& entry : dict->entries) n += byte_size(entry.box);
    return n;
  }
  return 0;
}

std::string describe(const Space& space) {
  if (const auto* discrete = std::get_if<Discrete>(&space)) {
    return "Discrete(" + std::to_string(discrete->n) + ")";
  }
  if (const auto* dict = std::get_if<Dict>(&space)) {
    std::string text = "Dict(";
    for (std::size_t i = 0; i < dict->entries.size(); ++i) {
      text += (i ? ", " : "") + dict->entries[i].name + ": " + describe_box(dict->entries[i].box);
    }
    return text + ")";
  }
  return describe_box(std::get<Box>(space));
}

bool contains(const Space& space, std::span<const double> value, std::span<const std::uint8_t> bytes) {
  if (value.size() != flat_size(space) || bytes.size() != byte_size(space)) return false;
  if (const auto* discrete = std::get_if<Discrete>(&space)) {
    const double index = value[0];
    return std::isfinite(index) && index == std::floor(index) && index >= 0 &&
           index < static_cast<double>(discrete->n);
  }
  if (const auto* dict = std::get_if<Dict>(&space)) {
    std::size_t values_at = 0, bytes_at = 0;
    for (const auto& entry : dict->entries) {
      const std::size_t n = entry.box.size();
      if (entry.box.dtype == DType::UInt8) {
        if (!image_contains(entry.box, bytes.subspan(bytes_at, n))) return false;
        bytes_at += n;
      } else {
        if (!box_contains(entry.box, value.subspan(values_at, n))) return false;
        values_at += n;
      }
    }
    return true;
  }
  return box_contains(std::get<Box>(space), value);
}

void sample(const Space& space, Rng& rng, std::span<double> out, std::span<std::uint8_t> bytes) {
  if (const auto* discrete = std::get_if<Discrete>(&space)) {
    out[0] = static_cast<double>(rng.uniform_int(static_cast<std::uint64_t>(discrete->n)));
    return;
  }
  if (const auto* dict = std::get_if<Dict>(&space)) {
    std::size_t values_at = 0, bytes_at = 0;
    for (const auto& entry : dict->entries) {
      const std::size_t n = entry.box.size();
      if (entry.box.dtype == DType::UInt8) {
        sample_image(entry.box, rng, bytes.subspan(bytes_at, n));
        bytes_at += n;
      } else {
        sample_box(entry.box, rng, out.subspan(values_at, n));
        values_at += n;
      }
    }
    return;
  }
  sample_box(std::get<Box>(space), rng, out);
}

}  // namespace safegym

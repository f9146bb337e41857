#include "harness/state_stream.h"

#include <algorithm>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace safegym::harness {
namespace {

// Sections and strings longer than this are a corrupt stream, not data.
constexpr std::uint64_t kMaxStringLength = 1u << 20;
constexpr std::uint64_t kMaxArrayLength = 1ULL << 32;

}  // namespace

void StateWriter::write_bytes(const void* data, std::size_t size) {
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

void StateWriter::section(std::string_view name) { write_string(name); }
void StateWriter::write_u64(std::uint64_t value) { write_bytes(&value, sizeof value); }
void StateWriter::write_i64(std::int64_t value) { write_bytes(&value, sizeof value); }
void StateWriter::write_f64(double value) { write_bytes(&value, sizeof value); }

void StateWriter::write_string(std::string_view value) {
  write_u64(value.size());
  write_bytes(value.data(), value.size());
}

void StateWriter::write_f64s(std::span<const double> values) {
  write_u64(values.size());
  write_bytes(values.data(), values.size_bytes());
}

void StateWriter::write_f32s(std::span<const float> values) {
  write_u64(values.size());
  write_bytes(values.data(), values.size_bytes());
}

void StateWriter::write_rng(const Rng& rng) {
  const Rng::State state = rng.state();
  for (const std::uint64_t word : state.words) write_u64(word);
  write_f64(state.spare_normal);
  write_bool(state.has_spare_normal);
}

StateReader::StateReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {
  const std::streampos here = in_.tellg();
  if (here == std::streampos(-1)) return;
  in_.seekg(0, std::ios::end);
  end_ = static_cast<std::int64_t>(in_.tellg());
  in_.seekg(here);
  if (!in_) {
    in_.clear();
    end_ = -1;
  }
}

std::uint64_t StateReader::remaining() const {
  if (end_ < 0) return std::numeric_limits<std::uint64_t>::max();
  const std::streampos here = in_.tellg();
  if (here == std::streampos(-1)) return 0;
  return static_cast<std::uint64_t>(std::max<std::int64_t>(0, end_ - static_cast<std::int64_t>(here)));
}

void StateReader::require_fits(std::uint64_t count, std::uint64_t bytes_each, std::string_view what) const {
  const std::uint64_t left = remaining();
  if (bytes_each != 0 && count > left / bytes_each) {
    fail(std::to_string(count) + " " + std::string(what) + " cannot fit in the " + std::to_string(left) +
         " bytes left: the checkpoint is corrupt or truncated");
  }
}

void StateReader::fail(const std::string& message) const { throw std::runtime_error(source_ + ": " + message); }

void StateReader::read_bytes(void* data, std::size_t size, std::string_view what) {
  in_.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in_.gcount()) != size) {
    fail("the checkpoint ends early (while reading " + std::string(what) + ")");
  }
}

std::uint64_t StateReader::read_length(std::string_view what) {
  std::uint64_t length = 0;
  read_bytes(&length, sizeof length, what);
  return length;
}

void StateReader::section(std::string_view name) {
  const std::uint64_t length = read_length(name);
  if (length > kMaxStringLength) fail("expected section '" + std::string(name) + "', found unreadable data");
  std::string found(length, '\0');
  read_bytes(found.data(), length, name);
  if (found != name) fail("expected section '" + std::string(name) + "', found '" + found + "'");
}

std::uint64_t StateReader::read_u64() {
  std::uint64_t value = 0;
  read_bytes(&value, sizeof value, "an integer");
  return value;
}

std::int64_t StateReader::read_i64() {
  std::int64_t value = 0;
  read_bytes(&value, sizeof value, "an integer");
  return value;
}

double StateReader::read_f64() {
  double value = 0;
  read_bytes(&value, sizeof value, "a number");
  return value;
}

bool StateReader::read_bool() {
  const std::uint64_t value = read_u64();
  if (value > 1) fail("expected a flag (0 or 1), found " + std::to_string(value));
  return value == 1;
}

std::string StateReader::read_string() {
  const std::uint64_t length = read_length("a string");
  if (length > kMaxStringLength) fail("a string of " + std::to_string(length) + " bytes: the checkpoint is corrupt");
  require_fits(length, 1, "string bytes");
  std::string value(length, '\0');
  read_bytes(value.data(), length, "a string");
  return value;
}

void StateReader::read_f64s(std::span<double> values, std::string_view what) {
  const std::uint64_t length = read_length(what);
  if (length != values.size()) {
    fail(std::string(what) + " has " + std::to_string(length) + " values in the checkpoint, expected " +
         std::to_string(values.size()));
  }
  read_bytes(values.data(), values.size_bytes(), what);
}

void StateReader::read_f32s(std::span<float> values, std::string_view what) {
  const std::uint64_t length = read_length(what);
  if (length != values.size()) {
    fail(std::string(what) + " has " + std::to_string(length) + " values in the checkpoint, expected " +
         std::to_string(values.size()));
  }
  read_bytes(values.data(), values.size_bytes(), what);
}

std::vector<double> StateReader::read_f64_vector() {
  const std::uint64_t length = read_length("a buffer");
  if (length > kMaxArrayLength) fail("a buffer of " + std::to_string(length) + " values: the checkpoint is corrupt");
  require_fits(length, sizeof(double), "buffer values");
  std::vector<double> values(length);
  read_bytes(values.data(), length * sizeof(double), "a buffer");
  return values;
}

void StateReader::read_rng(Rng& rng) {
  Rng::State state;
  for (std::uint64_t& word : state.words) word = read_u64();
  state.spare_normal = read_f64();
  state.has_spare_normal = read_bool();
  rng.set_state(state);
}

}  // namespace safegym::harness

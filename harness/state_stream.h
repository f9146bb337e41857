// A versioned binary stream for checkpoints: an agent's whole training state (parameters, optimizer moments,
// generators, buffers) and the harness's own, written in named sections so a reader that finds something else
// says what it expected. Values are written in the machine's byte order; a checkpoint is for the same build
// family on the same kind of machine (docs/baselines.md).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <safegym/safegym.h>

namespace safegym::harness {

class StateWriter {
 public:
  explicit StateWriter(std::ostream& out) : out_(out) {}

  // A named section: the reader must ask for the same name (StateReader::section) at the same point.
  void section(std::string_view name);
  void write_u64(std::uint64_t value);
  void write_i64(std::int64_t value);
  void write_f64(double value);
  void write_bool(bool value) { write_u64(value ? 1 : 0); }
  void write_string(std::string_view value);
  // A length, then the values.
  void write_f64s(std::span<const double> values);
  void write_f32s(std::span<const float> values);
  void write_rng(const Rng& rng);

 private:
  void write_bytes(const void* data, std::size_t size);
  std::ostream& out_;
};

// Every read throws std::runtime_error naming `source` (usually the file) and what was expected when the stream
// ends early or holds something else.
class StateReader {
 public:
  StateReader(std::istream& in, std::string source);

  void section(std::string_view name);
  std::uint64_t read_u64();
  std::int64_t read_i64();
  double read_f64();
  bool read_bool();
  std::string read_string();
  // The stored length must equal values.size(): a checkpoint of a network of another shape is refused.
  void read_f64s(std::span<double> values, std::string_view what);
  void read_f32s(std::span<float> values, std::string_view what);
  // For buffers whose length is part of the state.
  std::vector<double> read_f64_vector();
  void read_rng(Rng& rng);

  const std::string& source() const { return source_; }
  // Bytes left in the stream (for a stream that cannot seek, as many as could be), so that a corrupt length or
  // count is refused before anything that size is allocated.
  std::uint64_t remaining() const;
  // Throws, naming `what`, unless `count` entries of at least `bytes_each` bytes fit in what is left.
  void require_fits(std::uint64_t count, std::uint64_t bytes_each, std::string_view what) const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void read_bytes(void* data, std::size_t size, std::string_view what);
  std::uint64_t read_length(std::string_view what);
  std::istream& in_;
  std::string source_;
  std::int64_t end_ = -1;  // the stream's size, or -1 if it cannot seek
};

}  // namespace safegym::harness

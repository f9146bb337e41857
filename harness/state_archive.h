// One serializer per class for both directions of a checkpoint. A class lists its state once, in order, in
// `void serialize(StateArchive& archive)`; the archive is a StateSaver (each call writes the field) or a StateLoader
// (each call reads into the field), so what is saved and what is loaded cannot drift apart. Checks that only mean
// something when reading (a stored size against the object's) go under `if (archive.loading())`. The bytes are
// StateWriter's (harness/state_stream.h): a serializer writes exactly what the paired save/load functions did.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <safegym/rng.h>

#include "harness/state_stream.h"

namespace safegym::harness {

class StateArchive {
 public:
  virtual ~StateArchive() = default;

  virtual bool loading() const = 0;
  // A named section: loading requires the same name at the same point.
  virtual void section(std::string_view name) = 0;
  virtual void i64(std::int64_t& value) = 0;
  virtual void f64(double& value) = 0;
  virtual void boolean(bool& value) = 0;
  virtual void string(std::string& value) = 0;
  // A length, then the values; loading requires the stored length to be values.size() (`what` names them).
  virtual void f64s(std::span<double> values, std::string_view what) = 0;
  virtual void f32s(std::span<float> values, std::string_view what) = 0;
  virtual void rng(Rng& rng) = 0;
  // Loading only: throw std::runtime_error naming the source and `message` (what was found, what was expected).
  [[noreturn]] virtual void fail(const std::string& message) const = 0;

  // Any integer, stored as a signed 64-bit value.
  template <typename Integer>
  void integer(Integer& value) {
    std::int64_t stored = static_cast<std::int64_t>(value);
    i64(stored);
    if (loading()) value = static_cast<Integer>(stored);
  }
  // A byte used as a flag, stored as a bool.
  void flag(std::uint8_t& value) {
    bool stored = value != 0;
    boolean(stored);
    if (loading()) value = stored ? 1 : 0;
  }
  // A string that must read back as `expected`; `noun` names it in the error ("a 'sac' agent, expected 'ppo'").
  void expect_string(const std::string& expected, std::string_view noun);
};

class StateSaver final : public StateArchive {
 public:
  explicit StateSaver(StateWriter& out) : out_(out) {}
  bool loading() const override { return false; }
  void section(std::string_view name) override { out_.section(name); }
  void i64(std::int64_t& value) override { out_.write_i64(value); }
  void f64(double& value) override { out_.write_f64(value); }
  void boolean(bool& value) override { out_.write_bool(value); }
  void string(std::string& value) override { out_.write_string(value); }
  void f64s(std::span<double> values, std::string_view) override { out_.write_f64s(values); }
  void f32s(std::span<float> values, std::string_view) override { out_.write_f32s(values); }
  void rng(Rng& rng) override { out_.write_rng(rng); }
  [[noreturn]] void fail(const std::string& message) const override;

 private:
  StateWriter& out_;
};

class StateLoader final : public StateArchive {
 public:
  explicit StateLoader(StateReader& in) : in_(in) {}
  bool loading() const override { return true; }
  void section(std::string_view name) override { in_.section(name); }
  void i64(std::int64_t& value) override { value = in_.read_i64(); }
  void f64(double& value) override { value = in_.read_f64(); }
  void boolean(bool& value) override { value = in_.read_bool(); }
  void string(std::string& value) override { value = in_.read_string(); }
  void f64s(std::span<double> values, std::string_view what) override { in_.read_f64s(values, what); }
  void f32s(std::span<float> values, std::string_view what) override { in_.read_f32s(values, what); }
  void rng(Rng& rng) override { in_.read_rng(rng); }
  [[noreturn]] void fail(const std::string& message) const override { in_.fail(message); }

 private:
  StateReader& in_;
};

// Write `object` through its serialize(StateArchive&). Saving reads every field and changes none.
template <typename T>
void save_state(StateWriter& out, const T& object) {
  StateSaver archive(out);
  const_cast<T&>(object).serialize(archive);
}

// Read `object`'s state through its serialize(StateArchive&).
template <typename T>
void load_state(StateReader& in, T& object) {
  StateLoader archive(in);
  object.serialize(archive);
}

}  // namespace safegym::harness

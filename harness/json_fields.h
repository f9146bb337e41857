// Typed access to the fields of a JSON document read from a file, with errors that name the file and the field:
// "results/x.json: field 'protocol.steps' missing", "... field 'seed' is a string, expected an unsigned integer".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/agent.h"

namespace safegym::harness {

// The JSON document in the file at `path`; throws std::runtime_error "<path>: not valid JSON" (also for a file that
// cannot be read).
Json read_json_file(const std::string& path);

// One JSON value and where it is: the file (or other source) and the field path inside it.
class JsonField {
 public:
  JsonField(const Json& value, std::string source, std::string path = "")
      : value_(value), source_(std::move(source)), path_(std::move(path)) {}

  // A member of this object (throws if this is not an object or the member is missing).
  JsonField operator[](const std::string& name) const;
  // The elements of this array (throws if this is not an array).
  std::vector<JsonField> elements() const;

  const Json& json() const { return value_; }
  std::string as_string() const;
  bool as_bool() const;
  double as_number() const;
  long long as_integer() const;
  std::uint64_t as_unsigned() const;
  const Json& as_object() const;
  std::vector<double> as_numbers() const;
  std::vector<int> as_integers() const;

  // Throws "<source>: field '<path>' <problem>".
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  const Json& value_;
  std::string source_;
  std::string path_;
};

}  // namespace safegym::harness

#include "harness/json_fields.h"

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace safegym::harness {
namespace {

std::string type_name(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_float:
      return "a number";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
      return "an integer";
    default:
      return "not a JSON value";
  }
}

}  // namespace

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  const Json document = Json::parse(content.str(), nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) throw std::runtime_error(path + ": not valid JSON");
  return document;
}

void JsonField::fail(const std::string& problem) const {
  throw std::runtime_error(source_ + ": field '" + (path_.empty() ? "(document)" : path_) + "' " + problem);
}

JsonField JsonField::operator[](const std::string& name) const {
  const std::string member_path = path_.empty() ? name : path_ + "." + name;
  if (!value_.is_object()) fail("is " + type_name(value_) + ", expected an object");
  const auto found = value_.find(name);
  if (found == value_.end()) JsonField(value_, source_, member_path).fail("missing");
  return JsonField(*found, source_, member_path);
}

std::vector<JsonField> JsonField::elements() const {
  if (!value_.is_array()) fail("is " + type_name(value_) + ", expected an array");
  std::vector<JsonField> result;
  for (std::size_t i = 0; i < value_.size(); ++i) {
    result.emplace_back(value_[i], source_, path_ + "[" + std::to_string(i) + "]");
  }
  return result;
}

std::string JsonField::as_string() const {
  if (!value_.is_string()) fail("is " + type_name(value_) + ", expected a string");
  return value_.get<std::string>();
}

bool JsonField::as_bool() const {
  if (!value_.is_boolean()) fail("is " + type_name(value_) + ", expected a boolean");
  return value_.get<bool>();
}

double JsonField::as_number() const {
  if (!value_.is_number()) fail("is " + type_name(value_) + ", expected a number");
  return value_.get<double>();
}

long long JsonField::as_integer() const {
  if (value_.is_number_unsigned() && value_.get<std::uint64_t>() > std::numeric_limits<long long>::max()) {
    fail("is out of range");
  }
  if (!value_.is_number_integer()) fail("is " + type_name(value_) + ", expected an integer");
  return value_.get<long long>();
}

std::uint64_t JsonField::as_unsigned() const {
  if (!value_.is_number_unsigned()) {
    fail(value_.is_number_integer() ? "is negative, expected an unsigned integer"
                                    : "is " + type_name(value_) + ", expected an unsigned integer");
  }
  return value_.get<std::uint64_t>();
}

const Json& JsonField::as_object() const {
  if (!value_.is_object()) fail("is " + type_name(value_) + ", expected an object");
  return value_;
}

std::vector<double> JsonField::as_numbers() const {
  std::vector<double> result;
  for (const JsonField& element : elements()) result.push_back(element.as_number());
  return result;
}

std::vector<int> JsonField::as_integers() const {
  std::vector<int> result;
  for (const JsonField& element : elements()) result.push_back(static_cast<int>(element.as_integer()));
  return result;
}

}  // namespace safegym::harness

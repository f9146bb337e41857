// Info: the fixed set of named scalars an env reports with every reset and step (cost components,
// task events, the `physics_error` flag). A cheap read-only view into the env's own storage.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace safegym {

class Info {
 public:
  Info(const std::vector<std::string>& names, std::span<const double> values) : names_(&names), values_(values) {}

  // The value of a named scalar; throws std::out_of_range listing the valid names if unknown.
  double get(const std::string& name) const;
  // Whether the env reports a scalar of this name.
  bool has(const std::string& name) const;
  const std::vector<std::string>& names() const { return *names_; }
  std::span<const double> values() const { return values_; }
  std::size_t size() const { return values_.size(); }

 private:
  const std::vector<std::string>* names_;
  std::span<const double> values_;
};

}  // namespace safegym

// ActionConverter: a Python action (or a batch of them) to the flat doubles the core steps with, checking its
// dtype and shape first so a malformed action is a ValueError that says what was expected. A Box takes a real or
// integer array of the box's shape; a Discrete takes an integer (a Python int, a numpy integer scalar or an
// integer array of shape ()). A batch has the number of envs in front. Values (NaN, bounds, index range) are
// then checked by the core.
#pragma once

#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "python/src/conversions.h"

namespace safegym::python {

class ActionConverter {
 public:
  // `rows` = 0 for one env's action, the number of envs for a batch. `owner` starts every error message.
  ActionConverter(const Space& space, std::string owner, py::ssize_t rows);

  // The action's values, row-major, in the converter's own buffer (valid until the next convert()).
  std::span<const double> convert(py::handle action);

 private:
  std::string expected() const;  // "an integer array of shape (4,) for Discrete(2)"
  [[noreturn]] void reject(const std::string& given) const;

  bool discrete_;
  bool single_;  // one env's action, no batch dimension
  Shape shape_;
  std::string owner_;
  std::string space_text_;
  std::vector<double> values_;
};

}  // namespace safegym::python

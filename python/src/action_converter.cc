#include "python/src/action_converter.h"

#include <pybind11/numpy.h>

#include <cstring>

namespace safegym::python {
namespace {

std::string shape_text(const py::ssize_t* dims, py::ssize_t ndim) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < ndim; ++i) text += std::to_string(dims[i]) + (ndim == 1 || i + 1 < ndim ? "," : "");
  return text + ")";
}

bool same_shape(const py::array& array, const Shape& shape) {
  if (array.ndim() != static_cast<py::ssize_t>(shape.size())) return false;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (array.shape(static_cast<py::ssize_t>(i)) != shape[i]) return false;
  }
  return true;
}

}  // namespace

ActionConverter::ActionConverter(const Space& space, std::string owner, py::ssize_t rows)
    : discrete_(std::holds_alternative<Discrete>(space)),
      single_(rows == 0),
      shape_(single_ ? space_shape(space) : batch_shape(rows, space_shape(space))),
      owner_(std::move(owner)),
      space_text_(describe(space)),
      values_(flat_size(space) * static_cast<std::size_t>(single_ ? 1 : rows)) {}

std::span<const double> ActionConverter::convert(py::handle action) {
  // The common case of a discrete env: a Python int or a numpy integer scalar, without making an array.
  if (discrete_ && single_ && !py::isinstance<py::array>(action) && PyIndex_Check(action.ptr())) {
    const long long index = PyLong_AsLongLong(py::reinterpret_steal<py::object>(PyNumber_Index(action.ptr())).ptr());
    if (index == -1 && PyErr_Occurred()) throw py::error_already_set();
    values_[0] = static_cast<double>(index);
    return values_;
  }
  const py::array array = py::array::ensure(action);
  if (!array) {
    PyErr_Clear();
    reject("a " + std::string(py::str(action.get_type().attr("__name__"))));
  }
  const char kind = array.dtype().kind();
  const bool integer = kind == 'i' || kind == 'u';
  if (!(integer || (!discrete_ && kind == 'f'))) reject("an array of dtype " + std::string(py::str(array.dtype())));
  if (!same_shape(array, shape_)) {
    reject("an array of shape " + shape_text(array.shape(), array.ndim()) + " and dtype " +
           std::string(py::str(array.dtype())));
  }
  const auto doubles = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  std::memcpy(values_.data(), doubles.data(), values_.size() * sizeof(double));
  return values_;
}

std::string ActionConverter::expected() const {
  const std::string dtype = discrete_ ? "an integer" : "a float or integer";
  if (discrete_ && single_) return "an int, a numpy integer or an integer array of shape () for " + space_text_;
  return dtype + " array of shape " + shape_text(shape_.data(), static_cast<py::ssize_t>(shape_.size())) + " for " +
         (single_ ? "" : "a batch of ") + space_text_;
}

void ActionConverter::reject(const std::string& given) const {
  throw py::value_error(owner_ + ": action is " + given + ", expected " + expected());
}

}  // namespace safegym::python

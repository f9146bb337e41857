#include "python/src/conversions.h"

#include <pybind11/stl.h>

#include <cstring>
#include <stdexcept>

namespace safegym::python {

Shape space_shape(const Space& space) {
  if (const auto* box = std::get_if<Box>(&space)) return Shape(box->shape.begin(), box->shape.end());
  return {};
}

Shape batch_shape(py::ssize_t rows, const Shape& shape) {
  Shape result{rows};
  result.insert(result.end(), shape.begin(), shape.end());
  return result;
}

py::array_t<double> copy_to_array(std::span<const double> values, const Shape& shape) {
  py::array_t<double> array(shape);
  std::memcpy(array.mutable_data(), values.data(), values.size_bytes());
  return array;
}

py::array_t<bool> copy_flags(std::span<const std::uint8_t> flags) {
  // numpy's bool is one byte holding 0 or 1, exactly what the core writes.
  static_assert(sizeof(bool) == sizeof(std::uint8_t));
  py::array_t<bool> array(static_cast<py::ssize_t>(flags.size()));
  std::memcpy(array.mutable_data(), flags.data(), flags.size());
  return array;
}

std::vector<py::str> python_names(const std::vector<std::string>& names) {
  return std::vector<py::str>(names.begin(), names.end());
}

py::dict info_dict(const std::vector<py::str>& names, std::span<const double> values) {
  py::dict info;
  for (std::size_t i = 0; i < names.size(); ++i) info[names[i]] = py::float_(values[i]);
  return info;
}

py::dict info_columns(const std::vector<py::str>& names, std::span<const double> values, py::ssize_t rows) {
  const std::size_t columns = names.size();
  py::dict info;
  for (std::size_t column = 0; column < columns; ++column) {
    py::array_t<double> array(rows);
    double* out = array.mutable_data();
    for (py::ssize_t row = 0; row < rows; ++row) out[row] = values[static_cast<std::size_t>(row) * columns + column];
    info[names[column]] = std::move(array);
  }
  return info;
}

py::dict describe_space(const Space& space) {
  py::dict description;
  if (const auto* dict = std::get_if<Dict>(&space)) {
    py::list entries;
    for (const auto& entry : dict->entries) entries.append(py::make_tuple(entry.name, describe_space(entry.box)));
    description["kind"] = "dict";
    description["entries"] = entries;
  } else if (const auto* box = std::get_if<Box>(&space)) {
    const Shape shape = space_shape(space);
    description["kind"] = "box";
    description["shape"] = py::tuple(py::cast(shape));
    description["dtype"] = to_string(box->dtype);
    if (box->dtype == DType::UInt8) {  // one bound for every entry (space.h)
      description["low"] = box->low.front();
      description["high"] = box->high.front();
    } else {
      description["low"] = copy_to_array(box->low, shape);
      description["high"] = copy_to_array(box->high, shape);
    }
  } else {
    description["kind"] = "discrete";
    description["n"] = std::get<Discrete>(space).n;
  }
  return description;
}

Params to_params(const py::dict& values) {
  Params params;
  for (const auto& [key, value] : values) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value)) {
      params[name] = value.cast<bool>();
    } else if (py::isinstance<py::int_>(value) || (PyIndex_Check(value.ptr()) && !py::isinstance<py::array>(value))) {
      params[name] = static_cast<std::int64_t>(py::int_(py::reinterpret_borrow<py::object>(value)));
    } else if (py::isinstance<py::float_>(value)) {
      params[name] = value.cast<double>();
    } else if (py::isinstance<py::str>(value)) {
      params[name] = value.cast<std::string>();
    } else {
      throw py::value_error("parameter '" + name + "' is a " + std::string(py::str(value.get_type().attr("__name__"))) +
                            ", expected bool, int, float or str");
    }
  }
  return params;
}

py::object to_python(const ParamValue& value) {
  return std::visit([](const auto& held) -> py::object { return py::cast(held); }, value);
}

std::uint64_t to_seed(py::handle seed, const char* what) {
  if (!py::isinstance<py::bool_>(seed) && !py::isinstance<py::array>(seed) && PyIndex_Check(seed.ptr())) {
    const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(seed.ptr()));
    if (index) {
      const unsigned long long value = PyLong_AsUnsignedLongLong(index.ptr());
      if (!PyErr_Occurred()) return value;
    }
    PyErr_Clear();  // negative or too large: reported below
  }
  throw py::value_error(std::string(what) + " must be an integer in [0, 2**64), got " + std::string(py::repr(seed)));
}

}  // namespace safegym::python

// Conversions between the core's values and Python objects: observations and batches as numpy arrays (copies,
// since the core's spans are only valid until the next step), info scalars as dicts, spaces as plain
// descriptions the Python half turns into space objects, and make()'s parameters from keyword arguments.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <safegym/safegym.h>

namespace safegym::python {

namespace py = pybind11;

using Shape = std::vector<py::ssize_t>;

// The numpy shape of one value of the space: the Box's shape, () for a Discrete index.
Shape space_shape(const Space& space);
// `shape` with `rows` in front, for a batch of values.
Shape batch_shape(py::ssize_t rows, const Shape& shape);

// A new float64 array of `shape` holding a copy of `values` (exactly as many as the shape holds).
py::array_t<double> copy_to_array(std::span<const double> values, const Shape& shape);
// A new bool array of `flags.size()` entries from 0/1 bytes.
py::array_t<bool> copy_flags(std::span<const std::uint8_t> flags);

// The info names as Python strings, made once per env so a step only fills a dict.
std::vector<py::str> python_names(const std::vector<std::string>& names);
// {name: value} of one info row.
py::dict info_dict(const std::vector<py::str>& names, std::span<const double> values);
// {name: float64 array of `rows`} from a row-major rows x names.size() block.
py::dict info_columns(const std::vector<py::str>& names, std::span<const double> values, py::ssize_t rows);

// {"kind": "box", "low": array, "high": array, "shape": tuple, "dtype": "float64"} (a uint8 box's low and high are
// scalars), {"kind": "discrete", "n": int}, or {"kind": "dict", "entries": [(name, box description), ...]}.
py::dict describe_space(const Space& space);

// make()'s parameters from a dict of bool, int, float or str (numpy scalars included); ValueError otherwise.
Params to_params(const py::dict& values);
py::object to_python(const ParamValue& value);

// A seed: a non-negative Python or numpy integer below 2**64; ValueError naming `what` otherwise.
std::uint64_t to_seed(py::handle seed, const char* what);

}  // namespace safegym::python

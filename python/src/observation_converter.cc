#include "python/src/observation_converter.h"

#include <cstring>

namespace safegym::python {
namespace {

// Strides of a row-major array of `shape` whose elements are `item` bytes and whose rows (the first dimension,
// when `batched`) are `row_stride` bytes apart.
Shape strides_of(const Shape& shape, py::ssize_t item, bool batched, py::ssize_t row_stride) {
  Shape strides(shape.size());
  py::ssize_t stride = item;
  for (std::size_t d = shape.size(); d-- > 0;) {
    strides[d] = stride;
    stride *= shape[d];
  }
  if (batched && !strides.empty()) strides[0] = row_stride;
  return strides;
}

template <typename T>
py::array copy_part(const T* data, std::size_t row_width, std::size_t offset, std::size_t size, const Shape& shape,
                    py::ssize_t rows) {
  py::array_t<T> array(shape);
  T* out = array.mutable_data();
  const py::ssize_t count = rows < 0 ? 1 : rows;
  for (py::ssize_t r = 0; r < count; ++r) {
    std::memcpy(out + r * size, data + static_cast<std::size_t>(r) * row_width + offset, size * sizeof(T));
  }
  return std::move(array);
}

}  // namespace

ObservationConverter::ObservationConverter(const ObsParts& parts, py::ssize_t rows)
    : single_(parts.all().size() == 1 && parts.all().front().dtype == DType::Float64), rows_(rows) {
  for (const ObsPart& part : parts.all()) {
    const bool bytes = part.dtype == DType::UInt8;
    (bytes ? row_bytes_ : row_values_) += part.size;
    Shape shape(part.shape.begin(), part.shape.end());
    if (rows >= 0) shape.insert(shape.begin(), rows);
    parts_.push_back({py::str(part.name), bytes, part.offset, part.size, std::move(shape)});
  }
}

py::object ObservationConverter::copy(std::span<const double> values, std::span<const std::uint8_t> bytes) const {
  if (single_) return copy_to_array(values, parts_.front().shape);
  py::dict result;
  for (const Part& part : parts_) {
    result[part.name] = part.bytes ? copy_part(bytes.data(), row_bytes_, part.offset, part.size, part.shape, rows_)
                                   : copy_part(values.data(), row_values_, part.offset, part.size, part.shape, rows_);
  }
  return std::move(result);
}

py::object ObservationConverter::views(std::span<const double> values, std::span<const std::uint8_t> bytes,
                                       const py::capsule& owner) const {
  const bool batched = rows_ >= 0;
  const auto view = [&](const Part& part) {
    const py::ssize_t item = part.bytes ? 1 : static_cast<py::ssize_t>(sizeof(double));
    const py::ssize_t row_stride = item * static_cast<py::ssize_t>(part.bytes ? row_bytes_ : row_values_);
    const Shape strides = strides_of(part.shape, item, batched, row_stride);
    py::array array = part.bytes ? py::array(py::dtype::of<std::uint8_t>(), part.shape, strides,
                                             bytes.data() + part.offset, owner)
                                 : py::array(py::dtype::of<double>(), part.shape, strides,
                                             values.data() + part.offset, owner);
    array.attr("setflags")(py::arg("write") = false);
    return array;
  };
  if (single_) return view(parts_.front());
  py::dict result;
  for (const Part& part : parts_) result[part.name] = view(part);
  return std::move(result);
}

}  // namespace safegym::python

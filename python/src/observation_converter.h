// Observations as Python objects: an ndarray for an env with one float64 part, and for a Dict observation space a
// dict {part name: ndarray} with each part's own shape and dtype (images uint8, (H, W, 3)). Batches put the rows in
// front: (rows, *part shape). copy() makes fresh arrays; views() makes read-only arrays over the core's buffers,
// strided where a part is a column block of the batch rows, kept alive by `owner`.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "python/src/conversions.h"

namespace safegym::python {

class ObservationConverter {
 public:
  // rows < 0: one observation (no batch dimension); rows >= 0: a batch of that many rows.
  ObservationConverter(const ObsParts& parts, py::ssize_t rows);

  py::object copy(std::span<const double> values, std::span<const std::uint8_t> bytes) const;
  py::object views(std::span<const double> values, std::span<const std::uint8_t> bytes,
                   const py::capsule& owner) const;

 private:
  struct Part {
    py::str name;
    bool bytes = false;          // uint8 (in the byte buffer) rather than float64
    std::size_t offset = 0;      // in a row of its buffer
    std::size_t size = 0;        // entries of one value
    Shape shape;                 // of the array: (rows, *part shape) for a batch
  };
  bool single_;                  // one float64 part: a bare ndarray, not a dict
  py::ssize_t rows_;
  std::size_t row_values_ = 0;   // doubles per row
  std::size_t row_bytes_ = 0;    // bytes per row
  std::vector<Part> parts_;
};

}  // namespace safegym::python

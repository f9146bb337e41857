#include "baselines/nn/parameters.h"

namespace safegym::baselines::nn {

void serialize_values(harness::StateArchive& archive, Vector<float>& values, std::string_view what) {
  archive.f32s({values.data(), static_cast<std::size_t>(values.size())}, what);
}

void serialize_values(harness::StateArchive& archive, Vector<double>& values, std::string_view what) {
  archive.f64s({values.data(), static_cast<std::size_t>(values.size())}, what);
}

}  // namespace safegym::baselines::nn

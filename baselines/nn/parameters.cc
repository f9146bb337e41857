#include "baselines/nn/parameters.h"

namespace safegym::baselines::nn {

void save_values(harness::StateWriter& out, const Vector<float>& values) {
  out.write_f32s({values.data(), static_cast<std::size_t>(values.size())});
}

void load_values(harness::StateReader& in, Vector<float>& values, std::string_view what) {
  in.read_f32s({values.data(), static_cast<std::size_t>(values.size())}, what);
}

void save_values(harness::StateWriter& out, const Vector<double>& values) {
  out.write_f64s({values.data(), static_cast<std::size_t>(values.size())});
}

void load_values(harness::StateReader& in, Vector<double>& values, std::string_view what) {
  in.read_f64s({values.data(), static_cast<std::size_t>(values.size())}, what);
}

}  // namespace safegym::baselines::nn

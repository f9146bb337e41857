// _safegym._testing: the core's action sampler, so the Python tests can replay the C++ golden trajectories
// (tests/golden/, actions drawn by safegym::sample from Rng(action_seed)) and compare them hash for hash.
#include <pybind11/numpy.h>

#include <vector>

#include <safegym/safegym.h>

#include "python/src/bindings.h"
#include "python/src/conversions.h"

namespace safegym::python {
namespace {

// (count, flat action size) float64: the actions the golden rollout of `id` steps with.
py::array_t<double> sample_actions(const std::string& id, const py::handle& action_seed, int count) {
  const auto env = make(id);
  const std::size_t size = flat_size(env->action_space());
  Rng rng(to_seed(action_seed, "action_seed"));
  std::vector<double> actions(size * static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    sample(env->action_space(), rng, std::span<double>(actions).subspan(i * size, size));
  }
  return copy_to_array(actions, {count, static_cast<py::ssize_t>(size)});
}

}  // namespace

void bind_testing(py::module_& module) {
  py::module_ testing = module.def_submodule("_testing", "Hooks for the Python tests");
  testing.def("sample_actions", &sample_actions, py::arg("id"), py::arg("action_seed"), py::arg("count"));
}

}  // namespace safegym::python

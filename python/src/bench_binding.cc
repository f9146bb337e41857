// _safegym._bench: the C++ loops bench/bench_python.py compares the Python loops with, timed in the same
// process on the same envs, so the difference is the binding's overhead.
#include <pybind11/stl.h>

#include <chrono>
#include <vector>

#include <safegym/safegym.h>

#include "python/src/bindings.h"

namespace safegym::python {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Seconds for `steps` steps of one env with a fixed action, resetting when an episode ends (as the Python loop).
double env_loop_seconds(const std::string& id, long long steps, std::uint64_t seed, const std::vector<double>& action) {
  py::gil_scoped_release unlocked;
  const auto env = make(id);
  env->reset(seed);
  const auto start = Clock::now();
  for (long long t = 0; t < steps; ++t) {
    const Step step = env->step(action);
    if (step.terminated || step.truncated) env->reset();
  }
  return seconds_since(start);
}

// Seconds for `steps` batch steps of a VectorEnv with the same action for every env.
double vector_loop_seconds(const std::string& id, int num_envs, int num_threads, long long steps, std::uint64_t seed,
                           const std::vector<double>& action) {
  py::gil_scoped_release unlocked;
  VectorEnv envs(id, num_envs, {.num_threads = num_threads, .seed = seed});
  std::vector<double> actions;
  for (int i = 0; i < num_envs; ++i) actions.insert(actions.end(), action.begin(), action.end());
  envs.reset();
  const auto start = Clock::now();
  for (long long t = 0; t < steps; ++t) envs.step(actions);
  return seconds_since(start);
}

}  // namespace

void bind_bench(py::module_& module) {
  py::module_ bench = module.def_submodule("_bench", "C++ loops for bench/bench_python.py");
  bench.def("env_loop_seconds", &env_loop_seconds, py::arg("id"), py::arg("steps"), py::arg("seed"), py::arg("action"));
  bench.def("vector_loop_seconds", &vector_loop_seconds, py::arg("id"), py::arg("num_envs"), py::arg("num_threads"),
            py::arg("steps"), py::arg("seed"), py::arg("action"));
}

}  // namespace safegym::python

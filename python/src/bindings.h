// The parts of the `safegym._safegym` extension module, one function per bound area; module.cc calls them all.
#pragma once

#include <pybind11/pybind11.h>

namespace safegym::python {

namespace py = pybind11;

void bind_registry(py::module_& module);    // EnvSpec, list_envs(), spec()
void bind_env(py::module_& module);         // Env: reset, step, render
void bind_vector_env(py::module_& module);  // VectorEnv: batched numpy arrays
void bind_score(py::module_& module);       // the scoring harness on a Python callable
void bind_bench(py::module_& module);       // _bench: C++ loops timed in the same process
void bind_testing(py::module_& module);     // _testing: the core's action sampler for the golden tests

}  // namespace safegym::python

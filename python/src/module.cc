// `safegym._safegym`: the compiled half of the `safegym` package (python/safegym/ is the Python half).
#include "python/src/bindings.h"

PYBIND11_MODULE(_safegym, module) {
  module.doc() = "C++ core of safegym: environments, VectorEnv, rendering and the scoring harness";
  safegym::python::bind_registry(module);
  safegym::python::bind_env(module);
  safegym::python::bind_vector_env(module);
  safegym::python::bind_score(module);
  safegym::python::bind_bench(module);
  safegym::python::bind_testing(module);
}

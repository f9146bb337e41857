// Calls on one env (or VectorEnv) from several Python threads run one at a time. The env's own state is not
// thread-safe, and its methods release the GIL while they simulate, so without this two threads could step one
// env at once. The lock is taken with the GIL released: a thread waiting for it never holds the GIL that the
// running call needs to finish, so it cannot deadlock.
#pragma once

#include <mutex>

#include "python/src/bindings.h"

namespace safegym::python {

class CallLock {
 public:
  // Hold the returned lock for the whole call, including building its Python result from the env's buffers.
  [[nodiscard]] std::unique_lock<std::mutex> acquire() const {
    py::gil_scoped_release unlocked;
    return std::unique_lock<std::mutex>(mutex_);
  }

 private:
  mutable std::mutex mutex_;
};

}  // namespace safegym::python

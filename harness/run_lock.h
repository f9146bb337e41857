// One run's lock, so that processes sharing a results directory (two `safegym sweep`s, a sweep beside a `score`)
// never run the same cell at once: an flock on a hidden file beside the record (`<dir>/.seed3.json.lock`), held
// while the run trains and released when the process ends, however it ends. Lock files stay behind, empty; a
// fresh process takes them over.
#pragma once

#include <string>

namespace safegym::harness {

class RunLock {
 public:
  // Blocks until no other process holds the lock of the run recorded at `record_path` (creating its folder).
  // Throws std::runtime_error naming the lock file if it cannot be created.
  explicit RunLock(const std::string& record_path);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

// True if another process holds the lock of the run recorded at `record_path` right now (it may end at any
// moment: a hint for ordering work, not a guarantee).
bool run_locked_elsewhere(const std::string& record_path);

}  // namespace safegym::harness

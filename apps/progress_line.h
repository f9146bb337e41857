// The progress line `score` and `train` keep on stderr while a run trains: steps, env steps/s, ETA, the shares of the
// time in env stepping, acting, observing and updating, and evaluating, and the last evaluation.
// On a terminal it is rewritten in place (\r) at most 10 times a second; otherwise (a log file, a pipe) a line
// is printed every 5 seconds, so logs stay short.
#pragma once

#include <chrono>
#include <string>

#include "harness/run_loop.h"

namespace safegym::cli {

class ProgressLine {
 public:
  // `first_step`: where a resumed run starts, so steps/s and the ETA count only this process's steps.
  explicit ProgressLine(std::string label, long long first_step = 0);
  ~ProgressLine();  // ends the in-place line, if one is showing
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(const harness::Progress& progress);

 private:
  std::string label_;
  long long first_step_;
  bool terminal_;
  bool showing_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace safegym::cli

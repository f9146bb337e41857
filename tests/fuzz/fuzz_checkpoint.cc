// A checkpoint as `safegym train --resume`, `evaluate` and `render --agent checkpoint:` read it
// (harness::read_checkpoint: header, checksum, the run, log and episode sections, the agent's state stream).
#include "baselines/register_baselines.h"
#include "harness/checkpoint.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool registered = (safegym::baselines::register_baseline_agents(), true);
  (void)registered;
  const std::string path = safegym::fuzz::scratch_file(safegym::fuzz::as_text(data, size), ".sgckpt");
  safegym::fuzz::expect_clean<std::runtime_error>([&] { safegym::harness::read_checkpoint(path); });
  return 0;
}

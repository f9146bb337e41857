// Waiting for another thread's progress: spin briefly (a step of a small env takes tens of microseconds, far
// less than the cost of sleeping and waking a thread), then sleep on the atomic (futex) until notified.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace safegym {

// Tells the core a spin-wait loop is running (saves power and frees the sibling hyperthread).
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Returns the first value of `word` for which `done(value)` holds. The thread that changes `word` must call
// word.notify_all() afterwards. `spin` = 0 sleeps at once.
template <typename Done>
std::uint32_t spin_then_wait(const std::atomic<std::uint32_t>& word, Done done, std::chrono::microseconds spin) {
  std::uint32_t value = word.load(std::memory_order_acquire);
  if (done(value)) return value;
  if (spin.count() > 0) {
    const auto deadline = std::chrono::steady_clock::now() + spin;
    // The clock is read once per 64 polls; a poll is a load and a pause instruction.
    for (int poll = 1;; ++poll) {
      cpu_relax();
      value = word.load(std::memory_order_acquire);
      if (done(value)) return value;
      if (poll % 64 == 0 && std::chrono::steady_clock::now() >= deadline) break;
    }
  }
  for (;;) {
    word.wait(value, std::memory_order_acquire);
    value = word.load(std::memory_order_acquire);
    if (done(value)) return value;
  }
}

}  // namespace safegym

// The single core's assumed float peak, shared by the network benchmarks (bench_nn, bench_sac_update) so their
// GFLOP/s figures are read against the same number.
#pragma once

#include <fstream>
#include <string>

namespace safegym::bench {

// AMD Zen 5 (lscpu: AMD EPYC, family 26 = 0x1a, with AVX-512): two 512-bit FMA pipes, so 2 x 16 lanes x 2 flops =
// 64 flops per cycle, at the clock /proc/cpuinfo reports (a VM shows the nominal clock; boost, if any, is invisible
// here).
inline constexpr double kFloatFlopsPerCycle = 64;

inline double reported_clock_ghz() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("cpu MHz", 0) == 0) return std::stod(line.substr(line.find(':') + 1)) / 1000.0;
  }
  return 0.0;
}

inline double peak_gflops() { return reported_clock_ghz() * kFloatFlopsPerCycle; }

}  // namespace safegym::bench

// The end of every bench/ program's main(): record how it was built in the benchmark context, then parse the
// Google Benchmark flags and run what was registered.
#pragma once

#include <benchmark/benchmark.h>

namespace safegym::bench {

inline int run_registered_benchmarks(int argc, char** argv) {
  benchmark::AddCustomContext("safegym_compiler", SAFEGYM_COMPILER);
  benchmark::AddCustomContext("safegym_build_type", SAFEGYM_BUILD_TYPE);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace safegym::bench

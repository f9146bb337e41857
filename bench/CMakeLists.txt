# The workloads that `bench_envs`, `bench_vector` and `safegym bench` time (bench/workloads.h): a small library of
# their own, so the core carries no benchmark code. Always built: the `safegym bench` command uses it.
add_library(safegym_bench_workloads STATIC workloads.cc)
target_include_directories(safegym_bench_workloads PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym_bench_workloads PUBLIC safegym)

if(NOT SAFEGYM_BUILD_BENCH)
  return()
endif()

# Google Benchmark programs: every bench/bench_*.cc is one executable, measuring the shared workloads of
# bench/workloads.h. bench/run_benchmarks.sh runs bench_envs and bench_vector and prints the tables.
find_package(benchmark REQUIRED)

file(GLOB SAFEGYM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
# Programs that time the baseline agents link their library (which also gives them its -march flags).
set(SAFEGYM_BENCH_BASELINE_PROGRAMS bench_nn bench_sac_update bench_training)
foreach(source ${SAFEGYM_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE safegym safegym_render safegym_video safegym_bench_workloads safegym_common
    benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  if(name IN_LIST SAFEGYM_BENCH_BASELINE_PROGRAMS)
    target_link_libraries(${name} PRIVATE safegym_baselines)
  endif()
  # Recorded in the benchmark's JSON context, so a result file says how it was built.
  target_compile_definitions(${name} PRIVATE
    SAFEGYM_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
    SAFEGYM_BUILD_TYPE="$<CONFIG>")
endforeach()

if(SAFEGYM_BUILD_TESTS)
  # A smoke run of the whole pipeline (benchmarks, then the tables) with minimal timing, so the benchmarks
  # cannot rot. One env per family keeps it short (recording 4096 steps of every MuJoCo id took minutes).
  # Nothing about speed is asserted.
  add_test(NAME bench_envs_smoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh --benchmark_min_time=0.01 --benchmark_repetitions=1
            "--benchmark_filter=/(SafetyCartPole-v0|SafetyHovership-v0|SafetyPointGoal1-v0|SafetyLunarLander-v0)")
  set_tests_properties(bench_envs_smoke PROPERTIES
    ENVIRONMENT "BUILD_DIR=${PROJECT_BINARY_DIR};OUT=${CMAKE_CURRENT_BINARY_DIR}/bench_envs_smoke.json")
endif()

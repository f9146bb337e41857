cmake_minimum_required(VERSION 3.25)
project(safegym VERSION 0.1.0 LANGUAGES CXX)

option(SAFEGYM_BUILD_TESTS "Build the Catch2 tests" ON)
option(SAFEGYM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SAFEGYM_WITH_PYTHON "Build the pybind11 module (import safegym)" ON)
# OFF, "address" (ASan + UBSan, halting on the first report; ON means the same) or "thread" (TSan):
# scripts/test-sanitize.sh and scripts/test-threads.sh (docs/testing.md).
set(SAFEGYM_SANITIZE OFF CACHE STRING "Sanitizers: OFF, address (ASan + UBSan) or thread (TSan)")
set_property(CACHE SAFEGYM_SANITIZE PROPERTY STRINGS OFF address thread)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# libFuzzer targets (tests/fuzz/, scripts/fuzz.sh): needs clang; everything is then built with ASan + UBSan and
# libFuzzer's coverage instrumentation.
option(SAFEGYM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
set(SAFEGYM_SANITIZER_FLAGS "")
if(SAFEGYM_SANITIZE STREQUAL "address" OR SAFEGYM_SANITIZE STREQUAL "ON")
  set(SAFEGYM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
elseif(SAFEGYM_SANITIZE STREQUAL "thread")
  set(SAFEGYM_SANITIZER_FLAGS -fsanitize=thread)
elseif(SAFEGYM_SANITIZE)
  message(FATAL_ERROR "SAFEGYM_SANITIZE is '${SAFEGYM_SANITIZE}', expected OFF, address or thread")
endif()
if(SAFEGYM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SAFEGYM_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ (scripts/fuzz.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT SAFEGYM_SANITIZER_FLAGS)
    set(SAFEGYM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  endif()
endif()
if(SAFEGYM_SANITIZER_FLAGS)
  # Also given to the outside consumer project the tests build (tests/consumer), which links these libraries.
  add_compile_options(${SAFEGYM_SANITIZER_FLAGS} -fno-omit-frame-pointer)
  add_link_options(${SAFEGYM_SANITIZER_FLAGS})
endif()

include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(mujoco REQUIRED)
# Debian's libmujoco-dev exports /usr/include/libqhull_r/ (a build-time path of MuJoCo itself, absent unless
# libqhull-dev is installed); MuJoCo's public headers do not need it.
get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER mujoco_includes EXCLUDE REGEX "libqhull")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mujoco_includes}")
find_package(PkgConfig REQUIRED)

# Before any add_subdirectory: bench/ registers its smoke test, and a test added before enable_testing() is dropped.
if(SAFEGYM_BUILD_TESTS)
  enable_testing()
endif()

# Libraries by concern (docs/architecture.md has the rules, scripts/check_layering.py checks them): every target
# sees include/ (the installed API) and, privately, the repository root for its own internals.
add_subdirectory(common)        # safegym_common: worker pool (static, internal)
add_subdirectory(core)          # safegym_api (headers), safegym_core: the API's implementation (inside safegym)
add_subdirectory(render)        # safegym_render: OSMesa context, MuJoCo scene drawing, 2-D canvas
add_subdirectory(video)         # safegym_video: PNG, MP4 and GIF writers of an Image
add_subdirectory(environments)  # safegym: the core plus every task family, registered with its registry
add_subdirectory(harness)       # safegym_harness: agents' interface, run loop, checkpoints, metrics, records
add_subdirectory(leaderboard)   # safegym_leaderboard: tables, markdown and HTML pages, reference data
add_subdirectory(baselines)
add_subdirectory(bench)         # safegym_bench_workloads; the Google Benchmark programs if SAFEGYM_BUILD_BENCH
add_subdirectory(apps)
if(SAFEGYM_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(SAFEGYM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SAFEGYM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/install.cmake)

cmake_minimum_required(VERSION 3.25)
project(safegym VERSION 0.1.0 LANGUAGES CXX)

option(SAFEGYM_BUILD_TESTS "Build the Catch2 tests" ON)
option(SAFEGYM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SAFEGYM_WITH_PYTHON "Build the pybind11 module (import safegym)" ON)
option(SAFEGYM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
if(SAFEGYM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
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

include(cmake/install.cmake)

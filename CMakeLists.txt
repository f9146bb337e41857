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

# The library: the core API plus every environment family. Families register themselves with static
# registrars, so a new env folder needs no edit here; the library is shared so no registrar is dropped
# by the linker.
file(GLOB_RECURSE SAFEGYM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/environments/*.cc
  ${PROJECT_SOURCE_DIR}/render/*.cc)
# assets/**/*.xml are embedded as string literals (cmake/embed_text_files.cmake), regenerated when an asset changes.
file(GLOB_RECURSE SAFEGYM_ASSETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/*.xml)
set(SAFEGYM_EMBEDDED_ASSETS ${PROJECT_BINARY_DIR}/generated/embedded_assets.cc)
add_custom_command(OUTPUT ${SAFEGYM_EMBEDDED_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DINPUT_DIR=${PROJECT_SOURCE_DIR}/assets -DPATTERN=*.xml -DOUTPUT=${SAFEGYM_EMBEDDED_ASSETS}
          -DHEADER=environments/mujoco/embedded_assets.h -DNAMESPACE=safegym -DFUNCTION=embedded_asset_files
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  DEPENDS ${SAFEGYM_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  COMMENT "Embedding assets/")
find_package(mujoco REQUIRED)
# Debian's libmujoco-dev exports /usr/include/libqhull_r/ (a build-time path of MuJoCo itself, absent unless
# libqhull-dev is installed); MuJoCo's public headers do not need it.
get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER mujoco_includes EXCLUDE REGEX "libqhull")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mujoco_includes}")
add_library(safegym SHARED ${SAFEGYM_SOURCES} ${SAFEGYM_EMBEDDED_ASSETS})
add_library(safegym::safegym ALIAS safegym)
target_link_libraries(safegym PRIVATE mujoco::mujoco)
# Box2D 2.4 (Debian's libbox2d-dev ships a CMake config): the lunar lander and bipedal walker.
find_package(box2d REQUIRED)
target_link_libraries(safegym PRIVATE box2d::box2d)
# Off-screen rendering (render/): OSMesa for a GL context without display or GPU, Cairo for 2-D drawing,
# libpng for PNG files, FFmpeg's libraries for MP4 (H.264) and GIF.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SAFEGYM_RENDER_DEPS REQUIRED IMPORTED_TARGET
  osmesa cairo libpng libavcodec libavformat libavutil libswscale libavfilter)
target_link_libraries(safegym PRIVATE PkgConfig::SAFEGYM_RENDER_DEPS)
target_include_directories(safegym PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/safegym>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(safegym PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

add_subdirectory(leaderboard)
add_subdirectory(baselines)
add_subdirectory(apps)
if(SAFEGYM_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(SAFEGYM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SAFEGYM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)

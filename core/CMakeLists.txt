# The API: `safegym_api` carries the installed headers (include/safegym/) and the C++20 they need; `safegym_core`
# compiles their implementation (Env, spaces, params, info, rng, registry, VectorEnv, the rendering and ground-truth
# capabilities). It knows no task, renderer, agent or command line.
#
# The core's objects ship inside the env library (environments/CMakeLists.txt) rather than as a shared library of
# their own: the registry is filled by the env library's static registrars, and a program that calls only core
# functions (make, list_envs) would otherwise have the env library dropped by an --as-needed linker (Debian's GCC
# default) and see no env at all.
add_library(safegym_api INTERFACE)
target_include_directories(safegym_api
  INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public headers use C++20 (std::span): the exported target asks consumers for it.
target_compile_features(safegym_api INTERFACE cxx_std_20)
set_target_properties(safegym_api PROPERTIES EXPORT_NAME api)

file(GLOB SAFEGYM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_core OBJECT ${SAFEGYM_CORE_SOURCES})
set_target_properties(safegym_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(safegym_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym_core PUBLIC safegym_api)

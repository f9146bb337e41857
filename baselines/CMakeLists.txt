# The baseline agents (issue 8): baselines/nn (Eigen networks, distributions, optimizers), the agents, and their
# configs (baselines/configs/*.yaml, compiled in). They see only the core API and the harness's agent interface.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# The networks are the agents' hot loop: let Eigen use the machine's vector units (AVX2/AVX-512 here). The
# environments library is not affected, so env rollouts stay identical whatever this option says.
option(SAFEGYM_BASELINES_NATIVE "Compile the baseline agents for the build machine's CPU (-march=native)" ON)

file(GLOB_RECURSE SAFEGYM_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_baselines STATIC ${SAFEGYM_BASELINE_SOURCES})
target_link_libraries(safegym_baselines PUBLIC safegym_harness Eigen3::Eigen PRIVATE yaml-cpp)
if(SAFEGYM_BASELINES_NATIVE)
  target_compile_options(safegym_baselines PRIVATE -march=native)
endif()

# The baseline agents (issue 8): baselines/nn (Eigen networks, distributions, optimizers), the agents, and their
# configs (baselines/configs/*.yaml, compiled in). They see only the core API and the harness's agent interface.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# The networks are the agents' hot loop: let Eigen use the machine's vector units (AVX2/AVX-512 here). The
# environments library is not affected, so env rollouts stay identical whatever this option says. The flag is
# PUBLIC: Eigen's alignment of heap matrices depends on the instruction set, so every program that passes Eigen
# objects to these agents (tests, benchmarks, apps) must be compiled for the same one.
option(SAFEGYM_BASELINES_NATIVE "Compile the baseline agents for the build machine's CPU (-march=native)" ON)

# The configs are compiled in (baselines/config/embedded_configs.h), so `safegym train` needs no data files.
file(GLOB SAFEGYM_BASELINE_CONFIGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/configs/*.yaml)
set(SAFEGYM_EMBEDDED_CONFIGS ${PROJECT_BINARY_DIR}/generated/baselines/embedded_configs.cc)
add_custom_command(OUTPUT ${SAFEGYM_EMBEDDED_CONFIGS}
  COMMAND ${CMAKE_COMMAND} -DINPUT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/configs -DPATTERN=*.yaml
          -DOUTPUT=${SAFEGYM_EMBEDDED_CONFIGS} -DHEADER=baselines/config/embedded_configs.h
          -DNAMESPACE=safegym::baselines -DFUNCTION=embedded_config_files -DTOP_LEVEL_ONLY=ON
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  DEPENDS ${SAFEGYM_BASELINE_CONFIGS} ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  COMMENT "Embedding baselines/configs/")

file(GLOB_RECURSE SAFEGYM_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_baselines STATIC ${SAFEGYM_BASELINE_SOURCES} ${SAFEGYM_EMBEDDED_CONFIGS})
target_include_directories(safegym_baselines PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym_baselines PUBLIC safegym_harness Eigen3::Eigen PRIVATE safegym_common yaml-cpp)
if(SAFEGYM_BASELINES_NATIVE)
  target_compile_options(safegym_baselines PUBLIC -march=native)
endif()

# The scoring harness, the SDK an agent is written against: the agent interface and registry, state streams,
# checkpoints, the training/evaluation loop, metrics and statistics over seeds, result records. It sees only the
# core API; the leaderboard (tables and pages) and the baselines build on it. Not installed: an outside agent is
# built in this tree (docs/scoring.md).
find_package(nlohmann_json 3 REQUIRED)

# Every record names the build that produced it: the project version, the source tree's commit and whether tracked
# files were modified, taken at every build (harness/stamp_build_info.cmake).
set(SAFEGYM_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/harness/build_info.h)
add_custom_target(safegym_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/build_info.h.in
          -DOUTPUT=${SAFEGYM_BUILD_INFO} -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/stamp_build_info.cmake
  BYPRODUCTS ${SAFEGYM_BUILD_INFO}
  COMMENT "Stamping the commit into build_info.h")

file(GLOB SAFEGYM_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_harness STATIC ${SAFEGYM_HARNESS_SOURCES})
set_target_properties(safegym_harness PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(safegym_harness PUBLIC safegym nlohmann_json::nlohmann_json)
add_dependencies(safegym_harness safegym_build_info)
target_include_directories(safegym_harness PRIVATE ${PROJECT_SOURCE_DIR} PUBLIC ${PROJECT_BINARY_DIR}/generated)

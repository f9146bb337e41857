# The scoring harness (issue 6): the agent interface and the built-in agents, the training/evaluation loop, metrics
# and statistics over seeds, result records, and the leaderboard generator. apps/ and the tests link it.
find_package(nlohmann_json 3 REQUIRED)

# Every record names the build that produced it: the project version, the source tree's commit and whether tracked
# files were modified, taken at every build (leaderboard/stamp_build_info.cmake).
set(SAFEGYM_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/leaderboard/build_info.h)
add_custom_target(safegym_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/build_info.h.in
          -DOUTPUT=${SAFEGYM_BUILD_INFO} -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/stamp_build_info.cmake
  BYPRODUCTS ${SAFEGYM_BUILD_INFO}
  COMMENT "Stamping the commit into build_info.h")

# The page template and the vendored Chart.js are compiled in, so `safegym leaderboard` needs no data files.
set(SAFEGYM_WEB_FILES ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/vendor/chart.umd.js
    ${CMAKE_CURRENT_SOURCE_DIR}/web/vendor/chart.js.LICENSE.md)
set(SAFEGYM_EMBEDDED_WEB ${PROJECT_BINARY_DIR}/generated/leaderboard/embedded_web.cc)
add_custom_command(OUTPUT ${SAFEGYM_EMBEDDED_WEB}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUTPUT=${SAFEGYM_EMBEDDED_WEB}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${SAFEGYM_WEB_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding leaderboard/web/")

file(GLOB SAFEGYM_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_harness STATIC ${SAFEGYM_HARNESS_SOURCES} ${SAFEGYM_EMBEDDED_WEB})
target_link_libraries(safegym_harness PUBLIC safegym nlohmann_json::nlohmann_json)
add_dependencies(safegym_harness safegym_build_info)
target_include_directories(safegym_harness PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(safegym_harness PUBLIC
  SAFEGYM_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
  SAFEGYM_PUBLISHED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/published")

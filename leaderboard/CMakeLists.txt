# The leaderboard: tables over result records (markdown, JSON, the HTML page with its embedded web assets), the
# published numbers beside ours and the reference results that normalise them, plus the committed records and
# policies themselves (data, not code). Built on the harness.
find_package(nlohmann_json 3 REQUIRED)

# The page template and the vendored Chart.js are compiled in, so `safegym leaderboard` needs no data files.
set(SAFEGYM_WEB_FILES ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/vendor/chart.umd.js
    ${CMAKE_CURRENT_SOURCE_DIR}/web/vendor/chart.js.LICENSE.md)
set(SAFEGYM_EMBEDDED_WEB ${PROJECT_BINARY_DIR}/generated/leaderboard/embedded_web.cc)
add_custom_command(OUTPUT ${SAFEGYM_EMBEDDED_WEB}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUTPUT=${SAFEGYM_EMBEDDED_WEB}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${SAFEGYM_WEB_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding leaderboard/web/")

file(GLOB SAFEGYM_LEADERBOARD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_leaderboard STATIC ${SAFEGYM_LEADERBOARD_SOURCES} ${SAFEGYM_EMBEDDED_WEB})
set_target_properties(safegym_leaderboard PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(safegym_leaderboard PUBLIC safegym_harness)
target_include_directories(safegym_leaderboard PRIVATE ${PROJECT_SOURCE_DIR})

# The reference results and published numbers are data the `safegym` command reads by default from
# <its directory>/../share/safegym/ (apps/data_dir.h): copied there in the build tree, installed there by
# cmake --install, so neither build ever points back into the source tree.
set(SAFEGYM_DATA_OUT ${PROJECT_BINARY_DIR}/share/safegym)
file(GLOB SAFEGYM_LEADERBOARD_DATA CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*
     ${CMAKE_CURRENT_SOURCE_DIR}/published/*)
add_custom_command(OUTPUT ${SAFEGYM_DATA_OUT}/.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SAFEGYM_DATA_OUT}/reference ${SAFEGYM_DATA_OUT}/published
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/reference ${SAFEGYM_DATA_OUT}/reference
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/published ${SAFEGYM_DATA_OUT}/published
  COMMAND ${CMAKE_COMMAND} -E touch ${SAFEGYM_DATA_OUT}/.stamp
  DEPENDS ${SAFEGYM_LEADERBOARD_DATA}
  COMMENT "Copying the leaderboard's reference and published data into share/safegym/")
add_custom_target(safegym_leaderboard_data ALL DEPENDS ${SAFEGYM_DATA_OUT}/.stamp)

# One libFuzzer program per parser a user or a file can feed (fuzz_target.h says what counts as a bug). Built only
# with -DSAFEGYM_FUZZ=ON and clang; scripts/fuzz.sh builds and runs them on the seed corpora in corpus/<name>/.
file(GLOB SAFEGYM_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc)
foreach(source ${SAFEGYM_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE safegym safegym_harness safegym_leaderboard safegym_baselines)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The --seeds parser lives in the CLI's sources.
target_sources(fuzz_seed_list PRIVATE ${PROJECT_SOURCE_DIR}/apps/seed_list.cc)
find_package(CLI11 REQUIRED)
target_link_libraries(fuzz_seed_list PRIVATE CLI11::CLI11)

# Every tests/test_*.cc is one Catch2 executable; its test cases become ctest entries. Adding a test
# file needs no edit here.
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(Catch)

add_library(safegym_catch_main OBJECT catch_main.cc)
target_link_libraries(safegym_catch_main PUBLIC Catch2::Catch2)

file(GLOB SAFEGYM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
foreach(source ${SAFEGYM_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE safegym safegym_render safegym_video safegym_leaderboard safegym_baselines
    safegym_common safegym_catch_main mujoco::mujoco)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    SAFEGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SAFEGYM_CLI="$<TARGET_FILE:safegym_cli>")
  add_dependencies(${name} safegym_cli)
  # A test that cannot run its check exits with 77 (tests/skip_test.h): ctest reports it skipped, not passed.
  # --warn NoTests makes a ctest entry that matches no test case fail instead of passing with nothing run (a ';' in a
  # TEST_CASE name splits it into two entries that match nothing, which then fail).
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
  list(JOIN SAFEGYM_SANITIZER_FLAGS " " consumer_flags)
  add_test(NAME consumer_project
    COMMAND ${CMAKE_COMMAND} -DSAFEGYM_BUILD_DIR=${PROJECT_BINARY_DIR} -DSAFEGYM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            "-DCONSUMER_FLAGS=${consumer_flags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
endif()

# Golden trajectories: the rollout and hash code shared by test_golden and the tool that rewrites tests/golden/
# (run by scripts/regen_golden.sh). The tool's name does not start with test_, so the loop above skips it.
add_library(safegym_golden_rollout STATIC golden_rollout.cc)
target_link_libraries(safegym_golden_rollout PUBLIC safegym)
target_include_directories(safegym_golden_rollout PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(test_golden PRIVATE safegym_golden_rollout)
add_executable(safegym_golden_tool golden_tool.cc)
target_link_libraries(safegym_golden_tool PRIVATE safegym_golden_rollout)

# test_render_png reads the PNGs it wrote back with libpng.
pkg_check_modules(SAFEGYM_TEST_LIBPNG REQUIRED IMPORTED_TARGET libpng)
target_link_libraries(test_render_png PRIVATE PkgConfig::SAFEGYM_TEST_LIBPNG)

# The folders' include rules (docs/architecture.md, "Layers"), and a run showing the check catches a violation.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
  --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
  --self-test)

# The shim test_fault_injection preloads into the `safegym` process to fail its n-th file-writing call. Built
# without sanitizers: it is preloaded ahead of their runtimes.
enable_language(C)
add_library(safegym_fail_nth_write MODULE fault_injection/fail_nth_write.c)
target_link_libraries(safegym_fail_nth_write PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(safegym_fail_nth_write PRIVATE -fno-sanitize=all)
target_link_options(safegym_fail_nth_write PRIVATE -fno-sanitize=all)
target_compile_definitions(test_fault_injection PRIVATE SAFEGYM_FAULT_SHIM="$<TARGET_FILE:safegym_fail_nth_write>")
add_dependencies(test_fault_injection safegym_fail_nth_write)

# The soak (tests/soak_tool.cc): every id and a VectorEnv of each env family under random and extreme actions.
# scripts/soak.sh runs the full 1e7 steps; ctest runs 300 steps of each id.
add_executable(safegym_soak soak_tool.cc)
target_link_libraries(safegym_soak PRIVATE safegym)
target_include_directories(safegym_soak PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME soak_short COMMAND safegym_soak --steps-per-id 300 --vector-steps 100 --rss-tolerance-mb 16)
# --shard K/N: the two CartPole ids and their two families split one each; a K outside 0..N-1 is refused.
add_test(NAME soak_shard COMMAND safegym_soak --steps-per-id 20 --vector-steps 5 --only SafetyCartPole --shard 1/2)
set_tests_properties(soak_shard PROPERTIES PASS_REGULAR_EXPRESSION "soak: 1 ids and 1 VectorEnv families, 40 steps")
add_test(NAME soak_shard_refused COMMAND safegym_soak --shard 2/2)
set_tests_properties(soak_shard_refused PROPERTIES PASS_REGULAR_EXPRESSION "--shard: expected K/N with 0 <= K < N")

# SAFEGYM_MUJOCO_WARNINGS: MuJoCo's warnings printed to stderr when set, silent otherwise. A Goal2 world is built
# with its ten vases stacked at the origin (the model's qpos0) before the first reset lays them out, which fills the
# constraint buffer once per env.
add_test(NAME mujoco_warnings_printed COMMAND safegym_soak --only SafetyPointGoal2-v0 --steps-per-id 1 --vector-steps 0)
set_tests_properties(mujoco_warnings_printed PROPERTIES ENVIRONMENT SAFEGYM_MUJOCO_WARNINGS=1
                     PASS_REGULAR_EXPRESSION "MuJoCo warning: Pre-allocated constraint buffer is full")
add_test(NAME mujoco_warnings_silent COMMAND safegym_soak --only SafetyPointGoal2-v0 --steps-per-id 1 --vector-steps 0)
set_tests_properties(mujoco_warnings_silent PROPERTIES FAIL_REGULAR_EXPRESSION "MuJoCo warning")

# The consumer test: install the built safegym into a scratch prefix, then configure, build and run
# tests/consumer against that prefix alone. It shows that the installed headers, the exported
# safegym::safegym target and the library's RPATH work for an outside project.
#   cmake -DSAFEGYM_BUILD_DIR=<build tree> -DSAFEGYM_SOURCE_DIR=<repository> [-DCONSUMER_FLAGS=<flags>]
#         -P run_consumer_test.cmake
# CONSUMER_FLAGS: compile and link flags for the consumer, the sanitizer flags when safegym was built with them
# (a program must link the sanitizer runtime first to load a sanitized library).
cmake_minimum_required(VERSION 3.25)
foreach(required SAFEGYM_BUILD_DIR SAFEGYM_SOURCE_DIR)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "run_consumer_test.cmake: pass -D${required}=...")
  endif()
endforeach()

set(work_dir ${SAFEGYM_BUILD_DIR}/consumer_test)
set(prefix ${work_dir}/prefix)
set(consumer_build_dir ${work_dir}/build)
file(REMOVE_RECURSE ${work_dir})

# Run one stage; on failure stop with everything it printed. Its output is left in stage_output.
function(run_stage stage)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "consumer test: ${stage} failed (${result}):\n${output}")
  endif()
  set(stage_output "${output}" PARENT_SCOPE)
endfunction()

run_stage(install ${CMAKE_COMMAND} --install ${SAFEGYM_BUILD_DIR} --prefix ${prefix})
# Only include/safegym/ is installed: every other header is internal to its library (docs/architecture.md).
file(GLOB_RECURSE installed_headers RELATIVE ${prefix} ${prefix}/*.h ${prefix}/*.hpp)
list(FILTER installed_headers EXCLUDE REGEX "^include/safegym/")
if(installed_headers)
  message(FATAL_ERROR "consumer test: headers installed outside include/safegym/: ${installed_headers}")
endif()
if(NOT EXISTS ${prefix}/include/safegym/safegym.h OR NOT EXISTS ${prefix}/share/safegym/published)
  message(FATAL_ERROR "consumer test: the install lacks include/safegym/safegym.h or share/safegym/published/")
endif()
# The installed command reads its data beside itself (share/safegym/), never from the source tree.
run_stage(installed_command ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${prefix}/bin/safegym leaderboard --help)
if(NOT stage_output MATCHES "${prefix}/share/safegym/published")
  message(FATAL_ERROR "consumer test: the installed command's default --published is not under the prefix:\n"
                      "${stage_output}")
endif()
# The package registry is off so that nothing but the scratch prefix can provide safegym.
run_stage(configure ${CMAKE_COMMAND} -S ${SAFEGYM_SOURCE_DIR}/tests/consumer -B ${consumer_build_dir}
          -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
          "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}")
file(STRINGS ${consumer_build_dir}/CMakeCache.txt found_package REGEX "^safegym_DIR:")
if(NOT found_package MATCHES "=${prefix}/")
  message(FATAL_ERROR "consumer test: safegym was not found in the installed prefix ${prefix}: ${found_package}")
endif()
run_stage(build ${CMAKE_COMMAND} --build ${consumer_build_dir})
# Without LD_LIBRARY_PATH the program finds the installed library through its RPATH alone.
run_stage(run ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${consumer_build_dir}/consumer ${work_dir}/frame.png)
message(STATUS "consumer test: ${stage_output}")

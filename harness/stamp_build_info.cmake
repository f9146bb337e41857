# Run at every build (the safegym_build_info target): writes build_info.h with the source tree's commit and whether
# tracked files differ from it, so a record names the build that wrote it, not the last configure. configure_file
# rewrites the header only when its content changes, so an unchanged tree rebuilds nothing.
# Inputs: SOURCE_DIR, TEMPLATE, OUTPUT, PROJECT_VERSION.
execute_process(COMMAND git rev-parse --short HEAD
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE SAFEGYM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE commit_result ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE changed_files OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE status_result ERROR_QUIET)
if(NOT commit_result EQUAL 0 OR SAFEGYM_GIT_COMMIT STREQUAL "")
  set(SAFEGYM_GIT_COMMIT "unknown")
endif()
# Unknown (no git, not a checkout) counts as modified: nothing says the tree is the commit's.
if(NOT status_result EQUAL 0 OR NOT changed_files STREQUAL "")
  set(SAFEGYM_GIT_DIRTY "true")
else()
  set(SAFEGYM_GIT_DIRTY "false")
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)

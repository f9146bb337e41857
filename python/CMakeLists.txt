# The Python package `safegym`: the pybind11 extension safegym._safegym (src/) and the Python half (safegym/),
# assembled in <build>/python/safegym so that PYTHONPATH=<build>/python imports it. Installed by
# cmake/install.cmake into <prefix>/${SAFEGYM_PYTHON_INSTALL_DIR}/safegym.

# Debian's interpreter, the one python3-numpy and python3-pytest belong to, unless Python_EXECUTABLE is given
# (a python3 earlier on PATH, e.g. pyenv's, has neither).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(SAFEGYM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the safegym package, relative to the prefix (Debian's layout)")
set(SAFEGYM_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/safegym)

file(GLOB SAFEGYM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(safegym_python MODULE ${SAFEGYM_PYTHON_SOURCES})
# The harness is a static library linked into this shared module, so its code must be position-independent.
target_include_directories(safegym_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym_python PRIVATE safegym safegym_harness)
# The installed module finds libsafegym in <prefix>/${CMAKE_INSTALL_LIBDIR}.
file(RELATIVE_PATH SAFEGYM_PYTHON_TO_LIBDIR /${SAFEGYM_PYTHON_INSTALL_DIR}/safegym /${CMAKE_INSTALL_LIBDIR})
# In the build tree it also looks beside itself first, where `pip install .` (setup.py) puts the libraries.
set_target_properties(safegym_python PROPERTIES OUTPUT_NAME _safegym
  LIBRARY_OUTPUT_DIRECTORY ${SAFEGYM_PYTHON_PACKAGE_DIR} INSTALL_RPATH "$ORIGIN/${SAFEGYM_PYTHON_TO_LIBDIR}"
  BUILD_RPATH "$ORIGIN")

# The Python half next to the extension; configure_file copies again whenever a file changes.
file(GLOB SAFEGYM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/safegym/*.py)
foreach(file ${SAFEGYM_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${SAFEGYM_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# One ctest entry per tests/test_*.py, run by pytest against the build tree's package. The determinism tests
# compare with the `safegym` command's output; no bytecode is written into the source tree. The real Gymnasium
# (../shared/vendor, unmodified) goes on PYTHONPATH when that folder exists, so every test runs against it;
# python_without_gymnasium runs the API tests without it, as a user without Gymnasium has them.
set(SAFEGYM_GYMNASIUM_DIR "${PROJECT_SOURCE_DIR}/../shared/vendor/gymnasium-1.4.0" CACHE PATH
    "The vendored Gymnasium the Python tests import (skipped, saying so, where it is absent)")
if(SAFEGYM_BUILD_TESTS)
  enable_testing()
  set(SAFEGYM_TEST_PYTHONPATH ${PROJECT_BINARY_DIR}/python)
  if(EXISTS ${SAFEGYM_GYMNASIUM_DIR}/gymnasium/__init__.py)
    set(SAFEGYM_TEST_PYTHONPATH "${SAFEGYM_GYMNASIUM_DIR}:${PROJECT_BINARY_DIR}/python")
  else()
    message(STATUS "No vendored Gymnasium at ${SAFEGYM_GYMNASIUM_DIR}: python_test_gymnasium will skip")
  endif()
  set(SAFEGYM_TEST_ENVIRONMENT SAFEGYM_CLI=$<TARGET_FILE:safegym_cli> PYTHONDONTWRITEBYTECODE=1)
  file(GLOB SAFEGYM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test ${SAFEGYM_PYTHON_TESTS})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python_${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # A file whose every test skipped at collection (pytest.importorskip: no Gymnasium) ends with pytest's exit
    # code 5: ctest reports it skipped, not failed and not passed.
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${SAFEGYM_TEST_PYTHONPATH};${SAFEGYM_TEST_ENVIRONMENT}" SKIP_RETURN_CODE 5)
  endforeach()
  add_test(NAME python_without_gymnasium
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_api.py
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_vector_env.py ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_spaces.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_without_gymnasium PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;${SAFEGYM_TEST_ENVIRONMENT}")
endif()

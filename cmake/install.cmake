# Install the library, the public headers and the `safegym` command, and export a CMake package so an
# outside project can `find_package(safegym)` and link `safegym::safegym`.
include(CMakePackageConfigHelpers)

# The public headers use C++20 (std::span): the exported target asks consumers for it.
target_compile_features(safegym INTERFACE cxx_std_20)

install(TARGETS safegym EXPORT safegymTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/safegym DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/environments/core
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/safegym/environments FILES_MATCHING PATTERN "*.h")
# Rendering: render(env, options), PNG and video writers (render/renderable.h, png_writer.h, video_writer.h).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/render DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/safegym
  FILES_MATCHING PATTERN "*.h")

install(EXPORT safegymTargets NAMESPACE safegym:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safegym)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/safegymConfig.cmake.in
  ${PROJECT_BINARY_DIR}/safegymConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safegym)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/safegymConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/safegymConfig.cmake ${PROJECT_BINARY_DIR}/safegymConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safegym)

# The Python package (python/CMakeLists.txt): import it with PYTHONPATH=<prefix>/${SAFEGYM_PYTHON_INSTALL_DIR}
# (Debian's python3 searches /usr/lib/python3/dist-packages already).
if(SAFEGYM_WITH_PYTHON)
  install(TARGETS safegym_python LIBRARY DESTINATION ${SAFEGYM_PYTHON_INSTALL_DIR}/safegym)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/safegym/ DESTINATION ${SAFEGYM_PYTHON_INSTALL_DIR}/safegym
    FILES_MATCHING PATTERN "*.py")
endif()

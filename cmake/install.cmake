# Install the library, the public headers and the `safegym` command, and export a CMake package so an
# outside project can `find_package(safegym)` and link `safegym::safegym`.
include(CMakePackageConfigHelpers)

# The libraries: safegym::safegym (the core API and every env), safegym::video (PNG and video files of rendered
# frames), safegym::api (the headers alone). safegym_render is installed because the env library loads it, but has
# no public header.
install(TARGETS safegym_api safegym safegym_render safegym_video EXPORT safegymTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only include/safegym/ is the API; every other header is internal to its library.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/safegym DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The command's data (apps/data_dir.h): <prefix>/share/safegym/{reference,published}.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/leaderboard/reference ${PROJECT_SOURCE_DIR}/leaderboard/published
  DESTINATION ${CMAKE_INSTALL_DATADIR}/safegym)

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

find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB SAFEGYM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(safegym_cli ${SAFEGYM_CLI_SOURCES})
set_target_properties(safegym_cli PROPERTIES OUTPUT_NAME safegym INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(safegym_cli PRIVATE safegym safegym_render safegym_video safegym_leaderboard safegym_baselines
  safegym_bench_workloads CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(safegym_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(safegym_cli safegym_leaderboard_data)
# `safegym sweep` under mpirun: OpenMPI when it is installed (scripts/setup.sh installs it); without it the command
# still builds and refuses to run as one of several MPI ranks. The project's only language is C++, so MPI is found for
# it; only MPI's C API is used (MPI_CXX_SKIP_MPICXX: not the deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(safegym_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(safegym_cli PRIVATE SAFEGYM_WITH_MPI)
endif()
install(TARGETS safegym_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

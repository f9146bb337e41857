# Drawing: an OSMesa GL context without display or GPU, MuJoCo scene drawing into it, and a Cairo 2-D canvas. An env
# family that draws itself links this; core and video do not.
pkg_check_modules(SAFEGYM_RENDER_DEPS REQUIRED IMPORTED_TARGET osmesa cairo)
file(GLOB SAFEGYM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_render SHARED ${SAFEGYM_RENDER_SOURCES})
target_include_directories(safegym_render PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym_render PUBLIC safegym_api PRIVATE mujoco::mujoco PkgConfig::SAFEGYM_RENDER_DEPS)
set_target_properties(safegym_render PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME render
  INSTALL_RPATH "$ORIGIN")

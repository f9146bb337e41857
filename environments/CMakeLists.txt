# Every task family in one shared library, `safegym` (safegym::safegym for an outside project), with the core's
# objects (core/CMakeLists.txt says why). Families register
# themselves with static registrars, so a new family folder needs no edit here; the library is shared so the linker
# drops no registrar. One library rather than one per family: a user asks the registry for an id, not for a family,
# and a library per family would need every program to name (or dlopen) the families it may meet; the price is
# that every program using the envs loads MuJoCo, Box2D and the render library (not FFmpeg: video is apart).
file(GLOB_RECURSE SAFEGYM_ENV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# assets/**/*.xml are embedded as string literals (cmake/embed_text_files.cmake), regenerated when an asset changes.
file(GLOB_RECURSE SAFEGYM_ASSETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/*.xml)
set(SAFEGYM_EMBEDDED_ASSETS ${PROJECT_BINARY_DIR}/generated/embedded_assets.cc)
add_custom_command(OUTPUT ${SAFEGYM_EMBEDDED_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DINPUT_DIR=${PROJECT_SOURCE_DIR}/assets -DPATTERN=*.xml -DOUTPUT=${SAFEGYM_EMBEDDED_ASSETS}
          -DHEADER=environments/mujoco/embedded_assets.h -DNAMESPACE=safegym -DFUNCTION=embedded_asset_files
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  DEPENDS ${SAFEGYM_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  COMMENT "Embedding assets/")
# Box2D 2.4 (Debian's libbox2d-dev ships a CMake config): the lunar lander and bipedal walker.
find_package(box2d REQUIRED)
add_library(safegym SHARED ${SAFEGYM_ENV_SOURCES} ${SAFEGYM_EMBEDDED_ASSETS} $<TARGET_OBJECTS:safegym_core>)
add_library(safegym::safegym ALIAS safegym)
target_include_directories(safegym PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym PUBLIC safegym_api
  PRIVATE $<BUILD_INTERFACE:safegym_common> safegym_render mujoco::mujoco box2d::box2d)
set_target_properties(safegym PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} INSTALL_RPATH "$ORIGIN")

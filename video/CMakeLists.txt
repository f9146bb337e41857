# Files of rendered frames (include/safegym/png_writer.h, video_writer.h): PNG with libpng, MP4 (H.264) and GIF
# with FFmpeg's libraries. They take an Image and need nothing else of ours, so a program that only steps envs never
# loads FFmpeg.
pkg_check_modules(SAFEGYM_VIDEO_DEPS REQUIRED IMPORTED_TARGET
  libpng libavcodec libavformat libavutil libswscale libavfilter)
file(GLOB SAFEGYM_VIDEO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(safegym_video SHARED ${SAFEGYM_VIDEO_SOURCES})
add_library(safegym::video ALIAS safegym_video)
target_include_directories(safegym_video PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(safegym_video PUBLIC safegym_api PRIVATE PkgConfig::SAFEGYM_VIDEO_DEPS)
set_target_properties(safegym_video PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME video
  INSTALL_RPATH "$ORIGIN")

# fba_video: writes rendered frames as MP4 / Y4M / PNG through FFmpeg's libraries (PNG with
# zlib). Links fba_render and FFmpeg; nothing below it may link FFmpeg.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FBA_FFMPEG REQUIRED IMPORTED_TARGET ${FBA_FFMPEG_MODULES})
find_package(ZLIB REQUIRED)

add_library(fba_video STATIC
  png.cpp
  video_writer.cpp
)
target_link_libraries(fba_video PUBLIC fba_render PRIVATE PkgConfig::FBA_FFMPEG ZLIB::ZLIB)
fba_install_library(fba_video video DEPENDS FFMPEG ZLIB)

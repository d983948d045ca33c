# fba_video -> fba_render, FFmpeg (placeholder until video output lands).
add_library(fba_video INTERFACE)
target_link_libraries(fba_video INTERFACE fba_render)

# fba_codec -> fba_core only. Must never link FFmpeg, CLI11, synthesis or the rasterizer.
add_library(fba_codec INTERFACE)
target_link_libraries(fba_codec INTERFACE fba_core)

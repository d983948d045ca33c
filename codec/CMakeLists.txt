# fba_codec -> fba_core only. Must never link FFmpeg, CLI11, synthesis or the rasterizer.
add_library(fba_codec STATIC
  bit_io.cpp
  arith.cpp
  arith_dispatch.cpp
  syntax.cpp
  prediction.cpp
  plane_data.cpp
  coding_state.cpp
  level_choice.cpp
  encoder.cpp
  decoder.cpp
)
target_link_libraries(fba_codec PUBLIC fba_core)
fba_install_library(fba_codec codec)

# fba_render -> fba_core only (placeholder until the rasterizer lands).
add_library(fba_render INTERFACE)
target_link_libraries(fba_render INTERFACE fba_core)

# fba-body-render-bench: frames per second of the body renderer (posing + raster), single thread.
add_executable(fba-body-render-bench body_render_bench.cpp)
target_link_libraries(fba-body-render-bench PRIVATE fba_body_render)

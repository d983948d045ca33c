# fba-render-bench: frames per second of the reference rasterizer (deformation + raster) and of
# the video encode beside it, plus pose pictures for eyeballing the face model.
add_executable(fba-render-bench render_bench.cpp)
target_link_libraries(fba-render-bench PRIVATE fba_render fba_video)

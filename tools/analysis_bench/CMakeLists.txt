# The analysis benchmark (README "Analysis"): closed-loop accuracy, plausibility on the corpus's
# real tracker output, speed. The harness is a library so that tests/analysis can recompute the
# committed results; timings never go into tests.
add_library(fba_analysis_harness STATIC closed_loop.cpp ${PROJECT_SOURCE_DIR}/tools/svg_plot.cpp)
target_link_libraries(fba_analysis_harness PUBLIC fba_analysis fba_synthesis fba_render)
target_include_directories(fba_analysis_harness PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(fba-analysis-bench analysis_bench.cpp)
target_link_libraries(fba-analysis-bench PRIVATE fba_analysis_harness)

# The `fba` CLI: thin glue over every library. The only place that uses CLI11 and exceptions.
find_package(CLI11 CONFIG REQUIRED)

add_executable(fba
  main.cpp
  cmd_info.cpp
  cmd_codec.cpp
  cmd_synth.cpp
  cmd_render.cpp
  cmd_bench.cpp
  cmd_demo.cpp
)
target_link_libraries(fba PRIVATE fba_core fba_codec fba_synthesis fba_render fba_video CLI11::CLI11)
target_compile_definitions(fba PRIVATE FBA_VERSION="${PROJECT_VERSION}")

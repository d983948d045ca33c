# The `fba` CLI: thin glue over every library. The only place that uses CLI11 and exceptions.
# Every tools/*.cpp is part of the CLI (one cmd_*.cpp per subcommand family); folders below
# tools/ with their own CMakeLists.txt hold further programs (benchmarks, fuzz replayers).
find_package(CLI11 CONFIG REQUIRED)

file(GLOB FBA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fba ${FBA_CLI_SOURCES})
target_link_libraries(fba PRIVATE fba_core fba_codec fba_synthesis fba_render fba_video CLI11::CLI11)
target_compile_definitions(fba PRIVATE FBA_VERSION="${PROJECT_VERSION}")

file(GLOB FBA_TOOL_SUBDIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(listfile ${FBA_TOOL_SUBDIRS})
  get_filename_component(subdir ${listfile} DIRECTORY)
  add_subdirectory(${subdir})
endforeach()

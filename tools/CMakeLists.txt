# The `fba` CLI: thin glue over every library. The only place that uses CLI11 and exceptions.
# Every tools/*.cpp is part of the CLI (one cmd_*.cpp per subcommand family); folders below
# tools/ with their own CMakeLists.txt hold further programs (benchmarks, fuzz replayers).
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)  # bench baseline: the .fap text through zlib level 9

file(GLOB FBA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fba ${FBA_CLI_SOURCES})
target_link_libraries(fba PRIVATE fba_core fba_codec fba_synthesis fba_render fba_video fba_analysis fba_body fba_body_render
                      CLI11::CLI11 ZLIB::ZLIB)
# fba bench --recognition poses feature points as the analysis benchmark does (tools/analysis_bench).
target_link_libraries(fba PRIVATE fba_analysis_harness)
target_compile_definitions(fba PRIVATE FBA_VERSION="${PROJECT_VERSION}")
# CLI11 2.1 is header-only and every file that includes it compiles its validators again (about
# half of each cmd_*.cpp's compile time): a unity build compiles it once per batch of files.
set_target_properties(fba PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
install(TARGETS fba RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# tools/data/demo.fap is compiled into the binary (`fba demo` must run from any folder);
# the .cpp is regenerated whenever the data file changes.
set(FBA_EMBED_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/data/embed_file.cmake)
set(FBA_DEMO_FAP_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_demo_fap.cpp)
add_custom_command(
  OUTPUT ${FBA_DEMO_FAP_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/demo.fap -DOUTPUT=${FBA_DEMO_FAP_CPP}
          -DNAME=DemoFap -P ${FBA_EMBED_SCRIPT}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/demo.fap ${FBA_EMBED_SCRIPT}
  COMMENT "Embedding tools/data/demo.fap"
  VERBATIM)
target_sources(fba PRIVATE ${FBA_DEMO_FAP_CPP})

file(GLOB FBA_TOOL_SUBDIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(listfile ${FBA_TOOL_SUBDIRS})
  get_filename_component(subdir ${listfile} DIRECTORY)
  add_subdirectory(${subdir})
endforeach()

# One GoogleTest binary per layer; each links only the layer it tests (plus fba_core), so a
# test cannot lean on a dependency the layer is not allowed to have.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Where tests find the external corpus (optional: tests skip when it is absent), the repo's
# own data, and the CLI binary.
get_filename_component(FBA_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(FBA_TEST_DEFINITIONS
  FBA_SHARED_DIR="${FBA_SHARED_DIR}"
  FBA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FBA_CLI_PATH="$<TARGET_FILE:fba>")

# fba_add_test_binary(NAME DIR [USES_CLI] [SANITIZER_SUITE] LIBS...): the tests of DIR/*.cpp,
# labelled NAME (ctest -L test_codec).
#  USES_CLI: some tests run the `fba` binary, so it is built first.
#  SANITIZER_SUITE: part of the suite CI runs under ASan + UBSan (see sanitizer_suite below).
function(fba_add_test_binary name dir)
  cmake_parse_arguments(PARSE_ARGV 2 arg "USES_CLI;SANITIZER_SUITE" "" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${FBA_TEST_DEFINITIONS})
  if(arg_USES_CLI)
    add_dependencies(${name} fba)
  endif()
  if(arg_SANITIZER_SUITE)
    add_dependencies(sanitizer_suite ${name})
    set_property(GLOBAL APPEND PROPERTY FBA_SANITIZER_SUITE_LABELS ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${name})
endfunction()

# What CI builds and runs under ASan + UBSan (.ci/run): every fuzz replay (tests/fuzz: each
# reader, the stream decoder and the codec round trips, over every seed and past crash) and the
# unit tests of the file readers. `cmake --build B --target sanitizer_suite` builds it and
# B/sanitizer_suite_labels.txt holds the ctest -L expression that runs it. The whole suite under
# the sanitizers takes about 25 minutes on 2 cores, beyond CI's budget (README "Robustness").
add_custom_target(sanitizer_suite)

fba_add_test_binary(test_fba fba SANITIZER_SUITE fba_core)
fba_add_test_binary(test_codec codec USES_CLI fba_codec)
find_package(ZLIB REQUIRED)  # bitrate.csv's body rows are compared with zlib -9 of the .bap text
target_link_libraries(test_codec PRIVATE ZLIB::ZLIB)
fba_add_test_binary(test_synthesis synthesis SANITIZER_SUITE fba_synthesis)
fba_add_test_binary(test_render render USES_CLI fba_render fba_video)
fba_add_test_binary(test_cli cli USES_CLI fba_core)
fba_add_test_binary(test_bench bench USES_CLI fba_core fba_codec fba_synthesis)
fba_add_test_binary(test_analysis analysis USES_CLI fba_analysis fba_analysis_harness)
fba_add_test_binary(test_body body SANITIZER_SUITE fba_body)
fba_add_test_binary(test_body_render body_render fba_body_render fba_video)
add_subdirectory(fuzz)
add_subdirectory(package)
add_subdirectory(python)

get_property(suite_labels GLOBAL PROPERTY FBA_SANITIZER_SUITE_LABELS)
list(JOIN suite_labels "|" suite_labels)
file(WRITE ${CMAKE_BINARY_DIR}/sanitizer_suite_labels.txt "^(${suite_labels})$")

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

function(fba_add_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${FBA_TEST_DEFINITIONS})
  add_dependencies(${name} fba)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

fba_add_test_binary(test_fba fba fba_core)
fba_add_test_binary(test_codec codec fba_codec)
fba_add_test_binary(test_synthesis synthesis fba_synthesis)
fba_add_test_binary(test_render render fba_render fba_video)
fba_add_test_binary(test_cli cli fba_core)
fba_add_test_binary(test_bench bench fba_core fba_codec fba_synthesis)
fba_add_test_binary(test_analysis analysis fba_analysis fba_analysis_harness)
add_subdirectory(fuzz)
add_subdirectory(package)
add_subdirectory(python)

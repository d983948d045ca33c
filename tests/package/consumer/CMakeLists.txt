# A tiny project that uses the installed fba package the way an integrator would. Built by
# tests/package/CMakeLists.txt against an install into the build tree.
cmake_minimum_required(VERSION 3.20)
project(fba_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fba 0.1 REQUIRED)

# The layering rule, as the exported targets carry it: the codec pulls in the core only.
get_target_property(codec_links fba::codec INTERFACE_LINK_LIBRARIES)
if(NOT codec_links STREQUAL "fba::core")
  message(FATAL_ERROR "fba::codec links '${codec_links}', expected 'fba::core' only")
endif()

add_executable(codec_round_trip codec_round_trip.cpp)
target_link_libraries(codec_round_trip PRIVATE fba::codec)

add_executable(synth_and_render synth_and_render.cpp)
target_link_libraries(synth_and_render PRIVATE fba::synthesis fba::video)

enable_testing()
add_test(NAME codec_round_trip COMMAND codec_round_trip)
add_test(NAME synth_and_render COMMAND synth_and_render ${CMAKE_CURRENT_BINARY_DIR}/joy.y4m)

cmake_minimum_required(VERSION 3.20)
project(fba VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FBA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FBA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FBA_FUZZ "Build libFuzzer targets (needs clang); implies FBA_SANITIZE" OFF)
if(FBA_FUZZ)
  set(FBA_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s string operator+ (GCC PR 105329).
  add_compile_options(-Wno-restrict)
endif()
if(FBA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Position-independent code everywhere: the Python module links the static libraries into a
# shared object, and so may an integrator's own shared library.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# fba_install_library(): how each library joins the installed package (README "Using the library").
include(tools/package/fba_package.cmake)

# Layering (see README "Architecture"): each directory is one library target and may
# only link the targets named here. fba_core depends on nothing of ours.
add_subdirectory(fba)          # fba_core, fba_render, fba_video
add_subdirectory(codec)        # fba_codec      -> fba_core
add_subdirectory(synthesis)    # fba_synthesis  -> fba_core
add_subdirectory(tools)        # the `fba` CLI  -> everything
fba_write_package()            # fbaConfig.cmake, fba.pc, ... for `cmake --install`

if(FBA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

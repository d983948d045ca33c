# The Python module `fba` (README "Python"): pybind11 over the libraries, numpy arrays in and
# out. Built with everything else when pybind11, the Python headers and numpy are present
# (Debian: pybind11-dev python3-dev python3-numpy); skipped with a message otherwise.
option(FBA_PYTHON "Build the Python module when pybind11, the Python headers and numpy are found" ON)
set(FBA_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "Folder holding the built fba module")
set(FBA_PYTHON_SKIPPED "" CACHE INTERNAL "Why the Python module is not built")

function(fba_skip_python reason)
  message(STATUS "Python module: skipped (${reason})")
  set(FBA_PYTHON_SKIPPED "${reason}" CACHE INTERNAL "Why the Python module is not built")
endfunction()

if(NOT FBA_PYTHON)
  fba_skip_python("FBA_PYTHON=OFF")
  return()
endif()
# A sanitizer build's module needs the ASan runtime loaded before the (uninstrumented)
# interpreter starts: tests/python preloads GCC's shared libasan. Clang links its runtime into
# executables only, so there the module could not be imported.
if(FBA_SANITIZE AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  fba_skip_python("a sanitizer build with ${CMAKE_CXX_COMPILER_ID}: the module could not load its ASan runtime")
  return()
endif()

# The interpreter: -DPython3_EXECUTABLE=/path/to/python3 chooses it. Otherwise the first of
# python3 on PATH and /usr/bin/python3 that imports numpy: a pyenv or virtualenv python3 first on
# PATH often lacks numpy, while Debian's python3-numpy belongs to /usr/bin/python3.
if(NOT Python3_EXECUTABLE)
  find_program(FBA_PATH_PYTHON3 python3)
  foreach(candidate IN ITEMS ${FBA_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE no_numpy OUTPUT_QUIET ERROR_QUIET)
      if(no_numpy EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "Python interpreter of the fba module (must have numpy)")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_FOUND)
  fba_skip_python("no Python 3 with headers and numpy; on Debian: apt-get install python3-dev python3-numpy, or -DPython3_EXECUTABLE=...")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  fba_skip_python("pybind11 not found; on Debian: apt-get install pybind11-dev")
  return()
endif()

# NO_EXTRAS: no LTO (a slow serial link for nothing measurable here) and no stripping.
pybind11_add_module(fba_python MODULE NO_EXTRAS module.cpp py_track.cpp py_body.cpp py_recognize.cpp py_analyze.cpp
                    ${PROJECT_SOURCE_DIR}/tools/profile_limits.cpp ${PROJECT_SOURCE_DIR}/tools/recognizer_build.cpp
                    ${PROJECT_SOURCE_DIR}/tools/landmark_analysis.cpp)
set_target_properties(fba_python PROPERTIES OUTPUT_NAME fba LIBRARY_OUTPUT_DIRECTORY ${FBA_PYTHON_MODULE_DIR})
target_link_libraries(fba_python PRIVATE fba_core fba_codec fba_synthesis fba_render fba_analysis)
target_compile_definitions(fba_python PRIVATE FBA_VERSION="${PROJECT_VERSION}")
message(STATUS "Python module: building fba for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION})")

# `cmake --install`: into P/lib/python3.X/site-packages unless FBA_PYTHON_INSTALL_DIR says otherwise.
set(FBA_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where `cmake --install` puts the fba Python module, relative to the prefix")
install(TARGETS fba_python LIBRARY DESTINATION ${FBA_PYTHON_INSTALL_DIR})

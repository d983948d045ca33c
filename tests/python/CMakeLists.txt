# pytest over the Python module (tests/python/*.py), run by ctest. Without the module (no
# pybind11 / numpy / Python headers) or without pytest, the test reports a skip and says why.
set(FBA_PYTEST_SKIP "")
if(NOT TARGET fba_python)
  set(FBA_PYTEST_SKIP "the Python module is not built: ${FBA_PYTHON_SKIPPED}")
else()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(NOT no_pytest EQUAL 0)
    set(FBA_PYTEST_SKIP "pytest is not installed for ${Python3_EXECUTABLE} (Debian: apt-get install python3-pytest)")
  endif()
endif()

if(FBA_PYTEST_SKIP)
  add_test(NAME python.pytest COMMAND sh -c "echo 'skipped: ${FBA_PYTEST_SKIP}'; exit 77")
  set_tests_properties(python.pytest PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()

set(FBA_PYTEST_ENV PYTHONPATH=${FBA_PYTHON_MODULE_DIR} PYTHONDONTWRITEBYTECODE=1 FBA_CLI=$<TARGET_FILE:fba>
    FBA_SOURCE_DIR=${PROJECT_SOURCE_DIR} FBA_SHARED_DIR=${FBA_SHARED_DIR})
if(FBA_SANITIZE)
  # The interpreter is not instrumented: ASan's runtime must be loaded first, with the C++
  # runtime whose __cxa_throw it intercepts (the interpreter does not link libstdc++); what
  # CPython leaves allocated at exit is not ours to report.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE libasan
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE libstdcxx
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND FBA_PYTEST_ENV "LD_PRELOAD=${libasan}:${libstdcxx}" ASAN_OPTIONS=detect_leaks=0)
endif()
add_test(NAME python.pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES TIMEOUT 300 ENVIRONMENT "${FBA_PYTEST_ENV}")

# The installed package, tried as an integrator would: `cmake --install` into the build tree,
# then the tiny project in consumer/ is configured and built against it with
# find_package(fba REQUIRED), and its sources again with pkg-config. Each builds only the
# consumer (two small programs), so the tests take seconds.
set(FBA_TEST_PREFIX ${CMAKE_BINARY_DIR}/test-install)
set(FBA_CONSUMER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
# A sanitizer build's libraries need the sanitizer runtime in whatever links them.
set(FBA_CONSUMER_FLAGS "")
if(FBA_SANITIZE)
  set(FBA_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()

add_test(NAME package.install COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${FBA_TEST_PREFIX})
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP fba_installed)

set(consumer_options -DCMAKE_PREFIX_PATH=${FBA_TEST_PREFIX} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${FBA_CONSUMER_FLAGS}")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_options -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME package.find_package
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${FBA_CONSUMER_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cmake-consumer
                 --build-generator ${CMAKE_GENERATOR} --build-noclean --build-options ${consumer_options}
                 --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)

find_program(FBA_PKG_CONFIG NAMES pkg-config pkgconf)
add_test(NAME package.pkg_config
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config_consumer.sh ${FBA_TEST_PREFIX} ${FBA_CONSUMER_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/pkg-config-consumer ${CMAKE_CXX_COMPILER} "${FBA_CONSUMER_FLAGS}")
set_tests_properties(package.find_package package.pkg_config PROPERTIES FIXTURES_REQUIRED fba_installed TIMEOUT 300)

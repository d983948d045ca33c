# Fuzz targets. Each target is one <name>_fuzzer.cpp defining LLVMFuzzerTestOneInput.
#  - Always: a replayer <name>_replay (plain main) that ctest runs over corpus/<name>/ and
#    crashers/<name>/, so the seeds and every past crash replay on each CI run.
#  - With -DFBA_FUZZ=ON and clang: a libFuzzer binary <name>_fuzz (with ASan + UBSan).

# Every replay is in the sanitizer suite (tests/CMakeLists.txt), by its label.
set_property(GLOBAL APPEND PROPERTY FBA_SANITIZER_SUITE_LABELS fuzz_replay)

function(fba_add_fuzz_target name)
  set(libs ${ARGN})
  add_executable(${name}_replay ${name}_fuzzer.cpp replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${libs})
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${name})
    list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${name})
  endif()
  add_test(NAME fuzz_replay.${name} COMMAND ${name}_replay ${dirs})
  set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 300 LABELS fuzz_replay)
  add_dependencies(sanitizer_suite ${name}_replay)
  if(FBA_FUZZ)
    add_executable(${name}_fuzz ${name}_fuzzer.cpp)
    target_link_libraries(${name}_fuzz PRIVATE ${libs})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

fba_add_fuzz_target(fap_reader fba_core)
fba_add_fuzz_target(bap_reader fba_core)
fba_add_fuzz_target(timeline_reader fba_synthesis)
fba_add_fuzz_target(profile_reader fba_synthesis)
fba_add_fuzz_target(stream_decoder fba_codec)
fba_add_fuzz_target(codec_roundtrip fba_codec)
fba_add_fuzz_target(body_codec fba_codec)
fba_add_fuzz_target(landmark_reader fba_analysis)
fba_add_fuzz_target(bvh_reader fba_body)

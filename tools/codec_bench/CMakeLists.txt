# fba_codec_bench: bitrate and speed of the FAP codec on .fap files (Release builds give the
# meaningful speed figures). Not part of the test suite: timings never go into tests.
add_executable(fba_codec_bench main.cpp)
target_link_libraries(fba_codec_bench PRIVATE fba_codec fba_core)

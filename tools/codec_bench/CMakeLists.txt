# fba_codec_bench: bitrate and speed of the FAP codec on .fap files (Release builds give the
# meaningful speed figures). Not part of the test suite: timings never go into tests.
add_executable(fba_codec_bench main.cpp)
find_package(ZLIB REQUIRED)  # bitrate.csv's baseline: zlib -9 of each .bap file's text
target_link_libraries(fba_codec_bench PRIVATE fba_codec fba_core ZLIB::ZLIB)

# fba_conformance_gen: regenerates conformance/vectors/ and conformance/manifest.csv from
# conformance/vector_defs.h (see codec/README.md).
add_executable(fba_conformance_gen conformance_gen.cpp)
target_link_libraries(fba_conformance_gen PRIVATE fba_codec fba_core)

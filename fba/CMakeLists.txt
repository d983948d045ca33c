# fba_core: the shared model. Depends on nothing of ours (and on no third-party library).
add_library(fba_core
  fap_table.cpp
  fapu.cpp
  fap_file.cpp
  bap_table.cpp
  bap_track.cpp
  bap_file.cpp
  text_lines.cpp
  file_io.cpp
  track_metrics.cpp
)
target_include_directories(fba_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${FBA_INSTALL_INCLUDEDIR}>)
fba_install_library(fba_core core)

# fba_render: face models, FAP-driven deformation, software rasterizer, picture metrics.
# Depends on fba_core only, so the codec never links it.
add_subdirectory(render)
# fba_video: writes rendered frames as MP4 / Y4M / PNG through FFmpeg's libraries.
add_subdirectory(video)
# fba_analysis: feature-point tracks to FAP tracks (Table 2 features, model fit). Links
# fba_core, fba_render and Eigen.
add_subdirectory(analysis)

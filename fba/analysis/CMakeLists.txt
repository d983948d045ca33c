# fba_analysis: feature-point tracks (landmark CSVs of OpenFace, py-feat, the rasterizer) to FAP
# tracks: neutral reference, FAP units, head-pose removal, the seed's Table 2 features and a
# model fit against a face model's rig. Links fba_core, fba_render (face models and their
# deformation) and Eigen; never FFmpeg or the codec.
find_package(Eigen3 CONFIG REQUIRED)
add_library(fba_analysis STATIC
  analyze.cpp
  geometry.cpp
  ibug68.cpp
  landmark_csv.cpp
  model_fit.cpp
  point_track.cpp
  table2.cpp
)
# Eigen is public: model_fit.h hands Eigen matrices to its callers.
target_link_libraries(fba_analysis PUBLIC fba_core fba_render Eigen3::Eigen)
fba_install_library(fba_analysis analysis DEPENDS Eigen3)

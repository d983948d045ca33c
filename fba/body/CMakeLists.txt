# fba_body: the default humanoid, body poses, BVH files and BVH <-> BAP conversion. Links fba_core
# and Eigen only (no FFmpeg, no codec, no rasterizer).
find_package(Eigen3 CONFIG REQUIRED)
add_library(fba_body STATIC
  bvh.cpp
  bvh_convert.cpp
  humanoid.cpp
  body_metrics.cpp
  joint_map.cpp
  pose.cpp
  rotation.cpp
)
target_link_libraries(fba_body PUBLIC fba_core Eigen3::Eigen)
fba_install_library(fba_body body DEPENDS Eigen3)
# Bit-identical poses (and so renders) on every machine: no fused multiply-add contraction.
target_compile_options(fba_body PRIVATE -ffp-contract=off)

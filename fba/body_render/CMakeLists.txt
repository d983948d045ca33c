# fba_body_render: the humanoid drawn by the reference rasterizer (capsules per segment, the face
# on the neck). Links fba_render and fba_body; no FFmpeg, no codec.
add_library(fba_body_render STATIC
  body_mesh.cpp
  body_renderer.cpp
)
target_link_libraries(fba_body_render PUBLIC fba_render fba_body)
fba_install_library(fba_body_render body_render DEPENDS Eigen3)
# Bit-identical renders on every machine: no fused multiply-add contraction.
target_compile_options(fba_body_render PRIVATE -ffp-contract=off)

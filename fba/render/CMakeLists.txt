# fba_render: face models, FAP-driven deformation, software rasterizer, picture metrics.
# Depends on fba_core only, so the codec never links it.
add_library(fba_render STATIC
  candide3.cpp
  default_face_mesh.cpp
  default_face_parts.cpp
  default_face_rig.cpp
  default_face_shape.cpp
  deform.cpp
  face_model.cpp
  face_shapes.cpp
  metrics.cpp
  raster.cpp
  renderer.cpp
)
target_link_libraries(fba_render PUBLIC fba_core)
fba_install_library(fba_render render)
# Bit-identical renders on every machine: no fused multiply-add contraction.
target_compile_options(fba_render PRIVATE -ffp-contract=off)

# render: the only layer that sees OpenGL (OSMesa, llvmpipe, 4.5 core).
add_library(rotviz_render STATIC
  context.cpp
  gpu_mesh.cpp
  mesh.cpp
  mesh_cache.cpp
  multisample_target.cpp
  renderer.cpp
  shader.cpp
)
rotviz_embed(rotviz_render shader_sources
  ${PROJECT_SOURCE_DIR}/shaders/mesh.vert
  ${PROJECT_SOURCE_DIR}/shaders/mesh.frag
)
target_include_directories(rotviz_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_render PUBLIC rotviz_scene PkgConfig::OSMESA)

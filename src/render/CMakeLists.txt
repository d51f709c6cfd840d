# render: the only layer that sees OpenGL (OSMesa, llvmpipe, 4.5 core).
add_library(rotviz_render STATIC
  context.cpp
  font_atlas.cpp
  gl.cpp
  gpu_mesh.cpp
  imgui_draw.cpp
  label_layout.cpp
  mesh.cpp
  mesh_cache.cpp
  multisample_target.cpp
  static_layer.cpp
  renderer.cpp
  shader.cpp
  shared_library.cpp
  text_markup.cpp
  text_overlay.cpp
  ui_canvas.cpp
)
rotviz_embed(rotviz_render shader_sources
  ${PROJECT_SOURCE_DIR}/shaders/mesh.vert
  ${PROJECT_SOURCE_DIR}/shaders/mesh.frag
  ${PROJECT_SOURCE_DIR}/shaders/text.vert
  ${PROJECT_SOURCE_DIR}/shaders/text.frag
)
target_include_directories(rotviz_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
# libOSMesa is opened at run time by the first Context (render/context.cpp, render/gl.hpp): only
# its headers at build time, and libdl to open it.
target_include_directories(rotviz_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(rotviz_render PUBLIC rotviz_scene rotviz_image PkgConfig::IMGUI PRIVATE ${CMAKE_DL_LIBS})

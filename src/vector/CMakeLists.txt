# vector: a figure's 2D display list (strokes, fills, text in paint order) built from the
# evaluated scene and the renderer's depth; between render and output (no GL here).
add_library(rotviz_vector STATIC build_display_list.cpp plane_geometry.cpp shading.cpp)
target_include_directories(rotviz_vector PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_vector PUBLIC rotviz_render)

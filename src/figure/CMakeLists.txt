# figure: one Figure (scene + values + frame + size + options) and what it becomes: an Image, a
# recorded PNG, SVG/PDF/pdf_tex, a contact sheet or strip, a PNG sequence or a video. The one
# still pipeline of render, gallery, test and view, and the API the Python module binds.
add_library(rotviz_figure STATIC
  contact_sheet.cpp
  figure.cpp
  figure_record.cpp
  frame_range.cpp
  output_directory.cpp
  output_format.cpp
  scene_files.cpp
  sequence.cpp
  supersample.cpp
  tiles.cpp
)
target_include_directories(rotviz_figure PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_figure PUBLIC rotviz_output rotviz_vector rotviz_render rotviz_scene
  PRIVATE nlohmann_json::nlohmann_json)

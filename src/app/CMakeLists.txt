add_executable(rotviz
  convert.cpp
  convert_json.cpp
  convert_line.cpp
  convert_rotation.cpp
  describe.cpp
  diff.cpp
  frame_range.cpp
  gallery.cpp
  list.cpp
  main.cpp
  output_directory.cpp
  render_command.cpp
  scene_arguments.cpp
  strip.cpp
)
target_include_directories(rotviz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz PRIVATE rotviz_so3 rotviz_scene rotviz_render rotviz_output
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# The binary is build/rotviz, as the README's commands expect.
set_target_properties(rotviz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

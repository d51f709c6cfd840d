add_executable(rotviz
  contact_sheet.cpp
  convert.cpp
  convert_json.cpp
  convert_rotation.cpp
  describe.cpp
  diff.cpp
  frame_range.cpp
  gallery.cpp
  interrupt_signals.cpp
  list.cpp
  main.cpp
  output_directory.cpp
  output_format.cpp
  progress.cpp
  render_command.cpp
  render_sequence.cpp
  render_sheet.cpp
  scene_arguments.cpp
)
target_include_directories(rotviz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz PRIVATE rotviz_so3 rotviz_scene rotviz_render rotviz_output
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# The binary is build/rotviz, as the README's commands expect.
set_target_properties(rotviz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

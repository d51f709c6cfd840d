add_executable(rotviz
  contact_sheet.cpp
  convert.cpp
  convert_json.cpp
  convert_line.cpp
  convert_rotation.cpp
  describe.cpp
  diff.cpp
  figure_record.cpp
  frame_range.cpp
  gallery.cpp
  huge_pages.cpp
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
  script_runner.cpp
  supersample.cpp
  ui_script.cpp
  view_command.cpp
  viewer.cpp
)
target_include_directories(rotviz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz PRIVATE rotviz_so3 rotviz_scene rotviz_render rotviz_output
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# The viewer's window needs SDL2; without it `rotviz view` runs headless only.
pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
if(SDL2_FOUND)
  target_sources(rotviz PRIVATE sdl_window.cpp)
  target_compile_definitions(rotviz PRIVATE ROTVIZ_HAVE_SDL2)
  target_link_libraries(rotviz PRIVATE PkgConfig::SDL2)
else()
  message(STATUS "rotviz: libsdl2-dev not found, `rotviz view` will be headless only")
endif()
# The binary is build/rotviz, as the README's commands expect.
set_target_properties(rotviz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(rotviz
  main.cpp
  error_report.cpp
  # commands
  commands/describe.cpp
  commands/diff.cpp
  commands/gallery.cpp
  commands/json_location.cpp
  commands/list.cpp
  commands/new_command.cpp
  commands/render_command.cpp
  commands/scene_arguments.cpp
  commands/schema_command.cpp
  commands/test_command.cpp
  commands/version.cpp
  commands/view_command.cpp
  # convert
  convert/convert.cpp
  convert/convert_json.cpp
  convert/convert_line.cpp
  convert/convert_log.cpp
  convert/convert_rotation.cpp
  # viewer
  viewer/script_runner.cpp
  viewer/ui_script.cpp
  viewer/viewer.cpp
  # animation
  animation/figure_progress.cpp
  animation/progress.cpp
  # test (rotviz test: manifest, workers, report)
  test/figure_check.cpp
  test/figure_render.cpp
  test/figure_result.cpp
  test/manifest.cpp
  test/report_directory.cpp
  test/report_html.cpp
  test/report_junit.cpp
  test/report_summary.cpp
  test/suite_init.cpp
  test/suite_run.cpp
  test/suite_runner.cpp
  test/test_worker.cpp
  test/worker_pool.cpp
  # process
  process/file_watch.cpp
  process/huge_pages.cpp
  process/interrupt_signals.cpp
)
target_include_directories(rotviz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz PRIVATE rotviz_figure rotviz_so3 rotviz_scene rotviz_render rotviz_vector
  rotviz_output CLI11::CLI11 nlohmann_json::nlohmann_json)
# The viewer's window needs SDL2's headers (found in ../../CMakeLists.txt); without them
# `rotviz view` runs headless only. libSDL2 itself is opened by the first window
# (viewer/sdl_library.cpp), so it is not linked and is declared in the package's Depends.
if(SDL2_FOUND)
  target_sources(rotviz PRIVATE viewer/sdl_library.cpp viewer/sdl_window.cpp)
  target_compile_definitions(rotviz PRIVATE ROTVIZ_HAVE_SDL2)
  target_include_directories(rotviz PRIVATE ${SDL2_INCLUDE_DIRS})
  target_compile_options(rotviz PRIVATE ${SDL2_CFLAGS_OTHER})
else()
  message(STATUS "rotviz: libsdl2-dev not found, `rotviz view` will be headless only")
endif()
# The binary is build/rotviz, as the README's commands expect.
set_target_properties(rotviz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# `rotviz schema --manifest` prints the test manifest's JSON Schema, the committed file itself.
rotviz_embed(rotviz manifest_schema ${PROJECT_SOURCE_DIR}/docs/test-manifest.schema.json)

# CLI tests: the rotviz binary's exit codes, one-line errors and outputs (tests/cli/cli_test.py,
# one ctest test per case), and unit tests of the render command's --size/--frames/--strip
# parsing.
set(ROTVIZ_CLI_CASES
  list_presets describe_lists_every_parameter preset_name_beside_a_directory_of_that_name
  help_on_every_subcommand
  unknown_preset_suggests malformed_json_names_line_and_column scene_file_with_wrong_types
  unknown_parameter_suggests wrong_type_values bad_sizes unwritable_output bad_frame_ranges
  diff_errors render_one_frame render_transparent render_frame_range
  failed_render_keeps_existing_file diff_exit_codes
  scene_name_cannot_steer_output hostile_scene_files hostile_png_files)
foreach(_case ${ROTVIZ_CLI_CASES})
  add_test(NAME cli.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(cli.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)
endforeach()

# frame_range.cpp and strip.cpp belong to the rotviz executable; compile them into the test too.
rotviz_add_gtest(cli_parse_tests
  SOURCES frame_range_test.cpp ${PROJECT_SOURCE_DIR}/src/app/frame_range.cpp
          strip_test.cpp ${PROJECT_SOURCE_DIR}/src/app/strip.cpp
  LIBS rotviz_render)
target_include_directories(cli_parse_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# --strip: three 64x36 frames side by side give one 192x36 PNG (width and height from IHDR).
add_test(NAME cli.render_strip
  COMMAND sh -c "$<TARGET_FILE:rotviz> render euler-gimbal --strip 0,60,120 --size 64x36 -q -o ${PROJECT_BINARY_DIR}/test-output/strip.png && od -An -tu1 -j16 -N8 ${PROJECT_BINARY_DIR}/test-output/strip.png | tr -s ' ' | grep -qx ' 0 0 0 192 0 0 0 36'")
set_tests_properties(cli.render_strip PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)

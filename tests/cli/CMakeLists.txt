# CLI tests: the rotviz binary's exit codes, one-line errors and outputs (tests/cli/cli_test.py,
# one ctest test per case), and unit tests of the render command's --size/--frames/--strip/--sheet
# parsing.
set(ROTVIZ_CLI_CASES
  list_presets describe_lists_every_parameter preset_name_beside_a_directory_of_that_name
  help_on_every_subcommand
  unknown_preset_suggests malformed_json_names_line_and_column scene_file_with_wrong_types
  unknown_parameter_suggests wrong_type_values bad_sizes unwritable_output bad_frame_ranges
  diff_errors render_one_frame render_transparent render_frame_range
  failed_render_keeps_existing_file diff_exit_codes
  scene_name_cannot_steer_output hostile_scene_files hostile_png_files
  non_utf8_in_scene_files_and_set_values)
foreach(_case ${ROTVIZ_CLI_CASES})
  add_test(NAME cli.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(cli.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)
endforeach()

# The libraries opened at first use (libOSMesa by the first GL context, libcairo by the first PDF,
# libSDL2 by the viewer's window): for each, a library that does not load, and a stand-in
# (STUB.cpp, built as FILE_NAME in a directory of its own, given to cli_test.py's CASE in the
# environment variable VARIABLE) that lacks two functions.
function(rotviz_stand_in_test stub output_name suffix case variable)
  add_library(${stub} MODULE ${stub}.cpp)
  add_dependencies(rotviz_test_programs ${stub})
  set_target_properties(${stub} PROPERTIES PREFIX "" OUTPUT_NAME ${output_name} SUFFIX ${suffix}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${stub})
  add_test(NAME cli.${case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties(cli.${case} PROPERTIES
    ENVIRONMENT "${ROTVIZ_TEST_ENV};${variable}=$<TARGET_FILE_DIR:${stub}>" TIMEOUT 120)
endfunction()
rotviz_stand_in_test(osmesa_stub libOSMesa .so.8 gl_library_errors ROTVIZ_OSMESA_STUB)
rotviz_stand_in_test(cairo_stub libcairo .so.2 pdf_library_errors ROTVIZ_CAIRO_STUB)
if(SDL2_FOUND)
  rotviz_stand_in_test(sdl_stub libSDL2-2.0 .so.0 window_library_errors ROTVIZ_SDL_STUB)
endif()

# Print quality (--supersample, --dpi, --from-png) and the timeline example: print_test.py.
foreach(_case supersample_and_dpi from_png_renders_the_same_figure from_png_errors
              timeline_example_scene)
  add_test(NAME cli.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/print_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(cli.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)
endforeach()

# The gallery (every still, the animations as GIF and MP4, index.html) and every preset.
foreach(_case gallery_writes_everything every_preset_renders_at_two_sizes)
  add_test(NAME gallery.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gallery_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(gallery.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 600)
endforeach()

# The viewer (rotviz view): scripts through the real widgets, and the window under Xvfb.
foreach(_case export_equals_render typing_the_singular_value_changes_the_figure
              dragging_the_view_turns_the_camera play_and_scrub script_errors
              screenshot_without_script windowed_under_xvfb idle_window_sleeps)
  add_test(NAME view.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(view.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)
endforeach()

# Live reload (issue 16, item 1): render --watch and view --watch driven as an editor drives them,
# the new flags' errors, and the tutorial's scene files (tests/cli/watch_test.py).
foreach(_case render_follows_saves_in_place_and_by_rename render_error_keeps_the_output
              render_delete_and_recreate render_signals_end_cleanly view_follows_saves
              watch_option_errors tutorial_scenes_render)
  add_test(NAME watch.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/watch_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(watch.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 240)
endforeach()

# frame_range.cpp and contact_sheet.cpp are rotviz_figure's; progress.cpp belongs to the rotviz
# executable, so it is compiled into the test.
rotviz_add_gtest(cli_parse_tests
  SOURCES frame_range_test.cpp contact_sheet_test.cpp
          progress_test.cpp ${PROJECT_SOURCE_DIR}/src/app/animation/progress.cpp
  LIBS rotviz_figure)
target_include_directories(cli_parse_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# --strip: three 64x36 frames side by side give one 192x36 PNG (width and height from IHDR).
add_test(NAME cli.render_strip
  COMMAND sh -c "$<TARGET_FILE:rotviz> render euler-gimbal --strip 0,60,120 --size 64x36 -q -o ${PROJECT_BINARY_DIR}/test-output/strip.png && od -An -tu1 -j16 -N8 ${PROJECT_BINARY_DIR}/test-output/strip.png | tr -s ' ' | grep -qx ' 0 0 0 192 0 0 0 36'")
set_tests_properties(cli.render_strip PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)

# Animation output (issue 7): formats checked with ffprobe and decoded by ffmpeg, contact sheets,
# shards, --resume, progress, signals, missing ffmpeg, full disk (tests/cli/animation_test.py).
set(ROTVIZ_ANIMATION_CASES
  mp4_format gif_format gif_equals_one_pass_gif gif_memory_does_not_grow_with_frames
  webm_format_has_alpha contact_sheet shards_equal_full_run
  resume_renders_only_missing_frames progress_plain_lines progress_on_a_terminal
  sigint_leaves_complete_frames sigterm_leaves_no_partial_video missing_ffmpeg_names_the_package
  video_option_errors full_disk long_sequence_stays_flat)
foreach(_case ${ROTVIZ_ANIMATION_CASES})
  add_test(NAME animation.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/animation_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  # full_disk exits 77 when it cannot mount a tmpfs (not root).
  set_tests_properties(animation.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 180
                       SKIP_RETURN_CODE 77)
endforeach()

# The heap on transparent huge pages (src/app/process/huge_pages): its own process, as it changes malloc.
rotviz_add_gtest(huge_pages_tests
  SOURCES huge_pages_test.cpp ${PROJECT_SOURCE_DIR}/src/app/process/huge_pages.cpp)
target_include_directories(huge_pages_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# `rotviz test` (issue 15): manifests, the report, --update, --init, -j, bad manifests, the report
# in headless Chromium, the manifest's JSON Schema (tests/cli/test_command_test.py), and the
# project's own still and animation goldens run through it (project_goldens: tests/figures.json).
set(ROTVIZ_TEST_COMMAND_CASES
  mutation_fails_exactly_one_figure_and_update_fixes_it jobs_1_and_4_give_identical_reports
  bad_manifests_are_one_line_and_write_nothing figures_equal_render_and_strip
  init_starts_a_working_suite reports_stay_valid_whatever_the_text
  a_dead_worker_is_one_error_and_is_replaced report_opens_in_chromium
  report_fits_1400_and_390_pixels corrupt_golden_is_reported_as_corrupt
  junit_validates_against_jenkins_and_ant
  schema_accepts_the_manifests_and_rejects_bad_ones project_goldens)
foreach(_case ${ROTVIZ_TEST_COMMAND_CASES})
  add_test(NAME test_command.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_command_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(test_command.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 600)
endforeach()

# Every error points at its place (issue 29): a table of broken scenes and manifests, each
# message checked whole (tests/cli/error_places_test.py).
foreach(_case broken_scenes_name_their_place broken_manifests_name_their_place)
  add_test(NAME errors.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/error_places_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(errors.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 300)
endforeach()

# Authoring scene files (issue 16): `rotviz schema` against python3-jsonschema, the broken-scene
# corpus refused by parser and schema, named definitions, `rotviz new` (tests/cli/authoring_test.py).
foreach(_case schema_is_valid_and_committed presets_examples_and_new_files_validate
              broken_scenes_are_refused_by_parser_and_schema definitions_errors_name_their_place
              definitions_render_as_written_out new_writes_starter_and_copies new_refuses_bad_input
              schema_of_manifests_and_where_new_points)
  add_test(NAME authoring.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/authoring_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(authoring.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)
endforeach()

# Vector figures (issue 14): each preset's SVG and PDF against its PNG, occlusion in the SVG,
# text, the LaTeX overlay through pdflatex, bad input (tests/cli/vector_test.py).
set(ROTVIZ_VECTOR_CASES
  axis_behind_opaque_sphere interlocking_rings_hide_each_other hidden_curve_dashed_behind_occluder
  text_is_text two_line_label_is_two_lines latex_overlay_compiles latex_figures_fit_the_page vector_bad_input sphere_shading_matches_png
  side_beside_a_tube_shows coincident_later_wins coincident_later_wins_steep_in_depth
  enclosed_world_axis_stays_inside ring_edge_on_has_no_cracks label_positions_independent_of_size
  smaller_head_at_a_larger_tip_stays_hidden heads_in_a_translucent_sphere_are_behind_it
  straight_shaft_has_no_notches segment_seen_end_on_shows_its_cap
  iou_axis_angle iou_composition iou_euler_branches iou_euler_gimbal iou_euler_gimbal_family
  iou_euler_xyz_rpy iou_euler_zyz iou_exp_map_sphere iou_fixed_point_rotation
  iou_interpolation_sphere iou_no_free_lunch iou_quaternion_double_cover iou_rotating_frame
  iou_sphere_atlas)
foreach(_case ${ROTVIZ_VECTOR_CASES})
  add_test(NAME vector.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vector_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(vector.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)
endforeach()

# Reproducible files (issue 28): every output kind twice at the same time gives the same bytes,
# rotviz test's reports too (but for timings), and renders/ is what the binary makes.
foreach(_case every_format_is_the_same_bytes_twice test_reports_are_the_same_bytes_twice
              renders_are_what_the_binary_makes)
  add_test(NAME reproducible.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reproducible_test.py
            $<TARGET_FILE:rotviz> ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(reproducible.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}"
                       TIMEOUT 600)
endforeach()

# Untrusted manifests, scenes and PNGs (issue 31, items 4-11): what a manifest may reach, what
# errors quote, control characters in paths, terminal output, XML and LaTeX writers, file modes,
# the PNG record's path, long names, --fps and --resume's temporaries (tests/cli/hardening_test.py).
set(ROTVIZ_HARDENING_CASES
  report_directory_link_cannot_leave_the_folder only_the_command_line_allows_outside
  errors_never_quote_a_file_that_is_not_json paths_with_control_characters_are_refused
  terminal_output_is_escaped xml_writers_drop_what_xml_forbids
  latex_overlay_compiles_whatever_the_text files_take_the_umask_and_keep_their_mode
  png_record_holds_no_absolute_path long_names_bounded_fps_and_resume_cleans_its_temporaries)
foreach(_case ${ROTVIZ_HARDENING_CASES})
  add_test(NAME hardening.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(hardening.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 180)
endforeach()

# Recorded orientation logs through `rotviz convert --from-file` (issue 25): log_cli_test.py.
# real_tum_log reads ../shared/data beside the source directory and skips (77) without it.
foreach(_case every_format_prints_the_known_rotations resampled_times_equal_slerp_of_the_samples
              same_keys_and_numbers_as_convert sign_flips_do_not_turn_the_long_way
              gaps_are_slerped_across_and_rate_covers_the_log
              repeated_time_warns_and_strict_refuses corrupt_files_get_one_line_each
              auto_refuses_to_guess_a_quaternion_order usage_errors_exit_2 real_tum_log
              data_tracks_read_only_inside_the_scene_folder
              trajectory_renders_the_tum_log_without_a_scene_file
              a_figure_of_a_log_replays_from_its_png_alone)
  add_test(NAME cli.log_${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/log_cli_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(cli.log_${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120
                       SKIP_RETURN_CODE 77)
endforeach()
# The trajectory case renders the whole TUM log as a PNG, an SVG, a PDF, a sheet and an MP4: 30 s
# in the plain build, beyond 120 s under the sanitizers (a fresh-clone .ci/run, 2026-12-22).
set_tests_properties(cli.log_trajectory_renders_the_tum_log_without_a_scene_file PROPERTIES
                     TIMEOUT 900)

# Issue 31's crash and hang findings: a PNG record nested 100000 deep, labels at their limits,
# scenes of endless work (the work budget), stop signals in a long evaluation: untrusted_test.py.
foreach(_case deep_png_record_is_refused labels_at_the_limits_render endless_scenes_are_refused
              signals_stop_a_long_evaluation signals_stop_rotviz_test_and_its_workers)
  add_test(NAME cli.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/untrusted_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_case})
  set_tests_properties(cli.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 300)
endforeach()

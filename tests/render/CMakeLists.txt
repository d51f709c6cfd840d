# The renderer pinned, deterministic and straight-alpha; the goldens themselves are checked by
# `rotviz test tests/figures.json` (tests/cli: test_command.project_goldens).
rotviz_add_gtest(rotviz_renderer_pixels_test
  SOURCES renderer_pixels_test.cpp
  LIBS rotviz_scene rotviz_render rotviz_output)

# The CLI draws the same pixels as the library: `rotviz render` without --frame (the still),
# checked by `rotviz diff` against the still's golden (labels, title and caption included).
add_test(NAME cli_render_matches_golden
  COMMAND sh -c "$<TARGET_FILE:rotviz> render rotating-frame --size 640x360 -q -o ${PROJECT_BINARY_DIR}/test-output/cli_still.png && $<TARGET_FILE:rotviz> diff ${PROJECT_BINARY_DIR}/test-output/cli_still.png ${PROJECT_SOURCE_DIR}/tests/goldens/still_rotating-frame.png")
set_tests_properties(cli_render_matches_golden PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}")

include(mesh.cmake)

# Figure text without GL: label markup, label placement and occlusion of label anchors.
rotviz_add_gtest(text_layout_tests
  SOURCES text_markup_test.cpp label_layout_test.cpp
  LIBS rotviz_render)

# Figure text drawn (one GL context): labels and title where expected, the same layout at
# 720p and 4K, the readout panel moving the figure right.
rotviz_add_gtest(rotviz_text_render_test
  SOURCES text_render_test.cpp
  LIBS rotviz_scene rotviz_render rotviz_output)
target_compile_definitions(rotviz_text_render_test PRIVATE
  ROTVIZ_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")

# The static layer: every preset's animation with it equals drawing everything (one context).
rotviz_add_gtest(static_layer_tests
  SOURCES static_layer_test.cpp
  LIBS rotviz_scene rotviz_render)

# A long sequence: the same views do the same work (indices drawn, primitives copied, text) and
# the heap stays flat (one context; counters, not clocks).
rotviz_add_gtest(long_run_tests
  SOURCES long_run_test.cpp
  LIBS rotviz_scene rotviz_render)

# LeakSanitizer at exit with a dlopened library's dynamic TLS block where GCC 12's runtime
# misreads it (the cause of the ASan crash of 2026-12-17, docs/hardening.md): the test program
# places the block and must end cleanly under tools/sanitize.sh's options; other builds skip it.
add_library(tls_module MODULE tls_module.cpp)
add_executable(dlopened_tls_test dlopened_tls_test.cpp)
target_link_libraries(dlopened_tls_test PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(rotviz_test_programs tls_module dlopened_tls_test)
add_test(NAME render.dlopened_tls_at_exit
  COMMAND dlopened_tls_test $<TARGET_FILE:tls_module>)
set_tests_properties(render.dlopened_tls_at_exit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

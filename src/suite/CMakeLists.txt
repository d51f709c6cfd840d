# suite: a suite of figures checked against their goldens, GL-free: the manifest of `rotviz test`,
# each figure's result by the two-tier rule of output/image_diff, a finished run and its HTML
# report. Shared by `rotviz test` (app/test: workers, JUnit, summary.json) and the Python
# module's pytest plugin (python/golden_check.cpp), so both write the same report.
add_library(rotviz_suite STATIC
  figure_result.cpp
  golden_comparison.cpp
  manifest.cpp
  report_html.cpp
  suite_run.cpp
)
target_include_directories(rotviz_suite PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_suite PUBLIC rotviz_figure PRIVATE nlohmann_json::nlohmann_json)

# Scene layer (no GL): expressions, parameters, scene JSON, evaluation, camera, presets.
rotviz_add_gtest(scene_tests
  SOURCES expression_test.cpp parameter_test.cpp scene_description_test.cpp evaluate_test.cpp
          timeline_test.cpp camera_view_test.cpp
          camera_test.cpp preset_test.cpp gimbal_test.cpp sphere_figure_test.cpp
          text_template_test.cpp readout_test.cpp scene_text_test.cpp scene_limits_test.cpp
          lecture_figures_test.cpp quaternion_path_test.cpp orientation_log_test.cpp
          work_budget_test.cpp coincidence_test.cpp data_track_test.cpp json_location_test.cpp
  LIBS rotviz_scene)
target_compile_definitions(scene_tests PRIVATE ROTVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

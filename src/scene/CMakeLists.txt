# scene: data (primitives, parameters, timeline, presets, JSON); no GL.
add_library(rotviz_scene STATIC
  camera.cpp
  camera_view.cpp
  coincidence.cpp
  color.cpp
  array_log.cpp
  csv_log.cpp
  data_track.cpp
  definitions.cpp
  did_you_mean.cpp
  euroc_log.cpp
  evaluate.cpp
  expression.cpp
  field_table.cpp
  gimbal.cpp
  json_field.cpp
  jsonl_log.cpp
  kitti_log.cpp
  log_columns.cpp
  log_reader.cpp
  npy_log.cpp
  orbit.cpp
  orientation_log.cpp
  quaternion_path.cpp
  parameter.cpp
  preset.cpp
  readout.cpp
  rotation_spec.cpp
  saved_scene.cpp
  scene_description.cpp
  scene_schema.cpp
  sphere_grid.cpp
  text_template.cpp
  timeline.cpp
  tum_log.cpp
  user_text.cpp
  work_budget.cpp
)
file(GLOB ROTVIZ_PRESETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/scenes/*.json)
rotviz_embed(rotviz_scene preset_sources ${ROTVIZ_PRESETS})
# The logs a preset's data tracks read when no --data is given (the trajectory preset's), beside
# the presets so that assets/scenes/trajectory.json read as a scene file finds the same bytes (a
# copy of examples/tum-fr1-xyz-first200.txt: a link leading out of the folder would be refused).
rotviz_embed(rotviz_scene preset_data ${PROJECT_SOURCE_DIR}/assets/scenes/tum-fr1-xyz-first200.txt)
target_include_directories(rotviz_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_scene PUBLIC rotviz_so3 Eigen3::Eigen nlohmann_json::nlohmann_json)

# so3: rotation math (Eigen, double precision, no GL).
add_library(rotviz_so3 STATIC
  so3.cpp
  quaternion.cpp
  axis_angle.cpp
  exp_log.cpp
  euler.cpp
  rotation_kind.cpp
)
target_include_directories(rotviz_so3 PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_so3 PUBLIC Eigen3::Eigen)

# so3 tests: the rotation-math library (GoogleTest) and `rotviz convert` (a Python driver).
rotviz_add_gtest(so3_tests
  SOURCES cases.cpp test_so3.cpp test_quaternion.cpp test_axis_angle.cpp test_exp_log.cpp
          test_euler.cpp test_accuracy.cpp
  LIBS rotviz_so3)

# so3 tests: the rotation-math library (GoogleTest) and `rotviz convert` (a Python driver).
rotviz_add_gtest(so3_tests
  SOURCES cases.cpp test_so3.cpp test_quaternion.cpp test_axis_angle.cpp test_exp_log.cpp
          test_euler.cpp test_accuracy.cpp
  LIBS rotviz_so3)

# `rotviz convert` is split into src/app/convert.cpp, convert_json.cpp and convert_rotation.cpp.
# Until src/app/CMakeLists.txt (the lead's) lists the two helpers, add them to the rotviz target
# here; once listed there, this block does nothing.
if(TARGET rotviz)
  get_target_property(_rotviz_sources rotviz SOURCES)
  foreach(_src convert_json.cpp convert_rotation.cpp)
    list(FIND _rotviz_sources ${_src} _found)
    if(_found EQUAL -1)
      target_sources(rotviz PRIVATE ${PROJECT_SOURCE_DIR}/src/app/${_src})
    endif()
  endforeach()
endif()

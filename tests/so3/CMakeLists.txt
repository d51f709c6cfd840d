# so3 tests: the rotation-math library (GoogleTest) and `rotviz convert` (a Python driver).
rotviz_add_gtest(so3_tests
  SOURCES cases.cpp test_so3.cpp test_quaternion.cpp test_axis_angle.cpp test_exp_log.cpp
          test_euler.cpp test_accuracy.cpp test_reference.cpp
  LIBS rotviz_so3 nlohmann_json::nlohmann_json)
target_compile_definitions(so3_tests PRIVATE
  ROTVIZ_SO3_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/reference/scipy_reference.json")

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

# `rotviz convert` end to end (contract, bad input, exit codes), checked with Debian's scipy.
if(TARGET rotviz)
  add_test(NAME so3_convert_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/convert_cli_test.py $<TARGET_FILE:rotviz>)
  set_tests_properties(so3_convert_cli PROPERTIES TIMEOUT 120)
endif()

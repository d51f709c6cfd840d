# so3 tests: the rotation-math library (GoogleTest) and `rotviz convert` (a Python driver).
rotviz_add_gtest(so3_tests
  SOURCES cases.cpp test_so3.cpp test_quaternion.cpp test_axis_angle.cpp test_exp_log.cpp
          test_euler.cpp test_accuracy.cpp test_reference.cpp
  LIBS rotviz_so3 nlohmann_json::nlohmann_json)
target_compile_definitions(so3_tests PRIVATE
  ROTVIZ_SO3_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/reference/scipy_reference.json")

# `rotviz convert` end to end (contract, bad input, exit codes), checked with Debian's scipy.
if(TARGET rotviz)
  add_test(NAME so3_convert_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/convert_cli_test.py $<TARGET_FILE:rotviz>
            Contract BadInput CommandLine)
  set_tests_properties(so3_convert_cli PROPERTIES TIMEOUT 120)
  # Issue 18: random bytes, random UTF-8 and invalid sequences in, strict UTF-8 JSON Lines out.
  add_test(NAME so3_convert_utf8
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/convert_cli_test.py $<TARGET_FILE:rotviz>
            Utf8)
  set_tests_properties(so3_convert_utf8 PROPERTIES TIMEOUT 120)
endif()

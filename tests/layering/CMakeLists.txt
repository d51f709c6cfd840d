# The layering of src/ (so3 < scene < render < output < app; GL only in render/), read from the
# #include lines: tests/layering/include_layers_test.py.
add_test(NAME layering.includes
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.includes PROPERTIES TIMEOUT 60)

# Every JSON parse has a depth limit: nlohmann's parse only inside scene::parse_json_text.
add_test(NAME layering.one_json_parser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/one_json_parser_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.one_json_parser PROPERTIES TIMEOUT 60)
